// A route through a vessel network crosses branches of different flow: the
// path's flow share scales the blood the plant and the controller see
// (PathInterpolant::setFlowShares). Checked against runs whose whole flow is
// scaled instead: a share s everywhere is the flow times s, a share −1 the
// flow against travel, and a step of the share a step of the blood speed.

#include "NavigationSimulator.h"
#include "PhysicalConstants.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace mrnav;

namespace {

constexpr double kRadius_m = 3.1e-3;

PathInterpolant withShares(PathInterpolant path, double (*share)(double x_m))
{
  std::vector<double> shares;
  for (std::size_t k = 0; k < path.pointCount(); ++k)
    shares.push_back(share(path.position(path.nodeAbscissas_m()[k]).x()));
  path.setFlowShares(shares);
  return path;
}

// The two runs agree sample for sample (the gain design included: its
// operating point takes the share's median).
void expectSameRuns(const NavigationResult& a, const NavigationResult& b)
{
  ASSERT_TRUE(a.summary.reachedTarget) << a.summary.message;
  ASSERT_TRUE(b.summary.reachedTarget) << b.summary.message;
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double position = 0.0, gradient = 0.0, blood = 0.0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    position = std::max(position, (a.samples[k].position_m - b.samples[k].position_m).norm());
    gradient =
      std::max(gradient, (a.samples[k].gradient_T_per_m - b.samples[k].gradient_T_per_m).norm());
    blood =
      std::max(blood, std::abs(a.samples[k].bloodSpeed_m_per_s - b.samples[k].bloodSpeed_m_per_s));
  }
  EXPECT_LT(position, 1e-9); // m: rounding, not physics
  EXPECT_LT(gradient, 1e-9); // T/m
  EXPECT_LT(blood, 1e-12);   // m/s
}

NavigationOptions baseOptions(FlowWaveform waveform)
{
  NavigationOptions options;
  options.flow.waveform = waveform;
  options.initialSpeed_m_per_s = 7.5e-3;
  return options;
}

} // namespace

TEST(FlowShare, AShareEverywhereIsTheFlowScaledByIt)
{
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const PathInterpolant plain = mrnav_test::straightVessel(40e-3, kRadius_m);
  const PathInterpolant shared = withShares(plain, [](double) { return 0.4; });
  for (const FlowWaveform& inlet : { FlowWaveform::constant(1e-6), FlowWaveform::normal(1e-6) }) {
    const NavigationResult scaled =
      simulateNavigation(plain, p, baseOptions(inlet.scaledToMean(0.4e-6)));
    const NavigationResult route = simulateNavigation(shared, p, baseOptions(inlet));
    expectSameRuns(route, scaled);
  }
}

TEST(FlowShare, ANegativeShareIsTheFlowAgainstTravel)
{
  const ModelParameters p = makeModelParameters(Preset::Paper);
  const PathInterpolant plain = mrnav_test::straightVessel(40e-3, kRadius_m);
  NavigationOptions against = baseOptions(FlowWaveform::constant(0.5e-6));
  against.flow.direction = FlowDirection::AgainstTravel;
  const NavigationResult upstream = simulateNavigation(plain, p, against);
  const NavigationResult route = simulateNavigation(
    withShares(plain, [](double) { return -0.5; }), p, baseOptions(FlowWaveform::constant(1e-6)));
  expectSameRuns(route, upstream);
}

TEST(FlowShare, TheBloodStepsWithTheShareAtAJunction)
{
  // 1 ml/s in the first 30 mm, then a daughter that takes 40 % of it (the
  // same lumen, so the speed steps by the share alone).
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const PathInterpolant path = withShares(mrnav_test::straightVessel(60e-3, kRadius_m),
                                          [](double x) { return x <= 30e-3 ? 1.0 : 0.4; });
  EXPECT_DOUBLE_EQ(path.flowShare(10e-3), 1.0);
  EXPECT_DOUBLE_EQ(path.flowShare(50e-3), 0.4);
  EXPECT_NEAR(path.flowShareSlope(10e-3), 0.0, 1e-12);
  const NavigationResult result =
    simulateNavigation(path, p, baseOptions(FlowWaveform::constant(1e-6)));
  ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
  const double centre = 2.0 * 1e-6 / (constants::pi * kRadius_m * kRadius_m);
  int before = 0, after = 0;
  for (const NavigationSample& s : result.samples) {
    const double x = s.position_m.x();
    const double rho = std::hypot(s.position_m.y(), s.position_m.z());
    const double profile = 1.0 - (rho * rho) / (kRadius_m * kRadius_m);
    if (x > 5e-3 && x < 28e-3) {
      EXPECT_NEAR(s.bloodSpeed_m_per_s, centre * profile, 1e-6 * centre) << x;
      ++before;
    } else if (x > 32e-3 && x < 58e-3) {
      EXPECT_NEAR(s.bloodSpeed_m_per_s, 0.4 * centre * profile, 1e-6 * centre) << x;
      ++after;
    }
  }
  EXPECT_GT(before, 10);
  EXPECT_GT(after, 10);
}

TEST(FlowShare, APathWithoutSharesCarriesTheWholeFlowAndBadSharesAreRefused)
{
  PathInterpolant path = mrnav_test::straightVessel(10e-3, kRadius_m);
  EXPECT_FALSE(path.hasFlowShare());
  EXPECT_EQ(path.flowShare(5e-3), 1.0);
  EXPECT_EQ(path.flowShareSlope(5e-3), 0.0);
  EXPECT_THROW(path.setFlowShares({ 1.0, 1.0 }), std::invalid_argument);
  std::vector<double> shares(path.pointCount(), 1.0);
  shares[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(path.setFlowShares(shares), std::invalid_argument);
  EXPECT_FALSE(path.hasFlowShare());
}
