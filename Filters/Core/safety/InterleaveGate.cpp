#include "InterleaveGate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrnav {

namespace {

// Period boundaries land on multiples of S up to rounding of t/S.
constexpr double kPeriodRounding = 1e-9;

} // namespace

InterleaveGate::InterleaveGate(const ScannerOperation& operation, const ScannerLimits& limits)
  : limits_(limits)
{
  if (!operation.interleaved())
    return;
  active_ = true;
  period_s_ = operation.interleavePeriod_s;
  window_s_ = operation.dutyCycle * period_s_;
}

double InterleaveGate::switchTime_s(const Eigen::Vector3d& command_T_per_m) const
{
  // A window too short for the coils' ramps squeezes them into a triangle:
  // steeper than the coils' pace, which the checks of the played waveform
  // then find (the nerve-stimulation limit first).
  return std::min(coilRampTime_s(command_T_per_m, limits_), 0.5 * window_s_);
}

double InterleaveGate::stretch(const Eigen::Vector3d& command_T_per_m) const
{
  if (!active_ || command_T_per_m.isZero(0.0))
    return 1.0;
  // A·(D S − t_r(A)) = D S·G: t_r grows with A, so a few fixed-point steps
  // from A = G settle it (t_r/(D S) is a few per cent).
  // Within G_max as the scanner clamps: per axis, or the vector's norm.
  const double limit = limits_.maxGradient_T_per_m;
  const double largest = limits_.clampMode == GradientClampMode::Norm
                           ? command_T_per_m.norm()
                           : command_T_per_m.cwiseAbs().maxCoeff();
  double stretch = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double ramp = switchTime_s(stretch * command_T_per_m);
    stretch = window_s_ / std::max(window_s_ - ramp, 0.5 * window_s_);
    stretch = std::min(stretch, std::max(1.0, limit / largest));
  }
  return stretch;
}

double InterleaveGate::fraction(double t_s, double rampTime_s) const
{
  if (!active_)
    return 1.0;
  const double u = t_s - period_s_ * std::floor(t_s / period_s_ + kPeriodRounding);
  if (u >= window_s_ || u < 0.0)
    return 0.0;
  if (rampTime_s <= 0.0)
    return 1.0;
  return std::clamp(std::min(u, window_s_ - u) / rampTime_s, 0.0, 1.0);
}

double InterleaveGate::integralWithin(double u, double r) const
{
  // The trapezoid: up over [0, r], held to D·S − r, down to D·S.
  const double w = window_s_;
  if (u <= 0.0)
    return 0.0;
  if (r <= 0.0)
    return std::min(u, w);
  if (u <= r)
    return 0.5 * u * u / r;
  if (u <= w - r)
    return u - 0.5 * r;
  if (u <= w) {
    const double v = w - u; // time left on the ramp down
    return (w - r) - 0.5 * v * v / r;
  }
  return w - r;
}

double InterleaveGate::meanFraction(double t0_s, double t1_s, double rampTime_s) const
{
  if (!active_)
    return 1.0;
  if (!(t1_s > t0_s)) {
    throw std::invalid_argument("InterleaveGate::meanFraction needs t1 > t0");
  }
  const auto cumulative = [&](double t) {
    const double k = std::floor(t / period_s_ + kPeriodRounding);
    return k * integralWithin(period_s_, rampTime_s) +
           integralWithin(t - k * period_s_, rampTime_s);
  };
  return (cumulative(t1_s) - cumulative(t0_s)) / (t1_s - t0_s);
}

double InterleaveGate::measurementTime_s(double t_s, double latency_s) const
{
  const double u = t_s - latency_s;
  if (!active_)
    return std::max(0.0, u);
  const double lastEnded = std::floor(u / period_s_ + kPeriodRounding) - 1.0;
  if (lastEnded < 0.0)
    return 0.0;
  return lastEnded * period_s_ + 0.5 * (window_s_ + period_s_);
}

GradientWaveform InterleaveGate::play(const GradientWaveform& commands) const
{
  commands.validate();
  if (!active_)
    return commands;
  const std::vector<double>& time = commands.time_s;
  const double begin = time.front();
  const double end = time.back();
  // The command held at t: the piecewise-linear waveform's value there.
  std::size_t piece = 0;
  const auto commandAt = [&](double t) -> Eigen::Vector3d {
    while (piece + 2 < time.size() && time[piece + 1] <= t)
      ++piece;
    const double a = time[piece], b = time[piece + 1];
    const double f = std::clamp((t - a) / (b - a), 0.0, 1.0);
    return commands.gradient_T_per_m[piece] +
           f * (commands.gradient_T_per_m[piece + 1] - commands.gradient_T_per_m[piece]);
  };
  GradientWaveform played;
  const auto add = [&](double t, const Eigen::Vector3d& g) {
    played.time_s.push_back(t);
    played.gradient_T_per_m.push_back(g);
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const double firstPeriod = std::ceil(begin / period_s_ - kPeriodRounding);
  if (firstPeriod * period_s_ > begin)
    add(begin, zero);
  for (double k = firstPeriod; k * period_s_ < end; k += 1.0) {
    const double start = k * period_s_;
    const Eigen::Vector3d g = amplitude(commandAt(start));
    const double r = switchTime_s(g);
    add(start, zero);
    if (r > 0.0) {
      add(start + r, g);
      if (window_s_ - r > r)
        add(start + window_s_ - r, g);
      add(start + window_s_, zero);
    }
  }
  const double last = played.time_s.back();
  if (end > last)
    add(end, zero);
  played.validate();
  return played;
}

} // namespace mrnav
