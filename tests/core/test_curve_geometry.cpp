// Curvature, torsion, Frenet frame and tortuosity: exact formulas on analytic
// curves in several parameterisations, then what sampleCurveGeometry gives
// (from the C2 fit of CurvatureFit.h) on sampled curves.
#include "CurveGeometry.h"

#include "CurvatureFit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Helix r(t) = (a cos t, a sin t, b t), reparameterised as t = v + c sin v so
// that the parameter is neither arc length nor of constant speed.
struct Helix
{
  double a, b, c;
  mrnav::CurveDerivatives at(double v) const
  {
    const double t = v + c * std::sin(v);
    const double t1 = 1 + c * std::cos(v), t2 = -c * std::sin(v), t3 = -c * std::cos(v);
    const Eigen::Vector3d r(a * std::cos(t), a * std::sin(t), b * t);
    const Eigen::Vector3d rt(-a * std::sin(t), a * std::cos(t), b);
    const Eigen::Vector3d rtt(-a * std::cos(t), -a * std::sin(t), 0);
    const Eigen::Vector3d rttt(a * std::sin(t), -a * std::cos(t), 0);
    mrnav::CurveDerivatives d;
    d.position = r;
    d.first = rt * t1;
    d.second = rtt * t1 * t1 + rt * t2;
    d.third = rttt * t1 * t1 * t1 + 3.0 * rtt * t1 * t2 + rt * t3;
    return d;
  }
};

double median(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(CurveGeometry, HelixFromAnalyticDerivatives)
{
  for (const Helix h :
       { Helix{ 0.01, 0.003, 0.0 }, Helix{ 0.01, 0.003, 0.4 }, Helix{ 2.0, -0.5, 0.7 } }) {
    const double k = h.a / (h.a * h.a + h.b * h.b), tau = h.b / (h.a * h.a + h.b * h.b);
    for (int i = 0; i < 50; ++i) {
      const double v = 0.37 * i;
      const mrnav::CurveDerivatives d = h.at(v);
      EXPECT_NEAR(mrnav::curvature(d.first, d.second), k, 1e-12 * k);
      EXPECT_NEAR(mrnav::torsion(d.first, d.second, d.third), tau, 1e-12 * std::abs(tau));
      // Frenet frame of the helix in closed form.
      const double t = v + h.c * std::sin(v), speed = std::hypot(h.a, h.b);
      const mrnav::FrenetFrame f = mrnav::frenetFrame(d.first, d.second);
      const Eigen::Vector3d T(-h.a * std::sin(t) / speed, h.a * std::cos(t) / speed, h.b / speed);
      const Eigen::Vector3d N(-std::cos(t), -std::sin(t), 0.0);
      const Eigen::Vector3d B(h.b * std::sin(t) / speed, -h.b * std::cos(t) / speed, h.a / speed);
      EXPECT_LT((f.tangent - T).norm(), 1e-12);
      EXPECT_LT((f.normal - N).norm(), 1e-12);
      EXPECT_LT((f.binormal - B).norm(), 1e-12);
    }
  }
}

TEST(CurveGeometry, CircleAndStraightLine)
{
  const double radius = 0.004;
  for (double t : { 0.0, 1.0, 2.5, 4.0 }) {
    const Eigen::Vector3d d1(-radius * std::sin(t), radius * std::cos(t), 0);
    const Eigen::Vector3d d2(-radius * std::cos(t), -radius * std::sin(t), 0);
    const Eigen::Vector3d d3(radius * std::sin(t), -radius * std::cos(t), 0);
    EXPECT_NEAR(mrnav::curvature(d1, d2), 1.0 / radius, 1e-12 / radius);
    EXPECT_EQ(mrnav::torsion(d1, d2, d3), 0.0);
    EXPECT_LT((mrnav::frenetFrame(d1, d2).binormal - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  }
  // Straight line, also with an acceleration along it (non-uniform speed).
  const Eigen::Vector3d dir = Eigen::Vector3d(1, -2, 2) / 3.0;
  for (const Eigen::Vector3d& second :
       { Eigen::Vector3d(Eigen::Vector3d::Zero()), Eigen::Vector3d(0.3 * dir) }) {
    EXPECT_EQ(mrnav::curvature(2.0 * dir, second), 0.0);
    EXPECT_EQ(mrnav::torsion(2.0 * dir, second, Eigen::Vector3d(1, 2, 3)), 0.0);
    for (const Eigen::Vector3d& previous : { Eigen::Vector3d(Eigen::Vector3d::Zero()),
                                             Eigen::Vector3d(0, 0, 1),
                                             Eigen::Vector3d(dir) }) {
      const mrnav::FrenetFrame f = mrnav::frenetFrame(2.0 * dir, second, previous);
      EXPECT_LT((f.tangent - dir).norm(), 1e-15);
      EXPECT_NEAR(f.normal.norm(), 1.0, 1e-15);
      EXPECT_NEAR(f.normal.dot(f.tangent), 0.0, 1e-15);
      EXPECT_LT((f.binormal - f.tangent.cross(f.normal)).norm(), 1e-15);
    }
    // A usable previous normal is carried over (projected normal to T).
    const Eigen::Vector3d previous(0, 0, 1);
    const Eigen::Vector3d expected = (previous - previous.dot(dir) * dir).normalized();
    EXPECT_LT((mrnav::frenetFrame(2.0 * dir, second, previous).normal - expected).norm(), 1e-15);
  }
  EXPECT_THROW(mrnav::curvature(Eigen::Vector3d::Zero(), dir), std::invalid_argument);
  EXPECT_THROW(
    mrnav::curvature(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0), dir),
    std::invalid_argument);
}

TEST(CurveGeometry, SampledPlanarCircleHasZeroTorsionAndConvergingCurvature)
{
  // A circle of radius 1 cm in a plane z = const: planar, so the torsion is
  // exactly zero and the binormal the plane normal at every abscissa. The
  // curvature comes from the C2 fit (default width, four node spacings),
  // whose bias falls as (width / R)^4: 16 times per halving of the spacing.
  const double radius = 0.01;
  const Eigen::Vector3d centre(0.02, -0.01, 0.005);
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::vector<double> medianError;
  for (int n : { 100, 200, 400 }) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < n; ++i) {
      const double t = 0.3 + 1.5 * kPi * i / (n - 1);
      points.push_back(centre + radius * Eigen::Vector3d(std::cos(t), std::sin(t), 0.0));
    }
    const mrnav::PathInterpolant path(points);
    std::vector<double> s;
    for (int i = 0; i < 3000; ++i) {
      s.push_back(path.length_m() * (0.05 + 0.9 * i / 3000.0));
    }
    std::vector<double> error;
    for (const mrnav::CurveGeometrySample& g : mrnav::sampleCurveGeometry(path, s)) {
      error.push_back(std::abs(g.curvature_per_m * radius - 1.0));
      EXPECT_EQ(g.torsion_per_m, 0.0);
      EXPECT_LT(std::abs(std::abs(g.frame.binormal.dot(normal)) - 1.0), 1e-15);
    }
    medianError.push_back(median(error));
  }
  EXPECT_GT(medianError[0] / medianError[1], 8.0);
  EXPECT_GT(medianError[1] / medianError[2], 8.0);
  EXPECT_LT(medianError[1], 1e-4);
  RecordProperty("median_curvature_error_200", std::to_string(medianError[1]));
}

