// Closed-loop navigation runs (NavigationSimulator): steady-state force
// balance against the drag laws and gravity, step-size convergence,
// reproducibility, saturation, wall contact and the bumpless start.
//
// Reference numbers (1 ml/s Poiseuille in a 3.1 mm carotid, centre-line blood
// speed 2Q/(πR²) = 66.2 mm/s; sphere r_s = 0.3 mm, M V = 2.205e-4 A·m²):
//   paper preset (Cd 0.47, additive setpoint V = 10 − (2.8 − 0.3)·1 = 7.5 mm/s):
//     with travel, slip 58.7 mm/s: G_x = −1.07 mT/m; against, slip 73.7 mm/s: +1.68 mT/m;
//   physical preset (Schiller–Naumann + wall, product setpoint 10 mm/s):
//     with travel, slip 56.2 mm/s; vertical G_y = −(ρs − ρb) g / M = −35.51 mT/m.

#include "Drag.h"
#include "FixtureMonitor.h"
#include "Forces.h"
#include "NavigationSimulator.h"
#include "PhysicalConstants.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace mrnav;

namespace {

constexpr double kCarotidRadius_m = 3.1e-3;

PathInterpolant straightPath(double length_m, double radius_m = kCarotidRadius_m)
{
  return mrnav_test::straightVessel(length_m, radius_m);
}

// An S-curve in the horizontal x–z plane: one sine period of amplitude 3 mm
// over 32 mm (curvature up to 0.12 1/mm), node every mm, the extremes of z on
// nodes (pchip flattens a coordinate between two nodes that straddle its
// extreme, which would double the curvature there).
PathInterpolant sCurvePath(double radius_m = kCarotidRadius_m)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 32; ++i) {
    const double x = 1e-3 * i;
    points.emplace_back(x, 0.0, 3e-3 * std::sin(2.0 * constants::pi * x / 32e-3));
    radii.push_back(radius_m);
  }
  return PathInterpolant(points, radii);
}

double centrelineBloodSpeed(double flow_m3_per_s = 1e-6, double radius_m = kCarotidRadius_m)
{
  return 2.0 * flow_m3_per_s / (constants::pi * radius_m * radius_m);
}

struct SteadyMean
{
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero();
  double speed_m_per_s = 0.0;
  int count = 0;
};

SteadyMean steadyMean(const NavigationResult& result, double from_s, double to_s)
{
  SteadyMean mean;
  for (const NavigationSample& s : result.samples) {
    if (s.time_s >= from_s && s.time_s <= to_s) {
      mean.gradient_T_per_m += s.gradient_T_per_m;
      mean.speed_m_per_s += s.speed_m_per_s;
      ++mean.count;
    }
  }
  if (mean.count > 0) {
    mean.gradient_T_per_m /= mean.count;
    mean.speed_m_per_s /= mean.count;
  }
  return mean;
}

void expectAllFinite(const NavigationResult& result)
{
  for (const NavigationSample& s : result.samples) {
    ASSERT_TRUE(s.position_m.allFinite()) << s.time_s;
    ASSERT_TRUE(s.velocity_m_per_s.allFinite()) << s.time_s;
    ASSERT_TRUE(s.gradient_T_per_m.allFinite()) << s.time_s;
    ASSERT_TRUE(s.dragForce_N.allFinite()) << s.time_s;
    ASSERT_TRUE(std::isfinite(s.reynolds)) << s.time_s;
  }
  for (const TrajectoryPoint& p : result.trajectory) {
    ASSERT_TRUE(p.position_m.allFinite()) << p.time_s;
    ASSERT_TRUE(p.velocity_m_per_s.allFinite()) << p.time_s;
  }
}

// The gradient that holds the sphere at setpoint speed V along +x in the
// centre-line blood velocity u (signed along x), from the Drag functions.
double steadyAxialGradient(const ModelParameters& p, double setpoint_m_per_s, double blood_m_per_s)
{
  const DragModel drag = DragModel::fromParameters(p);
  // A free sphere lags the flow (Haberman–Sayre), so drag sees lag·u.
  const double lag = flowLagFactor(drag, kCarotidRadius_m);
  const Eigen::Vector3d slip((setpoint_m_per_s - lag * blood_m_per_s), 0.0, 0.0);
  return forceToHoldRelativeVelocity_N(drag, slip, kCarotidRadius_m).x() / p.sphere.moment_A_m2();
}

} // namespace

