// Equation of motion and its RK4 integration against analytic solutions.
//
// Stokes regime, constant force F: m dv/dt = F − c v, c = 6πμ r_s,
//   v(t) = v_t (1 − e^{−t/τ}),  x(t) = v_t (t − τ (1 − e^{−t/τ})),
//   v_t = F/c,  τ = m/c.
// Default sphere, μ = 3.5e-3: c = 6π·3.5e-3·3e-4 = 1.979203e-5 N·s/m,
// m = 9.183504e-7 kg → τ = 0.0464 s (46.4 ms). With added mass ½ρ_b V
// (ρ_b 1060): m = 9.782920e-7 kg → τ = 0.0494286 s.

#include "Drag.h"
#include "Forces.h"
#include "PhysicalConstants.h"
#include "SphereDynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace mrnav;

namespace {

ModelParameters stokesWithoutGravity()
{
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.drag.law = DragLaw::Stokes;
  p.drag.wallEffect = false;
  p.gravity.enabled = false;
  return p;
}

double stokesCoefficient(const ModelParameters& p)
{
  return 6.0 * constants::pi * p.blood.viscosity_Pa_s * p.sphere.radius_m;
}

// Integrates from rest for duration with steps of duration/steps under a
// constant 1 mT/m x gradient; returns |v − exact| / v_t at the end.
double terminalVelocityError(int steps, double duration_s)
{
  const ModelParameters p = stokesWithoutGravity();
  const SphereDynamics dynamics(p);
  const Eigen::Vector3d gradient(1e-3, 0.0, 0.0);
  const double vt = magneticForce_N(p.sphere, gradient).x() / stokesCoefficient(p);
  const double tau = dynamics.stokesTimeConstant_s();
  const double dt = duration_s / steps;
  SphereState s;
  for (int i = 0; i < steps; ++i)
    s = dynamics.step(s, gradient, LocalFlow{}, dt);
  return std::abs(s.velocity_m_per_s.x() - vt * (1.0 - std::exp(-duration_s / tau))) / vt;
}

} // namespace

TEST(SphereDynamics, TimeConstantsOfTheDefaultSphere)
{
  ModelParameters p = stokesWithoutGravity();
  EXPECT_NEAR(SphereDynamics(p).stokesTimeConstant_s(), 0.0464, 1e-6);
  p.addedMass = true;
  EXPECT_NEAR(SphereDynamics(p).stokesTimeConstant_s(), 0.0494286, 1e-6);
  EXPECT_NEAR(SphereDynamics(p).inertialMass_kg(), 9.782920e-7, 1e-12);
}

TEST(SphereDynamics, StokesTerminalVelocityMatchesAnalyticAtTheDefaultStep)
{
  const ModelParameters p = stokesWithoutGravity();
  const SphereDynamics dynamics(p);
  const Eigen::Vector3d gradient(1e-3, 0.0, 0.0);
  const double vt = magneticForce_N(p.sphere, gradient).x() / stokesCoefficient(p); // 11.14 mm/s
  const double tau = dynamics.stokesTimeConstant_s();
  SphereState s;
  double worstVelocity = 0.0;
  double worstPosition = 0.0;
  for (int i = 0; i < 3000; ++i) { // 0.3 s ≈ 6.5 τ
    s = dynamics.step(s, gradient, LocalFlow{}, p.timing.integrationStep_s);
    const double t = s.time_s;
    const double decay = std::exp(-t / tau);
    worstVelocity = std::max(worstVelocity, std::abs(s.velocity_m_per_s.x() - vt * (1 - decay)));
    worstPosition =
      std::max(worstPosition, std::abs(s.position_m.x() - vt * (t - tau * (1 - decay))));
    EXPECT_EQ(s.velocity_m_per_s.y(), 0.0);
  }
  EXPECT_NEAR(s.time_s, 0.3, 1e-12);
  EXPECT_LT(worstVelocity, 1e-6 * vt);
  EXPECT_LT(worstPosition, 1e-6 * vt * tau);
}

TEST(SphereDynamics, ObservedOrderIsFour)
{
  const double duration = 4.0 * 0.0464;
  const double e16 = terminalVelocityError(16, duration);
  const double e32 = terminalVelocityError(32, duration);
  const double e64 = terminalVelocityError(64, duration);
  EXPECT_NEAR(std::log2(e16 / e32), 4.0, 0.3);
  EXPECT_NEAR(std::log2(e32 / e64), 4.0, 0.3);
}

