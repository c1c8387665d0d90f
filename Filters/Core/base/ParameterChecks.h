// Argument checks shared by the core: a bad parameter throws
// std::invalid_argument with a message naming it and its value.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

inline void requirePositive(double value, const char* name)
{
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

inline void requireNonNegative(double value, const char* name)
{
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be non-negative and finite, got " +
                                std::to_string(value));
  }
}

} // namespace mrnav
