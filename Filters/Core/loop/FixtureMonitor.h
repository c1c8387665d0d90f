#pragma once

// The fixture monitor of the navigation loop: the virtual fixture's checks
// and the decisions to stop. It watches the sphere against the corridor
// (R_GC, NavigationSimulator.h), keeps the deviation statistics, and says
// when a run must end: the setpoint left behind or stalled, and in the
// navigator also a corridor exit and tracking that stopped. The offline
// simulator shows it the true position at every physics step; the navigator
// the tracked one at every sample.

#include "NavigationModel.h"
#include "NavigationResult.h"

#include <optional>
#include <string>

namespace mrnav {

struct StopDecision
{
  TerminationReason reason = TerminationReason::TimeLimit;
  std::string message;
};

class FixtureMonitor
{
public:
  explicit FixtureMonitor(const NavigationModel& model);

  void reset();
  /// The sphere at abscissa_m, squaredDeviation_m2 off the centre line, in a
  /// corridor of radius corridor_m, at t_s, for duration_s. Returns whether
  /// it is outside the corridor.
  bool observe(double t_s,
               double abscissa_m,
               double squaredDeviation_m2,
               double corridor_m,
               double duration_s);
  /// At a sample, before the setpoint moves on: too far behind, or the
  /// setpoint stopped short of the target.
  std::optional<StopDecision> judgeSetpoint(double t_s,
                                            double setpointAbscissa_m,
                                            const SpeedSetpoint& speed,
                                            double sphereAbscissa_m) const;
  /// After the setpoint moved on: it has waited for the sphere too long.
  std::optional<StopDecision> judgeWaiting(double waiting_s,
                                           double lag_m,
                                           double sphereAbscissa_m) const;
  /// No tracked position for `silence_s`: more than 2·T_p is a loss.
  std::optional<StopDecision> judgeTracking(double silence_s) const;
  /// The latest observation left the corridor (the navigator stops on it).
  std::optional<StopDecision> judgeCorridor(double t_s) const;

  bool outside() const { return outside_; }
  int violations() const { return violations_; }
  std::optional<double> firstViolationTime_s() const { return firstViolationTime_s_; }
  std::optional<double> firstViolationAbscissa_m() const { return firstViolationAbscissa_m_; }
  double timeOutside_s() const { return timeOutside_s_; }
  double sumSquaredDeviation_m2() const { return sumSquaredDeviation_; }
  double maxSquaredDeviation_m2() const { return maxSquaredDeviation_; }
  long observations() const { return observations_; }

private:
  const NavigationModel& model_;
  bool outside_ = false;
  int violations_ = 0;
  std::optional<double> firstViolationTime_s_;
  std::optional<double> firstViolationAbscissa_m_;
  double lastAbscissa_m_ = 0.0;
  double lastDeviation_m_ = 0.0;
  double lastCorridor_m_ = 0.0;
  double timeOutside_s_ = 0.0;
  double sumSquaredDeviation_ = 0.0;
  double maxSquaredDeviation_ = 0.0;
  long observations_ = 0;
};

} // namespace mrnav
