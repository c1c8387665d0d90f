// Gains designed for the plant (GainDesign.h): the physical preset corrects a
// 1 mm sideways start within 2 s and keeps tracking noise small; the paper
// preset keeps the printed gains.
#include "GainDesign.h"
#include "LabSemicircle.h"
#include "NavigationSimulator.h"
#include "PlantMismatch.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <utility>
#include <vector>

using namespace mrnav;
using mrnav_test::labSemicircle;
using mrnav_test::labSphere;

namespace {

PathInterpolant straightPath(double length_m, double radius_m)
{
  return mrnav_test::straightVessel(length_m, radius_m);
}

double deviationAt(const NavigationResult& result, double time_s)
{
  for (const NavigationSample& s : result.samples) {
    if (std::abs(s.time_s - time_s) < 1e-6)
      return s.deviation_m;
  }
  ADD_FAILURE() << "no sample at " << time_s << " s";
  return INFINITY;
}

} // namespace

TEST(GainDesign, FormulasFollowTheDesign)
{
  const ModelParameters p = makeModelParameters(Preset::Physical);
  PlantOperatingPoint point;
  point.vesselRadius_m = 1.5e-3;
  point.slipSpeed_m_per_s = 0.02;
  const PlantGainDesign d = designPlantGains(p, point);
  const double c = d.dragPerUnitSlip_N_s_per_m;
  EXPECT_GT(c, 6.0 * 3.14159 * 3.5e-3 * 0.3e-3); // at least Stokes: wall and Re add to it
  EXPECT_NEAR(d.errorToForceMass_kg, p.sphere.mass_kg(), 1e-18);
  EXPECT_NEAR(d.gains.kp * d.errorToForceMass_kg, kDesignVelocityFeedbackRatio * c, 1e-15);
  EXPECT_NEAR(d.gains.kp * d.gains.positionWeight_per_s * d.errorToForceMass_kg * 0.1 / c,
              kDesignPositionGainPerPeriod,
              1e-12);
  EXPECT_EQ(d.gains.kd, 0.0);
  // z² − 0.75 z − 0.05 = 0: 0.8116 per period, no overshoot.
  EXPECT_NEAR(d.dominantPole, 0.81165, 1e-4);
  EXPECT_THROW(designPlantGains(p, PlantOperatingPoint{ 0.0, 0.01 }), std::invalid_argument);
}

TEST(GainDesign, PaperPresetKeepsThePrintedGains)
{
  const ModelParameters paper = makeModelParameters(Preset::Paper);
  EXPECT_EQ(paper.gains.design, GainDesign::Printed);
  const NavigationSimulator simulator(straightPath(10e-3, 3.1e-3), paper);
  EXPECT_EQ(simulator.model().parameters().gains.kp, 2.0);
  EXPECT_EQ(simulator.model().parameters().gains.ki, 1.0);
  EXPECT_EQ(simulator.model().parameters().gains.kd, 0.01);
  EXPECT_EQ(simulator.model().parameters().gains.positionWeight_per_s, 0.7);
  EXPECT_EQ(makeModelParameters(Preset::Physical).gains.design, GainDesign::Plant);
}

