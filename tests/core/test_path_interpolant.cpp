// PathInterpolant: exactness where pchip is exact, the arc-length
// reparameterisation against independent quadrature and finite differences,
// convergence on a helix, closest-point queries, resampling, bad input.
#include "PathInterpolant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> helixPoints(double a, double b, double turns, int n)
{
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * kPi * turns * i / (n - 1);
    p.emplace_back(a * std::cos(t), a * std::sin(t), b * t);
  }
  return p;
}

// A wiggly 3D path with uneven spacing, in metres (vessel-sized).
std::vector<Eigen::Vector3d> wigglyPoints()
{
  std::vector<Eigen::Vector3d> p;
  double t = 0.0;
  for (int i = 0; i < 60; ++i) {
    t += 0.05 + 0.04 * std::sin(1.7 * i);
    p.emplace_back(0.02 * t + 0.004 * std::sin(3 * t),
                   0.006 * std::cos(2 * t),
                   0.003 * std::sin(5 * t) + 0.001 * t * t);
  }
  return p;
}

TEST(PathInterpolant, StraightLineIsExact)
{
  const Eigen::Vector3d origin(0.01, -0.02, 0.03), direction = Eigen::Vector3d(1, 2, -2) / 3.0;
  std::vector<Eigen::Vector3d> points;
  for (double s : { 0.0, 0.001, 0.0012, 0.004, 0.0041, 0.01 }) {
    points.push_back(origin + s * direction);
  }
  const mrnav::PathInterpolant path(points, { 1e-3, 1e-3, 1.5e-3, 2e-3, 2e-3, 1e-3 });
  EXPECT_NEAR(path.length_m(), 0.01, 1e-16);
  for (double s : { 0.0, 0.0005, 0.0011, 0.003, 0.00405, 0.0099, 0.01 }) {
    const mrnav::CurveDerivatives d = path.derivatives(s);
    EXPECT_LT((d.position - (origin + s * direction)).norm(), 1e-16);
    EXPECT_LT((d.first - direction).norm(), 1e-14);
    EXPECT_LT(d.second.norm(), 1e-9); // 1/m; zero up to rounding of the cubic
    EXPECT_LT(d.third.norm(), 1e-5);
  }
  // Outside [0, L] the ends are held.
  EXPECT_LT((path.position(-1.0) - origin).norm(), 1e-16);
  EXPECT_LT((path.position(1.0) - (origin + 0.01 * direction)).norm(), 1e-16);
  EXPECT_NEAR(path.radius_m(0.0012), 1.5e-3, 1e-17);
}

// Composite Simpson on 400 panels per chord interval, from the chord
// derivatives: independent of the adaptive Gauss rule of the class.
double bruteForceLength(const mrnav::PathInterpolant& path)
{
  const std::vector<double>& u = path.chordKnots_m();
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < u.size(); ++k) {
    const int m = 400;
    const double h = (u[k + 1] - u[k]) / m;
    auto speed = [&](int i) {
      // Stay inside the interval at its ends, where r'' may jump.
      const double x = std::clamp(u[k] + i * h, u[k], std::nextafter(u[k + 1], u[k]));
      return path.chordDerivatives(x).first.norm();
    };
    double sum = speed(0) + speed(m);
    for (int i = 1; i < m; ++i) {
      sum += (i % 2 ? 4.0 : 2.0) * speed(i);
    }
    total += sum * h / 3.0;
  }
  return total;
}

TEST(PathInterpolant, ArcLengthMatchesIndependentQuadrature)
{
  const mrnav::PathInterpolant path(wigglyPoints());
  const double reference = bruteForceLength(path);
  EXPECT_NEAR(path.length_m(), reference, 1e-12 * reference);
  // Node abscissas: chord <= arc between consecutive nodes.
  const auto& s = path.nodeAbscissas_m();
  const auto& u = path.chordKnots_m();
  for (std::size_t k = 1; k < s.size(); ++k) {
    EXPECT_GE(s[k] - s[k - 1], (u[k] - u[k - 1]) * (1 - 1e-14));
  }
}

