#pragma once

// The interleave as the scanner plays it (PHYSICS.md, "Scanner frame and duty
// cycle"): every interleave period S = [kS, (k + 1)S) starts with a
// propulsion window of D·S, in which the coils ramp from zero to the command,
// hold it and ramp back to zero, and ends with an imaging window of
// (1 − D)·S with no propulsion gradient, in which the sphere is imaged. The
// switching ramps are the coils' ramps for a step from zero to the command
// (coilRampTime_s: the slew limit, slower where that would stimulate
// nerves), inside the propulsion window so that the imaging window is clean.
//
// The gate is the factor w(t) ∈ [0, 1] the coils' amplitude is played with;
// the plant is pushed by w(t)·M·V·A, not by a mean force. The controller
// plans with the mean, D·M·V·G for its command G. Over a period the
// trapezoid carries D·S − t_r of the amplitude (t_r the switching ramp), so
// the amplitude is the command stretched by D·S/(D·S − t_r) (2 % for a 1 ms
// ramp in a 45 ms window), within G_max: the ramps cost no mean force. What
// the controller does not know is the pulse itself: with nonlinear drag a
// pulsed force moves the sphere less than its mean would, and the sphere
// sinks in every imaging window. With D = 1 the gate is open all the time.

#include "ModelParameters.h"
#include "ScannerSafety.h"

#include <Eigen/Core>

#include <vector>

namespace mrnav {

class InterleaveGate
{
public:
  InterleaveGate() = default; ///< always open (continuous propulsion)
  InterleaveGate(const ScannerOperation& operation, const ScannerLimits& limits);

  bool active() const { return active_; }
  double period_s() const { return period_s_; }
  double propulsionWindow_s() const { return window_s_; }

  /// The switching ramp from zero to `command` [s]: coilRampTime_s, or half
  /// the propulsion window where that is shorter (a triangle whose ramps are
  /// steeper than the coils' pace: the checks of the played waveform judge
  /// them).
  double switchTime_s(const Eigen::Vector3d& command_T_per_m) const;
  /// The amplitude the coils play a command with in the propulsion windows:
  /// stretched so that the trapezoid's mean is D times the command, each
  /// axis within G_max (the command itself when the gate is open).
  Eigen::Vector3d amplitude(const Eigen::Vector3d& command_T_per_m) const
  {
    return stretch(command_T_per_m) * command_T_per_m;
  }
  /// The factor amplitude() applies to a command (1 when the gate is open).
  double stretch(const Eigen::Vector3d& command_T_per_m) const;
  /// w(t) for an amplitude whose switching ramp lasts rampTime_s.
  double fraction(double t_s, double rampTime_s) const;
  /// The mean of w over [t0_s, t1_s] (exact: w is piecewise linear).
  double meanFraction(double t0_s, double t1_s, double rampTime_s) const;

  /// When the position reported at t_s was measured: the middle of the last
  /// imaging window that ended by t_s − latency_s (t_s − latency_s itself
  /// when the gate is open); never before 0.
  double measurementTime_s(double t_s, double latency_s) const;

  /// The waveform as played: a piecewise-linear command waveform (held
  /// commands and their ramps, as pnsSafeCommandWaveform makes it) switched
  /// by the gate. Each period plays the amplitude of the command held at its
  /// start (the gradients change at period starts, ModelParameters::validate);
  /// the result starts and ends at zero. An open gate returns `commands`.
  GradientWaveform play(const GradientWaveform& commands) const;

private:
  // ∫₀^u w for u in one period.
  double integralWithin(double u, double rampTime_s) const;

  bool active_ = false;
  double period_s_ = 1.0;
  double window_s_ = 1.0;
  ScannerLimits limits_;
};

} // namespace mrnav