TEST(NavigationSimulator, PaperPresetSteadyGradientBalancesDrag)
{
  // Released at the setpoint speed: the paper's gains settle in ~2.5 s
  // (slowest pole −0.4 1/s), so a start from rest would still be visible.
  const PathInterpolant path = straightPath(60e-3);
  const ModelParameters p = makeModelParameters(Preset::Paper);
  for (FlowDirection direction : { FlowDirection::WithTravel, FlowDirection::AgainstTravel }) {
    NavigationOptions options;
    options.flow.direction = direction;
    options.initialSpeed_m_per_s = 7.5e-3;
    options.gravityDirection = Eigen::Vector3d::UnitY(); // off in the paper preset anyway
    const NavigationSimulator simulator(path, p, options);
    const NavigationResult result = simulator.run();
    expectAllFinite(result);
    const NavigationSummary& summary = result.summary;
    ASSERT_TRUE(summary.reachedTarget) << summary.message;
    EXPECT_EQ(summary.termination, TerminationReason::ReachedTarget);

    const double setpoint = simulator.model().speedSetpointAt(10e-3).speed_m_per_s;
    EXPECT_NEAR(setpoint, 7.5e-3, 1e-12); // V0 − (R_GC − r_s)/R0 · 1 mm/s
    const double sign = direction == FlowDirection::WithTravel ? 1.0 : -1.0;
    const double expected = steadyAxialGradient(p, setpoint, sign * centrelineBloodSpeed());
    ASSERT_TRUE(summary.transitTime_s.has_value());
    const SteadyMean mean = steadyMean(result, 2.0, *summary.transitTime_s - 0.2);
    ASSERT_GT(mean.count, 50);
    // Tolerance 0.2 %: in steady state feed-forward carries the drag exactly
    // and the feedback only trims what the 0.1 s sampling leaves.
    EXPECT_NEAR(mean.gradient_T_per_m.x(), expected, 2e-3 * std::abs(expected));
    EXPECT_NEAR(mean.gradient_T_per_m.y(), 0.0, 1e-6);
    EXPECT_NEAR(mean.gradient_T_per_m.z(), 0.0, 1e-6);
    EXPECT_NEAR(mean.speed_m_per_s, setpoint, 1e-2 * setpoint);
    // Transit ≈ (L − tolerance)/V, the start transient adding a fraction of a second.
    EXPECT_NEAR(*summary.transitTime_s, (60e-3 - 0.5e-3) / setpoint, 0.1);
    EXPECT_LT(summary.maxDeviation_m, 1e-9);
    EXPECT_EQ(summary.wallContacts, 0);
    EXPECT_EQ(summary.corridorViolations, 0);
    EXPECT_EQ(summary.saturationFraction, 0.0);
    RecordProperty(direction == FlowDirection::WithTravel ? "gx_with_mT_per_m"
                                                          : "gx_against_mT_per_m",
                   std::to_string(mean.gradient_T_per_m.x() * 1e3));
    std::printf("paper %s: mean Gx %.5f mT/m, expected %.5f mT/m, transit %.2f s\n",
                direction == FlowDirection::WithTravel ? "with" : "against",
                mean.gradient_T_per_m.x() * 1e3,
                expected * 1e3,
                *summary.transitTime_s);
  }
}

TEST(NavigationSimulator, TheFlowUsesTheLumensRadiusAndTheWallItsClearance)
{
  // A lumen 3.1 mm in equivalent radius whose nearest wall is 2.5 mm away
  // (a bulge on one side): the blood's mean speed is the flow over the
  // lumen's area, the corridor the clearance's.
  PathInterpolant path = straightPath(60e-3, 2.5e-3);
  path.setFlowRadii(std::vector<double>(path.pointCount(), kCarotidRadius_m));
  const ModelParameters p = makeModelParameters(Preset::Paper);
  NavigationOptions options;
  options.initialSpeed_m_per_s = 7.5e-3;
  const NavigationSimulator simulator(path, p, options);
  EXPECT_NEAR(simulator.model().corridorRadius_m(10e-3),
              2.5e-3 - p.sphere.radius_m - options.safetyMargin_m,
              1e-12);
  const NavigationResult result = simulator.run();
  ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
  const double setpoint = simulator.model().speedSetpointAt(10e-3).speed_m_per_s;
  const double expected = steadyAxialGradient(p, setpoint, centrelineBloodSpeed());
  const SteadyMean mean = steadyMean(result, 2.0, *result.summary.transitTime_s - 0.2);
  ASSERT_GT(mean.count, 50);
  EXPECT_NEAR(mean.gradient_T_per_m.x(), expected, 2e-3 * std::abs(expected));
  for (const NavigationSample& s : result.samples) {
    EXPECT_NEAR(s.bloodSpeed_m_per_s, centrelineBloodSpeed(), 1e-3 * centrelineBloodSpeed());
    EXPECT_NEAR(s.vesselRadius_m, 2.5e-3, 1e-12);
  }
  // Without the flow radius the same flow through the clearance's circle
  // would be (3.1 / 2.5)^2 = 1.54 times as fast.
  const NavigationResult narrow = simulateNavigation(straightPath(60e-3, 2.5e-3), p, options);
  ASSERT_FALSE(narrow.samples.empty());
  EXPECT_NEAR(narrow.samples.back().bloodSpeed_m_per_s,
              centrelineBloodSpeed(1e-6, 2.5e-3),
              1e-3 * centrelineBloodSpeed(1e-6, 2.5e-3));
}

