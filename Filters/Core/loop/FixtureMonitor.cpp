#include "FixtureMonitor.h"

#include "RunText.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

using text::millimetres;
using text::seconds;

FixtureMonitor::FixtureMonitor(const NavigationModel& model) : model_(model) {}

void FixtureMonitor::reset()
{
  outside_ = false;
  violations_ = 0;
  firstViolationTime_s_.reset();
  firstViolationAbscissa_m_.reset();
  lastAbscissa_m_ = lastDeviation_m_ = lastCorridor_m_ = 0.0;
  timeOutside_s_ = 0.0;
  sumSquaredDeviation_ = maxSquaredDeviation_ = 0.0;
  observations_ = 0;
}

bool FixtureMonitor::observe(double t_s,
                             double abscissa_m,
                             double squaredDeviation_m2,
                             double corridor_m,
                             double duration_s)
{
  const bool outside = !(corridor_m > 0.0) || squaredDeviation_m2 > corridor_m * corridor_m;
  if (outside) {
    if (!outside_) {
      ++violations_;
      if (!firstViolationTime_s_) {
        firstViolationTime_s_ = t_s;
        firstViolationAbscissa_m_ = abscissa_m;
      }
    }
    timeOutside_s_ += duration_s;
  }
  outside_ = outside;
  lastAbscissa_m_ = abscissa_m;
  lastCorridor_m_ = corridor_m;
  lastDeviation_m_ = std::sqrt(squaredDeviation_m2);
  sumSquaredDeviation_ += squaredDeviation_m2;
  maxSquaredDeviation_ = std::max(maxSquaredDeviation_, squaredDeviation_m2);
  ++observations_;
  return outside;
}

std::optional<StopDecision> FixtureMonitor::judgeSetpoint(double t_s,
                                                          double setpointAbscissa_m,
                                                          const SpeedSetpoint& speed,
                                                          double sphereAbscissa_m) const
{
  const NavigationOptions& o = model_.options();
  const double lag = setpointAbscissa_m - sphereAbscissa_m;
  if (lag > o.fallBehindDistance_m && lag > model_.path().length_m()) {
    // Farther behind than the whole path is long: the sphere was not held
    // at all (pushed away by the flow, or the loop ran away). Its distance
    // then says nothing a user could act on.
    return StopDecision{ TerminationReason::FellBehind,
                         "diverged at t = " + seconds(t_s) +
                           ": the controller lost the sphere (it is farther behind the "
                           "setpoint than the whole path's " +
                           millimetres(model_.path().length_m()) + ")" };
  }
  if (lag > o.fallBehindDistance_m) {
    return StopDecision{ TerminationReason::FellBehind,
                         "fell behind: " + millimetres(lag) +
                           " behind the setpoint at t = " + seconds(t_s) };
  }
  if (speed.speed_m_per_s <= 0.0 &&
      setpointAbscissa_m < model_.path().length_m() - o.targetTolerance_m) {
    return StopDecision{ TerminationReason::SetpointStalled,
                         "the speed setpoint is zero at s = " + millimetres(setpointAbscissa_m) +
                           " (corridor radius " +
                           millimetres(model_.corridorRadius_m(setpointAbscissa_m)) +
                           "): the corridor closes there" };
  }
  return std::nullopt;
}

std::optional<StopDecision> FixtureMonitor::judgeWaiting(double waiting_s,
                                                         double lag_m,
                                                         double sphereAbscissa_m) const
{
  const NavigationOptions& o = model_.options();
  const double h = model_.parameters().timing.samplePeriod_s;
  if (waiting_s >= o.stallTimeout_s - 1e-9 * h) {
    return StopDecision{ TerminationReason::FellBehind,
                         "fell behind: the setpoint waited " + seconds(waiting_s) +
                           " for the sphere, " + millimetres(lag_m) +
                           " behind it at s = " + millimetres(sphereAbscissa_m) };
  }
  return std::nullopt;
}

std::optional<StopDecision> FixtureMonitor::judgeTracking(double silence_s) const
{
  const double limit = 2.0 * model_.parameters().timing.samplePeriod_s;
  if (silence_s > limit) {
    return StopDecision{ TerminationReason::TrackingLoss,
                         "tracking lost: no position for " + seconds(silence_s) +
                           " (limit 2 T_p = " + seconds(limit) + ")" };
  }
  return std::nullopt;
}

std::optional<StopDecision> FixtureMonitor::judgeCorridor(double t_s) const
{
  if (!outside_)
    return std::nullopt;
  return StopDecision{ TerminationReason::CorridorExit,
                       "left the corridor at s = " + millimetres(lastAbscissa_m_) +
                         ", t = " + seconds(t_s) + ": " + millimetres(lastDeviation_m_) +
                         " off the centre line, corridor radius " + millimetres(lastCorridor_m_) };
}

} // namespace mrnav