TEST(CurveGeometry, SampledHelixCurvatureAndTorsionFromTheFit)
{
  // pchip's own derivatives give this helix's curvature to about 5 % at 400
  // points, and its torsion not at all; the fit gives both to well under 1 %.
  const double a = 0.01, b = 0.003, k = a / (a * a + b * b), tau = b / (a * a + b * b);
  for (int n : { 200, 400 }) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < n; ++i) {
      const double t = 6 * kPi * i / (n - 1);
      points.emplace_back(a * std::cos(t), a * std::sin(t), b * t);
    }
    const mrnav::PathInterpolant path(points);
    std::vector<double> s;
    for (int i = 0; i < 4000; ++i) {
      s.push_back(path.length_m() * (0.1 + 0.8 * i / 4000.0)); // away from the ends
    }
    double worstK = 0.0, worstTau = 0.0, pchipWorstK = 0.0;
    for (const mrnav::CurveGeometrySample& g : mrnav::sampleCurveGeometry(path, s)) {
      worstK = std::max(worstK, std::abs(g.curvature_per_m / k - 1.0));
      worstTau = std::max(worstTau, std::abs(g.torsion_per_m / tau - 1.0));
      const mrnav::CurveDerivatives d = path.derivatives(g.abscissa_m);
      pchipWorstK = std::max(pchipWorstK, std::abs(mrnav::curvature(d.first, d.second) / k - 1.0));
    }
    EXPECT_LT(worstK, 0.005) << n;
    EXPECT_LT(worstTau, 0.01) << n;
    EXPECT_GT(pchipWorstK, 10 * worstK) << n;
  }
}

TEST(CurveGeometry, SamplesComeFromTheFitOfTheGivenWidth)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 120; ++i) {
    const double t = 0.05 * i;
    points.emplace_back(0.01 * std::cos(t), 0.01 * std::sin(t), 0.001 * t * t);
  }
  const mrnav::PathInterpolant path(points);
  std::vector<double> s;
  for (int i = 0; i <= 50; ++i) {
    s.push_back(path.length_m() * i / 50.0);
  }
  for (double width : { mrnav::defaultCurvatureWidth_m(path), 0.002, 0.004 }) {
    const mrnav::CurvatureFit fit(path, width);
    const std::vector<mrnav::CurveGeometrySample> viaFit = mrnav::sampleCurveGeometry(fit, s);
    const std::vector<mrnav::CurveGeometrySample> viaWidth =
      mrnav::sampleCurveGeometry(path, s, width);
    ASSERT_EQ(viaFit.size(), s.size());
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(viaFit[i].abscissa_m, s[i]);
      EXPECT_EQ(viaFit[i].curvature_per_m, fit.curvature_per_m(s[i]));
      EXPECT_EQ(viaFit[i].torsion_per_m, fit.torsion_per_m(s[i]));
      EXPECT_EQ(viaFit[i].frame.normal, fit.frame(s[i], previous).normal);
      previous = viaFit[i].frame.normal;
      EXPECT_EQ(viaWidth[i].curvature_per_m, viaFit[i].curvature_per_m);
    }
  }
  const std::vector<mrnav::CurveGeometrySample> automatic = mrnav::sampleCurveGeometry(path, s);
  const std::vector<mrnav::CurveGeometrySample> explicitDefault =
    mrnav::sampleCurveGeometry(path, s, mrnav::defaultCurvatureWidth_m(path));
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(automatic[i].curvature_per_m, explicitDefault[i].curvature_per_m);
  }
  EXPECT_THROW(mrnav::sampleCurveGeometry(path, s, 0.0), std::invalid_argument);
  EXPECT_THROW(mrnav::sampleCurveGeometry(path, s, -0.001), std::invalid_argument);
}

