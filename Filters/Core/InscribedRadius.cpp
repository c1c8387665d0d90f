#include "InscribedRadius.h"

#include <cmath>
#include <stdexcept>

namespace mrnav {

InscribedRadii ComputeInscribedRadii(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& equivalentRadius,
  const std::function<NearestWall(const Eigen::Vector3d&)>& nearestWall,
  const std::function<bool(const Eigen::Vector3d&)>& inside,
  const InscribedRadiusOptions& options)
{
  const std::size_t count = points.size();
  if (count < 2 || equivalentRadius.size() != count) {
    throw std::invalid_argument("inscribed radii need at least two points and one equivalent "
                                "radius per point");
  }
  if (!nearestWall || !inside) {
    throw std::invalid_argument("inscribed radii need a nearest-wall query and an inside test");
  }
  std::vector<double> abscissa(count, 0.0);
  for (std::size_t n = 1; n < count; ++n) {
    abscissa[n] = abscissa[n - 1] + (points[n] - points[n - 1]).norm();
  }
  const double length = abscissa.back();

  InscribedRadii result;
  result.radius.assign(count, 0.0);
  // Whether the nearest wall of a point near an end lies ahead of it.
  std::vector<bool> capAhead(count, false);
  for (std::size_t n = 0; n < count; ++n) {
    if (!inside(points[n])) {
      ++result.pointsOutside;
      continue;
    }
    const NearestWall wall = nearestWall(points[n]);
    result.radius[n] = wall.distance;
    const double reach = options.endReach * equivalentRadius[n];
    if (abscissa[n] >= reach && length - abscissa[n] >= reach) {
      continue;
    }
    const Eigen::Vector3d chord = points[n == count - 1 ? n : n + 1] - points[n == 0 ? 0 : n - 1];
    const double chordLength = chord.norm();
    if (chordLength > 0.0 &&
        std::abs(wall.direction.dot(chord) / chordLength) > options.aheadCosine) {
      capAhead[n] = true;
    }
  }
  // Each held point takes the radius of the nearest point inward, towards the
  // middle of the path, whose wall is beside it.
  for (std::size_t n = 0; n < count; ++n) {
    if (!capAhead[n]) {
      continue;
    }
    const bool nearStart = abscissa[n] < length - abscissa[n];
    for (std::size_t m = n; m < count; nearStart ? ++m : --m) {
      if (!capAhead[m] && result.radius[m] > 0.0) {
        result.radius[n] = result.radius[m];
        ++result.pointsHeldAtEnds;
        break;
      }
      if (!nearStart && m == 0) {
        break;
      }
    }
  }
  return result;
}

} // namespace mrnav
