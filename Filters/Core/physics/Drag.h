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

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace mrnav {

/// Everything the drag law needs, copied out of ModelParameters so that the
/// hot paths (controller, dynamics) do not chase the whole parameter set.
struct DragModel
{
  // The model parameters' defaults (fromParameters gives a run's).
  DragLaw law = DragParameters().law;
  /// C_d of DragLaw::Paper [1]
  double paperDragCoefficient = DragParameters().paperDragCoefficient;
  bool wallEffect = DragParameters().wallEffect;
  double sphereRadius_m = SphereParameters().radius_m;
  double bloodDensity_kg_per_m3 = BloodParameters().density_kg_per_m3;
  double bloodViscosity_Pa_s = BloodParameters().viscosity_Pa_s;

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

namespace detail {

/// habermanSayreWallFactor and habermanSayreLag without the check of λ.
inline double habermanSayreWallFactor(double l)
{
  const double l3 = l * l * l;
  const double l5 = l3 * l * l;
  const double l6 = l5 * l;
  return (1.0 - 0.75857 * l5) / (1.0 - 2.1050 * l + 2.0865 * l3 - 1.7068 * l5 + 0.72603 * l6);
}
inline double habermanSayreLag(double l)
{
  const double l2 = l * l;
  const double l5 = l2 * l2 * l;
  return (1.0 - 2.0 / 3.0 * l2 - 0.20217 * l5) / (1.0 - 0.75857 * l5);
}

/// y^q for one fixed q, by table: y = 2^e m, m in [1, 2), splits into
/// 2^(q e) (one entry per e) times c^q (c the centre of m's 1/256 piece)
/// times (1 + t)^q, t = (m − c)/c, |t| < 1/500, by its binomial series to
/// t^5 (truncation < 1e-17). Within 4 ulp of the correctly rounded power
/// (about 0.6 ulp on average; std::pow: 1); half the latency of std::pow.
/// Outside 2^±128 (and at 0, subnormals, inf, NaN) it is std::pow.
class PowerTable
{
public:
  explicit PowerTable(double exponent);

  double operator()(double y) const
  {
    std::uint64_t bits;
    std::memcpy(&bits, &y, sizeof bits);
    const int e = static_cast<int>(bits >> 52) - 1023; // y > 0: no sign bit
    if (e < kMinExponent || e > kMaxExponent)
      return std::pow(y, exponent_);
    const Piece& piece = pieces_[(bits >> (52 - kPieceBits)) & (kPieces - 1)];
    const std::uint64_t mantissaBits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
    double m;
    std::memcpy(&m, &mantissaBits, sizeof m);
    const double t = (m - piece.centre) * piece.inverseCentre; // m − c is exact
    const double t2 = t * t;
    // Estrin's scheme: three short chains instead of one of length five.
    const double series = (1.0 + b1_ * t) + t2 * ((b2_ + b3_ * t) + t2 * (b4_ + b5_ * t));
    return scales_[e - kMinExponent] * (piece.power * series);
  }

private:
  static constexpr int kPieceBits = 8;
  static constexpr int kPieces = 1 << kPieceBits;
  static constexpr int kMinExponent = -128;
  static constexpr int kMaxExponent = 127;
  struct Piece
  {
    double centre, inverseCentre, power;
  };
  double exponent_;
  double b1_, b2_, b3_, b4_, b5_; // binomial coefficients of (1 + t)^q
  Piece pieces_[kPieces];
  double scales_[kMaxExponent - kMinExponent + 1];
};

/// Taylor coefficients in δ, to δ⁷, of (1 + δ)^(0.687/2) (Re^0.687 over
/// Re₁^0.687), of √(1 + δ) (slip over slip₁) and of the powers of
/// √(1 + δ) − 1: what DragKernel's expansions are built from.
struct SlipSeries
{
  static constexpr int kOrder = 7;
  double power[kOrder + 1];
  double root[kOrder + 1];
  double rootStepPowers[kOrder + 1][kOrder + 1]; // [m][n]: δⁿ of (√(1 + δ) − 1)^m
  SlipSeries();
};

} // namespace detail

/// The drag law prepared for the physics step's hot loop (SphereDynamics): the
/// law's constants are computed once per model, what depends on the vessel
/// radius only (the flow lag, the Haberman–Sayre factor and its logarithm)
/// once per radius (WallTerms: once per step, since the plant freezes the
/// lumen at the step's midpoint), and per RK4 stage only what depends on the
/// slip. For the Paper and Stokes laws perUnitSlip() is
/// dragPerUnitSlip_N_s_per_m bit for bit (same operations in the same order);
/// Schiller–Naumann's Re^0.687 comes from a PowerTable of Re² (no wait for
/// the square root) and the finite-Re wall factor K_HS^(α(Re)/α(0)) from
/// exp(ln K_HS · α(Re)/α(0)) with ln K_HS per radius: a few ulp from std::pow.
class DragKernel
{
public:
  explicit DragKernel(const DragModel& model);

  /// What the drag needs of the vessel radius: a function of the vessel
  /// radius, the sphere radius and the wall-effect switch only, which it
  /// records, so that a caller can keep it while the radius stays the same.
  struct WallTerms
  {
    double vesselRadius_m = std::numeric_limits<double>::quiet_NaN(); ///< NaN: none
    double sphereRadius_m = 0.0;
    bool wallEffect = false;
    bool wallFactor = false;     ///< wall effect on and λ > 0
    double lag = 1.0;            ///< flowLagFactor(model, vessel radius)
    double creepingFactor = 1.0; ///< K_HS(λ); 1 without a wall factor
    double exponentScale = 0.0;  ///< ln K_HS / α(0) (not for Stokes)
  };
  /// The vessel radius's terms; throws where flowLagFactor and
  /// dragPerUnitSlip_N_s_per_m would (non-positive radius, λ ≥ 1). Inline
  /// and short for a finite radius, so that along a vessel of constant
  /// radius it overlaps the step before.
  WallTerms wallTerms(double vesselRadius_m) const
  {
    WallTerms terms;
    terms.vesselRadius_m = vesselRadius_m;
    terms.sphereRadius_m = model_.sphereRadius_m;
    terms.wallEffect = model_.wallEffect;
    if (!model_.wallEffect)
      return terms; // flowLagFactor 1, no wall factor, no check of the radius
    // λ as flowLagFactor and dragPerUnitSlip_N_s_per_m compute it.
    const double lambda = model_.sphereRadius_m / vesselRadius_m;
    if (!(vesselRadius_m > 0.0 && vesselRadius_m < kNoWall && lambda > 0.0 && lambda < 1.0))
      return checkedWallTerms(vesselRadius_m); // no wall, or an error to throw
    terms.lag = detail::habermanSayreLag(lambda);
    terms.wallFactor = true;
    terms.creepingFactor = detail::habermanSayreWallFactor(lambda);
    if (law_ != DragLaw::Stokes)
      terms.exponentScale = std::log(terms.creepingFactor) * (1.0 / 3.3); // α(0) = 3.3
    return terms;
  }
  /// Whether terms are this model's at this vessel radius (never for NaN).
  bool holds(const WallTerms& terms, double vesselRadius_m) const
  {
    return terms.vesselRadius_m == vesselRadius_m &&
           terms.sphereRadius_m == model_.sphereRadius_m && terms.wallEffect == model_.wallEffect;
  }

  /// k [N·s/m] at |w|² = squaredSlip: dragPerUnitSlip_N_s_per_m(model, |w|,
  /// radius of wall). Throws std::invalid_argument on a NaN slip, like it.
  double perUnitSlip(double squaredSlip, const WallTerms& wall) const
  {
    return transcendental(wall) ? transcendentalPerUnitSlip(squaredSlip, wall)
                                : algebraicPerUnitSlip(squaredSlip, wall);
  }

  /// k near a slip where it was computed. Within one RK4 step the stages'
  /// slips differ by little (δ = |w|²/|w₁|² − 1 is mostly 1e-6 to 1e-3), so
  /// the later stages can take k = k₁·F(δ), F the Taylor series of
  /// k(|w₁|²(1 + δ))/k₁ to δ⁷, where |δ| ≤ 1e-2 (truncation below 1e-17
  /// relative; computed in full beyond). Only for the laws whose k needs a
  /// power or an exponential: Schiller–Naumann (Re₁ < 990, so that no stage
  /// crosses Re = 1000) and the finite-Re wall factor; the Paper law without
  /// wall and Stokes are always computed in full (bit for bit the
  /// unexpanded law).
  static constexpr int kExpansionOrder = 7;
  static constexpr double kMaxExpansionStep = 1e-2;
  /// A caller that keeps an expansion over several steps (SphereDynamics::
  /// Carry) makes a new one when a step's first stage is this far from it.
  static constexpr double kReexpansionStep = 1e-3;
  struct Expansion
  {
    bool usable = false;
    double inverseSquaredSlip = 0.0; ///< 1/|w₁|²
    double k = 0.0;                  ///< k₁
    double c[kExpansionOrder] = {};  ///< F(δ) = 1 + Σ c[n−1] δⁿ
  };
  /// perUnitSlip, and the expansion around that slip.
  double perUnitSlip(double squaredSlip, const WallTerms& wall, Expansion& expansion) const
  {
    if (transcendental(wall))
      return expandedPerUnitSlip(squaredSlip, wall, expansion);
    expansion.usable = false;
    return algebraicPerUnitSlip(squaredSlip, wall);
  }
  /// k from an expansion (made with the same wall terms), if it is usable
  /// and squaredSlip lies within its range: whether it did; step: δ.
  static bool expandedPerUnitSlip(double squaredSlip,
                                  const Expansion& expansion,
                                  double& k,
                                  double& step)
  {
    if (!expansion.usable)
      return false;
    step = squaredSlip * expansion.inverseSquaredSlip - 1.0; // NaN: not taken
    if (!(std::abs(step) <= kMaxExpansionStep))
      return false;
    const double* c = expansion.c;
    const double d = step, d2 = d * d;
    const double series = ((1.0 + c[0] * d) + d2 * (c[1] + c[2] * d)) +
                          (d2 * d2) * ((c[3] + c[4] * d) + d2 * (c[5] + c[6] * d));
    k = expansion.k * series;
    return true;
  }
  static bool expandedPerUnitSlip(double squaredSlip, const Expansion& expansion, double& k)
  {
    double step;
    return expandedPerUnitSlip(squaredSlip, expansion, k, step);
  }
  /// perUnitSlip from the expansion where it holds (the same wall terms).
  double perUnitSlipNear(double squaredSlip,
                         const WallTerms& wall,
                         const Expansion& expansion) const
  {
    double k;
    return expandedPerUnitSlip(squaredSlip, expansion, k) ? k : perUnitSlip(squaredSlip, wall);
  }

  /// perUnitSlip for a model that does not expand() (the Paper law without
  /// the wall effect, Stokes): dragPerUnitSlip_N_s_per_m's operations in its
  /// order, nothing called.
  double algebraicPerUnitSlip(double squaredSlip, const WallTerms& wall) const
  {
    const double slip = std::sqrt(squaredSlip);
    if (!(slip >= 0.0))
      throwInvalidSlip(slip);
    if (law_ == DragLaw::Paper)
      return paperDragCoefficient_ * (halfRhoArea_ * slip);
    return wall.wallFactor ? stokes_ * wall.creepingFactor : stokes_;
  }
  DragLaw law() const { return law_; }
  /// Whether k may need a power or an exponential (Schiller–Naumann, or
  /// the Paper law with the wall effect): whether expansions can help.
  bool expands() const
  {
    return law_ == DragLaw::SchillerNaumann || (law_ == DragLaw::Paper && model_.wallEffect);
  }
  const DragModel& model() const { return model_; }
  /// Whether a model is this kernel's (all fields equal).
  bool isFor(const DragModel& model) const
  {
    return model.law == model_.law && model.paperDragCoefficient == model_.paperDragCoefficient &&
           model.wallEffect == model_.wallEffect && model.sphereRadius_m == model_.sphereRadius_m &&
           model.bloodDensity_kg_per_m3 == model_.bloodDensity_kg_per_m3 &&
           model.bloodViscosity_Pa_s == model_.bloodViscosity_Pa_s;
  }

private:
  static constexpr double kSchillerNaumannUpperReynolds = 1000.0;
  static constexpr double kNewtonDragCoefficient = 0.44;
  [[noreturn]] static void throwInvalidSlip(double slip);
  WallTerms checkedWallTerms(double vesselRadius_m) const; // with the public functions' checks

  // Whether k needs a power or an exponential (see perUnitSlipNear).
  bool transcendental(const WallTerms& wall) const
  {
    return law_ == DragLaw::SchillerNaumann || (law_ == DragLaw::Paper && wall.wallFactor);
  }
  // The others (out of line: the stages' code stays small).
  struct Point
  {
    double k = 0.0, reynolds = 0.0,
           reynoldsPower = 0.0; // reynoldsPower: Re^0.687 (S–N)
  };
  Point transcendentalPoint(double squaredSlip, const WallTerms& wall) const;
  double transcendentalPerUnitSlip(double squaredSlip, const WallTerms& wall) const;
  double expandedPerUnitSlip(double squaredSlip, const WallTerms& wall, Expansion& e) const;

  DragModel model_;
  DragLaw law_ = DragLaw::SchillerNaumann;
  double paperDragCoefficient_ = 0.47;
  double reynoldsPerSpeed_ = 0.0;                     ///< 2 r_s ρ_b / μ
  double squaredReynoldsPerSquaredSpeed_ = 0.0;       ///< its square
  double stokes_ = 0.0;                               ///< 6π μ r_s
  double halfRhoArea_ = 0.0;                          ///< ½ ρ_b π r_s²
  const detail::PowerTable* reynoldsPower_ = nullptr; ///< y ↦ y^(0.687/2)
  const detail::SlipSeries* series_ = nullptr;
};

} // namespace mrnav
