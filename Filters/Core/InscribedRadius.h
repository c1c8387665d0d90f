// The radius of the largest sphere centred on each centerline point that
// stays inside the lumen: the distance to the nearest wall in 3D. A circle
// fitted to the wall in the normal plane (LumenCentering.h) is an
// equivalent radius: where the lumen is not round (a bifurcation, an
// aneurysm's neck, a branch origin) it reaches into the wall, by up to
// twice the clearance at a carotid bifurcation. A virtual fixture built on
// it would let the sphere touch the wall, so the corridor takes this one.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace mrnav {

/// The wall point nearest a centre point.
struct NearestWall
{
  double distance = 0.0;
  /// Unit vector from the centre point towards that wall point.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

struct InscribedRadiusOptions
{
  /// Within this many equivalent radii of a path end, a nearest wall lying
  /// ahead of the end along the path (a cap, or the vessel's blind end) is
  /// not a wall the sphere passes beside: there the radius is held at that of
  /// the nearest point inward whose nearest wall is beside it.
  double endReach = 2.0;
  /// |direction . tangent| above this puts the nearest wall ahead (45 deg).
  double aheadCosine = 0.7071;
};

struct InscribedRadii
{
  /// One radius per point (same units as the points); 0 where the point
  /// lies outside the lumen.
  std::vector<double> radius;
  /// Points the inside test put outside the lumen.
  int pointsOutside = 0;
  /// Points near an end whose radius was held because the wall ahead was a cap.
  int pointsHeldAtEnds = 0;
};

/// `points` (at least two) are a path's centre points in order,
/// `equivalentRadius` the fitted radius at each (for the reach at the ends);
/// `nearestWall(p)` the wall nearest p, `inside(p)` whether p is in the
/// lumen. Throws std::invalid_argument on inconsistent sizes.
InscribedRadii ComputeInscribedRadii(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& equivalentRadius,
  const std::function<NearestWall(const Eigen::Vector3d&)>& nearestWall,
  const std::function<bool(const Eigen::Vector3d&)>& inside,
  const InscribedRadiusOptions& options = {});

} // namespace mrnav
