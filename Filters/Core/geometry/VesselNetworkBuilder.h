// A vessel network from the polylines other tools write (route planning):
//
// - one cell per branch whose junctions are not shared: VMTK's network
//   extraction gives each branch its own copy of the junction point, a
//   little apart (vmtk#324);
// - a tree of short segments whose ends coincide (SimVascular);
// - a polyline with branches that start on its interior (a junction in the
//   middle of a cell).
//
// Polyline ends within the merge tolerance are one junction; a junction
// within it of another polyline's interior point splits that polyline there;
// the branches through a node where only two meet are joined into one. So
// every junction is one shared node, and every branch runs between two
// nodes that are junctions or ends. Loops stay loops.
#pragma once

#include "VesselGraph.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mrnav {

struct VesselNetwork
{
  VesselGraph graph;
  std::vector<Eigen::Vector3d> nodePositions;
  /// Each branch's points from its `from` node to its `to` node, both
  /// included (at the nodes' positions), and the radius at each.
  std::vector<std::vector<Eigen::Vector3d>> branchPoints;
  std::vector<std::vector<double>> branchRadii;
};

/// The network of polyline `cells` (point ids into `points`, a radius per
/// point). Branch lengths run along their points; radii are their
/// length-weighted means. Throws std::invalid_argument when there is no
/// polyline of two distinct points, an id is out of range, a point or a
/// radius is not finite, or the tolerance is not positive.
VesselNetwork buildVesselNetwork(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::vector<std::size_t>>& cells,
                                 const std::vector<double>& radii,
                                 double mergeTolerance);

} // namespace mrnav

namespace mrnav {

/// Paths that start at one source and share their way until they part
/// (vmtkcenterlines: one cell per source-target path, the trunk repeated in
/// each; MRNav's centerline to several targets) as polylines with the
/// shared stretches once, for buildVesselNetwork: the first path whole,
/// then each other from where it parts from them (the last point of its
/// first run within the larger of `mergeTolerance` and half the lumen
/// radius there of a point laid before) to where it joins them again (a
/// loop) or its end, starting and ending at the laid points nearest. A path
/// that never parts adds nothing; one that does not start on them is laid
/// whole. Point ids are into `points`.
std::vector<std::vector<std::size_t>> sharedPathsAsBranches(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::vector<std::size_t>>& paths,
  const std::vector<double>& radii,
  double mergeTolerance);

} // namespace mrnav