TEST(CurveGeometry, Tortuosity)
{
  EXPECT_DOUBLE_EQ(mrnav::tortuosity(3.0, 2.0), 0.5);
  EXPECT_EQ(mrnav::tortuosity(2.0, 0.0), std::numeric_limits<double>::infinity());
  EXPECT_THROW(mrnav::tortuosity(1.0, 2.0), std::invalid_argument);
  EXPECT_THROW(mrnav::tortuosity(std::numeric_limits<double>::quiet_NaN(), 2.0),
               std::invalid_argument);

  std::vector<Eigen::Vector3d> line = { Eigen::Vector3d(0, 0, 0),
                                        Eigen::Vector3d(0.01, 0, 0),
                                        Eigen::Vector3d(0.03, 0, 0) };
  EXPECT_NEAR(mrnav::tortuosity(mrnav::PathInterpolant(line)), 0.0, 1e-14);

  std::vector<Eigen::Vector3d> semicircle;
  for (int i = 0; i < 400; ++i) {
    const double t = kPi * i / 399.0;
    semicircle.emplace_back(0.01 * std::cos(t), 0.01 * std::sin(t), 0.0);
  }
  // pi R / 2R - 1, to the interpolant's length error (1.6e-8 relative at 400 points).
  EXPECT_NEAR(mrnav::tortuosity(mrnav::PathInterpolant(semicircle)), kPi / 2 - 1, 1e-7);
}

TEST(CurveGeometry, FramesStayContinuousThroughStraightStretches)
{
  // Straight, quarter circle, straight: where the fit is straight the normal
  // carries over the last curved one instead of jumping to an axis.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 10; ++i) {
    points.emplace_back(0.001 * i, 0.0, 0.0);
  }
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.5 * kPi * i / 40.0;
    points.emplace_back(0.01 + 0.005 * std::sin(t), 0.005 - 0.005 * std::cos(t), 0.0);
  }
  for (int i = 1; i < 10; ++i) {
    points.emplace_back(0.015, 0.005 + 0.001 * i, 0.0);
  }
  const mrnav::PathInterpolant path(points);
  std::vector<double> s;
  for (int i = 0; i <= 2000; ++i) {
    s.push_back(path.length_m() * i / 2000.0);
  }
  const std::vector<mrnav::CurveGeometrySample> g = mrnav::sampleCurveGeometry(path, s);
  int carried = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const mrnav::FrenetFrame& f = g[i].frame;
    EXPECT_NEAR(f.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.tangent.dot(f.normal), 0.0, 1e-12);
    EXPECT_LT((f.binormal - f.tangent.cross(f.normal)).norm(), 1e-12);
    EXPECT_NEAR(f.normal.z(), 0.0, 1e-12); // planar path: the normal stays in its plane
    if (i > 0 && g[i].curvature_per_m == 0.0 && g[i - 1].curvature_per_m == 0.0) {
      // The tangent turns by at most K ds between samples (K under the fit's
      // straight threshold), and the carried normal with it.
      EXPECT_LT((f.normal - g[i - 1].frame.normal).norm(), 1e-8) << "sample " << i;
      ++carried;
    }
  }
  EXPECT_GT(carried, 500); // both straights, away from the arc
  // In the arc the normal points to its centre (0.01, 0.005).
  for (double along : { 0.25, 0.5, 0.75 }) {
    const double at = 0.009 + along * 0.5 * kPi * 0.005;
    const mrnav::CurvatureFit fit(path, mrnav::defaultCurvatureWidth_m(path));
    const Eigen::Vector3d towardCentre =
      (Eigen::Vector3d(0.01, 0.005, 0) - path.position(at)).normalized();
    EXPECT_GT(fit.frame(at).normal.dot(towardCentre), 0.99) << along;
  }
  // On the last straight the normal is carried: normal to the tangent (+y),
  // so along x, and the same to its end. (Its sign is the last curved
  // sample's: a fit of degree 5 overshoots a step in curvature, so just past
  // the arc r'' turns over once, weakly, before the data are straight.)
  EXPECT_NEAR(std::abs(g.back().frame.normal.x()), 1.0, 1e-6);
  EXPECT_LT((g.back().frame.normal - g[g.size() - 200].frame.normal).norm(), 1e-9);
}

} // namespace
