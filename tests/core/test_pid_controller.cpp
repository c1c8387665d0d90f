// The paper's PID + feed-forward controller, alone and in a closed loop with
// SphereDynamics on a straight path (gradient updates and measurements every
// 0.1 s, physics at 1e-4 s).
//
// Reading of the gains (PidController.h): PID sum = acceleration × sphere
// mass m_e = 9.183504e-7 kg; moment M V = 2.204946e-4 A·m². So 1 cm/s of
// error asks k_p·m_e·0.01/(M V) = 2·9.183504e-7·0.01/2.204946e-4 = 0.0833 mT/m.

#include "Drag.h"
#include "Forces.h"
#include "PhysicalConstants.h"
#include "PidController.h"
#include "SphereDynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

using namespace mrnav;

namespace {

struct LoopSample
{
  double time_s;
  SphereState state; ///< at the update
  ControllerOutput output;
};

struct StraightPath
{
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
  Eigen::Vector3d position(double t) const { return start_m + velocity_m_per_s * t; }
};

using FlowAtTime = std::function<LocalFlow(double time_s)>;

// Closed loop: measure exactly, update the controller, hold the gradient for
// one update period while the physics runs at the integration step.
std::vector<LoopSample> runStraightLine(const ModelParameters& p,
                                        PidController& controller,
                                        const StraightPath& path,
                                        SphereState sphere,
                                        const FlowAtTime& flowAt,
                                        double duration_s)
{
  const SphereDynamics dynamics(p);
  const int updates = static_cast<int>(std::lround(duration_s / p.timing.gradientUpdatePeriod_s));
  const int substeps =
    static_cast<int>(std::lround(p.timing.gradientUpdatePeriod_s / p.timing.integrationStep_s));
  std::vector<LoopSample> samples;
  for (int k = 0; k < updates; ++k) {
    const double t = k * p.timing.gradientUpdatePeriod_s;
    const LocalFlow flow = flowAt(t);
    ControllerInput input;
    input.measuredPosition_m = sphere.position_m;
    input.measuredVelocity_m_per_s = sphere.velocity_m_per_s;
    input.setpointPosition_m = path.position(t);
    input.setpointVelocity_m_per_s = path.velocity_m_per_s;
    input.bloodVelocity_m_per_s = flow.bloodVelocity_m_per_s;
    input.vesselRadius_m = flow.vesselRadius_m;
    const ControllerOutput output = controller.update(input);
    samples.push_back({ t, sphere, output });
    for (int i = 0; i < substeps; ++i)
      sphere = dynamics.step(sphere, output.gradient_T_per_m, flow, p.timing.integrationStep_s);
  }
  return samples;
}

// 1 ml/s through a carotid of radius 3.1 mm, Poiseuille centreline speed
// 2Q/(πR²) = 2e-6/(π·9.61e-6) = 0.066245 m/s, along +x.
LocalFlow carotidCentreline(double)
{
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(2e-6 / (constants::pi * 3.1e-3 * 3.1e-3), 0.0, 0.0);
  flow.vesselRadius_m = 3.1e-3;
  return flow;
}

ControllerInput onSetpoint(const Eigen::Vector3d& velocity, const LocalFlow& flow)
{
  ControllerInput input;
  input.measuredVelocity_m_per_s = velocity;
  input.setpointVelocity_m_per_s = velocity;
  input.bloodVelocity_m_per_s = flow.bloodVelocity_m_per_s;
  input.vesselRadius_m = flow.vesselRadius_m;
  return input;
}

} // namespace

TEST(PidController, GainReadingGivesSmallFeedbackPerError)
{
  const ModelParameters p = makeModelParameters(Preset::Paper);
  PidControllerConfig config = PidControllerConfig::fromParameters(p);
  config.feedForward = false;
  config.bumplessStart = BumplessStart::Off;
  PidController controller(config);
  ControllerInput input;
  input.measuredVelocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0); // 1 cm/s too fast
  const ControllerOutput out = controller.update(input);
  // PF = −2·m_e·0.01; PI = −1·0.1·m_e·0.01; PD = −0.01·m_e·0.01/0.1:
  // total −(0.02 + 0.001 + 0.001)·m_e = −0.022 m_e → −0.0916 mT/m.
  EXPECT_NEAR(out.gradient_T_per_m.x(), -0.022 * 9.183504e-7 / 2.204946e-4, 1e-10);
  EXPECT_NEAR(out.gradient_T_per_m.x(), -0.0916e-3, 0.0002e-3);
  EXPECT_EQ(out.gradient_T_per_m.y(), 0.0);
}