TEST(PathInterpolant, AbscissaIsArcLengthAndDerivativesAreConsistent)
{
  const mrnav::PathInterpolant path(wigglyPoints());
  const double length = path.length_m();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const double s = length * uniform(rng);
    const mrnav::CurveDerivatives d = path.derivatives(s);
    EXPECT_NEAR(d.first.norm(), 1.0, 1e-13);                                  // unit speed in s
    EXPECT_NEAR(d.first.dot(d.second), 0.0, 1e-11 * d.second.norm() + 1e-12); // r' . r'' = 0
    EXPECT_NEAR(path.abscissaAtChordParameter(path.chordParameter(s)), s, 1e-13 * length);
  }
  // Derivatives against central differences of the next lower one, at
  // points a safe distance from the nodes (where r'' and r''' jump).
  const auto& nodes = path.nodeAbscissas_m();
  for (std::size_t k = 0; k + 1 < nodes.size(); k += 7) {
    const double s = 0.5 * (nodes[k] + nodes[k + 1]);
    const double h = 1e-3 * (nodes[k + 1] - nodes[k]);
    const mrnav::CurveDerivatives d = path.derivatives(s);
    const mrnav::CurveDerivatives plus = path.derivatives(s + h), minus = path.derivatives(s - h);
    const Eigen::Vector3d fd1 = (plus.position - minus.position) / (2 * h);
    const Eigen::Vector3d fd2 = (plus.first - minus.first) / (2 * h);
    const Eigen::Vector3d fd3 = (plus.second - minus.second) / (2 * h);
    EXPECT_LT((fd1 - d.first).norm(), 1e-6) << "segment " << k;
    EXPECT_LT((fd2 - d.second).norm(), 1e-6 * (1.0 + d.second.norm())) << "segment " << k;
    EXPECT_LT((fd3 - d.third).norm(), 1e-5 * (1.0 + d.third.norm())) << "segment " << k;
  }
}

TEST(PathInterpolant, HelixLengthConvergesAtThirdOrder)
{
  // Pchip of sampled points is O(h^3) accurate, so the interpolant's length
  // approaches the helix's 2 pi N sqrt(a^2 + b^2) at that rate.
  const double a = 0.01, b = 0.003, turns = 3.0;
  const double exact = 2 * kPi * turns * std::hypot(a, b);
  std::vector<double> error;
  for (int n : { 100, 200, 400, 800 }) {
    const mrnav::PathInterpolant path(helixPoints(a, b, turns, n));
    error.push_back(std::abs(path.length_m() / exact - 1.0));
  }
  for (std::size_t i = 1; i < error.size(); ++i) {
    EXPECT_GT(error[i - 1] / error[i], 5.5) << "refinement " << i;
  }
  EXPECT_LT(error[2], 3e-6); // 400 points
}

TEST(PathInterpolant, ClosestPointOnACircle)
{
  const double radius = 0.01;
  std::vector<Eigen::Vector3d> points;
  const int n = 400;
  for (int i = 0; i < n; ++i) { // three quarters of a circle in the z = 0 plane
    const double t = 1.5 * kPi * i / (n - 1);
    points.emplace_back(radius * std::cos(t), radius * std::sin(t), 0.0);
  }
  const mrnav::PathInterpolant path(points);
  // The interpolant itself is off the circle by up to 5.2e-6 R (flat spots
  // where pchip zeroes a coordinate's slope), which bounds what can be
  // asked of distances. Directions are worse conditioned: the nearest point
  // slides by (radial error slope)/(rho R), below 1e-3 rad here, still far
  // below the node spacing of 1.2e-2 rad, so a wrong segment would show.
  double worstDistance = 0.0, worstAngle = 0.0;
  for (double theta : { 0.7, 1.3, 2.9, 3.3, 4.0 }) {
    for (double rho : { 0.5, 0.9, 1.1, 1.5 }) {
      const Eigen::Vector3d q(
        rho * radius * std::cos(theta), rho * radius * std::sin(theta), 0.002 * (rho - 1.0));
      const mrnav::ClosestPathPoint c = path.closestPoint(q);
      const Eigen::Vector3d expected(radius * std::cos(theta), radius * std::sin(theta), 0.0);
      const double expectedDistance = (q - expected).norm();
      const double angle = std::atan2(c.point_m.y(), c.point_m.x());
      const double foundAngle = angle < 0 ? angle + 2 * kPi : angle;
      worstDistance = std::max(worstDistance, std::abs(c.distance_m - expectedDistance));
      worstAngle = std::max(worstAngle, std::abs(foundAngle - theta));
      EXPECT_NEAR(c.distance_m, expectedDistance, 1e-5 * radius) << theta << " " << rho;
      EXPECT_NEAR(foundAngle, theta, 1e-3) << theta << " " << rho;
      // Along the circle, arc length is R times the angle (to the
      // interpolant's length error, 1e-9 m here).
      EXPECT_NEAR(c.abscissa_m, radius * foundAngle, 1e-8);
      // First-order optimality on the interpolant: the offset is normal to it.
      const mrnav::CurveDerivatives d = path.derivatives(c.abscissa_m);
      EXPECT_LT(std::abs((q - c.point_m).dot(d.first)), 1e-10 * c.distance_m);
      EXPECT_LT((d.position - c.point_m).norm(), 1e-14);
      // The hinted query agrees when hinted anywhere nearby.
      const mrnav::ClosestPathPoint h = path.closestPoint(q, radius * theta + 0.002);
      EXPECT_NEAR(h.abscissa_m, c.abscissa_m, 1e-14);
    }
  }
  RecordProperty("worst_distance_error_m", std::to_string(worstDistance));
  RecordProperty("worst_angle_error_rad", std::to_string(worstAngle));
}

