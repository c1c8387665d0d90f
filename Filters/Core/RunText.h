#pragma once

// Numbers in the one-line messages that say why a run ended.

#include <cstdio>
#include <string>

namespace mrnav::text {

inline std::string millimetres(double metres)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f mm", metres * 1e3);
  return buffer;
}

inline std::string seconds(double s)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

inline std::string percent(double fraction)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", 100.0 * fraction);
  return buffer;
}

} // namespace mrnav::text
