// A centerline file as the filters that take other tools' centerlines read
// it (MRNav Centerline Path, MRNav Vessel Network): points and radii in
// patient LPS, times the unit scale, the polylines as point ids, and the
// inlet's hint where the file has one.
#ifndef MRNavCenterlineFile_h
#define MRNavCenterlineFile_h

#include "CenterlineTracts.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <Eigen/Core>

#include <cstddef>
#include <stdexcept>
#include <string>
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

/// The tract order of VMTK's branch extraction: `centerlineIds` and
/// `tractIds` get each polyline's CenterlineIds and TractIds (the cell
/// arrays' values at the lines, which follow the vertices in a polydata's
/// cell numbering). False when the input has neither array; throws naming
/// the array when it has only one, or one that is not a single value per
/// cell.
inline bool ReadTractIds(vtkPolyData* input,
                         std::vector<double>& centerlineIds,
                         std::vector<double>& tractIds)
{
  vtkCellData* cellData = input->GetCellData();
  vtkDataArray* centerline = cellData->GetArray(kCenterlineIdsArrayName);
  vtkDataArray* tract = cellData->GetArray(kTractIdsArrayName);
  if (!centerline && !tract) {
    return false;
  }
  const auto quoted = [](const char* name) { return std::string("'") + name + "'"; };
  if (!centerline || !tract) {
    const char* has = centerline ? kCenterlineIdsArrayName : kTractIdsArrayName;
    const char* lacks = centerline ? kTractIdsArrayName : kCenterlineIdsArrayName;
    throw std::invalid_argument("the centerline has a " + quoted(has) + " cell array but no " +
                                quoted(lacks) +
                                " one: VMTK's branch extraction gives both (which centerline each "
                                "tract belongs to, and its place along it)");
  }
  const vtkIdType first = input->GetNumberOfVerts();
  const vtkIdType lines = input->GetNumberOfLines();
  for (vtkDataArray* array : { centerline, tract }) {
    if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() < first + lines) {
      throw std::invalid_argument("the " + quoted(array->GetName()) +
                                  " cell array must have one value per cell");
    }
  }
  centerlineIds.clear();
  tractIds.clear();
  for (vtkIdType k = 0; k < lines; ++k) {
    centerlineIds.push_back(centerline->GetTuple1(first + k));
    tractIds.push_back(tract->GetTuple1(first + k));
  }
  return true;
}

/// VMTK's branch extraction in `file`: each centerline's tracts laid end
/// to end again (centerlinesFromTracts), its joint's copy within 0.01 mm
/// (VMTK's float copy) dropped. Nothing without the two cell arrays;
/// throws as ReadTractIds and centerlinesFromTracts.
inline void JoinBranchExtractorTracts(vtkPolyData* input, CenterlineFile& file)
{
  std::vector<double> centerlineIds, tractIds;
  if (ReadTractIds(input, centerlineIds, tractIds)) {
    file.cells = centerlinesFromTracts(file.points, file.cells, centerlineIds, tractIds, 1e-2);
  }
}

} // namespace mrnav

#endif