TEST(PathInterpolant, ClosestPointIsNoWorseThanDenseSampling)
{
  const mrnav::PathInterpolant path(wigglyPoints());
  std::vector<Eigen::Vector3d> dense;
  for (int i = 0; i <= 20000; ++i) {
    dense.push_back(path.position(path.length_m() * i / 20000.0));
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> box(-0.01, 0.05);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d q(box(rng), 0.4 * box(rng), 0.4 * box(rng));
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& p : dense) {
      brute = std::min(brute, (p - q).norm());
    }
    const mrnav::ClosestPathPoint c = path.closestPoint(q);
    EXPECT_LE(c.distance_m, brute + 1e-15);
    // Dense sampling is within half a sample spacing (~ 5 um) of the truth.
    EXPECT_GT(c.distance_m, brute - 1e-5);
  }
}

TEST(PathInterpolant, HintedQueryStaysOnItsLimbOfAHairpin)
{
  // Two parallel limbs 2 mm apart joined by a half turn.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 20; ++i) {
    points.emplace_back(0.001 * i, 0.0, 0.0);
  }
  for (int i = 1; i < 20; ++i) {
    const double t = kPi * i / 20.0;
    points.emplace_back(0.02 + 0.001 * std::sin(t), 0.001 - 0.001 * std::cos(t), 0.0);
  }
  for (int i = 20; i >= 0; --i) {
    points.emplace_back(0.001 * i, 0.002, 0.0);
  }
  const mrnav::PathInterpolant path(points);
  const Eigen::Vector3d q(0.008, 0.0012, 0.0); // nearer the upper limb
  const mrnav::ClosestPathPoint global = path.closestPoint(q);
  EXPECT_NEAR(global.point_m.y(), 0.002, 1e-12);
  EXPECT_NEAR(global.distance_m, 0.0008, 1e-12);
  const mrnav::ClosestPathPoint tracked = path.closestPoint(q, 0.0075);
  EXPECT_NEAR(tracked.point_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(tracked.abscissa_m, 0.008, 1e-12);
  EXPECT_NEAR(tracked.distance_m, 0.0012, 1e-12);
  // Farther than the fallback distance from the tracked limb: global answer.
  const mrnav::ClosestPathPoint fallback = path.closestPoint(q, 0.0075, 0.001);
  EXPECT_NEAR(fallback.distance_m, 0.0008, 1e-12);
}

TEST(PathInterpolant, ResampleAtSpacing)
{
  std::vector<double> radii;
  const auto points = helixPoints(0.01, 0.003, 1.0, 50);
  for (std::size_t i = 0; i < points.size(); ++i) {
    radii.push_back(0.002 + 0.0005 * std::sin(0.3 * i));
  }
  const mrnav::PathInterpolant path(points, radii);
  const double spacing = 0.001;
  const mrnav::PathSamples samples = path.resample(spacing);
  const std::size_t n = samples.abscissa_m.size();
  ASSERT_EQ(n, static_cast<std::size_t>(std::ceil(path.length_m() / spacing)) + 1);
  ASSERT_EQ(samples.position_m.size(), n);
  ASSERT_EQ(samples.radius_m.size(), n);
  EXPECT_EQ(samples.abscissa_m.front(), 0.0);
  EXPECT_EQ(samples.abscissa_m.back(), path.length_m());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    EXPECT_NEAR(samples.abscissa_m[i] - samples.abscissa_m[i - 1], spacing, 1e-15);
    // Chord of a 1 mm arc with curvature K = 91/m is shorter by K^2 h^2/24
    // = 3.5e-4; the interpolant's curvature wanders up to about twice the
    // helix's (pchip, see PathInterpolant.h), hence the margin.
    const double chord = (samples.position_m[i] - samples.position_m[i - 1]).norm();
    EXPECT_LT(chord, spacing);
    EXPECT_GT(chord, spacing * (1 - 1.5e-3));
  }
  EXPECT_LE(samples.abscissa_m[n - 1] - samples.abscissa_m[n - 2], spacing);
  EXPECT_THROW(path.resample(0.0), std::invalid_argument);
}

