#pragma once

// The paper's closed-loop controller: PID on a combined velocity/position
// error plus feed-forward, turned into a gradient through the sphere's moment
// and held inside the scanner's limits.
//
//   e  = (V_c − V_s) + K_r (P_c − P_s)          [m/s]   (measured − setpoint)
//   PF = −k_p e · m_e
//   PI ← PI − k_i e δ · m_e                       (δ = T_p, the sample period)
//   PD = −k_d (e − e_prev)/δ · m_e
//   FF = −F_drag(V_s − u_blood) − F_gravity        [N]
//   G  = (PF + PI + PD + FF) / (M V)               [T/m], clamped, slew limited
//
// Unit reading of the gains. The paper gives no units. Read literally in SI
// (PID output in N) k_p = 2 turns a 1 cm/s error into ~90 T/m; read as µN
// with e in mm/s it gives ~90 mT/m per cm/s, and with T_p = 0.1 s that loop is
// unstable (per-sample gain k_p T_p/m ≈ 200 ≫ 2 for this 0.9 mg sphere).
// This core reads the PID sum as an acceleration command [m/s²] multiplied by
// a mass m_e (default: the sphere's inertial mass). Then k_p [1/s], k_i [1/s²],
// K_r [1/s] and k_d [1] are the rates of a loop around the sphere's inertia:
// with negligible drag the closed loop is s³ + k_p s² + (k_p K_r + k_i) s +
// k_i K_r = 0, poles −0.40 and −0.80 ± 1.06i for the paper's gains (ζ ≈ 0.6),
// and k_p T_p = 0.2 per sample. The feedback is small (1 mm/s of error asks
// for 0.008 mT/m); the gradients the paper reports (0.93–3.84 mT/m) are the
// feed-forward's drag compensation of blood flowing at 5–11 cm/s relative to
// the sphere, which this reading reproduces (Cd 0.47: 1 ml/s through a
// 3.1 mm radius carotid, sphere at 10 mm/s with or against the flow, needs
// 0.98 and 1.80 mT/m). Where drag dominates inertia (the physical model:
// drag stiffness ≈ 5e-5 N·s/m against k_p m_e ≈ 2e-6 for the paper's gains)
// that feedback acts slowly and the feed-forward carries the load: a 1 mm
// lateral offset takes about a minute to settle. So the physical preset
// designs its gains from that plant instead (GainDesign.h): it closes 1 mm
// to 0.05 mm within 2 s.
//
// Feed-forward uses the setpoint velocity, so that the commanded force is what
// holds the sphere at the setpoint in the flow at the sphere; with gravity on
// it also cancels weight minus buoyancy (≈ 35.5 mT/m along −g).
//
// Limits. G is clamped to ±G_max per axis (each gradient coil has its own
// amplifier) or, with GradientClampMode::Norm, scaled to |G| ≤ G_max. Then it
// is slew limited between updates: |ΔG| ≤ slew · gradientUpdatePeriod per axis
// (at 200 T/m/s and 0.1 s this never binds; it matters for fast updates).
// Anti-windup is conditional integration: on an axis whose request is clamped,
// the integrator does not move further in the direction of the saturation.
//
// Bumpless start. The paper shows gradient spikes at the start and blames the
// integrator's first value. On the first update (after reset()):
//   SeedIntegrator (default): e_prev = e, so there is no derivative kick, and
//     the integrator is seeded with the part of the need that feed-forward
//     does not supply (zero with feed-forward on, the whole need with it off).
//     The first command is the need plus the proportional answer to the
//     initial error; when the sphere starts on its setpoint it is exactly the
//     need.
//   MatchFeedForward: as above and the integrator also absorbs −PF, so the
//     first command equals the need whatever the initial error. The price is
//     an integrator offset of k_p e0 m_e that is worked off only at the rate
//     k_i: a sphere released at rest under a 10 mm/s setpoint then lags by
//     4.5 mm (paper preset) instead of 0.8 mm. Prefer starting the setpoint
//     at the sphere's state.
//   Off: e_prev = 0, integrator 0, as the paper.
//
// update() allocates nothing; it takes 0.1–0.2 µs (tests/bench/bench_controller).

#include "Drag.h"
#include "ModelParameters.h"

#include <Eigen/Core>

#include <array>

