#pragma once

// Numbers in the one-line messages that say why a run ended, and in the
// cues and the verdict: rounded once, the same way everywhere (no "-0.00 s",
// no "segment -2-5 mm", no "segment 10-10 mm").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace mrnav::text {

/// `value` printed with `decimals` decimals, a value that rounds to zero
/// printed as 0 (never "-0.00").
inline std::string fixed(double value, int decimals)
{
  const double unit = std::pow(10.0, -decimals);
  if (std::abs(value) < 0.5 * unit) {
    value = 0.0;
  }
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

/// A parameter's value as a user typed it: up to 6 significant digits
/// (0.05, 0.9, 1e-05).
inline std::string general(double value)
{
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

inline std::string millimetres(double metres)
{
  return fixed(metres * 1e3, 2) + " mm";
}

inline std::string seconds(double s)
{
  return fixed(s, 2) + " s";
}

inline std::string percent(double fraction)
{
  return fixed(100.0 * fraction, 0) + " %";
}

/// "at t = 1.23 s" with `decimals` decimals; a time before the run's start
/// (the played waveform's ramp up from rest) as "on the ramp up before the
/// run".
inline std::string atTime(double s, int decimals)
{
  if (s < -0.5 * std::pow(10.0, -decimals)) {
    return "on the ramp up before the run";
  }
  return "at t = " + fixed(s, decimals) + " s";
}

/// Where along the path a stretch lies, in whole mm from the injection site:
/// "segment 10-15 mm", or "at 10 mm" when both ends round to the same
/// millimetre. Negative abscissas (a sphere that starts behind the path's
/// first point) read as 0 mm.
inline std::string alongPath(double from_m, double to_m)
{
  double from = std::max(0.0, std::min(from_m, to_m)) * 1e3;
  double to = std::max(0.0, std::max(from_m, to_m)) * 1e3;
  from = std::round(from);
  to = std::round(to);
  if (from == to) {
    return "at " + fixed(from, 0) + " mm";
  }
  return "segment " + fixed(from, 0) + "-" + fixed(to, 0) + " mm";
}

} // namespace mrnav::text
