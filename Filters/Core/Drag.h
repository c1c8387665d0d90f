#pragma once

// Hydrodynamic drag on the sphere for the relative velocity
// w = v_sphere − u_blood (PHYSICS.md, "Drag"):
//   F = −½ ρ_b C_d(Re) A |w| w,   A = π r_s²,   Re = ρ_b |w| 2 r_s / μ,
// optionally multiplied by a wall factor for a sphere in a tube.
//
// Internally every law is written as F = −k(|w|)·w with the "drag per unit
// slip" k [N·s/m] = ½ ρ_b C_d A |w|, which stays finite as w → 0 (C_d ∝ 1/Re
// there), so w = 0 gives F = 0 without a 0/0.
//
// Wall effect. Haberman & Sayre's factor K(λ), λ = r_s/R_vessel, is exact
// for creeping flow only; at Re ~ 10–50 walls matter less. What is applied:
//   K_eff(λ, Re) = K_HS(λ)^(α(Re)/α(0)),  α(Re) = (3.3 + 0.085 Re)/(1 + 0.1 Re),
// α being Di Felice's (1996) wall-effect exponent, which falls from 3.3 in
// creeping flow to 0.85 in the Newton regime. So K_eff = K_HS at Re → 0 (and
// always for the Stokes law), and the wall's excess drag shrinks with Re in
// the proportion Di Felice measured for settling spheres (at Re = 18 the
// exponent is 0.52: K_HS = 1.26 becomes 1.13). This is an engineering
// blend, not an exact result; it is monotone in both λ and Re.

#include "ModelParameters.h"

#include <Eigen/Core>

#include <limits>

namespace mrnav {

/// Everything the drag law needs, copied out of ModelParameters so that the
/// hot paths (controller, dynamics) do not chase the whole parameter set.
struct DragModel
{
  DragLaw law = DragLaw::SchillerNaumann;
  double paperDragCoefficient = 0.47; ///< C_d of DragLaw::Paper [1]
  bool wallEffect = true;
  double sphereRadius_m = 0.3e-3;
  double bloodDensity_kg_per_m3 = 1060.0;
  double bloodViscosity_Pa_s = 3.5e-3;

  static DragModel fromParameters(const ModelParameters& parameters);
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Vessel radius meaning "no wall nearby" (λ = 0).
inline constexpr double kNoWall = std::numeric_limits<double>::infinity();

/// Particle Reynolds number ρ_b |w| 2 r_s / μ [1].
double reynoldsNumber(double slipSpeed_m_per_s,
                      double sphereRadius_m,
                      double bloodDensity_kg_per_m3,
                      double bloodViscosity_Pa_s);
double reynoldsNumber(const DragModel& model, double slipSpeed_m_per_s);

/// C_d = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above (Re > 0).
double schillerNaumannDragCoefficient(double reynolds);
/// C_d of a law at Re > 0; Stokes is 24/Re. paperDragCoefficient is used by
/// DragLaw::Paper only.
double dragCoefficient(DragLaw law, double reynolds, double paperDragCoefficient = 0.47);

/// Haberman–Sayre creeping-flow wall factor K(λ), λ = r_s/R in [0, 1).
double habermanSayreWallFactor(double radiusRatio);
/// The factor applied at finite Re (see the file comment).
double wallFactorAtReynolds(double radiusRatio, double reynolds);

/// Haberman–Sayre's lag of a free sphere on the axis of Poiseuille flow: it
/// moves at V/U_c = (1 − ⅔λ² − 0.20217λ⁵)/(1 − 0.75857λ⁵) of the centre-line
/// speed (0.993, 0.941, 0.847 at λ = 0.1, 0.3, 0.5), λ in [0, 1). PHYSICS.md's
/// "≈ 1 − ⅔λ²" is its leading term (0.833 at λ = 0.5).
double habermanSayreLag(double radiusRatio);
/// The fraction of the local blood velocity that the drag sees: the
/// Haberman–Sayre lag at λ = r_s/R when the wall effect is on, else 1. Applied
/// to the flow term, w = v − lag·u, it makes a force-free sphere move at the
/// lagged speed (exact on the axis; taken locally off it).
double flowLagFactor(const DragModel& model, double vesselRadius_m);

/// k such that F = −k·w [N·s/m], wall factor included; finite at w = 0.
double dragPerUnitSlip_N_s_per_m(const DragModel& model,
                                 double slipSpeed_m_per_s,
                                 double vesselRadius_m = kNoWall);
/// The drag force on the sphere [N] for w = v_sphere − u_blood.
Eigen::Vector3d dragForce_N(const DragModel& model,
                            const Eigen::Vector3d& relativeVelocity_m_per_s,
                            double vesselRadius_m = kNoWall);
/// |F| [N] at slip speed |w|.
double dragForceMagnitude_N(const DragModel& model,
                            double slipSpeed_m_per_s,
                            double vesselRadius_m = kNoWall);
/// The force another agent (the gradient) must apply to keep the sphere at
/// relative velocity w against drag: −dragForce_N(w). Feed-forward uses it.
Eigen::Vector3d forceToHoldRelativeVelocity_N(const DragModel& model,
                                              const Eigen::Vector3d& relativeVelocity_m_per_s,
                                              double vesselRadius_m = kNoWall);
/// Inverse of dragForceMagnitude_N: the slip speed at which drag balances a
/// steady force [m/s] (the terminal slip). Bisection; not for hot loops.
double slipSpeedForDragForce_m_per_s(const DragModel& model,
                                     double forceMagnitude_N,
                                     double vesselRadius_m = kNoWall);
/// d|F|/d|w| [N·s/m]: the stiffness of the drag along w, which sets the
/// sphere's fastest velocity time constant m/(d|F|/d|w|).
double dragStiffness_N_s_per_m(const DragModel& model,
                               double slipSpeed_m_per_s,
                               double vesselRadius_m = kNoWall);

} // namespace mrnav
