// The paths of a centerline file as other tools write them:
//
// - one polyline (MRNav, 3D Slicer's VMTK extension): the path, first point
//   first;
// - several polylines that share their first point (vmtkcenterlines: one
//   cell per source-target path, the trunk repeated in each): each cell is a
//   path;
// - a tree of short segments (SimVascular: two-point line cells whose ends
//   coincide): assembled into one path from the common inlet to each outlet.
//
// Points closer than a tolerance are one node, so segments that meet join.
// The inlet of a tree is the end where an arc-length array (SimVascular's
// Path, VMTK's Abscissas) is smallest, else the widest end (the inflow of a
// vascular tree is its largest vessel).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace mrnav {

struct CenterlinePaths
{
  /// Point ids of each path, inlet first, consecutive points distinct.
  std::vector<std::vector<std::size_t>> paths;
  /// "one polyline", "paths sharing their start" or "tree of segments".
  std::string layout;
};

/// The paths of polyline `cells` (point ids into `points`). `inletHint` (one
/// value per point: an arc length from the inlet) or else `radii` (one per
/// point) choose a tree's inlet; either may be empty. Paths are in the order
/// their outlets first appear in the cells. Throws std::invalid_argument when
/// there is no polyline of two distinct points, an id is out of range or a
/// point is not finite.
CenterlinePaths findCenterlinePaths(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::vector<std::size_t>>& cells,
                                    const std::vector<double>& inletHint,
                                    const std::vector<double>& radii,
                                    double mergeTolerance);

/// Length of a path along its points.
double pathLength(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& path);

/// The path whose last point is nearest `target`.
std::size_t pathEndingNearest(const std::vector<Eigen::Vector3d>& points,
                              const CenterlinePaths& found,
                              const Eigen::Vector3d& target);

} // namespace mrnav