TEST(NavigationSimulator, PhysicalPresetHoldsGravityAndBalancesDrag)
{
  const PathInterpolant path = straightPath(30e-3);
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const double cancel =
    gravityCancellingGradient_T_per_m(
      p.sphere, p.blood, Eigen::Vector3d(0.0, constants::standardGravity_m_per_s2, 0.0))
      .y();
  EXPECT_NEAR(cancel, -35.5e-3, 0.05e-3);
  for (double gravitySign : { 1.0, -1.0 }) {
    NavigationOptions options;
    options.gravityDirection = Eigen::Vector3d(0.0, gravitySign, 0.0);
    const NavigationSimulator simulator(path, p, options);
    const NavigationResult result = simulator.run();
    expectAllFinite(result);
    const NavigationSummary& summary = result.summary;
    ASSERT_TRUE(summary.reachedTarget) << summary.message;

    const double setpoint = simulator.model().speedSetpointAt(10e-3).speed_m_per_s;
    EXPECT_NEAR(setpoint, 10e-3, 1e-12); // clearance factor capped at 1
    const double expected = steadyAxialGradient(p, setpoint, centrelineBloodSpeed());
    const SteadyMean mean = steadyMean(result, 1.0, *summary.transitTime_s - 0.2);
    ASSERT_GT(mean.count, 15);
    EXPECT_NEAR(mean.gradient_T_per_m.y(), gravitySign * cancel, 1e-3 * std::abs(cancel));
    EXPECT_NEAR(mean.gradient_T_per_m.x(), expected, 5e-3 * std::abs(expected));
    EXPECT_NEAR(mean.gradient_T_per_m.z(), 0.0, 1e-6);
    EXPECT_LT(summary.maxDeviation_m, 20e-6); // gravity held: the sphere stays centred
    EXPECT_EQ(summary.wallContacts, 0);
    std::printf("physical g %+.0f y: mean Gx %.5f (expected %.5f), Gy %.5f (expected %.5f) mT/m, "
                "max deviation %.2f um\n",
                gravitySign,
                mean.gradient_T_per_m.x() * 1e3,
                expected * 1e3,
                mean.gradient_T_per_m.y() * 1e3,
                gravitySign * cancel * 1e3,
                summary.maxDeviation_m * 1e6);
  }
}

TEST(NavigationSimulator, HalvingTheIntegrationStepChangesThePathByLessThanATenthOfAMicrometre)
{
  const PathInterpolant path = sCurvePath();
  for (Preset preset : { Preset::Paper, Preset::Physical }) {
    ModelParameters coarse = makeModelParameters(preset);
    ModelParameters fine = coarse;
    fine.timing.integrationStep_s = 0.5 * coarse.timing.integrationStep_s;
    NavigationOptions options;
    options.flow.direction = FlowDirection::AgainstTravel;
    const NavigationResult a = simulateNavigation(path, coarse, options);
    const NavigationResult b = simulateNavigation(path, fine, options);
    ASSERT_TRUE(a.summary.reachedTarget) << a.summary.message;
    ASSERT_TRUE(b.summary.reachedTarget) << b.summary.message;
    const std::size_t n = std::min(a.samples.size(), b.samples.size());
    ASSERT_GT(n, 20u);
    double maxDifference = 0.0;
    double maxGradientDifference = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_DOUBLE_EQ(a.samples[i].time_s, b.samples[i].time_s);
      maxDifference =
        std::max(maxDifference, (a.samples[i].position_m - b.samples[i].position_m).norm());
      maxGradientDifference = std::max(
        maxGradientDifference,
        (a.samples[i].gradient_T_per_m - b.samples[i].gradient_T_per_m).cwiseAbs().maxCoeff());
    }
    // Stated tolerance: 0.1 µm (3e-6 of the 34 mm path) in position and
    // 0.1 µT/m in gradient; measured: a few nm and ~1e-9 T/m (the residual is
    // first order: the step that crosses a pchip node still sees the lumen of
    // the piece before it).
    EXPECT_LT(maxDifference, 1e-7) << presetName(preset);
    EXPECT_LT(maxGradientDifference, 1e-7) << presetName(preset);
    EXPECT_NEAR(*a.summary.transitTime_s, *b.summary.transitTime_s, 2e-4);
    std::printf("%s: dt halving, max position difference %.3g m, max gradient difference %.3g "
                "T/m, transit %.4f vs %.4f s\n",
                presetName(preset).c_str(),
                maxDifference,
                maxGradientDifference,
                *a.summary.transitTime_s,
                *b.summary.transitTime_s);
  }
}