TEST(GainDesign, OneMillimetreSidewaysIsCorrectedWithinTwoSeconds)
{
  // A straight vessel of 3 mm radius at the default 1 ml/s, and one of 3 mm
  // diameter at 0.3 ml/s (at 1 ml/s its 283 mm/s centre line needs more
  // than G_max to hold the sphere back), physical preset, gravity on:
  // started 1 mm off sideways (along z, across gravity), within 0.1 mm of
  // the path after 2 s. The printed gains leave ~0.9 mm.
  const std::pair<double, double> vessels[] = { { 3e-3, 1e-6 }, { 1.5e-3, 0.3e-6 } };
  for (const auto& [radius, flow] : vessels) {
    const PathInterpolant path = straightPath(40e-3, radius);
    NavigationOptions options;
    options.flow.waveform = FlowWaveform::constant(flow);
    options.initialOffset_m = Eigen::Vector3d(0.0, 0.0, 1e-3);
    ModelParameters p = makeModelParameters(Preset::Physical);
    const NavigationResult designed = simulateNavigation(path, p, options);
    ASSERT_TRUE(designed.summary.reachedTarget) << designed.summary.message;
    EXPECT_LT(deviationAt(designed, 2.0), 0.1e-3) << "radius " << radius;
    EXPECT_LT(designed.summary.maxDeviation_m, 1.0e-3 + 1e-6); // no overshoot past the start
    EXPECT_EQ(designed.summary.wallContacts, 0);
    EXPECT_EQ(designed.summary.saturationFraction, 0.0);

    p.gains.design = GainDesign::Printed;
    const NavigationResult printed = simulateNavigation(path, p, options);
    EXPECT_GT(deviationAt(printed, 2.0), 0.5e-3);
    std::printf("radius %.1f mm: deviation after 2 s %.3f mm designed, %.3f mm printed\n",
                radius * 1e3,
                deviationAt(designed, 2.0) * 1e3,
                deviationAt(printed, 2.0) * 1e3);
  }
}

TEST(GainDesign, TrackingNoiseOfFiftyMicronsKeepsTheRmsDeviationBelowATenth)
{
  const PathInterpolant path = straightPath(40e-3, 1.5e-3);
  for (std::uint64_t seed : { 1u, 2u, 3u }) {
    NavigationOptions options;
    options.flow.waveform = FlowWaveform::constant(0.3e-6);
    options.tracking.noise_m = 0.05e-3;
    options.tracking.seed = seed;
    const NavigationResult result =
      simulateNavigation(path, makeModelParameters(Preset::Physical), options);
    ASSERT_TRUE(result.summary.reachedTarget) << result.summary.message;
    EXPECT_LE(result.summary.rmsDeviation_m, 0.1e-3) << seed;
    EXPECT_GT(result.summary.rmsDeviation_m, 0.0);
  }
}

TEST(GainDesign, AHeavySphereGetsTheStiffnessAndDampingOfTheBandwidth)
{
  const ModelParameters p = labSphere(0.1);
  PlantOperatingPoint point;
  point.vesselRadius_m = 4e-3;
  point.slipSpeed_m_per_s = 0.01;
  const PlantGainDesign d = designPlantGains(p, point);
  const double m = d.errorToForceMass_kg, c = d.dragPerUnitSlip_N_s_per_m;
  ASSERT_GT(m / c, 1.0); // inertia-dominated: m/c of seconds
  EXPECT_TRUE(d.inertial);
  // ω = a/T = 2 rad/s and ζ = 0.7: m s² + (c + κ_v) s + κ_x = m (s² + 2ζω s + ω²).
  const double omega = kDesignPositionGainPerPeriod / 0.1;
  EXPECT_NEAR(d.positionStiffness_N_per_m / m, omega * omega, 1e-9 * omega * omega);
  EXPECT_NEAR((c + d.velocityFeedback_N_s_per_m) / m, 2.0 * kDesignInertialDamping * omega, 1e-9);
  EXPECT_TRUE(d.gains.inertialFeedForward);
  // The poles -ζω ± iω√(1-ζ²): a period's decay exp(-ζωT).
  EXPECT_NEAR(d.dominantPole, std::exp(-kDesignInertialDamping * omega * 0.1), 1e-9);

  // The physical preset's own sphere keeps the drag design.
  PlantOperatingPoint small;
  small.vesselRadius_m = 1.5e-3;
  small.slipSpeed_m_per_s = 0.02;
  const PlantGainDesign light = designPlantGains(makeModelParameters(Preset::Physical), small);
  EXPECT_FALSE(light.inertial);
  EXPECT_FALSE(light.gains.inertialFeedForward);
}

