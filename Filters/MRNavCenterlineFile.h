// A centerline file as the filters that take other tools' centerlines read
// it (MRNav Centerline Path, MRNav Vessel Network): points and radii in
// patient LPS, times the unit scale, the polylines as point ids, and the
// inlet's hint where the file has one.
#ifndef MRNavCenterlineFile_h
#define MRNavCenterlineFile_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mrnav {

/// The point array of a route through a vessel network (MRNav Vessel
/// Routes): the share of the inlet's flow at each point, signed along the
/// route. MRNav Centerline Path passes it on; the simulator scales the
/// blood by it.
inline constexpr const char* kFlowShareArrayName = "FlowShare";

/// An arc length from the inlet, when the file has one (its order is all
/// that is used, so its unit does not matter).
inline vtkDataArray* InletHintArray(vtkPolyData* input)
{
  for (const char* name : { "Path", "Abscissas" }) {
    vtkDataArray* array = input->GetPointData()->GetArray(name);
    if (array && array->GetNumberOfComponents() == 1) {
      return array;
    }
  }
  return nullptr;
}

/// Patient LPS: x and y negated from RAS. (Eigen::Vector3d, not an
/// expression outliving its operand.)
inline Eigen::Vector3d ToLPS(const double p[3], bool inputIsRAS)
{
  const double flip = inputIsRAS ? -1.0 : 1.0;
  return Eigen::Vector3d(flip * p[0], flip * p[1], p[2]);
}

/// The input's centerline in patient LPS mm, as the core reads it.
struct CenterlineFile
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  /// The inlet's hint per point, empty when the file has none.
  std::vector<double> hint;
  std::vector<std::vector<std::size_t>> cells;
};

inline CenterlineFile ReadCenterlineFile(vtkPolyData* input,
                                         vtkDataArray* radius,
                                         double unitScale,
                                         bool inputIsRAS)
{
  CenterlineFile file;
  file.points.resize(input->GetNumberOfPoints());
  file.radii.resize(file.points.size());
  vtkDataArray* hintArray = InletHintArray(input);
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i) {
    double p[3];
    input->GetPoint(i, p);
    file.points[i] = ToLPS(p, inputIsRAS) * unitScale;
    file.radii[i] = radius->GetTuple1(i) * unitScale;
    if (hintArray) {
      file.hint.push_back(hintArray->GetTuple1(i));
    }
  }
  vtkNew<vtkIdList> ids;
  input->GetLines()->InitTraversal();
  while (input->GetLines()->GetNextCell(ids)) {
    std::vector<std::size_t> cell;
    for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
      cell.push_back(static_cast<std::size_t>(ids->GetId(n)));
    }
    file.cells.push_back(cell);
  }
  return file;
}

} // namespace mrnav

#endif
