// The coils' gradient off isocentre (PHYSICS.md, "Terms still missing"):
// the plant is pushed by G (1 + K r²/(20 cm)²), the controller plans with
// linear coils. Hand checks: the force of one step from rest, and the
// gravity hold 20 cm out with K = −0.1, which needs 35.5/0.9 = 39.4 mT/m.
#include "NavigationModel.h"
#include "NavigationSimulator.h"
#include "Plant.h"
#include "SteadyCommand.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mrnav;

namespace {

// The steady middle of a run's commands along y.
double steadyHold(const NavigationResult& r)
{
  return mrnav_test::steadyCommand(r, 6).y();
}

} // namespace

TEST(GradientNonlinearity, OneStepFromRestFeelsTheGradientAtTheSphere)
{
  // Linear (Stokes) drag from rest: the velocity after a step is linear in
  // the force, so the ratio of two plants' steps is the coils' factor.
  const PathInterpolant path = mrnav_test::straightVessel(30e-3, 3e-3);
  ModelParameters linear = makeModelParameters(Preset::Physical);
  linear.gravity.enabled = false;
  linear.drag.law = DragLaw::Stokes;
  linear.drag.wallEffect = false;
  ModelParameters curved = linear;
  curved.operation.gradientNonlinearity = -0.12;
  curved.operation.isocentre_m = Eigen::Vector3d(-0.1, 0.0, 0.0);
  NavigationOptions still;
  still.flow.waveform = FlowWaveform::constant(0.0);
  const NavigationModel a(path, linear, still), b(path, curved, still);
  Plant ideal(a), real(b);
  const Eigen::Vector3d start(0.015, 0.0, 0.0); // 11.5 cm from the isocentre
  ideal.reset(start, Eigen::Vector3d::Zero());
  real.reset(start, Eigen::Vector3d::Zero());
  const Eigen::Vector3d command(0.0, 10e-3, 0.0);
  ideal.step(0, command);
  real.step(0, command);
  const double factor = 1.0 - 0.12 * (0.115 * 0.115) / (0.2 * 0.2); // 0.960325
  EXPECT_NEAR(
    real.state().velocity_m_per_s.y() / ideal.state().velocity_m_per_s.y(), factor, 1e-12);
  EXPECT_GT(ideal.state().velocity_m_per_s.y(), 0.0);
}

TEST(GradientNonlinearity, TwentyCentimetresOutTheHoldNeedsATenthMore)
{
  // A straight 6 mm vessel with gravity (35.5 mT/m to hold), 20 cm from
  // the isocentre along z, coils 10 % weak there. The designed integrator
  // takes about 12 s to clear such a bias (PHYSICS.md § Model error): the
  // disturbance observer takes it out within the run.
  const PathInterpolant path = mrnav_test::straightVessel(60e-3, 3e-3);
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.scanner.maxGradient_T_per_m = 80e-3;
  NavigationOptions still;
  still.flow.waveform = FlowWaveform::constant(0.0);
  still.disturbanceObserverGain = 0.8;
  const NavigationResult linear = simulateNavigation(path, p, still);
  p.operation.gradientNonlinearity = -0.1;
  p.operation.isocentre_m = Eigen::Vector3d(0.01, 0.0, 0.2);
  const NavigationResult weak = simulateNavigation(path, p, still);
  ASSERT_TRUE(linear.summary.reachedTarget && weak.summary.reachedTarget);
  // The observer finds the 10 % the model does not know (r² varies by
  // 0.5 % along the vessel).
  EXPECT_NEAR(steadyHold(weak) / steadyHold(linear), 1.0 / 0.9, 0.01);

  // On a 37 mT/m scanner the linear coils hold it (35.5 mT/m), the weak
  // ones cannot (39.4 mT/m).
  p.scanner.maxGradient_T_per_m = 37e-3;
  const NavigationResult tight = simulateNavigation(path, p, still);
  p.operation.gradientNonlinearity = 0.0;
  const NavigationResult enough = simulateNavigation(path, p, still);
  EXPECT_TRUE(enough.summary.reachedTarget);
  EXPECT_LT(enough.summary.maxDeviation_m, 0.1e-3);
  EXPECT_GT(tight.summary.saturationFraction, 0.5);
  EXPECT_GT(tight.summary.maxDeviation_m, 1e-3);
  std::printf("hold 20 cm out, K = -0.1: x%.4f of the linear coils' command; at 37 mT/m the "
              "sphere sags %.2f mm (linear coils %.3f mm)\n",
              steadyHold(weak) / steadyHold(linear),
              1e3 * tight.summary.maxDeviation_m,
              1e3 * enough.summary.maxDeviation_m);
}