TEST(PidController, PaperPresetGradientsAreOfThePapersOrder)
{
  // The paper reports 0.93–3.84 mT/m. With C_d 0.47 (ρ 1025) the feed-forward
  // for 1 ml/s in the carotid centreline (66.25 mm/s): sphere at 10 mm/s with
  // the flow, slip 56.25 mm/s: ½·1025·0.47·2.82743e-7·0.05625² = 2.1546e-7 N
  // → 0.9772 mT/m; against it, slip 76.25 mm/s → 1.7956 mT/m; 20 mm/s
  // against, 86.25 mm/s → 2.2975 mT/m.
  const ModelParameters p = makeModelParameters(Preset::Paper);
  const LocalFlow flow = carotidCentreline(0.0);
  const std::vector<std::pair<double, double>> speedAndGradient = { { 0.01, 0.9772e-3 },
                                                                    { -0.01, 1.7956e-3 },
                                                                    { -0.02, 2.2975e-3 } };
  for (const auto& [speed, expected] : speedAndGradient) {
    PidController controller(PidControllerConfig::fromParameters(p));
    const ControllerOutput out =
      controller.update(onSetpoint(Eigen::Vector3d(speed, 0.0, 0.0), flow));
    EXPECT_NEAR(out.gradient_T_per_m.norm(), expected, 0.0002e-3) << "speed " << speed;
    EXPECT_GE(out.gradient_T_per_m.norm(), 0.9e-3);
    EXPECT_LE(out.gradient_T_per_m.norm(), 3.9e-3);
  }
}

TEST(PidController, BumplessStartCommandsExactlyTheNeed)
{
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const LocalFlow flow = carotidCentreline(0.0);
  const ControllerInput input = onSetpoint(Eigen::Vector3d(0.01, 0.0, 0.0), flow);
  const DragModel drag = DragModel::fromParameters(p);
  const Eigen::Vector3d need =
    forceToHoldRelativeVelocity_N(drag,
                                  input.setpointVelocity_m_per_s -
                                    flowLagFactor(drag, flow.vesselRadius_m) *
                                      input.bloodVelocity_m_per_s,
                                  flow.vesselRadius_m) -
    netGravityForce_N(p);
  const Eigen::Vector3d needGradient = need / p.sphere.moment_A_m2();
  EXPECT_NEAR(needGradient.y(), -35.5124e-3, 1e-7); // gravity compensation

  for (bool feedForward : { true, false }) {
    PidControllerConfig config = PidControllerConfig::fromParameters(p);
    config.feedForward = feedForward;
    PidController seeded(config);
    const ControllerOutput first = seeded.update(input);
    EXPECT_LT((first.gradient_T_per_m - needGradient).norm(), 1e-12 * needGradient.norm())
      << "feed-forward " << feedForward;
    EXPECT_FALSE(first.saturated);

    // The paper's start (integrator at 0) without feed-forward commands
    // nothing, and the sphere would be swept away while the integrator winds up.
    config.bumplessStart = BumplessStart::Off;
    PidController cold(config);
    const Eigen::Vector3d coldFirst = cold.update(input).gradient_T_per_m;
    if (feedForward)
      EXPECT_LT((coldFirst - needGradient).norm(), 1e-12 * needGradient.norm());
    else
      EXPECT_LT(coldFirst.norm(), 1e-12);
  }

  // MatchFeedForward: the need exactly even when the sphere starts at rest.
  PidControllerConfig config = PidControllerConfig::fromParameters(p);
  config.bumplessStart = BumplessStart::MatchFeedForward;
  PidController matched(config);
  ControllerInput atRest = input;
  atRest.measuredVelocity_m_per_s.setZero();
  atRest.measuredPosition_m = Eigen::Vector3d(0.0, 0.0, 1e-3);
  EXPECT_LT((matched.update(atRest).gradient_T_per_m - needGradient).norm(),
            1e-12 * needGradient.norm());
}

