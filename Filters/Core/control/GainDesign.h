#pragma once

// PID gains designed from the linearised plant (PHYSICS.md, "Gains that fit
// the plant"), for the physical preset. The paper's gains (k_p = 2, K_r = 0.7)
// were made for a sphere whose inertia dominates; this sphere's drag does
// (velocity time constant m/c ≈ 20 ms against T_p = 100 ms), so under the
// paper's gains a 1 mm sideways error decays with a time constant of about
// 30 s, while 1 mT/m moves the sphere at about 1 cm/s.
//
// Plant. Across the path (and along it, relative to the setpoint) the sphere
// is drag-dominated: after ~3 m/c its velocity is F/c, with c the drag per
// unit slip at the operating point (secant coefficient of the drag law,
// Haberman–Sayre wall factor included; for a sideways perturbation of an
// axial slip w this is exactly the lateral stiffness). Over one control
// period T (the slower of sampling and gradient updates) a held force F moves
// the sphere by T·F/c.
//
// Controller (PidController.h): F = −m_e (k_p e + k_i ∫e + k_d ė) with
// e = Δv + K_r Δx. Its position stiffness is κ_x = m_e k_p K_r, its velocity
// feedback κ_v = m_e k_p. With a position measured every T and the velocity a
// finite difference over T, the sampled loop is
//   x_{k+1} = (1 − β − a) x_k + β x_{k−1},  a = T κ_x / c,  β = κ_v / c.
// Design: a = 0.2 per period and β = 0.05. Its poles are 0.81 and −0.06: no
// overshoot (the negative pole, which velocity feedback of a finite
// difference always brings, is kept small), and a lateral error falls
// tenfold in about 11 periods (1.1 s at T = 0.1 s). The closed-loop
// bandwidth, −ln(0.81)/T ≈ 2 rad/s, stays far below the Nyquist rate π/T,
// which leaves room for the command's delay to the next gradient tick and
// for c varying with the vessel. Measured in the simulator (1 mm sideways
// start, straight vessel, after 2 s): 0.05 mm at the design; 0.035 mm with
// a = 0.3 (c at two thirds of the design value); 0.09 mm with a = 0.1 (at
// T_i = 20 T). So
//   k_p = β c / m_e,  K_r = a / (β T),  k_i = k_p / T_i with T_i = 50 T,
//   k_d = 0 (a derivative of a finite-difference velocity is noise).
// The integrator only removes the residual bias the feed-forward leaves (its
// model is the plant's, so in simulation there is little). It integrates
// e = Δv + K_r Δx, so it acts on the position error with rate 1/T_i; at
// T_i = 20 T it overshot a 1 mm start by 0.1 mm after 2 s, at 50 T by
// 0.05 mm (measured on a straight 3 mm vessel). Tracking noise σ enters as
// a σ per period: measured RMS deviation 0.023 mm for σ = 0.05 mm.
//
// Inertia. A heavy sphere (m/c from a fraction of a second to seconds: a
// 3 mm steel sphere has m/c ≈ 2 s) is not drag-dominated over a period,
// and the design above leaves it a slow oscillator: m s² + (c + κ_v) s +
// κ_x with κ_x = 2c and κ_v = 0.05c has ω_n = √(κ_x/m) ≈ 1 rad/s and
// ζ ≈ 0.25, and the lab's semicircle (R 50 mm, 4 mm lumen) pushes it onto
// the wall (RMS deviation 0.82 mm in a 0.9 mm corridor, no noise). So the
// stiffness is at least that of a loop of bandwidth ω = a/T (the same per-
// period rate as the drag design), and the damping at least ζ = 0.7:
//   κ_x = max(a c/T, m ω²),  κ_v = max(β c, 2 ζ √(κ_x m) − c).
// Both maxima take the drag design's value while m/c is below about
// 0.28 s (at T = 0.1 s), so the physical preset's 0.3 mm sphere
// (m/c ≈ 20 ms) keeps its gains to the bit; above, the continuous-time
// poles are those of s² + 2ζω s + ω² once drag no longer supplies the
// damping. Such a design also turns on the inertial feed-forward
// (PidController.h: m times the setpoint's acceleration, V² K in a bend).
// With it the lab's semicircle without
// noise: RMS 0.043 mm, max 0.11 mm at 100 ms updates; 0.001 mm at 10 ms
// (test_gain_design.cpp). With the lab's 1 mm tracking noise the
// finite-difference velocity is too noisy for that damping (RMS 0.92 mm, on
// the wall); the Kalman filter with the inertial model (Tracker.h) holds
// 0.17 mm at 100 ms updates and 0.16 mm at 10 ms.

#include "ModelParameters.h"

namespace mrnav {

/// Where the plant is linearised.
struct PlantOperatingPoint
{
  double vesselRadius_m = 1.5e-3; ///< lumen radius (for the wall factor)
  double slipSpeed_m_per_s = 0.0; ///< sphere relative to the blood, |v − lag·u|
};

struct PlantGainDesign
{
  ControllerGains gains;                  ///< design = Plant
  double dragPerUnitSlip_N_s_per_m = 0.0; ///< c at the operating point
  double errorToForceMass_kg = 0.0;       ///< m_e the gains are for
  double controlPeriod_s = 0.0;           ///< T
  double positionGainPerPeriod = 0.0;     ///< a
  double velocityFeedbackRatio = 0.0;     ///< β
  /// Per-period decay of a lateral error (the dominant pole's magnitude).
  double dominantPole = 0.0;
  /// The inertia, not the drag, set the stiffness or the damping.
  bool inertial = false;
  double positionStiffness_N_per_m = 0.0;  ///< κ_x
  double velocityFeedback_N_s_per_m = 0.0; ///< κ_v
};

constexpr double kDesignPositionGainPerPeriod = 0.2;
constexpr double kDesignVelocityFeedbackRatio = 0.05;
constexpr double kDesignIntegralPeriods = 50.0;
/// The damping ratio at least, where the inertia leaves too little.
constexpr double kDesignInertialDamping = 0.7;

/// The gains for this sphere, blood, drag law and timing at the operating
/// point; m_e is the sphere's inertial mass (plus added mass when on), as
/// PidControllerConfig::fromParameters uses it. Throws std::invalid_argument
/// for a non-positive radius or a non-finite slip.
PlantGainDesign designPlantGains(const ModelParameters& parameters,
                                 const PlantOperatingPoint& operatingPoint);

} // namespace mrnav
