// The open ends of a clipped vessel surface: its boundary loops, their
// geometry (centre, radius, outward normal), and where a seed near an
// opening belongs. Vessel models are usually kept clipped (VMTK, VaMPy,
// SimVascular), so each outlet is a hole in the surface whose rim is one
// loop of boundary edges; the centerline filter caps these before it
// voxelises, and starts and ends its paths at their centres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace mrnav {

struct BoundaryLoop
{
  /// The loop's point ids in walking order (closed: the last joins the first).
  std::vector<std::int64_t> points;
  /// Centre of the rim: the length-weighted mean of its edges, so uneven
  /// sampling along the rim does not pull it aside.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  /// Unit normal of the loop's best plane (Newell), pointing out of the
  /// surface: away from the cells next to the rim.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Length-weighted mean distance of the rim from the centroid, and its
  /// extremes; for a round opening all three are the lumen radius there.
  double meanRadius = 0.0;
  double minimumRadius = 0.0;
  double maximumRadius = 0.0;
  /// Largest distance of a rim point from the loop's plane: a planar cut
  /// gives zero.
  double planeDeviation = 0.0;
  /// Whether the polygons along the rim run its edges in the loop's walking
  /// order (most of them, for a consistently oriented surface all or none):
  /// a cap must run them the other way to keep the surface's orientation.
  bool followsSurface = false;
};

/// Boundary loops of a polygon mesh: edges used by exactly one polygon,
/// walked into closed loops. Point ids must be merged (a shared point has
/// one id). Chains that do not close (a damaged mesh) and loops of fewer
/// than three points are left out. `points` are the mesh's points.
std::vector<BoundaryLoop> FindBoundaryLoops(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<std::vector<std::int64_t>>& polygons);

/// The geometry of one closed loop through `points[ids]`; `inside` is a
/// point on the surface's side of the opening (e.g. the mean of the cells
/// along the rim), which orients the normal outwards.
BoundaryLoop MeasureLoop(const std::vector<Eigen::Vector3d>& points,
                         std::vector<std::int64_t> ids,
                         const Eigen::Vector3d& inside);

/// Distance from `point` to the loop's cap: the disc of radius
/// maximumRadius around the centroid in the loop's plane.
double DistanceToCap(const BoundaryLoop& loop, const Eigen::Vector3d& point);

/// The loop whose opening a seed at `point` was meant for, or -1: the
/// nearest cap within max(reach, loop radius) of the point. A seed clicked
/// roughly at an opening (a little outside it, or just inside the vessel)
/// then starts or ends its path at the opening's centre.
int NearestOpening(const std::vector<BoundaryLoop>& loops,
                   const Eigen::Vector3d& point,
                   double reach);

} // namespace mrnav
