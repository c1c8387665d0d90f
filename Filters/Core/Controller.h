#pragma once

// The controller of the navigation loop, once per tracked sample (T_p): the
// setpoint along the path (NavigationSimulator.h, "Setpoint"), projected at
// the sphere's tracked position, and the PID with feed-forward that turns the
// error into a gradient command. It sees only the tracker's estimate, never
// the true state, so the offline simulator and the navigator drive it alike.

#include "PathInterpolant.h"
#include "PidController.h"
#include "Tracker.h"
#include "VelocitySetpoint.h"
#include "WaveformGenerator.h"

#include <Eigen/Core>

namespace mrnav {

class NavigationSimulator;
class RadialVelocityProfile;
struct ModelParameters;
struct NavigationOptions;

struct ControllerCommand
{
  ControllerOutput output;     ///< the gradient command and what limited it
  double seenAbscissa_m = 0.0; ///< the tracked position's abscissa (continued past the ends)
};

class Controller
{
public:
  /// The model must outlive the controller.
  explicit Controller(const NavigationSimulator& model);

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
  /// How long the setpoint has waited for the sphere [s].
  double waiting_s() const { return waiting_s_; }

private:
  Eigen::Vector3d exactBloodVelocity(double rho_m,
                                     double vesselRadius_m,
                                     const Eigen::Vector3d& tangent,
                                     double t_s) const;

  const NavigationSimulator& model_;
  const PathInterpolant& path_;
  const ModelParameters& p_;
  const NavigationOptions& o_;
  const RadialVelocityProfile& profile_;
  PidController pid_;
  double length_m_ = 0.0;
  double flowSign_ = 1.0;
  bool steady_ = true;

  double measurementHint_m_ = 0.0;
  double targetAbscissa_m_ = 0.0;
  double setpointAbscissa_m_ = 0.0;
  SpeedSetpoint setpointSpeed_;
  double waiting_s_ = 0.0;
};

} // namespace mrnav