TEST(SphereDynamics, TimeVaryingFlowIsSampledAtEachStage)
{
  // Stokes drag in blood oscillating as u0 sin ωt along x, sphere from rest:
  // v' = (u0 sin ωt − v)/τ →
  // v = u0/(1 + ω²τ²) (sin ωt − ωτ cos ωt + ωτ e^{−t/τ}).
  // Fourth order is kept only if the flow is sampled at the stage times.
  const ModelParameters p = stokesWithoutGravity();
  const SphereDynamics dynamics(p);
  const double tau = dynamics.stokesTimeConstant_s();
  const double u0 = 0.05;
  const double omega = 2.0 * constants::pi; // 1 Hz heart
  const FlowField pulsatile = [&](const Eigen::Vector3d&, double t) {
    LocalFlow flow;
    flow.bloodVelocity_m_per_s = Eigen::Vector3d(u0 * std::sin(omega * t), 0.0, 0.0);
    return flow;
  };
  const auto error = [&](int steps) {
    const double duration = 0.5;
    SphereState s;
    for (int i = 0; i < steps; ++i)
      s = dynamics.step(s, Eigen::Vector3d::Zero(), pulsatile, duration / steps);
    const double wt = omega * tau;
    const double exact = u0 / (1 + wt * wt) *
                         (std::sin(omega * duration) - wt * std::cos(omega * duration) +
                          wt * std::exp(-duration / tau));
    return std::abs(s.velocity_m_per_s.x() - exact);
  };
  const double e1 = error(25);
  const double e2 = error(50);
  const double e3 = error(100);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.3);
  EXPECT_LT(error(5000), 1e-6 * u0); // the default step
}

TEST(SphereDynamics, PositionDependentFlowUsesTheStagePositions)
{
  // Uniform flow through a callable gives the same step as the value overload.
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const SphereDynamics dynamics(p);
  LocalFlow uniform;
  uniform.bloodVelocity_m_per_s = Eigen::Vector3d(0.06, 0.0, 0.0);
  uniform.vesselRadius_m = 3e-3;
  SphereState s;
  s.velocity_m_per_s = Eigen::Vector3d(0.01, 0.002, 0.0);
  const Eigen::Vector3d g(1e-3, -35e-3, 2e-3);
  const SphereState a = dynamics.step(s, g, uniform, 1e-4);
  const SphereState b = dynamics.step(
    s, g, [&](const Eigen::Vector3d&, double) { return uniform; }, 1e-4);
  EXPECT_EQ(a.position_m, b.position_m);
  EXPECT_EQ(a.velocity_m_per_s, b.velocity_m_per_s);

  // A shear flow u = (γ y, 0, 0): a sphere drifting in +y with the flow ends up
  // faster along x than in the flow at its starting point.
  const double shear = 10.0; // 1/s
  const FlowField sheared = [&](const Eigen::Vector3d& x, double) {
    LocalFlow flow;
    flow.bloodVelocity_m_per_s = Eigen::Vector3d(shear * x.y(), 0.0, 0.0);
    return flow;
  };
  SphereState drifting;
  drifting.velocity_m_per_s = Eigen::Vector3d(0.0, 0.01, 0.0);
  for (int i = 0; i < 1000; ++i)
    drifting = dynamics.step(drifting, Eigen::Vector3d::Zero(), sheared, 1e-4);
  EXPECT_GT(drifting.position_m.y(), 0.0);
  EXPECT_GT(drifting.velocity_m_per_s.x(), 0.0);
}

TEST(SphereDynamics, HeldInSteadyFlowByTheFeedForwardGradient)
{
  // Physical preset, gravity on: the gradient drag/(M V) plus the gravity
  // cancelling gradient holds the sphere at 5 mm/s in 60 mm/s flow.
  const ModelParameters p = makeModelParameters(Preset::Physical);
  const SphereDynamics dynamics(p);
  const DragModel drag = DragModel::fromParameters(p);
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.06, 0.0, 0.0);
  flow.vesselRadius_m = 3e-3;
  const Eigen::Vector3d v(5e-3, 0.0, 0.0);
  const Eigen::Vector3d gradient =
    gradientForForce_T_per_m(
      p.sphere,
      forceToHoldRelativeVelocity_N(drag,
                                    v - flowLagFactor(drag, flow.vesselRadius_m) *
                                          flow.bloodVelocity_m_per_s,
                                    flow.vesselRadius_m)) +
    gravityCancellingGradient_T_per_m(p.sphere, p.blood, p.gravity.acceleration_m_per_s2);
  EXPECT_NEAR(gradient.y(), -35.5124e-3, 1e-7);
  SphereState s;
  s.velocity_m_per_s = v;
  for (int i = 0; i < 10000; ++i) // 1 s
    s = dynamics.step(s, gradient, flow, 1e-4);
  EXPECT_LT((s.velocity_m_per_s - v).norm(), 1e-12);
  EXPECT_NEAR(s.position_m.x(), 5e-3, 1e-12);
  EXPECT_NEAR(s.position_m.y(), 0.0, 1e-12);

  // Without the vertical gradient it sinks (+Y, supine: posterior).
  SphereState sinking;
  sinking.velocity_m_per_s = v;
  const Eigen::Vector3d noLift(gradient.x(), 0.0, 0.0);
  for (int i = 0; i < 1000; ++i)
    sinking = dynamics.step(sinking, noLift, flow, 1e-4);
  EXPECT_GT(sinking.velocity_m_per_s.y(), 0.05);
}

