#pragma once

// Physical constants used across the core, in SI. Kept in their own
// namespace so that helpers writing other parts of the core cannot collide
// with short names such as `pi`.

namespace mrnav {
namespace constants {

inline constexpr double pi = 3.14159265358979323846;

/// Standard acceleration of gravity [m/s²] (CGPM 1901 conventional value).
inline constexpr double standardGravity_m_per_s2 = 9.80665;

/// Reduced gyromagnetic ratio γ/2π of the proton [Hz/T]; Pulseq stores
/// gradient amplitudes in Hz/m = γ̄·G, so 40 mT/m = 1.703e6 Hz/m.
inline constexpr double protonGyromagneticRatioBar_Hz_per_T = 42.576e6;

/// Vacuum permeability μ0 [H/m] (CODATA 2018).
inline constexpr double vacuumPermeability_H_per_m = 1.25663706212e-6;

// Unit factors for the few places where the core converts at its boundary
// (values are "how many SI units one of these is").
inline constexpr double millimetre_m = 1e-3;
inline constexpr double millitesla_T = 1e-3;
inline constexpr double millisecond_s = 1e-3;
inline constexpr double micronewton_N = 1e-6;
inline constexpr double millilitre_m3 = 1e-6;

} // namespace constants
} // namespace mrnav
