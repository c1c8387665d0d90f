#include "InscribedRadius.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrnav {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();
// How far beyond a point's equivalent radius the nearest wall is first
// looked for (a query that finds none there searches everywhere).
constexpr double kHintReach = 1.5;

void ForRanges(const PointRanges& ranges,
               std::size_t count,
               const std::function<void(std::size_t, std::size_t)>& body)
{
  if (ranges) {
    ranges(count, body);
  } else if (count > 0) {
    body(0, count);
  }
}

} // namespace

InscribedRadii ComputeInscribedRadii(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<double>& equivalentRadius,
                                     const WallQuery& nearestWall,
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
  // Per point (bytes, not std::vector<bool>'s shared words: the points may
  // be measured concurrently): outside the lumen, and whether the nearest
  // wall of a point near an end lies ahead of it.
  std::vector<char> outside(count, 0), capAhead(count, 0);
  const auto measure = [&](std::size_t n) {
    if (!inside(points[n])) {
      outside[n] = 1;
      return;
    }
    // Some wall lies about an equivalent radius away (the fitted circle runs
    // through wall points): the query need not search much farther.
    const NearestWall wall = nearestWall(points[n], kHintReach * equivalentRadius[n]);
    result.radius[n] = wall.distance;
    const double reach = options.endReach * equivalentRadius[n];
    if (abscissa[n] >= reach && length - abscissa[n] >= reach) {
      return;
    }
    // The path's direction over about a radius, not a point's step: the
    // first steps from a seed may turn.
    std::size_t before = n, after = n;
    while ((points[after] - points[before]).norm() < equivalentRadius[n] &&
           (before > 0 || after + 1 < count)) {
      before = before > 0 ? before - 1 : before;
      after = after + 1 < count ? after + 1 : after;
    }
    const Eigen::Vector3d chord = points[after] - points[before];
    const double chordLength = chord.norm();
    if (chordLength > 0.0 &&
        std::abs(wall.direction.dot(chord) / chordLength) > options.aheadCosine) {
      capAhead[n] = 1;
    }
  };
  ForRanges(options.ranges, count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t n = begin; n < end; ++n)
      measure(n);
  });
  result.pointsOutside = static_cast<int>(std::count(outside.begin(), outside.end(), 1));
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

std::vector<Eigen::Vector3d> CentreForClearance(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& equivalentRadius,
  const WallQuery& nearestWall,
  const std::function<bool(const Eigen::Vector3d&)>& inside,
  const ClearanceCentringOptions& options,
  double* moved)
{
  const std::size_t count = points.size();
  if (count < 2 || equivalentRadius.size() != count) {
    throw std::invalid_argument("clearance centring needs at least two points and one "
                                "equivalent radius per point");
  }
  if (!nearestWall || !inside) {
    throw std::invalid_argument("clearance centring needs a nearest-wall query and an inside test");
  }
  // The wall nearest p, or none (distance 0) outside the lumen.
  const auto wallOf = [&](const Eigen::Vector3d& p, double within) {
    return inside(p) ? nearestWall(p, within) : NearestWall{};
  };
  std::vector<double> abscissa(count, 0.0);
  for (std::size_t n = 1; n < count; ++n) {
    abscissa[n] = abscissa[n - 1] + (points[n] - points[n - 1]).norm();
  }
  std::vector<Eigen::Vector3d> shift(count, Eigen::Vector3d::Zero());
  std::vector<double> start(count, -1.0); // each point's clearance, once known
  // Each interior point's climb, on its own (concurrently with the others').
  const auto climb = [&](std::size_t n) {
    const Eigen::Vector3d chord = points[n + 1] - points[n - 1];
    if (!(chord.norm() > 0.0)) {
      return;
    }
    const Eigen::Vector3d tangent = chord.normalized();
    // Near the ends the reach tapers to zero at the seeds, so that the path
    // leaves them smoothly.
    const double fromEnd = std::min(abscissa[n], abscissa.back() - abscissa[n]);
    const double reach = options.maxShiftFraction * std::min(equivalentRadius[n], fromEnd);
    Eigen::Vector3d best = points[n];
    NearestWall wall = wallOf(best, kHintReach * equivalentRadius[n]);
    start[n] = wall.distance;
    if (!(wall.distance > 0.0) || wall.distance >= options.pinchedFraction * equivalentRadius[n]) {
      return; // outside the lumen, nothing to climb; or not pinched
    }
    // Ascent along the wall distance's gradient (away from the nearest wall
    // point), in the plane across the path; a step that does not deepen is
    // halved. Each accepted step deepens, so the search ends; the bound on
    // queries guards against a distance that keeps rising by ever less.
    double step = options.firstStepFraction * wall.distance;
    const double last = options.lastStepFraction * wall.distance;
    for (int queries = 0; step > last && queries < 64; ++queries) {
      Eigen::Vector3d uphill = -(wall.direction - wall.direction.dot(tangent) * tangent);
      if (!(uphill.norm() > 1e-9)) {
        break; // the nearest wall is straight ahead or behind
      }
      uphill.normalize();
      Eigen::Vector3d trial = best + step * uphill;
      const Eigen::Vector3d offset = trial - points[n];
      if (offset.norm() > reach) {
        trial = points[n] + reach * offset.normalized();
      }
      // The wall is within depth + step of a trial a step from `best`.
      const NearestWall there = wallOf(trial, 1.001 * (wall.distance + step));
      if (there.distance > wall.distance) {
        best = trial;
        wall = there;
        step *= 1.5;
      } else {
        step *= 0.5;
      }
    }
    shift[n] = best - points[n];
  };
  if (count > 2) {
    ForRanges(options.ranges, count - 2, [&](std::size_t begin, std::size_t end) {
      for (std::size_t n = begin + 1; n < end + 1; ++n)
        climb(n);
    });
  }
  // Neighbours move together: a [1 2 1] / 4 pass over the interior shifts
  // (the end points keep theirs, zero).
  for (int pass = 0; pass < options.shiftSmoothingPasses; ++pass) {
    std::vector<Eigen::Vector3d> smoothed = shift;
    for (std::size_t n = 1; n + 1 < count; ++n) {
      smoothed[n] = 0.25 * (shift[n - 1] + 2.0 * shift[n] + shift[n + 1]);
    }
    shift.swap(smoothed);
  }
  std::vector<Eigen::Vector3d> centred = points;
  std::vector<char> taken(count, 0);
  const auto keep = [&](std::size_t n) {
    if (shift[n].isZero()) {
      return;
    }
    // A smoothed shift that would leave less clearance than none is dropped.
    const Eigen::Vector3d candidate = points[n] + shift[n];
    const double before =
      start[n] >= 0.0 ? start[n] : wallOf(points[n], kHintReach * equivalentRadius[n]).distance;
    if (wallOf(candidate, kHintReach * equivalentRadius[n]).distance >= before) {
      centred[n] = candidate;
      taken[n] = 1;
    }
  };
  if (count > 2) {
    ForRanges(options.ranges, count - 2, [&](std::size_t begin, std::size_t end) {
      for (std::size_t n = begin + 1; n < end + 1; ++n)
        keep(n);
    });
  }
  double largest = 0.0;
  for (std::size_t n = 1; n + 1 < count; ++n) {
    if (taken[n])
      largest = std::max(largest, shift[n].norm());
  }
  if (moved) {
    *moved = largest;
  }
  return centred;
}

} // namespace mrnav
