// The smoothing of a centred path (SmoothAlongPath): it removes wall-scale
// jitter from a bend without pulling the bend inwards, keeps the end points,
// never widens the lumen radius, and does not average a narrowing away.
#include "LumenCentering.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Three quarters of a circle of radius `bend` (grid units, mm) sampled every
// `step`, in a lumen of radius `lumen`, each point displaced by up to
// `jitter` at random.
mrnav::CenteredPath NoisyArc(double bend, double lumen, double step, double jitter)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  mrnav::CenteredPath path;
  const int n = static_cast<int>(std::round(1.5 * kPi * bend / step));
  for (int k = 0; k <= n; ++k) {
    const double angle = 1.5 * kPi * k / n;
    Eigen::Vector3d p(bend * std::cos(angle), bend * std::sin(angle), 0.0);
    if (k > 0 && k < n) {
      p += Eigen::Vector3d(offset(random), offset(random), offset(random));
    }
    path.points.push_back(p);
    path.radius.push_back(lumen);
    path.fitted.push_back(true);
  }
  return path;
}

// Curvature through three points: 1 / circumradius.
double Curvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return 2.0 * (b - a).cross(c - a).norm() / ((b - a).norm() * (c - b).norm() * (c - a).norm());
}

struct ArcErrors
{
  double worstDistance = 0.0;  // from the true circle, mm
  double worstCurvature = 0.0; // relative, over 4 mm chords
};

// Over the points farther than `margin` (mm) from the ends: there the
// reflection through the end point straightens the smoothed path (its
// curvature falls to zero at the end), which is measured apart.
ArcErrors Errors(const mrnav::CenteredPath& path, double bend, double step, double margin)
{
  ArcErrors errors;
  const int chord = static_cast<int>(std::round(4.0 / step));
  const std::size_t skip = static_cast<std::size_t>(std::ceil(margin / step));
  for (std::size_t k = skip; k + skip < path.points.size(); ++k) {
    errors.worstDistance =
      std::max(errors.worstDistance, std::abs(path.points[k].head<2>().norm() - bend));
    errors.worstDistance = std::max(errors.worstDistance, std::abs(path.points[k].z()));
    if (k >= static_cast<std::size_t>(chord) && k + chord < path.points.size()) {
      const double curvature =
        Curvature(path.points[k - chord], path.points[k], path.points[k + chord]);
      errors.worstCurvature = std::max(errors.worstCurvature, std::abs(curvature * bend - 1.0));
    }
  }
  return errors;
}

TEST(SmoothAlongPath, RemovesJitterFromABendWithoutPullingItInwards)
{
  // A 20 mm bend in an 8 mm lumen, centred to within 0.3 mm per 0.9 mm step
  // (an aorta, slices of 1.5 mm): the jitter alone puts the curvature of
  // 4 mm chords 25 % or more away from the bend's.
  const double bend = 20.0, lumen = 8.0, step = 0.9;
  mrnav::CenteredPath path = NoisyArc(bend, lumen, step, 0.3);
  const ArcErrors before = Errors(path, bend, step, 0.0);
  ASSERT_GT(before.worstCurvature, 0.25);

  // A kernel of 0.75 lumen radii (6 mm): a Gaussian alone would pull the
  // bend in by about sigma^2 / (2 bend) = 0.9 mm; twicing keeps it.
  mrnav::SmoothAlongPath(path, 0.75, 0.75);
  const ArcErrors after = Errors(path, bend, step, 3.0 * 6.0);
  EXPECT_LT(after.worstDistance, 0.15);
  EXPECT_LT(after.worstCurvature, 0.1);
  // Next to the ends the path straightens but stays in the lumen's middle.
  EXPECT_LT(Errors(path, bend, step, 0.0).worstDistance, 0.1 * lumen);

  // Without the radius term the kernel is 0.75 mm: the jitter stays.
  mrnav::CenteredPath narrow = NoisyArc(bend, lumen, step, 0.3);
  mrnav::SmoothAlongPath(narrow, 0.75, 0.0);
  EXPECT_GT(Errors(narrow, bend, step, 3.0 * 6.0).worstCurvature, 2.0 * after.worstCurvature);
}

TEST(SmoothAlongPath, KeepsTheEndPointsAndNeverWidensTheLumen)
{
  const double bend = 20.0, lumen = 8.0, step = 0.9;
  const mrnav::CenteredPath original = NoisyArc(bend, lumen, step, 0.3);
  mrnav::CenteredPath path = original;
  mrnav::SmoothAlongPath(path, 0.75, 0.75);
  EXPECT_LT((path.points.front() - original.points.front()).norm(), 1e-12);
  EXPECT_LT((path.points.back() - original.points.back()).norm(), 1e-12);
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    // A sphere of radius r at the old centre holds one of r - |shift| at the
    // new one: that, and no more, is the radius after smoothing.
    const double shift = (path.points[k] - original.points[k]).norm();
    EXPECT_NEAR(path.radius[k], lumen - shift, 1e-12) << "point " << k;
  }
}

TEST(SmoothAlongPath, DoesNotAverageANarrowingAway)
{
  // A straight 60 mm vessel of radius 4 mm narrowed to 2 mm over 2 mm: the
  // points' kernel is 3 mm wide there, the radii's only 0.75 mm.
  mrnav::CenteredPath path;
  for (int k = 0; k <= 120; ++k) {
    const double z = 0.5 * k;
    path.points.emplace_back(0.0, 0.0, z);
    path.radius.push_back(std::abs(z - 30.0) <= 1.0 ? 2.0 : 4.0);
    path.fitted.push_back(true);
  }
  mrnav::SmoothAlongPath(path, 0.75, 0.75);
  EXPECT_LT(*std::min_element(path.radius.begin(), path.radius.end()), 2.2);
  for (const Eigen::Vector3d& p : path.points) {
    EXPECT_LT(p.head<2>().norm(), 1e-12); // a straight line stays straight
  }
}

} // namespace
