// The interleave as played (PHYSICS.md, "Scanner frame and duty cycle"):
// the gate's trapezoids against hand calculation, the imaging windows'
// positions, the PNS of a switch at the slew limit, the physical sphere's
// sinking while the propulsion is off, and the loop that plays all of it.
#include "InterleaveGate.h"
#include "NavigationSimulator.h"
#include "ScannerSafety.h"
#include "SphereDynamics.h"
#include "SteadyCommand.h"
#include "StraightVessel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace mrnav;

namespace {

ScannerOperation interleave(double duty, double period_s)
{
  ScannerOperation operation;
  operation.dutyCycle = duty;
  operation.interleavePeriod_s = period_s;
  return operation;
}

// The hyperbolic law's PNS-safe ramp of a single-axis step, by hand:
// τ = |ΔG| r / (0.95 · 0.8 · r_b) − c.
double handPnsRamp_s(double step_T_per_m, const ScannerLimits& limits)
{
  return step_T_per_m * limits.dbdtEvaluationRadius_m / (0.95 * 0.8 * limits.pnsRheobase_T_per_s) -
         limits.pnsChronaxie_s;
}

} // namespace

TEST(InterleaveGate, TheTrapezoidCarriesTheWindowLessOneSwitchingRamp)
{
  const ScannerLimits limits;
  const InterleaveGate gate(interleave(0.8, 0.05), limits);
  ASSERT_TRUE(gate.active());
  EXPECT_DOUBLE_EQ(gate.propulsionWindow_s(), 0.04);

  // 40 mT/m on one axis: 0.2 ms at 200 T/m/s would stimulate nerves; the
  // PNS-safe ramp is 0.02 T/s·m / 15.2 T/s − 0.36 ms = 0.956 ms.
  const Eigen::Vector3d command(0.0, 0.04, 0.0);
  const double ramp = gate.switchTime_s(command);
  EXPECT_NEAR(ramp, handPnsRamp_s(0.04, limits), 1e-12);
  EXPECT_NEAR(ramp, 0.956e-3, 1e-6);

  // Over a whole period: (D S − t_r) / S, the ramps' loss t_r / S = 1.9 %.
  EXPECT_NEAR(gate.meanFraction(0.0, 0.05, ramp), (0.04 - ramp) / 0.05, 1e-12);
  EXPECT_NEAR(gate.meanFraction(0.35, 0.40, ramp), (0.04 - ramp) / 0.05, 1e-12);
  // Step by step (the plant's 0.1 ms) the means add up to the same.
  double sum = 0.0;
  for (int n = 0; n < 500; ++n)
    sum += gate.meanFraction(n * 1e-4, (n + 1) * 1e-4, ramp) * 1e-4;
  EXPECT_NEAR(sum / 0.05, (0.04 - ramp) / 0.05, 1e-12);

  // Its shape: up, held, down, off.
  EXPECT_NEAR(gate.fraction(0.5 * ramp, ramp), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(gate.fraction(0.02, ramp), 1.0);
  EXPECT_NEAR(gate.fraction(0.04 - 0.25 * ramp, ramp), 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(gate.fraction(0.045, ramp), 0.0);
  EXPECT_DOUBLE_EQ(gate.fraction(0.1 + 0.02, ramp), 1.0);

  // The amplitude is stretched so that the mean is D times the command:
  // the ramps cost no force (within G_max: a 40 mT/m command stays 40).
  const Eigen::Vector3d half(0.0, 0.02, 0.0);
  const Eigen::Vector3d stretched = gate.amplitude(half);
  EXPECT_GT(stretched.y(), 0.02);
  EXPECT_NEAR(
    stretched.y() * gate.meanFraction(0.0, 0.05, gate.switchTime_s(stretched)), 0.8 * 0.02, 1e-8);
  EXPECT_DOUBLE_EQ(gate.amplitude(command).y(), 0.04);

  // Continuous propulsion: always open.
  const InterleaveGate open(interleave(1.0, 0.05), limits);
  EXPECT_FALSE(open.active());
  EXPECT_DOUBLE_EQ(open.meanFraction(0.0, 0.013, ramp), 1.0);
  EXPECT_DOUBLE_EQ(open.fraction(0.047, ramp), 1.0);
}

TEST(InterleaveGate, ThePositionIsTheOneImagedInTheLastImagingWindow)
{
  const InterleaveGate gate(interleave(0.8, 0.05), ScannerLimits{});
  // Imaging windows [0.04, 0.05), [0.09, 0.1), ...: their middles.
  EXPECT_NEAR(gate.measurementTime_s(0.1, 0.0), 0.095, 1e-12);
  EXPECT_NEAR(gate.measurementTime_s(0.12, 0.0), 0.095, 1e-12);
  EXPECT_NEAR(gate.measurementTime_s(0.2, 0.0), 0.195, 1e-12);
  // With 20 ms latency the image of [0.04, 0.05) is the last one out by 0.1 s.
  EXPECT_NEAR(gate.measurementTime_s(0.1, 0.02), 0.045, 1e-12);
  // Before the first window ended: the start.
  EXPECT_DOUBLE_EQ(gate.measurementTime_s(0.03, 0.0), 0.0);
  // Continuous propulsion: the latency alone.
  const InterleaveGate open;
  EXPECT_NEAR(open.measurementTime_s(0.1, 0.02), 0.08, 1e-15);
}

TEST(InterleaveGate, PlaysNothingInTheImagingWindowsAndJudgesTheSwitches)
{
  ScannerLimits limits;
  const InterleaveGate gate(interleave(0.9, 0.05), limits);
  // 40 mT/m along y, held for 0.3 s.
  GradientWaveform held;
  held.time_s = { 0.0, 0.3 };
  held.gradient_T_per_m = { Eigen::Vector3d(0, 0.04, 0), Eigen::Vector3d(0, 0.04, 0) };
  const GradientWaveform played = gate.play(held);

  const auto valueAt = [&](double t) {
    const auto& time = played.time_s;
    const auto it = std::upper_bound(time.begin(), time.end(), t);
    if (it == time.begin() || it == time.end())
      return Eigen::Vector3d(Eigen::Vector3d::Zero());
    const std::size_t k = static_cast<std::size_t>(it - time.begin()) - 1;
    const double f = (t - time[k]) / (time[k + 1] - time[k]);
    return Eigen::Vector3d(played.gradient_T_per_m[k] +
                           f * (played.gradient_T_per_m[k + 1] - played.gradient_T_per_m[k]));
  };
  for (int k = 0; k < 6; ++k) {
    const double start = 0.05 * k;
    EXPECT_NEAR(valueAt(start + 0.02).y(), 0.04, 1e-12) << k; // propulsion
    for (double u : { 0.0452, 0.0475, 0.0499 })               // imaging
      EXPECT_EQ(valueAt(start + u).norm(), 0.0) << k << " " << u;
  }
  EXPECT_DOUBLE_EQ(played.gradient_T_per_m.front().norm(), 0.0);
  EXPECT_DOUBLE_EQ(played.gradient_T_per_m.back().norm(), 0.0);

  // The switches are ramped for the nerves, so the played waveform passes.
  const PnsReport safe = hyperbolicPnsReport(played, limits);
  EXPECT_TRUE(safe.withinLimit) << safe.percentOfLimitTotal;
  EXPECT_NEAR(safe.percentOfLimitTotal, 95.0, 0.5);
  const GradientLimitsReport hardware = checkGradientLimits(played, limits);
  EXPECT_TRUE(hardware.slewWithinLimit);
  // The coils' RMS over 10 s (here the whole 0.3 s) is that of the windows:
  // 40 mT/m × √((D S − 4/3 t_r) / S) for trapezoids of ramp t_r.
  const double r = gate.switchTime_s(held.gradient_T_per_m[0]);
  EXPECT_NEAR(hardware.rms.maxPerAxis_T_per_m.y(),
              0.04 * std::sqrt((0.045 - 4.0 / 3.0 * r) / 0.05),
              1e-3 * 0.04);

  // The same switch at the slew limit (0.2 ms): dB/dt = 200 T/m/s × 0.5 m =
  // 100 T/s against the normal mode's 0.8 × 20 (1 + 0.36/0.2) = 44.8 T/s.
  GradientWaveform steep;
  steep.time_s = { 0.0, 0.2e-3, 44.8e-3, 45.0e-3, 50e-3 };
  steep.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                             Eigen::Vector3d(0, 0.04, 0),
                             Eigen::Vector3d(0, 0.04, 0),
                             Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::Zero() };
  const PnsReport stimulating = hyperbolicPnsReport(steep, limits);
  EXPECT_NEAR(stimulating.peakDbdt_T_per_s.y(), 100.0, 1e-9);
  EXPECT_NEAR(stimulating.percentOfLimitTotal, 100.0 * 100.0 / 44.8, 0.5);
  EXPECT_FALSE(stimulating.withinLimit);

  // A window too short for the PNS-safe ramps squeezes them: then the
  // played waveform is the one that fails.
  const InterleaveGate tight(interleave(0.9, 1.5e-3), limits);
  const GradientWaveform squeezed = tight.play(held);
  EXPECT_FALSE(hyperbolicPnsReport(squeezed, limits).withinLimit);
}

TEST(Interleave, AFreeSphereSinksAsThePhysicsSays)
{
  // The physical preset's sphere in still blood with the propulsion off:
  // PHYSICS.md gives 0.1 mm in 5 ms, 0.37 mm in 10 ms, 4.9 mm in 50 ms,
  // about 0.13 m/s at the end (time constant about 15 ms).
  // They are in a 3 mm vessel (the wall factor at λ = 0.2); without a wall
  // it would sink at 0.158 m/s.
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const SphereDynamics dynamics(p);
  SphereState state;
  LocalFlow still;
  still.vesselRadius_m = 1.5e-3;
  const Eigen::Vector3d off = Eigen::Vector3d::Zero();
  double at5 = 0.0, at10 = 0.0, at50 = 0.0;
  for (int n = 1; n <= 2000; ++n) {
    state = dynamics.step(state, off, still, 1e-4);
    if (n == 50)
      at5 = state.position_m.y();
    if (n == 100)
      at10 = state.position_m.y();
    if (n == 500)
      at50 = state.position_m.y();
  }
  EXPECT_NEAR(at5, 0.1e-3, 0.015e-3);
  EXPECT_NEAR(at10, 0.37e-3, 0.04e-3);
  EXPECT_NEAR(at50, 4.9e-3, 0.2e-3);
  EXPECT_NEAR(state.velocity_m_per_s.y(), 0.13, 0.01);
  EXPECT_NEAR(state.velocity_m_per_s.x(), 0.0, 1e-15);
  std::printf("free sinking: %.3f mm in 5 ms, %.3f mm in 10 ms, %.2f mm in 50 ms, %.3f m/s\n",
              at5 * 1e3,
              at10 * 1e3,
              at50 * 1e3,
              state.velocity_m_per_s.y());
}

TEST(Interleave, TheLoopPlaysTheWindowsAndTheSphereSinksInThoseForImaging)
{
  // A horizontal 6 mm vessel, gravity along +y, no flow: the hold alone.
  const PathInterpolant path = mrnav_test::straightVessel(20e-3, 3e-3);
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.scanner.maxGradient_T_per_m = 80e-3;
  NavigationOptions options;
  options.flow.waveform = FlowWaveform::constant(0.0);
  options.trajectoryDecimation = 1; // every physics step
  const NavigationResult continuous = simulateNavigation(path, p, options);
  p.operation.dutyCycle = 0.8;
  p.operation.interleavePeriod_s = 0.05;
  const NavigationResult interleaved = simulateNavigation(path, p, options);
  ASSERT_TRUE(continuous.summary.reachedTarget) << continuous.summary.message;
  ASSERT_TRUE(interleaved.summary.reachedTarget) << interleaved.summary.message;

  // In each imaging window (the last 10 ms of every 50 ms) the coils carry
  // nothing and the sphere sinks; over the propulsion window it is pushed
  // back up. Measured after the first second, once the hold has settled.
  double smallestDrop = 1.0, largestDrop = 0.0;
  int windows = 0;
  const auto& points = interleaved.trajectory;
  for (std::size_t i = 0; i + 100 < points.size(); ++i) {
    const double t = points[i].time_s;
    const double u = t - 0.05 * std::floor(t / 0.05 + 1e-9);
    if (t < 1.0 || std::abs(u - 0.04) > 0.5e-4)
      continue;
    // i: the start of an imaging window; i + 100: its end (0.1 ms a step).
    for (std::size_t j = i + 1; j < i + 100; ++j)
      ASSERT_EQ(points[j].gradient_T_per_m.norm(), 0.0) << points[j].time_s;
    const double drop = points[i + 100].position_m.y() - points[i].position_m.y();
    smallestDrop = std::min(smallestDrop, drop);
    largestDrop = std::max(largestDrop, drop);
    ++windows;
  }
  ASSERT_GT(windows, 10);
  // From the upward speed the propulsion window left, the sphere sinks by
  // less than from rest (0.37 mm in 10 ms) but by a tenth of a millimetre.
  EXPECT_GT(smallestDrop, 0.08e-3);
  EXPECT_LT(largestDrop, 0.3e-3);
  // The continuous hold does not move; the interleaved one saws, and from
  // rest at the start it takes the controller a second and more to centre
  // the saw (the integrator's pace, PHYSICS.md § Model error).
  EXPECT_LT(continuous.summary.maxDeviation_m, 1e-6);
  EXPECT_GT(interleaved.summary.maxDeviation_m, 0.2e-3);
  EXPECT_LT(interleaved.summary.maxDeviation_m, 2e-3);
  EXPECT_LT(interleaved.samples.back().deviation_m, 0.1e-3);
  // The controller divides by D (the amplitude's stretch for the ramps is
  // the gate's, not the command's); the 20 mm run has 4 steady samples.
  const double ratio =
    mrnav_test::steadyCommand(interleaved, 4).y() / mrnav_test::steadyCommand(continuous, 4).y();
  EXPECT_NEAR(ratio, 1.0 / 0.8, 0.03 / 0.8);
  std::printf("imaging windows: %d, sinking %.3f-%.3f mm each; max deviation %.3f mm "
              "(continuous %.3f mm); command x%.3f of the continuous one\n",
              windows,
              smallestDrop * 1e3,
              largestDrop * 1e3,
              interleaved.summary.maxDeviation_m * 1e3,
              continuous.summary.maxDeviation_m * 1e3,
              ratio);
}

TEST(Interleave, ADutyCycleMustLeaveTimeToImageAndUpdatesFallOnWindowStarts)
{
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.operation.dutyCycle = 0.9; // the most with the default 0.1 kept for imaging
  EXPECT_NO_THROW(p.validate());
  p.operation.dutyCycle = 0.95;
  try {
    p.validate();
    ADD_FAILURE() << "D = 0.95 accepted with a minimum imaging fraction of 0.1";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("minimum imaging fraction 0.1"), std::string::npos)
      << error.what();
  }
  p.operation.minImagingFraction = 0.05;
  EXPECT_NO_THROW(p.validate());
  p.operation.dutyCycle = 1.0; // continuous: tracked from outside the gradients
  EXPECT_NO_THROW(p.validate());

  p.operation.dutyCycle = 0.5;
  p.operation.interleavePeriod_s = 0.03; // 0.1 s updates: 3.33 periods
  try {
    p.validate();
    ADD_FAILURE() << "an update period of 3.33 interleave periods accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("whole number of interleave periods"),
              std::string::npos)
      << error.what();
  }
  p.operation.interleavePeriod_s = 0.025;
  EXPECT_NO_THROW(p.validate());
  p.operation.minImagingFraction = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}
