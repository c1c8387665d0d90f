#include "MRNavSurfaceVoxels.h"

#include "SurfaceParity.h"
#include "WallDistanceBand.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkImplicitPolyDataDistance.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace mrnav {

CappedSurface CapOpenEnds(vtkPolyData* surface, double margin)
{
  CappedSurface result;
  result.surface = surface;
  // Boundary edges need shared points: STL files and many writers repeat a
  // point for every cell that uses it. Strips and polygons become triangles.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(surface);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* cleaned = clean->GetOutput();

  std::vector<Eigen::Vector3d> points(cleaned->GetNumberOfPoints());
  for (vtkIdType n = 0; n < cleaned->GetNumberOfPoints(); ++n) {
    cleaned->GetPoint(n, points[n].data());
  }
  std::vector<std::vector<std::int64_t>> polygons;
  vtkCellArray* polys = cleaned->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);) {
    polygons.emplace_back(ids, ids + count);
  }
  result.openings = FindBoundaryLoops(points, polygons);
  if (result.openings.empty()) {
    return result;
  }

  vtkNew<vtkPoints> cappedPoints;
  cappedPoints->SetDataTypeToDouble();
  cappedPoints->DeepCopy(cleaned->GetPoints());
  vtkNew<vtkCellArray> cappedPolys;
  cappedPolys->DeepCopy(polys);
  for (const BoundaryLoop& opening : result.openings) {
    const double length = opening.maximumRadius + margin;
    result.extension.push_back(length);
    const Eigen::Vector3d shift = length * opening.normal;
    const std::size_t rim = opening.points.size();
    const vtkIdType first = cappedPoints->GetNumberOfPoints();
    for (std::int64_t id : opening.points) {
      const Eigen::Vector3d moved = points[id] + shift;
      cappedPoints->InsertNextPoint(moved.data());
    }
    const Eigen::Vector3d centre = opening.centroid + shift;
    const vtkIdType apex = cappedPoints->InsertNextPoint(centre.data());
    for (std::size_t n = 0; n < rim; ++n) {
      // The rim's edge a-b runs against its polygon's direction in the new
      // cells, so the closed surface keeps one orientation (the signed
      // distance's normals need it).
      vtkIdType a = opening.points[n], b = opening.points[(n + 1) % rim];
      vtkIdType c = first + static_cast<vtkIdType>(n);
      vtkIdType d = first + static_cast<vtkIdType>((n + 1) % rim);
      if (opening.followsSurface) {
        std::swap(a, b);
        std::swap(c, d);
      }
      const vtkIdType side1[3] = { a, b, d }, side2[3] = { a, d, c }, fan[3] = { apex, c, d };
      cappedPolys->InsertNextCell(3, side1);
      cappedPolys->InsertNextCell(3, side2);
      cappedPolys->InsertNextCell(3, fan);
    }
  }
  vtkNew<vtkPolyData> closed;
  closed->SetPoints(cappedPoints);
  closed->SetPolys(cappedPolys);
  // Meshes whose cells disagree in orientation (polygon soups, STL) are
  // made consistent too, for the same reason.
  vtkNew<vtkPolyDataNormals> consistent;
  consistent->SetInputData(closed);
  consistent->SplittingOff();
  consistent->ConsistencyOn();
  consistent->AutoOrientNormalsOff();
  consistent->ComputePointNormalsOff();
  consistent->ComputeCellNormalsOff();
  consistent->Update();
  result.surface = consistent->GetOutput();
  return result;
}

bool InExtension(const BoundaryLoop& opening, double extension, const double point[3])
{
  const Eigen::Vector3d offset = Eigen::Vector3d(point[0], point[1], point[2]) - opening.centroid;
  const double axial = offset.dot(opening.normal);
  // A little wider than the rim, so the voxels along the extension's wall
  // count too.
  return axial > 0.0 && axial <= 1.05 * extension &&
         (offset - axial * opening.normal).norm() <= 1.25 * opening.maximumRadius;
}

