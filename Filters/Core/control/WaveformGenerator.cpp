#include "WaveformGenerator.h"

#include "ScannerSafety.h"

namespace mrnav {

double CoilRamp::fractionIntegral(double t) const
{
  const double elapsed = t - start_s;
  if (elapsed <= 0.0)
    return 0.0;
  if (elapsed < duration_s)
    return 0.5 * elapsed * elapsed / duration_s;
  return elapsed - 0.5 * duration_s;
}

Eigen::Vector3d CoilRamp::valueAt(double t) const
{
  if (t >= start_s + duration_s)
    return to;
  if (t <= start_s)
    return from;
  return from + (to - from) * ((t - start_s) / duration_s);
}

Eigen::Vector3d CoilRamp::meanOver(double t0, double t1) const
{
  if (t0 >= start_s + duration_s)
    return to;
  const double fraction = (fractionIntegral(t1) - fractionIntegral(t0)) / (t1 - t0);
  return from + (to - from) * fraction;
}

void CoilRamp::restart(const Eigen::Vector3d& target, double t, const ScannerLimits& limits)
{
  from = valueAt(t);
  to = target;
  start_s = t;
  duration_s = coilRampTime_s(to - from, limits);
}

WaveformGenerator::WaveformGenerator(const ModelParameters& parameters, long stepsPerUpdate)
  : limits_(parameters.scanner), gate_(parameters.operation, parameters.scanner),
    dt_s_(parameters.timing.integrationStep_s),
    updatePeriod_s_(parameters.timing.gradientUpdatePeriod_s), stepsPerUpdate_(stepsPerUpdate)
{
}

void WaveformGenerator::reset()
{
  coils_ = CoilRamp();
  pending_.setZero();
  hasPending_ = false;
  switchTime_s_ = 0.0;
  rampingDown_ = false;
}

void WaveformGenerator::hold(const Eigen::Vector3d& command_T_per_m)
{
  coils_.from = coils_.to = gated() ? gate_.amplitude(command_T_per_m) : command_T_per_m;
  coils_.duration_s = 0.0;
  switchTime_s_ = gate_.switchTime_s(coils_.to);
}

Eigen::Vector3d WaveformGenerator::playedAt(double t_s) const
{
  if (!gated())
    return coils_.valueAt(t_s);
  return gate_.fraction(t_s, switchTime_s_) * coils_.to;
}

Eigen::Vector3d WaveformGenerator::playedMeanOver(double t0_s, double t1_s) const
{
  if (!gated())
    return coils_.meanOver(t0_s, t1_s);
  return gate_.meanFraction(t0_s, t1_s, switchTime_s_) * coils_.to;
}

CommandHold WaveformGenerator::holdAfter(long n) const
{
  const long tick = (n + stepsPerUpdate_ - 1) / stepsPerUpdate_ * stepsPerUpdate_;
  CommandHold hold;
  hold.start_s = tick * dt_s_;
  hold.duration_s = updatePeriod_s_;
  return hold;
}

void WaveformGenerator::submit(const Eigen::Vector3d& command_T_per_m)
{
  pending_ = command_T_per_m;
  hasPending_ = true;
}

void WaveformGenerator::energiseAtRelease()
{
  if (!hasPending_)
    return;
  hold(pending_);
  hasPending_ = false;
}

void WaveformGenerator::onUpdateTick(double t_s)
{
  if (!hasPending_)
    return;
  if (gated())
    hold(pending_); // at a window's start: the gate is closed, the ramp is its own
  else
    coils_.restart(pending_, t_s, limits_);
  hasPending_ = false;
}

double WaveformGenerator::rampDown(double t_s)
{
  hasPending_ = false;
  if (gated()) {
    // From what the gate lets through now, down at the coils' own pace.
    const Eigen::Vector3d now = playedAt(t_s);
    rampingDown_ = true;
    hold(now);
  }
  coils_.restart(Eigen::Vector3d::Zero(), t_s, limits_);
  return coils_.end_s();
}

} // namespace mrnav