TEST(PathInterpolant, RadiusFollowsPchipWithoutOvershoot)
{
  const auto points = helixPoints(0.01, 0.003, 1.0, 30);
  std::vector<double> radii;
  for (std::size_t i = 0; i < points.size(); ++i) {
    radii.push_back(i % 5 == 0 ? 0.003 : 0.002);
  }
  const mrnav::PathInterpolant path(points, radii);
  const auto& nodes = path.nodeAbscissas_m();
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    EXPECT_NEAR(path.radius_m(nodes[k]), radii[k], 1e-15);
  }
  for (int i = 0; i <= 3000; ++i) {
    const double s = path.length_m() * i / 3000.0;
    const double r = path.radius_m(s);
    EXPECT_GE(r, 0.002 - 1e-15);
    EXPECT_LE(r, 0.003 + 1e-15);
  }
  const double s = 0.5 * (nodes[2] + nodes[3]), h = 1e-7;
  EXPECT_NEAR(path.radiusSlope(s), (path.radius_m(s + h) - path.radius_m(s - h)) / (2 * h), 1e-6);
  EXPECT_THROW(mrnav::PathInterpolant(points).radius_m(0.0), std::invalid_argument);
}

TEST(PathInterpolant, RejectsBadInput)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using V = Eigen::Vector3d;
  EXPECT_THROW(mrnav::PathInterpolant(std::vector<V>{ V(0, 0, 0) }), std::invalid_argument);
  EXPECT_THROW(mrnav::PathInterpolant(std::vector<V>{ V(0, 0, 0), V(1, 0, 0), V(1, 0, 0) }),
               std::invalid_argument);
  EXPECT_THROW(mrnav::PathInterpolant(std::vector<V>{ V(0, 0, 0), V(nan, 0, 0) }),
               std::invalid_argument);
  EXPECT_THROW(mrnav::PathInterpolant(std::vector<V>{ V(0, 0, 0), V(1, 0, 0) }, { 1.0 }),
               std::invalid_argument);
  EXPECT_THROW(mrnav::PathInterpolant(std::vector<V>{ V(0, 0, 0), V(1, 0, 0) }, { 1.0, -1.0 }),
               std::invalid_argument);
  const mrnav::PathInterpolant path(std::vector<V>{ V(0, 0, 0), V(1, 0, 0) });
  EXPECT_THROW(path.position(nan), std::invalid_argument);
  EXPECT_THROW(path.closestPoint(V(nan, 0, 0)), std::invalid_argument);
  Eigen::MatrixX3d m(3, 3);
  m << 0, 0, 0, 1, 0, 0, 1, 1, 0;
  EXPECT_EQ(mrnav::PathInterpolant(m).position(0.0), Eigen::Vector3d::Zero());
  EXPECT_LT((mrnav::PathInterpolant(m).position(2.0) - Eigen::Vector3d(1, 1, 0)).norm(), 1e-15);
}

TEST(PathInterpolant, FlowRadiusIsItsOwnOrTheRadius)
{
  const std::vector<Eigen::Vector3d> points = {
    { 0.0, 0.0, 0.0 }, { 1e-3, 0.0, 0.0 }, { 2e-3, 0.5e-3, 0.0 }, { 3e-3, 0.5e-3, 0.0 }
  };
  mrnav::PathInterpolant path(points, { 1e-3, 1e-3, 0.8e-3, 1e-3 });
  EXPECT_FALSE(path.hasFlowRadius());
  for (double s : { 0.0, 0.7e-3, 1.9e-3, path.length_m() }) {
    EXPECT_EQ(path.flowRadius_m(s), path.radius_m(s));
    EXPECT_EQ(path.flowRadiusSlope(s), path.radiusSlope(s));
  }
  path.setFlowRadii({ 1.2e-3, 1.4e-3, 1.6e-3, 1.8e-3 });
  EXPECT_TRUE(path.hasFlowRadius());
  const std::vector<double>& nodes = path.nodeAbscissas_m();
  EXPECT_NEAR(path.flowRadius_m(nodes[2]), 1.6e-3, 1e-15);
  EXPECT_NEAR(path.radius_m(nodes[2]), 0.8e-3, 1e-15); // untouched
  // The slope against a central difference of the flow radius.
  const double s = 0.5 * (nodes[1] + nodes[2]), h = 1e-7;
  EXPECT_NEAR(path.flowRadiusSlope(s),
              (path.flowRadius_m(s + h) - path.flowRadius_m(s - h)) / (2.0 * h),
              1e-6);
  EXPECT_THROW(path.setFlowRadii({ 1e-3, 1e-3 }), std::invalid_argument);
  EXPECT_THROW(path.setFlowRadii({ 1e-3, 0.0, 1e-3, 1e-3 }), std::invalid_argument);
}

} // namespace