TEST(PidController, NoSpikeAfterTheStart)
{
  // Paper preset, closed loop from the setpoint, with and without
  // feed-forward (without it the seeded integrator carries the need): every
  // command stays within 1 % of the first, which is the need (0.9772 mT/m),
  // and consecutive commands differ by < 0.1 %. The paper's cold start
  // (integrator 0, no feed-forward) instead begins at 0 and swings.
  const ModelParameters p = makeModelParameters(Preset::Paper);
  StraightPath path;
  SphereState sphere;
  sphere.velocity_m_per_s = path.velocity_m_per_s;
  for (bool feedForward : { true, false }) {
    PidControllerConfig config = PidControllerConfig::fromParameters(p);
    config.feedForward = feedForward;
    PidController controller(config);
    const auto samples = runStraightLine(p, controller, path, sphere, carotidCentreline, 5.0);
    const Eigen::Vector3d first = samples.front().output.gradient_T_per_m;
    EXPECT_NEAR(first.norm(), 0.9772e-3, 0.0002e-3);
    for (std::size_t k = 1; k < samples.size(); ++k) {
      const Eigen::Vector3d g = samples[k].output.gradient_T_per_m;
      EXPECT_LT((g - first).norm(), 0.01 * first.norm()) << "update " << k;
      EXPECT_LT((g - samples[k - 1].output.gradient_T_per_m).norm(), 1e-3 * first.norm());
    }
  }
  PidControllerConfig cold = PidControllerConfig::fromParameters(p);
  cold.feedForward = false;
  cold.bumplessStart = BumplessStart::Off;
  PidController controller(cold);
  const auto samples = runStraightLine(p, controller, path, sphere, carotidCentreline, 5.0);
  EXPECT_LT(samples.front().output.gradient_T_per_m.norm(), 1e-9);
  EXPECT_GT((samples.back().state.position_m - path.position(samples.back().time_s)).norm(), 5e-3);
}

TEST(PidController, StepResponseTracksAStraightPathWithBoundedOvershoot)
{
  // Paper preset: the sphere starts at rest, 1 mm off the path (z), while the
  // setpoint moves at 10 mm/s along +x in the carotid flow. Linearised, the
  // loop is s³ + 2s² + 2.4s + 0.7 (poles −0.40, −0.80 ± 1.06i, ζ ≈ 0.6), so
  // the overshoot is modest and the error decays with e^{−0.4 t}.
  const ModelParameters p = makeModelParameters(Preset::Paper);
  PidController controller(PidControllerConfig::fromParameters(p));
  StraightPath path;
  SphereState sphere;
  sphere.position_m = Eigen::Vector3d(0.0, 0.0, 1e-3);
  const auto samples = runStraightLine(p, controller, path, sphere, carotidCentreline, 40.0);

  double peakSpeed = 0.0;
  double lateralUndershoot = 0.0;
  double worstGradient = 0.0;
  for (const LoopSample& s : samples) {
    EXPECT_TRUE(s.state.position_m.allFinite());
    peakSpeed = std::max(peakSpeed, s.state.velocity_m_per_s.x());
    lateralUndershoot = std::min(lateralUndershoot, s.state.position_m.z());
    worstGradient = std::max(worstGradient, s.output.gradient_T_per_m.norm());
    EXPECT_FALSE(s.output.saturated);
  }
  EXPECT_LT(peakSpeed, 1.10 * 0.01);      // < 10 % speed overshoot
  EXPECT_GT(lateralUndershoot, -0.25e-3); // < 25 % of the 1 mm step
  EXPECT_LT(worstGradient, 1.1e-3);       // paper-order gradients throughout
  const LoopSample& last = samples.back();
  const Eigen::Vector3d error = last.state.position_m - path.position(last.time_s);
  EXPECT_LT(error.norm(), 0.05e-3);
  EXPECT_LT((last.state.velocity_m_per_s - path.velocity_m_per_s).norm(), 0.05e-3);
}

TEST(PidController, PhysicalPresetHoldsThePathAgainstFlowAndGravity)
{
  // Schiller–Naumann + wall + gravity: accurate feed-forward keeps the sphere
  // on the path (the paper's gains are slow around this drag-dominated plant,
  // so feed-forward does the work); the vertical command cancels gravity.
  const ModelParameters p = makeModelParameters(Preset::Physical);
  PidController controller(PidControllerConfig::fromParameters(p));
  StraightPath path;
  SphereState sphere;
  sphere.velocity_m_per_s = path.velocity_m_per_s;
  const auto samples = runStraightLine(p, controller, path, sphere, carotidCentreline, 20.0);
  for (const LoopSample& s : samples) {
    EXPECT_LT((s.state.position_m - path.position(s.time_s)).norm(), 0.2e-3) << s.time_s;
    EXPECT_NEAR(s.output.gradient_T_per_m.y(), -35.5e-3, 0.1e-3);
    EXPECT_FALSE(s.output.saturated);
  }
}

