#pragma once

// The waveform generator of the navigation loop: the controller's commands
// become the coil waveform. A command takes effect at the next gradient
// update tick (multiples of the update period); the coils then ramp to it in
// ScannerSafety's coilRampTime_s (the slew limit, slower for steps that would
// stimulate nerves; all axes arriving together) and hold it. The offline
// simulator plays this waveform into the plant; the navigator sends it to
// the scanner, and ramps it down the same way when it stops.
//
// Interleaved with imaging (D < 1, InterleaveGate.h), the update ticks fall
// at the starts of propulsion windows, where the coils are at zero: the
// command changes there at once (to the gate's amplitude for it), and the
// gate's switching ramps carry it in and out of every propulsion window. What
// the coils play is then the gate times that amplitude (played*), not the
// amplitude (coils()).

#include "InterleaveGate.h"
#include "ModelParameters.h"

#include <Eigen/Core>

namespace mrnav {

/// The coils: ramp from `from` to `to` starting at `start` in duration_s,
/// then hold.
struct CoilRamp
{
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double start_s = 0.0;
  double duration_s = 0.0;

  /// ∫_start^t of the ramp fraction.
  double fractionIntegral(double t) const;
  Eigen::Vector3d valueAt(double t) const;
  /// Exact mean over [t0, t1]: the impulse a held gradient must carry in one step.
  Eigen::Vector3d meanOver(double t0, double t1) const;
  /// From wherever the coils are at t towards target, at the limits' pace.
  void restart(const Eigen::Vector3d& target, double t, const ScannerLimits& limits);
  double end_s() const { return start_s + duration_s; }
};

/// When a command issued at a sample acts: the hold that starts at the next
/// update tick.
struct CommandHold
{
  double start_s = 0.0;
  double duration_s = 0.0;
  /// How old the measurement was at its sample time t [s]; negative: the
  /// model's tracking latency (the simulated clock, where a sample's time is
  /// when the controller gets it). The navigator stamps samples with their
  /// measurement time, so there the age is in start_s − t already: 0.
  double measurementAge_s = -1.0;
};

class WaveformGenerator
{
public:
  /// stepsPerUpdate: the update period in physics steps of dt_s.
  WaveformGenerator(const ModelParameters& parameters, long stepsPerUpdate);

  void reset();
  /// The hold a command issued at physics step n will act over.
  CommandHold holdAfter(long n) const;
  /// The controller's latest command, played from the next update tick.
  void submit(const Eigen::Vector3d& command_T_per_m);
  /// Energises the coils with the pending command before the release (t = 0).
  void energiseAtRelease();
  /// At an update tick (time t_s): the coils start towards the pending command.
  void onUpdateTick(double t_s);
  /// Ramps every axis to zero from t_s within the limits; returns when the
  /// coils reach zero [s].
  double rampDown(double t_s);

  /// The command the coils carry, ramps between commands included (the
  /// envelope the gate switches when interleaved).
  const CoilRamp& coils() const { return coils_; }
  bool hasPendingCommand() const { return hasPending_; }

  /// What the coils play at t_s, and its exact mean over [t0_s, t1_s]: the
  /// command, switched by the gate when interleaved.
  Eigen::Vector3d playedAt(double t_s) const;
  Eigen::Vector3d playedMeanOver(double t0_s, double t1_s) const;
  const InterleaveGate& gate() const { return gate_; }

private:
  bool gated() const { return gate_.active() && !rampingDown_; }
  void hold(const Eigen::Vector3d& command_T_per_m);

  const ScannerLimits& limits_;
  InterleaveGate gate_;
  double switchTime_s_ = 0.0; // the gate's ramp for the held command
  bool rampingDown_ = false;  // after rampDown: the coils ramp, the gate is open
  double dt_s_ = 0.0;
  double updatePeriod_s_ = 0.0;
  long stepsPerUpdate_ = 1;
  CoilRamp coils_;
  Eigen::Vector3d pending_ = Eigen::Vector3d::Zero();
  bool hasPending_ = false;
};

} // namespace mrnav