TEST(GainDesign, TheLabsSemicircleIsFollowedAtBothUpdatePeriods)
{
  // Without tracking noise. With the drag design and no inertial
  // feed-forward: RMS 0.82 mm, the sphere on the wall.
  const PathInterpolant path = labSemicircle();
  NavigationOptions options;
  options.flow.waveform = FlowWaveform::constant(0.0503e-6);
  options.safetyMargin_m = 0.1e-3;
  options.timeLimit_s = 60.0;
  options.trajectoryDecimation = 0;
  for (double update : { 0.1, 0.01 }) {
    const NavigationSimulator simulator(path, labSphere(update), options);
    EXPECT_NEAR(simulator.model().corridorRadius_m(0.05), 0.9e-3, 1e-9);
    const NavigationResult run = simulator.run();
    EXPECT_TRUE(run.summary.reachedTarget) << update << ": " << run.summary.message;
    EXPECT_EQ(run.summary.corridorViolations, 0) << update;
    // Measured 0.043 / 0.11 mm at 100 ms, 0.001 / 0.001 mm at 10 ms.
    EXPECT_LT(run.summary.rmsDeviation_m, update > 0.05 ? 0.1e-3 : 0.01e-3) << update;
    EXPECT_LT(run.summary.maxDeviation_m, update > 0.05 ? 0.2e-3 : 0.01e-3) << update;
    std::cout << "update " << update << " s: RMS " << run.summary.rmsDeviation_m * 1e3
              << " mm, max " << run.summary.maxDeviation_m * 1e3 << " mm\n";
  }
  // The feed-forward carries m a for the heavy sphere's designed gains;
  // nothing for the light one's or the paper's printed controller.
  const NavigationSimulator simulator(path, labSphere(0.1), options);
  PidControllerConfig config = PidControllerConfig::fromParameters(simulator.model().parameters());
  ASSERT_TRUE(config.inertialFeedForward);
  ControllerInput input;
  input.setpointVelocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
  const Eigen::Vector3d straight = PidController(config).feedForwardForce_N(input);
  input.setpointAcceleration_m_per_s2 = Eigen::Vector3d(0.0, 0.0, 0.002); // V² K, R 50 mm
  const Eigen::Vector3d bend = PidController(config).feedForwardForce_N(input);
  EXPECT_NEAR((bend - straight).z(), config.errorToForceMass_kg * 0.002, 1e-15);
  EXPECT_NEAR((bend - straight).head<2>().norm(), 0.0, 1e-18);
  const NavigationSimulator light(path, makeModelParameters(Preset::Physical), options);
  EXPECT_FALSE(PidControllerConfig::fromParameters(light.model().parameters()).inertialFeedForward);
  PidControllerConfig paper =
    PidControllerConfig::fromParameters(makeModelParameters(Preset::Paper));
  EXPECT_FALSE(paper.inertialFeedForward);
  ControllerInput noTurn = input;
  noTurn.setpointAcceleration_m_per_s2.setZero();
  EXPECT_EQ(PidController(paper).feedForwardForce_N(input),
            PidController(paper).feedForwardForce_N(noTurn));
}

