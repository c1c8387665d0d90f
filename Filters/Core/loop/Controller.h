#pragma once

// The controller of the navigation loop, once per tracked sample (T_p): the
// setpoint along the path (NavigationSimulator.h, "Setpoint"), projected at
// the sphere's tracked position, and the PID with feed-forward that turns the
// error into a gradient command. It sees only the tracker's estimate, never
// the true state, so the offline simulator and the navigator drive it alike.
//
// Expected motion (the Kalman tracker's input, Tracker.h). With each command
// the controller says what the sphere will do until the next measurement.
// The plant is drag-dominated, so a held force F (the gradient sent, after
// the limits, times M·V, plus the net weight) keeps the slip w at which the
// drag balances it, k(|w|) w = F (Drag.h; solved by Newton's method on |w|
// from the setpoint slip, w ∥ F), and the sphere moves at the steady
// velocity v = lag · u + w, u the blood velocity the feed-forward answered
// (at the expected mid-hold position, averaged over the hold). Over the
// coming measurement interval [t − latency, t − latency + T_p] the previous
// command acts until this one's hold starts, and the velocity then relaxes
// from the old steady velocity to the new one with the drag's time constant
// (m/k across the slip, m/k' along it, k' = d|F|/d|w|: 16–31 ms against
// T_p = 100 ms for the physical preset), which lags the switch by m J⁻¹ Δv,
// J = k I + (k' − k) ŵŵᵀ. The expected velocity is the mean over the
// interval:
//   v̄ = v_new + (delay / T_p) Δv + (1 − e^(−(T_p − delay)/τ)) (m / T_p) J⁻¹ Δv,
// Δv = v_old − v_new, τ = m/k, delay = latency + (hold start − t) clamped to
// [0, T_p]. Its flow-carried part lag · u and the gradient of that part along
// the path (the tangent turning, lag · u · K n ⊗ T) come with it, for the
// filter's noise and its linearisation. The radial shear of the profile is
// left to the filter's flow-speed noise: the radial position is about as
// uncertain as it is large, and a gradient linearised there made the
// deviation worse (measured: curved lab vessel 0.56 against 0.47 mm, 8 seeds).
//
// An inertia-dominated sphere (the designed gains' inertial case) is not at
// any command's steady velocity; its tracker carries the velocity itself
// (Tracker.h) and is told the known force over the interval instead: the
// magnetic force of the commands in force, each from the tick its hold
// starts (only the last command issued before a tick is played, so one
// issued for the same tick replaces the one before), plus the net weight
// and the fluid's force. Such a sphere is also localised before it is
// moved (NavigationOptions::localisationSpreadFraction): until the Kalman
// filter's position spread is under a fifth of the corridor radius, the
// controller holds it with the feed-forward alone (no error answered, no
// speed or turn asked) and the setpoint waits. One noisy sample would
// otherwise start it towards the wrong place, a motion it keeps for
// seconds: the lab's semicircle with 1 mm noise left its 0.9 mm corridor
// on 2 of 8 seeds so; localised (1.2 s), on none.

#include "PathInterpolant.h"
#include "PidController.h"
#include "Tracker.h"
#include "VelocitySetpoint.h"
#include "WaveformGenerator.h"

#include <Eigen/Core>

#include <deque>
#include <optional>

namespace mrnav {

class NavigationModel;
class RadialVelocityProfile;
struct ModelParameters;
struct NavigationOptions;

struct ControllerCommand
{
  ControllerOutput output;     ///< the gradient command and what limited it
  double seenAbscissa_m = 0.0; ///< the tracked position's abscissa (continued past the ends)
  /// What the sphere is expected to do until the next measurement (see above).
  ExpectedMotion expected;
  /// The velocity this command alone holds once the sphere has relaxed to it [m/s].
  Eigen::Vector3d steadyVelocity_m_per_s = Eigen::Vector3d::Zero();
};

class Controller
{
public:
  /// The model must outlive the controller.
  explicit Controller(const NavigationModel& model);

  /// Setpoint at the injection site, PID reset.
  void reset();
  /// The command for a tracked sample taken at t_s, to be played over hold
  /// (the look-ahead uses it; a zero-length hold: no look-ahead).
  ControllerCommand update(double t_s, const TrackedState& tracked, const CommandHold& hold);
  /// Moves the setpoint on by one sample period (midpoint rule), waiting
  /// while it leads the sphere's seen abscissa by more than the allowed lead.
  void advanceSetpoint(double seenAbscissa_m);
  /// Moves the setpoint to an abscissa (a restart).
  void setSetpointAbscissa(double abscissa_m);
  /// The setpoint stops at this abscissa (the operator's SetTarget); the
  /// path's end unless set.
  void setTargetAbscissa(double abscissa_m);
  double targetAbscissa_m() const { return targetAbscissa_m_; }

  double setpointAbscissa_m() const { return setpointAbscissa_m_; }
  const SpeedSetpoint& setpointSpeed() const { return setpointSpeed_; }
  /// Localising before moving (NavigationOptions::localisationSpreadFraction),
  /// and when that ended (the time of the first sample steered) [s].
  bool localising() const { return localising_; }
  double localisedAt_s() const { return localisedAt_s_; }
  /// How long the setpoint has waited for the sphere [s].
  double waiting_s() const { return waiting_s_; }
  /// The last command's expected motion, the tracker's input for the next
  /// measurement; none after reset().
  const std::optional<ExpectedMotion>& expectedMotion() const { return expectedMotion_; }

private:
  /// The measurement's age at its sample time (CommandHold::measurementAge_s).
  double ageOf(const CommandHold& hold) const
  {
    return hold.measurementAge_s >= 0.0 ? hold.measurementAge_s : latency_s_;
  }

  /// Schedules the magnetic force of a command that holds from start_s and
  /// returns the mean force of the commands in force over
  /// [from_s, from_s + duration_s] (the inertial tracker's input).
  Eigen::Vector3d scheduleCommand(double start_s,
                                  const Eigen::Vector3d& force_N,
                                  double from_s,
                                  double duration_s);

  const NavigationModel& model_;
  const PathInterpolant& path_;
  const ModelParameters& p_;
  const NavigationOptions& o_;
  const RadialVelocityProfile& profile_;
  PidController pid_;
  double length_m_ = 0.0;
  double latency_s_ = 0.0;    ///< the model's tracking latency
  double fluidMass_kg_ = 0.0; ///< ρ_b V (1 + C_a): what the blood's acceleration pushes
  double flowSign_ = 1.0;
  bool steady_ = true;

  bool localising_ = false;
  double localisedAt_s_ = 0.0;
  double measurementHint_m_ = 0.0;
  double targetAbscissa_m_ = 0.0;
  double setpointAbscissa_m_ = 0.0;
  SpeedSetpoint setpointSpeed_;
  double waiting_s_ = 0.0;
  std::optional<ExpectedMotion> expectedMotion_;
  struct ScheduledCommand
  {
    double start_s = 0.0;
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  };
  std::deque<ScheduledCommand> schedule_; ///< issued commands, from the one in force

  // The disturbance observer (NavigationOptions::disturbanceObserverGain).
  std::optional<Eigen::Vector3d> previousMeasured_m_;
  double previousTime_s_ = 0.0;
  Eigen::Vector3d drift_m_per_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d steadyVelocity_m_per_s_ = Eigen::Vector3d::Zero();
};

} // namespace mrnav
