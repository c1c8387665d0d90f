#include "MRNavSurfaceVoxels.h"

#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkNew.h"
#include "vtkOBBTree.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mrnav {

vtkSmartPointer<vtkImageData> VoxeliseClosedSurface(vtkPolyData* surface,
                                                    double voxelSize,
                                                    std::string& error)
{
  double bounds[6];
  surface->GetBounds(bounds);
  int dims[3];
  double origin[3];
  for (int axis = 0; axis < 3; ++axis) {
    origin[axis] = bounds[2 * axis] - 2.0 * voxelSize;
    dims[axis] =
      static_cast<int>(std::ceil((bounds[2 * axis + 1] - bounds[2 * axis]) / voxelSize)) + 5;
  }
  const double voxels = static_cast<double>(dims[0]) * dims[1] * dims[2];
  if (voxels > 2.0e8) {
    error = "voxelising the surface at this voxel size needs too many voxels: increase the "
            "voxel size (or check the unit scale)";
    return nullptr;
  }

  // Inside by ray parity: each column along k crosses the closed wall an
  // even number of times; voxels between an entry and an exit are inside.
  vtkNew<vtkOBBTree> tree;
  tree->SetDataSet(surface);
  tree->BuildLocator();
  const vtkIdType slice = static_cast<vtkIdType>(dims[0]) * dims[1];
  std::vector<unsigned char> inside(static_cast<std::size_t>(voxels), 0);
  vtkNew<vtkPoints> hits;
  std::vector<double> crossings;
  for (int j = 0; j < dims[1]; ++j) {
    for (int i = 0; i < dims[0]; ++i) {
      const double x = origin[0] + i * voxelSize, y = origin[1] + j * voxelSize;
      const double a[3] = { x, y, origin[2] - voxelSize };
      const double b[3] = { x, y, origin[2] + (dims[2] + 1) * voxelSize };
      hits->Reset();
      tree->IntersectWithLine(a, b, hits, nullptr);
      crossings.clear();
      for (vtkIdType n = 0; n < hits->GetNumberOfPoints(); ++n) {
        crossings.push_back(hits->GetPoint(n)[2]);
      }
      std::sort(crossings.begin(), crossings.end());
      std::size_t passed = 0;
      for (int k = 0; k < dims[2]; ++k) {
        const double z = origin[2] + k * voxelSize;
        while (passed < crossings.size() && crossings[passed] < z) {
          ++passed;
        }
        inside[i + dims[0] * j + slice * k] = passed % 2;
      }
    }
  }

  vtkNew<vtkPolyDataNormals> oriented;
  oriented->SetInputData(surface);
  oriented->AutoOrientNormalsOn();
  oriented->SplittingOff();
  oriented->ConsistencyOn();
  oriented->ComputeCellNormalsOn();
  oriented->Update();
  vtkNew<vtkImplicitPolyDataDistance> distance;
  distance->SetInput(oriented->GetOutput());

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(voxelSize, voxelSize, voxelSize);
  vtkNew<vtkFloatArray> values;
  values->SetName("SignedDistance");
  values->SetNumberOfValues(static_cast<vtkIdType>(voxels));
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i) {
        const vtkIdType v = i + dims[0] * j + slice * k;
        bool wall = false;
        for (int axis = 0; axis < 3 && !wall; ++axis) {
          for (int step : { -1, 1 }) {
            int n[3] = { i, j, k };
            n[axis] += step;
            if (n[axis] >= 0 && n[axis] < dims[axis] &&
                inside[n[0] + dims[0] * n[1] + slice * n[2]] != inside[v]) {
              wall = true;
            }
          }
        }
        const double sign = inside[v] ? 1.0 : -1.0;
        double value = 2.0 * voxelSize * sign;
        if (wall) {
          double p[3] = { origin[0] + i * voxelSize,
                          origin[1] + j * voxelSize,
                          origin[2] + k * voxelSize };
          value = sign * std::abs(distance->EvaluateFunction(p));
        }
        values->SetValue(v, static_cast<float>(value));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

} // namespace mrnav