namespace {

struct NoisyLabRuns
{
  double meanRms_m = 0.0, largestMax_m = 0.0, meanNis = 0.0, longestLocalisation_s = 0.0;
  int exits = 0, reached = 0;
};

// The lab's scenario with its 1 mm tracking noise, over `seeds` noise seeds.
NoisyLabRuns noisyLabRuns(double update_s,
                          TrackingFilter filter,
                          const PlantMismatch& mismatch,
                          int seeds)
{
  const PathInterpolant path = labSemicircle();
  NoisyLabRuns runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    NavigationOptions options;
    options.flow.waveform = FlowWaveform::constant(0.0503e-6);
    options.safetyMargin_m = 0.1e-3;
    options.timeLimit_s = 60.0;
    options.trajectoryDecimation = 0;
    options.tracking.noise_m = 1e-3;
    options.tracking.filter = filter;
    options.plantMismatch = mismatch;
    const NavigationSimulator simulator(path, labSphere(update_s), options);
    const NavigationSummary s = simulator.run(static_cast<std::uint64_t>(seed)).summary;
    runs.meanRms_m += s.rmsDeviation_m / seeds;
    runs.largestMax_m = std::max(runs.largestMax_m, s.maxDeviation_m);
    runs.meanNis += s.meanInnovationSquared / seeds;
    runs.longestLocalisation_s = std::max(runs.longestLocalisation_s, s.localisationTime_s);
    runs.exits += s.corridorViolations;
    runs.reached += s.reachedTarget;
  }
  std::cout << "update " << update_s << " s, filter " << trackingFilterName(filter) << ", plant "
            << mismatch.text() << ": mean RMS deviation " << runs.meanRms_m * 1e3 << " mm, largest "
            << runs.largestMax_m * 1e3 << " mm, corridor exits " << runs.exits << ", reached "
            << runs.reached << " of " << seeds << ", mean NIS " << runs.meanNis
            << ", localised within " << runs.longestLocalisation_s << " s\n";
  return runs;
}

} // namespace

TEST(GainDesign, TheLabsSemicircleWithOneMillimetreNoiseStaysInTheCorridor)
{
  // Issue: RMS deviation at most 0.3 mm and no corridor exit at 100 ms
  // updates; better than the lab's own 0.215 mm at 10 ms. Measured over 8
  // seeds: 0.171 mm (largest 0.47 mm) and 0.157 mm (largest 0.57 mm), the
  // filter's innovations consistent (NIS 2.97 for χ²₃'s 3); the finite
  // difference rides the wall (0.92 and 0.85 mm).
  const int seeds = 8;
  for (double update : { 0.1, 0.01 }) {
    const NoisyLabRuns kalman = noisyLabRuns(update, TrackingFilter::Kalman, {}, seeds);
    EXPECT_EQ(kalman.reached, seeds) << update;
    EXPECT_EQ(kalman.exits, 0) << update;
    EXPECT_LE(kalman.meanRms_m, update > 0.05 ? 0.3e-3 : 0.215e-3) << update;
    EXPECT_LT(kalman.largestMax_m, 0.9e-3) << update; // the corridor
    EXPECT_NEAR(kalman.meanNis, 3.0, 0.3) << update;
    // It waited to be localised (1 mm noise against a 0.18 mm limit), not
    // for ever.
    EXPECT_GT(kalman.longestLocalisation_s, 0.0) << update;
    EXPECT_LT(kalman.longestLocalisation_s, 2.0) << update;
    const NoisyLabRuns difference =
      noisyLabRuns(update, TrackingFilter::FiniteDifference, {}, seeds);
    EXPECT_GT(difference.meanRms_m, 2.0 * kalman.meanRms_m) << update;
  }
}

TEST(GainDesign, TheLabsNoisySemicircleHoldsOnPlantsTheModelGetsWrong)
{
  // The uncertainty set's extremes the controller does not know: the
  // magnet 5 % weaker, the drag 20 % lower. Measured 0.18 and 0.25 mm at
  // 100 ms (largest 0.48 and 0.60 mm).
  PlantMismatch weaker;
  weaker.magnetisation = -0.05;
  PlantMismatch lessDrag;
  lessDrag.drag = -0.2;
  for (const PlantMismatch& mismatch : { weaker, lessDrag }) {
    const NoisyLabRuns runs = noisyLabRuns(0.1, TrackingFilter::Kalman, mismatch, 4);
    EXPECT_EQ(runs.reached, 4) << mismatch.text();
    EXPECT_EQ(runs.exits, 0) << mismatch.text();
    EXPECT_LE(runs.meanRms_m, 0.3e-3) << mismatch.text();
  }
}