TEST(NavigationSimulator, LocalLumenFrameAgreesWithAFinerOne)
{
  // The lumen around the sphere comes from a third-order Taylor frame,
  // refreshed every 100 µm of travel (and at pchip nodes); a 5 µm refresh is
  // the reference. Stated tolerance 1 µm; measured 0.2 µm (paper) and
  // 0.09 µm (physical) on the S-curve.
  const PathInterpolant path = sCurvePath();
  for (Preset preset : { Preset::Paper, Preset::Physical }) {
    const ModelParameters p = makeModelParameters(preset);
    NavigationOptions coarse;
    coarse.flow.direction = FlowDirection::AgainstTravel;
    NavigationOptions fine = coarse;
    fine.frameRefreshDistance_m = 5e-6;
    const NavigationResult a = simulateNavigation(path, p, coarse);
    const NavigationResult b = simulateNavigation(path, p, fine);
    ASSERT_TRUE(a.summary.reachedTarget && b.summary.reachedTarget);
    double maxDifference = 0.0;
    for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i) {
      maxDifference =
        std::max(maxDifference, (a.samples[i].position_m - b.samples[i].position_m).norm());
    }
    EXPECT_LT(maxDifference, 1e-6) << presetName(preset);
    std::printf("%s: frame refresh 100 um vs 5 um, max position difference %.3g m\n",
                presetName(preset).c_str(),
                maxDifference);
  }
}

TEST(NavigationSimulator, SameSeedGivesIdenticalRunsDifferentSeedDiffers)
{
  const PathInterpolant path = sCurvePath();
  const ModelParameters p = makeModelParameters(Preset::Paper);
  NavigationOptions options;
  options.tracking.noise_m = 0.1e-3;
  options.tracking.latency_s = 0.05;
  options.tracking.seed = 42;
  options.timeLimit_s = 3.0;
  const NavigationSimulator simulator(path, p, options);
  const NavigationResult a = simulator.run();
  const NavigationResult b = simulator.run();
  const NavigationResult c = simulator.run(43);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].position_m, b.samples[i].position_m) << i;
    EXPECT_EQ(a.samples[i].measuredPosition_m, b.samples[i].measuredPosition_m) << i;
    EXPECT_EQ(a.samples[i].gradient_T_per_m, b.samples[i].gradient_T_per_m) << i;
  }
  for (std::size_t i = 0; i < a.trajectory.size(); ++i)
    EXPECT_EQ(a.trajectory[i].position_m, b.trajectory[i].position_m) << i;
  EXPECT_EQ(a.summary.maxDeviation_m, b.summary.maxDeviation_m);

  ASSERT_GE(c.samples.size(), 10u);
  double difference = 0.0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), c.samples.size()); ++i)
    difference = std::max(difference, (a.samples[i].position_m - c.samples[i].position_m).norm());
  EXPECT_GT(difference, 1e-7);
  // The noise is what the controller sees: measured − true has σ ≈ 0.1 mm.
  double sum2 = 0.0;
  int count = 0;
  for (const NavigationSample& s : a.samples) {
    if (s.time_s < 0.5)
      continue; // latency: the first measurements are of the release point
    sum2 += (s.measuredPosition_m - s.position_m).squaredNorm();
    count += 3;
  }
  EXPECT_GT(std::sqrt(sum2 / count), 0.05e-3);
}