TEST(PidController, TooWeakScannerFallsBehindReportsSaturationAndAntiWindupRecovers)
{
  // Paper preset, sphere going upstream at 10 mm/s against 30 mm/s of flow
  // (need 0.49 mT/m) with G_max = 0.8 mT/m. From 5 s to 7 s the flow surges
  // to 80 mm/s (need 2.5 mT/m): the sphere is swept back. Afterwards the
  // conditional-integration controller recovers with less overshoot and
  // sooner than one that kept integrating while saturated.
  ModelParameters p = makeModelParameters(Preset::Paper);
  p.scanner.maxGradient_T_per_m = 0.8e-3;
  const auto flowAt = [](double t) {
    LocalFlow flow;
    flow.bloodVelocity_m_per_s = Eigen::Vector3d(t >= 5.0 && t < 7.0 ? 0.08 : 0.03, 0.0, 0.0);
    return flow;
  };
  StraightPath path;
  path.velocity_m_per_s = Eigen::Vector3d(-0.01, 0.0, 0.0);
  SphereState sphere;
  sphere.velocity_m_per_s = path.velocity_m_per_s;

  struct Recovery
  {
    double maxLag_m = 0.0;
    double overshoot_m = 0.0;
    double settle_s = 0.0; ///< after the surge, last time |error| > 1 mm
    int saturatedDuringSurge = 0;
  };
  const auto run = [&](AntiWindup mode) {
    PidControllerConfig config = PidControllerConfig::fromParameters(p);
    config.antiWindup = mode;
    PidController controller(config);
    const auto samples = runStraightLine(p, controller, path, sphere, flowAt, 60.0);
    Recovery r;
    for (const LoopSample& s : samples) {
      EXPECT_TRUE(s.output.gradient_T_per_m.allFinite());
      EXPECT_TRUE(s.state.velocity_m_per_s.allFinite());
      EXPECT_LE(s.output.gradient_T_per_m.cwiseAbs().maxCoeff(), 0.8e-3);
      const double lag = s.state.position_m.x() - path.position(s.time_s).x(); // > 0: behind
      r.maxLag_m = std::max(r.maxLag_m, lag);
      if (s.time_s >= 5.0 && s.time_s < 7.0)
        r.saturatedDuringSurge += s.output.saturated;
      if (s.time_s >= 7.0) {
        r.overshoot_m = std::max(r.overshoot_m, -lag);
        if (std::abs(lag) > 1e-3)
          r.settle_s = s.time_s - 7.0;
      }
    }
    const LoopSample& last = samples.back();
    EXPECT_LT(std::abs(last.state.position_m.x() - path.position(last.time_s).x()), 1e-3);
    return r;
  };
  const Recovery withAntiWindup = run(AntiWindup::ConditionalIntegration);
  const Recovery without = run(AntiWindup::None);

  EXPECT_GT(withAntiWindup.maxLag_m, 0.05);           // swept back by centimetres
  EXPECT_GE(withAntiWindup.saturatedDuringSurge, 19); // reported all through the surge
  EXPECT_LT(withAntiWindup.overshoot_m, 0.5 * without.overshoot_m);
  EXPECT_LT(withAntiWindup.settle_s, without.settle_s - 5.0);
  EXPECT_LT(withAntiWindup.settle_s, 35.0);
}

TEST(PidController, ConditionalIntegrationFreezesTheSaturatedAxis)
{
  const ModelParameters p = makeModelParameters(Preset::Paper);
  for (AntiWindup mode : { AntiWindup::ConditionalIntegration, AntiWindup::None }) {
    PidControllerConfig config = PidControllerConfig::fromParameters(p);
    config.antiWindup = mode;
    config.limits.maxGradient_T_per_m = 0.1e-3;
    PidController controller(config);
    ControllerInput input;
    input.bloodVelocity_m_per_s = Eigen::Vector3d(0.05, 0.0, 0.0); // need ≈ 2.4 mT/m along −x
    input.measuredVelocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
    ControllerOutput out = controller.update(input);
    const double integralAfterStart = controller.integralForce_N().x();
    for (int k = 0; k < 10; ++k)
      out = controller.update(input);
    EXPECT_TRUE(out.saturated);
    EXPECT_TRUE(out.saturatedAxis[0]);
    EXPECT_FALSE(out.saturatedAxis[1]);
    EXPECT_DOUBLE_EQ(out.gradient_T_per_m.x(), -0.1e-3);
    if (mode == AntiWindup::ConditionalIntegration)
      EXPECT_EQ(controller.integralForce_N().x(), integralAfterStart);
    else // ten steps of −k_i δ m_e e, e = 0.01 m/s
      EXPECT_NEAR(controller.integralForce_N().x() - integralAfterStart,
                  -10 * 1.0 * 0.1 * 9.183504e-7 * 0.01,
                  1e-15);
  }
}