vtkSmartPointer<vtkImageData> VoxeliseClosedSurface(vtkPolyData* surface,
                                                    double voxelSize,
                                                    std::string& error,
                                                    const std::function<void(double)>& progress)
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

  // Inside by the parity of the wall's crossings along lines through the
  // voxel centres (SurfaceParity.h), each triangle rasterised onto the
  // lines it covers.
  vtkNew<vtkTriangleFilter> triangulated;
  triangulated->SetInputData(surface);
  triangulated->PassLinesOff();
  triangulated->PassVertsOff();
  triangulated->Update();
  vtkPolyData* mesh = triangulated->GetOutput();
  std::vector<Eigen::Vector3d> meshPoints(static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType n = 0; n < mesh->GetNumberOfPoints(); ++n) {
    mesh->GetPoint(n, meshPoints[n].data());
  }
  std::vector<std::array<int, 3>> meshTriangles;
  meshTriangles.reserve(static_cast<std::size_t>(mesh->GetNumberOfPolys()));
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c) {
    mesh->GetCellPoints(c, cell);
    if (cell->GetNumberOfIds() == 3) {
      meshTriangles.push_back({ static_cast<int>(cell->GetId(0)),
                                static_cast<int>(cell->GetId(1)),
                                static_cast<int>(cell->GetId(2)) });
    }
  }
  mrnav::ParityGrid parityGrid;
  parityGrid.origin = Eigen::Vector3d(origin[0], origin[1], origin[2]);
  parityGrid.voxelSize = voxelSize;
  parityGrid.dimensions = { dims[0], dims[1], dims[2] };
  std::vector<unsigned char> inside = mrnav::InsideByParity(meshPoints, meshTriangles, parityGrid);
  const vtkIdType slice = static_cast<vtkIdType>(dims[0]) * dims[1];
  if (progress) {
    progress(0.5);
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(voxelSize, voxelSize, voxelSize);
  vtkNew<vtkFloatArray> values;
  values->SetName("SignedDistance");
  values->SetNumberOfValues(static_cast<vtkIdType>(voxels));
  float* out = values->GetPointer(0);
  // Two voxels inside or outside, except next to the wall (a 6-neighbour on
  // the other side), where the distance comes next.
  const float unknown = std::numeric_limits<float>::infinity();
  vtkSMPTools::For(0, dims[2], [&](vtkIdType firstSlice, vtkIdType endSlice) {
    for (int k = static_cast<int>(firstSlice); k < endSlice; ++k) {
      for (int j = 0; j < dims[1]; ++j) {
        for (int i = 0; i < dims[0]; ++i) {
          const vtkIdType v = i + dims[0] * j + slice * k;
          bool wall = false;
          for (int axis = 0; axis < 3 && !wall; ++axis) {
            for (int step : { -1, 1 }) {
              int n[3] = { i, j, k };
              n[axis] += step;
              if (n[axis] >= 0 && n[axis] < dims[axis] &&
                  (inside[n[0] + dims[0] * n[1] + slice * n[2]] & 1) != (inside[v] & 1)) {
                wall = true;
              }
            }
          }
          out[v] = wall ? unknown : static_cast<float>((inside[v] ? 2.0 : -2.0) * voxelSize);
        }
      }
    }
  });
  constexpr unsigned char kWallBit = 2;
  vtkSMPTools::For(0, static_cast<vtkIdType>(voxels), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType v = begin; v < end; ++v) {
      inside[v] |= std::isinf(out[v]) ? kWallBit : 0;
    }
  });
  // The wall voxels' distance to the nearest triangle, which is within one
  // voxel of each (WallDistanceBand.h), with a little slack for rounding.
  mrnav::LowerToNearbyTriangles(
    meshPoints,
    meshTriangles,
    parityGrid,
    inside,
    kWallBit,
    1.01 * voxelSize,
    out,
    [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
      vtkSMPTools::For(
        0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) { body(begin, end); });
    });
  if (progress) {
    progress(0.9);
  }
  // A voxel the parity put on the wrong side (a line grazing a fold) may
  // have no triangle within reach: VTK's locator measures those few.
  vtkSmartPointer<vtkImplicitPolyDataDistance> farther;
  for (vtkIdType v = 0; v < static_cast<vtkIdType>(voxels); ++v) {
    if (!(inside[v] & kWallBit)) {
      continue;
    }
    double value = out[v];
    if (std::isinf(value)) {
      if (!farther) {
        farther = vtkSmartPointer<vtkImplicitPolyDataDistance>::New();
        farther->SetInput(mesh);
      }
      const vtkIdType i = v % dims[0], j = (v / dims[0]) % dims[1], k = v / slice;
      double p[3] = { origin[0] + i * voxelSize,
                      origin[1] + j * voxelSize,
                      origin[2] + k * voxelSize };
      value = std::abs(farther->EvaluateFunction(p));
    }
    out[v] = static_cast<float>((inside[v] & 1) ? value : -value);
  }
  if (progress) {
    progress(1.0);
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

} // namespace mrnav