TEST(SphereDynamics, DefaultStepIsWellInsideTheStabilityBound)
{
  // Slips up to 0.5 m/s (beyond what 40 mT/m can drive) in vessels down to
  // λ = 0.5: RK4's bound 2.785 τ stays ten times above the 0.1 ms step.
  for (Preset preset : { Preset::Paper, Preset::Physical }) {
    const ModelParameters p = makeModelParameters(preset);
    const SphereDynamics dynamics(p);
    for (double slip : { 0.0, 0.01, 0.1, 0.5 }) {
      for (double vessel : { kNoWall, 3e-3, 0.6e-3 }) {
        EXPECT_GT(dynamics.maxStableStep_s(slip, vessel), 10.0 * p.timing.integrationStep_s)
          << presetName(preset) << " slip " << slip << " vessel " << vessel;
      }
    }
  }
  // Creeping flow without walls: 2.785 · 46.4 ms.
  EXPECT_NEAR(SphereDynamics(stokesWithoutGravity()).maxStableStep_s(0.01), 2.785 * 0.0464, 1e-6);
}

TEST(SphereDynamics, AcceleratingBloodPushesTheSphere)
{
  // Sphere moving with the blood, no gradient, no gravity: only the fluid
  // acceleration term acts, (1 + C_a) ρ_b V a_f / m_i.
  ModelParameters p = stokesWithoutGravity();
  p.addedMass = true;
  const SphereDynamics dynamics(p);
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.02, 0.0, 0.0);
  flow.bloodAcceleration_m_per_s2 = Eigen::Vector3d(0.5, 0.0, 0.0);
  const double volume = p.sphere.volume_m3();
  const double expected = 1.5 * 1060.0 * volume * 0.5 / (8120.0 * volume + 0.5 * 1060.0 * volume);
  const Eigen::Vector3d a =
    dynamics.acceleration_m_per_s2(flow.bloodVelocity_m_per_s, Eigen::Vector3d::Zero(), flow);
  EXPECT_NEAR(a.x(), expected, 1e-12);
  EXPECT_NEAR(a.y(), 0.0, 1e-15);
}

TEST(SphereDynamics, RejectsBadSteps)
{
  const SphereDynamics dynamics(makeModelParameters(Preset::Paper));
  EXPECT_THROW(dynamics.step(SphereState{}, Eigen::Vector3d::Zero(), LocalFlow{}, 0.0),
               std::invalid_argument);
  EXPECT_THROW(dynamics.step(SphereState{}, Eigen::Vector3d::Zero(), LocalFlow{}, std::nan("")),
               std::invalid_argument);
  ModelParameters bad = makeModelParameters(Preset::Paper);
  bad.sphere.radius_m = -1.0;
  EXPECT_THROW(SphereDynamics{ bad }, std::invalid_argument);
}

TEST(SphereDynamics, AFreeSphereLagsTheFlowAsHabermanSayre)
{
  // No gradient, no gravity: in a 1 mm vessel (λ = 0.3) the sphere comes to
  // 0.941 of the blood's speed, not to the blood's speed; without the wall
  // effect to the blood's speed.
  ModelParameters p = makeModelParameters(Preset::Physical);
  p.gravity.enabled = false;
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.1, 0.0, 0.0);
  flow.vesselRadius_m = 1e-3;
  for (bool wall : { true, false }) {
    p.drag.wallEffect = wall;
    const SphereDynamics dynamics(p);
    SphereState s;
    for (int i = 0; i < 20000; ++i) // 2 s, many velocity time constants
      s = dynamics.step(s, Eigen::Vector3d::Zero(), flow, 1e-4);
    const double expected = wall ? 0.1 * habermanSayreLag(0.3) : 0.1;
    EXPECT_NEAR(s.velocity_m_per_s.x(), expected, 1e-9) << "wall " << wall;
  }
}