TEST(NavigationSimulator, LatencyDelaysTheMeasurement)
{
  // Without noise the controller sees the true position `latency` earlier:
  // exactly a dense-trajectory point for 50 ms (500 steps), linearly
  // interpolated between two for 33.35 ms.
  const PathInterpolant path = sCurvePath();
  const ModelParameters p = makeModelParameters(Preset::Paper);
  for (double latency : { 0.05, 0.03335 }) {
    NavigationOptions options;
    options.tracking.latency_s = latency;
    options.trajectoryDecimation = 1;
    options.timeLimit_s = 2.0;
    const NavigationResult result = simulateNavigation(path, p, options);
    ASSERT_GE(result.samples.size(), 20u);
    const double dt = p.timing.integrationStep_s;
    for (const NavigationSample& s : result.samples) {
      const double q = (s.time_s - latency) / dt;
      if (q <= 0.0) {
        EXPECT_EQ(s.measuredPosition_m, result.trajectory.front().position_m);
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(std::floor(q + 1e-9));
      const double f = q - double(i);
      const Eigen::Vector3d expected =
        f < 1e-6 ? result.trajectory[i].position_m
                 : Eigen::Vector3d(
                     result.trajectory[i].position_m +
                     f * (result.trajectory[i + 1].position_m - result.trajectory[i].position_m));
      EXPECT_LT((s.measuredPosition_m - expected).norm(), 1e-12) << latency << " " << s.time_s;
    }
  }
}

TEST(NavigationSimulator, TooSmallGmaxAgainstTheFlowFallsBehindAndSaysSaturation)
{
  // Going upstream at 7.5 mm/s against 66 mm/s needs 1.68 mT/m (paper
  // preset); G_max = 1 mT/m cannot: the sphere is swept back.
  const PathInterpolant path = straightPath(30e-3);
  ModelParameters p = makeModelParameters(Preset::Paper);
  p.scanner.maxGradient_T_per_m = 1e-3;
  NavigationOptions options;
  options.flow.direction = FlowDirection::AgainstTravel;
  options.timeLimit_s = 30.0;
  const NavigationResult result = simulateNavigation(path, p, options);
  expectAllFinite(result);
  const NavigationSummary& summary = result.summary;
  EXPECT_FALSE(summary.reachedTarget);
  EXPECT_FALSE(summary.transitTime_s.has_value());
  EXPECT_EQ(summary.termination, TerminationReason::FellBehind);
  EXPECT_TRUE(summary.saturationLimited);
  EXPECT_GT(summary.saturationFraction, 0.9);
  EXPECT_NE(summary.message.find("saturated"), std::string::npos) << summary.message;
  EXPECT_LT(summary.finalAbscissa_m, 0.0); // swept back past the injection site
  EXPECT_LE(summary.maxAbsGradient_T_per_m.maxCoeff(), 1e-3);
  EXPECT_LT(summary.simulatedTime_s, options.timeLimit_s);
  std::printf("saturated: %s after %.2f s (%s)\n",
              terminationReasonName(summary.termination).c_str(),
              summary.simulatedTime_s,
              summary.message.c_str());
}

TEST(NavigationSimulator, SphereSinkingOntoTheWallNeverLeavesTheLumen)
{
  // Physical preset with G_max = 10 mT/m cannot hold the sphere against
  // gravity (35.5 mT/m): it sinks onto the lower wall and slides along it.
  const double radius = kCarotidRadius_m;
  const PathInterpolant path = straightPath(20e-3, radius);
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.scanner.maxGradient_T_per_m = 10e-3;
  NavigationOptions options;
  options.safetyMargin_m = 0.2e-3;
  options.timeLimit_s = 10.0;
  options.trajectoryDecimation = 1;
  const NavigationResult result = simulateNavigation(path, p, options);
  expectAllFinite(result);
  const NavigationSummary& summary = result.summary;
  const double wall = radius - p.sphere.radius_m;
  EXPECT_GE(summary.wallContacts, 1);
  EXPECT_GT(summary.wallContactTime_s, 0.5 * summary.simulatedTime_s);
  EXPECT_LE(summary.maxDeviation_m, wall + 1e-12);
  EXPECT_GT(summary.maxDeviation_m, wall - 1e-9);
  EXPECT_GE(summary.corridorViolations, 1);
  ASSERT_TRUE(summary.firstViolationTime_s.has_value());
  EXPECT_LT(*summary.firstViolationTime_s, 0.2);
  EXPECT_LT(*summary.firstViolationAbscissa_m, 1e-3);
  double maxExact = 0.0;
  for (const TrajectoryPoint& point : result.trajectory) {
    const ClosestPathPoint c = path.closestPoint(point.position_m);
    if (c.abscissa_m > 0.0 && c.abscissa_m < path.length_m())
      maxExact = std::max(maxExact, c.distance_m);
    EXPECT_GE(point.position_m.y(), -1e-6); // it sinks along +y (gravity), not up
  }
  EXPECT_LE(maxExact, wall + 1e-9);
  std::printf("wall: %d contacts, max deviation %.9f mm (wall at %.3f mm), %s\n",
              summary.wallContacts,
              summary.maxDeviation_m * 1e3,
              wall * 1e3,
              summary.message.c_str());
}

TEST(NavigationSimulator, NoGradientSpikeAtTheStart)
{
  const PathInterpolant path = straightPath(20e-3);
  for (Preset preset : { Preset::Paper, Preset::Physical }) {
    for (FlowDirection direction : { FlowDirection::WithTravel, FlowDirection::AgainstTravel }) {
      const ModelParameters p = makeModelParameters(preset);
      NavigationOptions options;
      options.flow.direction = direction;
      const NavigationResult result = simulateNavigation(path, p, options);
      ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
      const SteadyMean mean = steadyMean(result, 1.0, *result.summary.transitTime_s - 0.2);
      // The sphere is released at rest: the first command is the steady need
      // plus the proportional answer to the 7.5–10 mm/s start error (≤ 0.08 mT/m).
      for (const NavigationSample& s : result.samples) {
        if (s.time_s > 1.0)
          break;
        for (int a = 0; a < 3; ++a) {
          EXPECT_LE(std::abs(s.gradient_T_per_m[a]),
                    1.1 * std::abs(mean.gradient_T_per_m[a]) + 0.1e-3)
            << presetName(preset) << " axis " << a << " t " << s.time_s;
        }
      }
      const Eigen::Vector3d first = result.samples.front().gradient_T_per_m;
      EXPECT_LT((first - mean.gradient_T_per_m).cwiseAbs().maxCoeff(), 0.1e-3);
    }
  }
}

TEST(NavigationSimulator, ClosedCorridorStallsTheSetpoint)
{
  // r_s = 0.3 mm in a 0.35 mm vessel with a 0.1 mm margin: R_GC < 0, no room.
  const PathInterpolant path = straightPath(10e-3, 0.35e-3);
  NavigationOptions options;
  options.safetyMargin_m = 0.1e-3;
  const NavigationResult result =
    simulateNavigation(path, makeModelParameters(Preset::Physical), options);
  EXPECT_FALSE(result.summary.reachedTarget);
  EXPECT_EQ(result.summary.termination, TerminationReason::SetpointStalled);
  EXPECT_NE(result.summary.message.find("corridor"), std::string::npos);
  EXPECT_EQ(result.samples.size(), 1u);
}

TEST(NavigationSimulator, ACorridorJustOpenSlowsTheSphereButLetsItThrough)
{
  // R − r_s − margin = 0.45 − 0.3 − 0.1 = 0.05 mm: V = V0 · 0.05 mm / R0 =
  // 0.5 mm/s. Subtracting r_s once more (the old clearance factor) stopped
  // the run here at once.
  const PathInterpolant path = straightPath(3e-3, 0.45e-3);
  NavigationOptions options;
  options.safetyMargin_m = 0.1e-3;
  options.flow.waveform = FlowWaveform::constant(0.0);
  const NavigationSimulator simulator(path, makeModelParameters(Preset::Physical), options);
  EXPECT_NEAR(simulator.model().speedSetpointAt(1.5e-3).speed_m_per_s, 0.5e-3, 1e-9);
  const NavigationResult result = simulator.run();
  EXPECT_TRUE(result.summary.reachedTarget) << result.summary.message;
}

TEST(NavigationSimulator, PulsatileFlowWithEveryProfileStaysFiniteAndReports)
{
  const PathInterpolant path = sCurvePath();
  const ModelParameters p = makeModelParameters(Preset::Physical);
  // Normal (70 bpm) carotid-like waveform of mean 1 ml/s against travel: the
  // systolic surge (centre line up to ~160 mm/s) outruns the 0.1 s hold, so
  // the sphere is pushed about in the bends, but it stays clear of the wall.
  for (RadialProfileKind kind :
       { RadialProfileKind::Plug, RadialProfileKind::Poiseuille, RadialProfileKind::Womersley }) {
    NavigationOptions options;
    options.flow.waveform = FlowWaveform::normal(1e-6);
    options.flow.profile = kind;
    options.flow.direction = FlowDirection::AgainstTravel;
    options.tracking.latency_s = 0.02;
    const NavigationResult result = simulateNavigation(path, p, options);
    expectAllFinite(result);
    ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
    double qMin = 1e9, qMax = 0.0, blood = 0.0;
    for (const NavigationSample& s : result.samples) {
      qMin = std::min(qMin, s.flowRate_m3_per_s);
      qMax = std::max(qMax, s.flowRate_m3_per_s);
      blood = std::max(blood, -s.bloodSpeed_m_per_s);
      EXPECT_LE(s.bloodSpeed_m_per_s, 0.0); // against travel
    }
    EXPECT_GT(qMax, 1.5 * qMin); // pulsatile
    EXPECT_GT(blood, 0.05);
    // Measured 0.65, 1.57 and 1.17 mm with the plant-designed gains (0.40,
    // 0.91, 0.71 mm with the paper's): the surge outruns the 0.1 s hold in
    // the bends, and the stiffer loop answers the along-path error it leaves
    // harder. The corridor here is 2.8 mm.
    EXPECT_LT(result.summary.maxDeviation_m, 1.75e-3);
    EXPECT_EQ(result.summary.wallContacts, 0);
    std::printf("normal flow, profile %d: transit %.2f s, max |G| %.2f mT/m, max deviation "
                "%.1f um\n",
                static_cast<int>(kind),
                *result.summary.transitTime_s,
                result.summary.maxGradientNorm_T_per_m * 1e3,
                result.summary.maxDeviation_m * 1e6);
  }
}

TEST(NavigationSimulator, RejectsBadInput)
{
  const PathInterpolant path = straightPath(10e-3);
  const ModelParameters p = makeModelParameters(Preset::Paper);
  NavigationOptions options;
  options.timeLimit_s = -1.0;
  EXPECT_THROW(NavigationSimulator(path, p, options), std::invalid_argument);
  options = NavigationOptions();
  options.tracking.noise_m = std::nan("");
  EXPECT_THROW(NavigationSimulator(path, p, options), std::invalid_argument);
  ModelParameters odd = p;
  odd.timing.samplePeriod_s = 0.10005;
  EXPECT_THROW(NavigationSimulator(path, odd, NavigationOptions()), std::invalid_argument);
  const PathInterpolant bare(std::vector<Eigen::Vector3d>{ { 0, 0, 0 }, { 0.01, 0, 0 } });
  EXPECT_THROW(NavigationSimulator(bare, p, NavigationOptions()), std::invalid_argument);
}

TEST(NavigationSimulator, DriftingSphereFollowsTheExactPulsatileProfile)
{
  // No control (zero gains, no feed-forward, G = 0), Stokes drag: the sphere,
  // 1 mm off the axis, is carried by the blood. With F = 6πμr(u − v) plus the
  // fluid-acceleration force ρ_b V ∂u/∂t its speed obeys the linear ODE
  //   m v' = 6πμr (u − v) + ρ_b V ∂u/∂t,
  // integrated here with the exact profile. This checks the simulator's
  // per-sample flow tables (Hermite in time, Womersley's radial slope) and the
  // fluid-acceleration term against RadialVelocityProfile directly.
  const PathInterpolant path = straightPath(80e-3);
  ModelParameters p = makeModelParameters(Preset::Paper);
  p.drag.law = DragLaw::Stokes;
  p.gains.kp = p.gains.ki = p.gains.kd = 0.0;
  std::vector<double> time, flow;
  for (int i = 0; i <= 16; ++i) {
    time.push_back(0.25 * i);
    flow.push_back(0.2e-6 * (1.0 + 0.5 * std::sin(2.0 * constants::pi * time.back() / 4.0)));
  }
  const double rho = 1e-3;
  for (RadialProfileKind kind : { RadialProfileKind::Poiseuille, RadialProfileKind::Womersley }) {
    NavigationOptions options;
    options.flow.waveform = FlowWaveform::fromSamples(time, flow);
    options.flow.profile = kind;
    options.feedForward = false;
    options.bumplessStart = BumplessStart::Off;
    options.initialOffset_m = Eigen::Vector3d(0.0, rho, 0.0);
    options.timeLimit_s = 4.0;
    options.fallBehindDistance_m = 1.0;
    options.maxSetpointLead_m = 1.0;
    const NavigationSimulator simulator(path, p, options);
    const NavigationResult result = simulator.run();
    expectAllFinite(result);
    ASSERT_GE(result.samples.size(), 39u) << result.summary.message;

    const RadialVelocityProfile& profile = simulator.model().profile();
    const double k = 6.0 * constants::pi * p.blood.viscosity_Pa_s * p.sphere.radius_m;
    const double m = p.sphere.mass_kg();
    const double displaced = p.blood.density_kg_per_m3 * p.sphere.volume_m3();
    const auto u = [&](double t) {
      return profile.axialVelocity_m_per_s(rho, kCarotidRadius_m, t);
    };
    const auto dudt = [&](double t) { return (u(t + 1e-5) - u(t - 1e-5)) / 2e-5; };
    const auto f = [&](double t, double v) { return (k * (u(t) - v) + displaced * dudt(t)) / m; };
    double v = 0.0, t = 0.0, maxError = 0.0, maxSpeed = 0.0;
    const double h = 1e-3;
    for (const NavigationSample& s : result.samples) {
      while (t < s.time_s - 1e-12) {
        const double k1 = f(t, v), k2 = f(t + h / 2, v + h / 2 * k1),
                     k3 = f(t + h / 2, v + h / 2 * k2);
        const double k4 = f(t + h, v + h * k3);
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
      }
      EXPECT_NEAR(s.position_m.y(), rho, 1e-12);
      EXPECT_EQ(s.gradient_T_per_m, Eigen::Vector3d::Zero());
      maxError = std::max(maxError, std::abs(s.velocity_m_per_s.x() - v));
      maxSpeed = std::max(maxSpeed, std::abs(v));
    }
    EXPECT_LT(maxError, 1e-8 * maxSpeed) << static_cast<int>(kind); // measured 3e-10
    std::printf("drift, profile %d: max speed error %.3g m/s of %.4f m/s\n",
                static_cast<int>(kind),
                maxError,
                maxSpeed);
  }
}

TEST(NavigationSimulator, CurvatureOfTheRunIsTheVesselsNotPchips)
{
  // A horizontal arc of radius 10 mm (K = 0.1 1/mm), nodes every 0.7–1.3 mm:
  // pchip's own curvature swings by tens of per cent between and at the
  // nodes; the run's K (C² fit) is within 2 % away from the ends, and so is
  // the setpoint V0/(1 + K/K0) = 5 mm/s.
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  const double bend = 10e-3;
  double s = 0.0;
  for (int i = 0; s < 40e-3; ++i) {
    points.emplace_back(bend * std::sin(s / bend), 0.0, bend * (1.0 - std::cos(s / bend)));
    radii.push_back(2e-3);
    s += 1e-3 * (1.0 + 0.3 * std::sin(1.7 * i * i + 0.3 * i));
  }
  const PathInterpolant path(points, radii);
  const NavigationSimulator simulator(path, makeModelParameters(Preset::Physical));
  double pchipWorst = 0.0;
  for (double at = 10e-3; at < path.length_m() - 10e-3; at += 0.1e-3) {
    EXPECT_NEAR(simulator.model().curvature().curvature_per_m(at), 100.0, 2.0) << at;
    const CurveDerivatives d = path.derivatives(at);
    pchipWorst = std::max(pchipWorst, std::abs(d.first.cross(d.second).norm() - 100.0));
  }
  EXPECT_GT(pchipWorst, 10.0); // the pchip curvature would fail this test
  EXPECT_NEAR(simulator.model().speedSetpointAt(20e-3).speed_m_per_s, 5e-3, 0.1e-3);
  const NavigationResult result = simulator.run();
  ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
  for (const NavigationSample& sample : result.samples) {
    if (sample.abscissa_m > 10e-3 && sample.abscissa_m < path.length_m() - 10e-3)
      EXPECT_NEAR(sample.curvature_per_m, 100.0, 2.0) << sample.time_s;
  }
}

TEST(NavigationSimulator, ASphereLostFartherThanThePathIsLongIsSaidToDivergeWithoutItsDistance)
{
  // A run that blows up puts the sphere metres behind the setpoint: the
  // stop says "diverged", not "408173.35 mm behind the setpoint".
  const PathInterpolant path = straightPath(30e-3);
  const NavigationModel model(path, makeModelParameters(Preset::Paper), NavigationOptions{});
  const mrnav::FixtureMonitor monitor(model);
  const mrnav::SpeedSetpoint speed{ 5e-3, false };
  const auto lost = monitor.judgeSetpoint(1.5, 20e-3, speed, -408.0);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->reason, TerminationReason::FellBehind);
  EXPECT_EQ(lost->message.rfind("diverged at t = 1.50 s", 0), 0u) << lost->message;
  EXPECT_EQ(lost->message.find("408"), std::string::npos) << lost->message;
  EXPECT_NE(lost->message.find("30.00 mm"), std::string::npos) << lost->message;
  // Behind by more than the limit but less than the path: the distance is
  // worth saying.
  const auto behind = monitor.judgeSetpoint(1.5, 25e-3, speed, 2e-3);
  ASSERT_TRUE(behind.has_value());
  EXPECT_EQ(behind->message.rfind("fell behind: 23.00 mm behind the setpoint", 0), 0u)
    << behind->message;
}
