// Whole centerlines from the tracts of VMTK's branch extraction
// (vmtkbranchextractor, vtkvmtkCenterlineBranchExtractor).
//
// The branch extractor cuts each source-outlet centerline into tracts at
// the bifurcations: one polyline per tract, with the cell arrays
// CenterlineIds (which centerline it belongs to) and TractIds (its place
// along that centerline, from the source: 0, 1, 2, ...). Consecutive
// tracts of a centerline each carry a copy of the point where they meet.
// The tracts inside a bifurcation (Blanking 1) are tracts like the others
// here: they carry the centerline through the bifurcation. Cells come in
// any order.
//
// Laid end to end again, the tracts are the centerlines the extractor was
// given: paths sharing their start, as findCenterlinePaths reads them.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mrnav {

/// The cell arrays of the branch extractor that order its tracts.
inline constexpr const char* kCenterlineIdsArrayName = "CenterlineIds";
inline constexpr const char* kTractIdsArrayName = "TractIds";

/// The centerlines of tract polylines `cells` (point ids into `points`):
/// `centerlineIds` and `tractIds` hold each cell's ids (one value per
/// cell, whole numbers held as doubles, as a file's arrays are read). Each
/// centerline is its tracts in increasing tract id (a gap in the numbers is
/// passed over), a tract's first point left out where it lies within
/// `samePoint` of the last point laid (the copy of the joint), kept where it
/// does not (a file whose tracts do not repeat their joint). Centerlines in
/// increasing centerline id; one whose tracts have no points is left out.
/// Throws std::invalid_argument naming the array when the arrays' lengths
/// are not the number of cells, an id is not a whole number, or one
/// centerline has two tracts with one tract id; and when a point id is out
/// of range or `samePoint` is negative or not finite.
std::vector<std::vector<std::size_t>> centerlinesFromTracts(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::vector<std::size_t>>& cells,
  const std::vector<double>& centerlineIds,
  const std::vector<double>& tractIds,
  double samePoint);

} // namespace mrnav
