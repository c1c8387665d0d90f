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

/// The wall nearest a point. `within`: the wall is expected no farther
/// (infinity when nothing is known), so a query may search that far first;
/// it must still answer, searching everywhere, when there is none within.
/// With a PointRanges, it (and the inside test) is called concurrently.
using WallQuery = std::function<NearestWall(const Eigen::Vector3d& point, double within)>;

/// Calls body(begin, end) on ranges that cover [0, count) once, possibly
/// concurrently (the caller's thread pool). Empty: one call on the whole
/// range. The points' results do not depend on how they are split.
using PointRanges =
  std::function<void(std::size_t count,
                     const std::function<void(std::size_t begin, std::size_t end)>& body)>;

struct InscribedRadiusOptions
{
  /// Within this many equivalent radii of a path end, a nearest wall lying
  /// ahead of the end along the path (a cap, or the vessel's blind end) is
  /// not a wall the sphere passes beside: there the radius is held at that of
  /// the nearest point inward whose nearest wall is beside it.
  double endReach = 2.0;
  /// |direction . tangent| above this puts the nearest wall ahead (45 deg).
  double aheadCosine = 0.7071;
  /// The points' queries split over threads.
  PointRanges ranges;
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
/// `nearestWall` the wall nearest a point, `inside(p)` whether p is in the
/// lumen. Throws std::invalid_argument on inconsistent sizes.
InscribedRadii ComputeInscribedRadii(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<double>& equivalentRadius,
                                     const WallQuery& nearestWall,
                                     const std::function<bool(const Eigen::Vector3d&)>& inside,
                                     const InscribedRadiusOptions& options = {});

struct ClearanceCentringOptions
{
  /// How far a point may move from where it was, in equivalent radii.
  double maxShiftFraction = 0.5;
  /// The search's first step and the step it stops at, in the point's
  /// clearance.
  double firstStepFraction = 0.25;
  double lastStepFraction = 0.01;
  /// Passes of a [1 2 1] / 4 smoothing of the shifts along the path, so
  /// that neighbours move together.
  int shiftSmoothingPasses = 2;
  /// Only points whose clearance is below this fraction of their equivalent
  /// radius climb: in a round lumen the fitted centre is already where the
  /// clearance is largest, and the search would only trade its sub-voxel
  /// accuracy for the wall's facets.
  double pinchedFraction = 0.75;
  /// The points' searches split over threads.
  PointRanges ranges;
};

/// Moves each pinched interior point (clearance under pinchedFraction of its
/// equivalent radius), in the plane normal to the path there, up the
/// wall distance to where its clearance is locally largest (a pattern
/// search, at most maxShiftFraction of its equivalent radius away). A centre
/// found by circle fits and smoothed along the path cuts the inside of
/// tight bends and leans into a bulge; the corridor, a tube around these
/// points, is then pinched by the wall although the lumen is wide. The
/// ascent stays on the local maximum it starts under, so it does not jump
/// into an aneurysm's sac across the narrower neck. The end points stay
/// put (the seeds). Returns the moved points; `moved` (optional) gets the
/// largest shift.
std::vector<Eigen::Vector3d> CentreForClearance(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& equivalentRadius,
  const WallQuery& nearestWall,
  const std::function<bool(const Eigen::Vector3d&)>& inside,
  const ClearanceCentringOptions& options = {},
  double* moved = nullptr);

} // namespace mrnav
