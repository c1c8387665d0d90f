// Gains designed for the plant (GainDesign.h): the physical preset corrects a
// 1 mm sideways start within 2 s and keeps tracking noise small; the paper
// preset keeps the printed gains.
#include "GainDesign.h"
#include "NavigationSimulator.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace mrnav;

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