TEST(PidController, NormClampKeepsTheDirection)
{
  ModelParameters p = makeModelParameters(Preset::Paper);
  p.scanner.clampMode = GradientClampMode::Norm;
  p.scanner.maxGradient_T_per_m = 1e-3;
  PidController controller(PidControllerConfig::fromParameters(p));
  ControllerInput input;
  input.bloodVelocity_m_per_s = Eigen::Vector3d(0.05, 0.05, 0.0);
  const ControllerOutput out = controller.update(input);
  EXPECT_TRUE(out.saturated);
  EXPECT_NEAR(out.gradient_T_per_m.norm(), 1e-3, 1e-15);
  EXPECT_NEAR(
    out.gradient_T_per_m.normalized().dot(out.requestedGradient_T_per_m.normalized()), 1.0, 1e-14);
}

TEST(PidController, SlewLimitBetweenUpdates)
{
  // With 10 µs between updates, 200 T/m/s allows 2 mT/m per update.
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.timing.gradientUpdatePeriod_s = 1e-5;
  p.timing.integrationStep_s = 1e-5;
  PidController controller(PidControllerConfig::fromParameters(p));
  const ControllerInput input = onSetpoint(Eigen::Vector3d::Zero(), LocalFlow{});
  ControllerOutput out = controller.update(input); // need −35.5 mT/m on y
  EXPECT_TRUE(out.slewLimited);
  EXPECT_NEAR(out.gradient_T_per_m.y(), -2e-3, 1e-12);
  out = controller.update(input);
  EXPECT_NEAR(out.gradient_T_per_m.y(), -4e-3, 1e-12);
  for (int k = 0; k < 20; ++k)
    out = controller.update(input);
  EXPECT_FALSE(out.slewLimited);
  EXPECT_NEAR(out.gradient_T_per_m.y(), -35.5124e-3, 1e-6);

  // At the default 0.1 s the slew limit (20 T/m per update) never binds.
  PidController slow(PidControllerConfig::fromParameters(makeModelParameters(Preset::Physical)));
  EXPECT_FALSE(slow.update(input).slewLimited);
}

TEST(PidController, ResetStartsAgainBumplessly)
{
  const ModelParameters p = makeModelParameters(Preset::Paper);
  PidController controller(PidControllerConfig::fromParameters(p));
  const ControllerInput input = onSetpoint(Eigen::Vector3d(0.01, 0.0, 0.0), carotidCentreline(0.0));
  const Eigen::Vector3d first = controller.update(input).gradient_T_per_m;
  ControllerInput off = input;
  off.measuredPosition_m.x() = 5e-3;
  for (int k = 0; k < 5; ++k)
    controller.update(off);
  EXPECT_NE(controller.integralForce_N().x(), 0.0);
  controller.reset(first);
  EXPECT_EQ(controller.integralForce_N().norm(), 0.0);
  EXPECT_LT((controller.update(input).gradient_T_per_m - first).norm(), 1e-15);
}

TEST(PidController, RejectsBadConfigurationAndInput)
{
  PidControllerConfig config =
    PidControllerConfig::fromParameters(makeModelParameters(Preset::Paper));
  config.samplePeriod_s = 0.0;
  EXPECT_THROW(PidController{ config }, std::invalid_argument);
  config = PidControllerConfig::fromParameters(makeModelParameters(Preset::Paper));
  config.gains.kp = std::nan("");
  EXPECT_THROW(PidController{ config }, std::invalid_argument);

  PidController controller(PidControllerConfig::fromParameters(makeModelParameters(Preset::Paper)));
  ControllerInput input;
  input.measuredPosition_m.x() = std::nan("");
  EXPECT_THROW(controller.update(input), std::invalid_argument);
}