namespace mrnav {

enum class BumplessStart
{
  Off,             ///< e_prev = 0, integrator 0 (the paper)
  SeedIntegrator,  ///< no derivative kick; integrator seeded with the unmet need
  MatchFeedForward ///< also cancel PF: the first command is exactly the need
};

enum class AntiWindup
{
  ConditionalIntegration, ///< freeze the integrator on clamped axes (default)
  None                    ///< integrate always (for comparison only)
};

struct PidControllerConfig
{
  ControllerGains gains;
  double samplePeriod_s = TimingParameters().samplePeriod_s; ///< δ = T_p [s]
  /// Time between commands, for the slew limit [s].
  double gradientUpdatePeriod_s = TimingParameters().gradientUpdatePeriod_s;
  ScannerLimits limits;                 ///< G_max, slew, clamp mode
  DragModel drag;                       ///< drag law of the preset, for feed-forward
  double moment_A_m2 = 2.205e-4;        ///< M·V of the sphere [A·m²]
  double errorToForceMass_kg = 9.18e-7; ///< m_e: PID acceleration → force [kg]
  Eigen::Vector3d gravityForce_N = Eigen::Vector3d::Zero(); ///< net weight − buoyancy [N]
  bool feedForward = true;
  /// Feed-forward the setpoint's acceleration too (m_e a): on where the
  /// designed gains found the sphere inertia-dominated (the drag-dominated
  /// sphere's runs stay as they were; the paper's printed controller has no
  /// such term). A heavy sphere needs it in a bend: the centripetal force
  /// m V² K that no feed-forward gives is answered only by a position error.
  /// The simulated plant has no convective acceleration of the blood; in a
  /// real bend the fluid supplies part of m V² K (about a fifth for steel).
  bool inertialFeedForward = false;
  BumplessStart bumplessStart = BumplessStart::SeedIntegrator;
  AntiWindup antiWindup = AntiWindup::ConditionalIntegration;

  /// Everything from a run's parameters (gravity force zero when it is off,
  /// m_e the sphere's inertial mass including added mass when that is on).
  static PidControllerConfig fromParameters(const ModelParameters& parameters);
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// What the controller sees at one update, all in SI and patient LPS.
struct ControllerInput
{
  Eigen::Vector3d measuredPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d measuredVelocity_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d setpointPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d setpointVelocity_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d bloodVelocity_m_per_s = Eigen::Vector3d::Zero(); ///< at the sphere
  double vesselRadius_m = kNoWall; ///< at the sphere, for the wall factor
  /// A force the model lacks, as a disturbance observer estimates it: the
  /// feed-forward answers it with its opposite.
  Eigen::Vector3d disturbanceForce_N = Eigen::Vector3d::Zero();
  /// The acceleration the setpoint's motion asks of the sphere (V² K n in a
  /// bend) [m/s²]: with inertialFeedForward the feed-forward adds m_e times it.
  Eigen::Vector3d setpointAcceleration_m_per_s2 = Eigen::Vector3d::Zero();
  /// What the blood's acceleration pushes the sphere with (the convective
  /// term in a bend, ρ_b V (1 + C_a) u²κ n) [N]: the feed-forward needs that
  /// much less.
  Eigen::Vector3d fluidForce_N = Eigen::Vector3d::Zero();
};

struct ControllerOutput
{
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero();          ///< the command sent
  Eigen::Vector3d requestedGradient_T_per_m = Eigen::Vector3d::Zero(); ///< before limits
  Eigen::Vector3d feedForwardForce_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d feedbackForce_N = Eigen::Vector3d::Zero();    ///< PF + PI + PD
  Eigen::Vector3d error_m_per_s = Eigen::Vector3d::Zero();      ///< e
  std::array<bool, 3> saturatedAxis{ { false, false, false } }; ///< clamped to G_max
  bool saturated = false;   ///< any axis clamped: the sphere may not follow
  bool slewLimited = false; ///< the slew limit cut the change on some axis
};

class PidController
{
public:
  explicit PidController(const PidControllerConfig& config);

  /// One controller update: call once per new measurement (every T_p).
  ControllerOutput update(const ControllerInput& input);

  /// Forget the integrator and previous error; the next update starts
  /// bumplessly again. previousGradient is what the coils carry now.
  void reset(const Eigen::Vector3d& previousGradient_T_per_m = Eigen::Vector3d::Zero());

  const PidControllerConfig& config() const { return config_; }
  const Eigen::Vector3d& integralForce_N() const { return integral_N_; }
  const Eigen::Vector3d& lastGradient_T_per_m() const { return lastGradient_T_per_m_; }

  /// The feed-forward force for an input (drag of the setpoint slip, gravity).
  Eigen::Vector3d feedForwardForce_N(const ControllerInput& input) const;

private:
  /// Clamp to G_max as configured and record which axes were clamped.
  Eigen::Vector3d clampGradient(const Eigen::Vector3d& requested, ControllerOutput& out) const;

  PidControllerConfig config_;
  Eigen::Vector3d integral_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previousError_m_per_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lastGradient_T_per_m_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

} // namespace mrnav
