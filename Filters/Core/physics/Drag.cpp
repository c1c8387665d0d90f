#include "Drag.h"

#include "ParameterChecks.h"

#include "PhysicalConstants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

// Schiller–Naumann is used below this Re; above it C_d is the Newton value.
constexpr double kSchillerNaumannUpperReynolds = 1000.0;
constexpr double kNewtonDragCoefficient = 0.44;

double radiusRatio(const DragModel& model, double vesselRadius_m)
{
  if (!(vesselRadius_m > 0.0)) { // also rejects NaN
    throw std::invalid_argument("vesselRadius_m must be positive, got " +
                                std::to_string(vesselRadius_m));
  }
  return std::isinf(vesselRadius_m) ? 0.0 : model.sphereRadius_m / vesselRadius_m;
}

double diFeliceExponent(double reynolds)
{
  return (3.3 + 0.085 * reynolds) / (1.0 + 0.1 * reynolds);
}

} // namespace

DragModel DragModel::fromParameters(const ModelParameters& parameters)
{
  DragModel model;
  model.law = parameters.drag.law;
  model.paperDragCoefficient = parameters.drag.paperDragCoefficient;
  model.wallEffect = parameters.drag.wallEffect;
  model.sphereRadius_m = parameters.sphere.radius_m;
  model.bloodDensity_kg_per_m3 = parameters.blood.density_kg_per_m3;
  model.bloodViscosity_Pa_s = parameters.blood.viscosity_Pa_s;
  return model;
}

void DragModel::validate() const
{
  requirePositive(paperDragCoefficient, "DragModel::paperDragCoefficient");
  requirePositive(sphereRadius_m, "DragModel::sphereRadius_m");
  requirePositive(bloodDensity_kg_per_m3, "DragModel::bloodDensity_kg_per_m3");
  requirePositive(bloodViscosity_Pa_s, "DragModel::bloodViscosity_Pa_s");
}

double reynoldsNumber(double slipSpeed_m_per_s,
                      double sphereRadius_m,
                      double bloodDensity_kg_per_m3,
                      double bloodViscosity_Pa_s)
{
  if (!(slipSpeed_m_per_s >= 0.0)) {
    throw std::invalid_argument("slipSpeed_m_per_s must be non-negative, got " +
                                std::to_string(slipSpeed_m_per_s));
  }
  // Speed last: the division does not wait for |w| (a square root) in the hot loop.
  return (2.0 * sphereRadius_m * bloodDensity_kg_per_m3 / bloodViscosity_Pa_s) * slipSpeed_m_per_s;
}

double reynoldsNumber(const DragModel& model, double slipSpeed_m_per_s)
{
  return reynoldsNumber(slipSpeed_m_per_s,
                        model.sphereRadius_m,
                        model.bloodDensity_kg_per_m3,
                        model.bloodViscosity_Pa_s);
}

double schillerNaumannDragCoefficient(double reynolds)
{
  requirePositive(reynolds, "reynolds");
  if (reynolds >= kSchillerNaumannUpperReynolds)
    return kNewtonDragCoefficient;
  return 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687));
}

double dragCoefficient(DragLaw law, double reynolds, double paperDragCoefficient)
{
  requirePositive(reynolds, "reynolds");
  switch (law) {
    case DragLaw::Paper:
      return paperDragCoefficient;
    case DragLaw::Stokes:
      return 24.0 / reynolds;
    case DragLaw::SchillerNaumann:
      return schillerNaumannDragCoefficient(reynolds);
  }
  throw std::invalid_argument("dragCoefficient: invalid DragLaw value");
}

double habermanSayreWallFactor(double radiusRatio)
{
  if (!(radiusRatio >= 0.0 && radiusRatio < 1.0)) {
    throw std::invalid_argument("radiusRatio (sphere/vessel) must lie in [0, 1), got " +
                                std::to_string(radiusRatio));
  }
  return detail::habermanSayreWallFactor(radiusRatio);
}

double habermanSayreLag(double radiusRatio)
{
  if (!(radiusRatio >= 0.0 && radiusRatio < 1.0)) {
    throw std::invalid_argument("radiusRatio (sphere/vessel) must lie in [0, 1), got " +
                                std::to_string(radiusRatio));
  }
  return detail::habermanSayreLag(radiusRatio);
}

double flowLagFactor(const DragModel& model, double vesselRadius_m)
{
  if (!model.wallEffect || !(vesselRadius_m < kNoWall))
    return 1.0;
  return habermanSayreLag(model.sphereRadius_m / vesselRadius_m);
}

double wallFactorAtReynolds(double radiusRatio, double reynolds)
{
  if (!(reynolds >= 0.0)) {
    throw std::invalid_argument("reynolds must be non-negative, got " + std::to_string(reynolds));
  }
  const double creeping = habermanSayreWallFactor(radiusRatio);
  return std::pow(creeping, diFeliceExponent(reynolds) / diFeliceExponent(0.0));
}

double dragPerUnitSlip_N_s_per_m(const DragModel& model,
                                 double slipSpeed_m_per_s,
                                 double vesselRadius_m)
{
  const double reynolds = reynoldsNumber(model, slipSpeed_m_per_s);
  const double r = model.sphereRadius_m;
  const double stokes = 6.0 * constants::pi * model.bloodViscosity_Pa_s * r;
  const double halfRhoAreaSpeed =
    0.5 * model.bloodDensity_kg_per_m3 * constants::pi * r * r * slipSpeed_m_per_s;

  double k = 0.0;
  switch (model.law) {
    case DragLaw::Paper:
      k = model.paperDragCoefficient * halfRhoAreaSpeed;
      break;
    case DragLaw::Stokes:
      k = stokes;
      break;
    case DragLaw::SchillerNaumann:
      // 24/Re · ½ρA|w| = 6πμr, so the 1/Re of C_d cancels the speed.
      k = reynolds < kSchillerNaumannUpperReynolds
            ? stokes * (1.0 + 0.15 * std::pow(reynolds, 0.687))
            : kNewtonDragCoefficient * halfRhoAreaSpeed;
      break;
  }

  if (model.wallEffect) {
    const double lambda = radiusRatio(model, vesselRadius_m);
    if (lambda > 0.0) {
      k *= model.law == DragLaw::Stokes ? habermanSayreWallFactor(lambda)
                                        : wallFactorAtReynolds(lambda, reynolds);
    }
  }
  return k;
}

Eigen::Vector3d dragForce_N(const DragModel& model,
                            const Eigen::Vector3d& relativeVelocity_m_per_s,
                            double vesselRadius_m)
{
  const double slip = relativeVelocity_m_per_s.norm();
  return -dragPerUnitSlip_N_s_per_m(model, slip, vesselRadius_m) * relativeVelocity_m_per_s;
}

double dragForceMagnitude_N(const DragModel& model, double slipSpeed_m_per_s, double vesselRadius_m)
{
  return dragPerUnitSlip_N_s_per_m(model, slipSpeed_m_per_s, vesselRadius_m) * slipSpeed_m_per_s;
}

Eigen::Vector3d forceToHoldRelativeVelocity_N(const DragModel& model,
                                              const Eigen::Vector3d& relativeVelocity_m_per_s,
                                              double vesselRadius_m)
{
  return -dragForce_N(model, relativeVelocity_m_per_s, vesselRadius_m);
}

double slipSpeedForDragForce_m_per_s(const DragModel& model,
                                     double forceMagnitude_N,
                                     double vesselRadius_m)
{
  if (!(std::isfinite(forceMagnitude_N) && forceMagnitude_N >= 0.0)) {
    throw std::invalid_argument("forceMagnitude_N must be non-negative and finite, got " +
                                std::to_string(forceMagnitude_N));
  }
  if (forceMagnitude_N == 0.0)
    return 0.0;
  double low = 0.0;
  double high = 1e-3;
  while (dragForceMagnitude_N(model, high, vesselRadius_m) < forceMagnitude_N) {
    low = high;
    high *= 2.0;
    if (high > 1e6) {
      throw std::invalid_argument("forceMagnitude_N is beyond any physical slip speed");
    }
  }
  // The drag magnitude grows with slip for every law, so bisection converges
  // to the unique balance; 200 halvings reach the double precision floor.
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (dragForceMagnitude_N(model, mid, vesselRadius_m) < forceMagnitude_N ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double dragStiffness_N_s_per_m(const DragModel& model,
                               double slipSpeed_m_per_s,
                               double vesselRadius_m)
{
  if (!(slipSpeed_m_per_s >= 0.0)) {
    throw std::invalid_argument("slipSpeed_m_per_s must be non-negative, got " +
                                std::to_string(slipSpeed_m_per_s));
  }
  // Central difference, one-sided at w = 0; the laws are smooth away from
  // Re = 1000, where the stiffness is not defined anyway.
  const double h = std::max(1e-7, 1e-5 * slipSpeed_m_per_s);
  const double low = std::max(0.0, slipSpeed_m_per_s - h);
  const double high = slipSpeed_m_per_s + h;
  return (dragForceMagnitude_N(model, high, vesselRadius_m) -
          dragForceMagnitude_N(model, low, vesselRadius_m)) /
         (high - low);
}

namespace detail {

PowerTable::PowerTable(double exponent) : exponent_(exponent)
{
  // Long double (x87: 64-bit mantissa) for the entries, rounded once.
  const long double q = exponent;
  for (int j = 0; j < kPieces; ++j) {
    const double centre = 1.0 + (j + 0.5) / kPieces;
    pieces_[j] = { centre,
                   1.0 / centre,
                   static_cast<double>(std::pow(static_cast<long double>(centre), q)) };
  }
  for (int e = kMinExponent; e <= kMaxExponent; ++e)
    scales_[e - kMinExponent] = static_cast<double>(std::exp2(static_cast<long double>(e) * q));
  const long double c1 = q, c2 = c1 * (q - 1) / 2, c3 = c2 * (q - 2) / 3, c4 = c3 * (q - 3) / 4,
                    c5 = c4 * (q - 4) / 5;
  b1_ = static_cast<double>(c1);
  b2_ = static_cast<double>(c2);
  b3_ = static_cast<double>(c3);
  b4_ = static_cast<double>(c4);
  b5_ = static_cast<double>(c5);
}

SlipSeries::SlipSeries()
{
  const long double q = 0.5 * 0.687; // the exponent of the power table
  long double a = 1, b = 1;
  for (int n = 0; n <= kOrder; ++n) {
    power[n] = static_cast<double>(a); // binomial(q, n)
    root[n] = static_cast<double>(b);  // binomial(1/2, n)
    a *= (q - n) / (n + 1);
    b *= (0.5L - n) / (n + 1);
  }
  long double step[kOrder + 1] = {}, product[kOrder + 1] = { 1 }; // √(1 + δ) − 1, its powers
  for (int n = 1; n <= kOrder; ++n)
    step[n] = root[n];
  for (int m = 0; m <= kOrder; ++m) {
    for (int n = 0; n <= kOrder; ++n)
      rootStepPowers[m][n] = static_cast<double>(product[n]);
    long double next[kOrder + 1] = {};
    for (int i = 0; i <= kOrder; ++i)
      for (int j = 1; i + j <= kOrder; ++j)
        next[i + j] += product[i] * step[j];
    for (int n = 0; n <= kOrder; ++n)
      product[n] = next[n];
  }
}

} // namespace detail

namespace {

const detail::PowerTable& schillerNaumannPowerOfSquaredReynolds()
{
  static const detail::PowerTable table(0.5 * 0.687); // (Re²)^(0.687/2) = Re^0.687
  return table;
}

const detail::SlipSeries& slipSeries()
{
  static const detail::SlipSeries series;
  return series;
}

// Below this Re at the expansion's point no stage with |δ| ≤ 1e-2 reaches
// Schiller–Naumann's upper end (Re grows at most by √1.01 < 1.005).
constexpr double kMaxExpansionReynolds = 990.0;

} // namespace

DragKernel::Point DragKernel::transcendentalPoint(double squaredSlip, const WallTerms& wall) const
{
  const double slip = std::sqrt(squaredSlip);
  if (!(slip >= 0.0))
    throwInvalidSlip(slip);
  Point p;
  p.reynolds = reynoldsPerSpeed_ * slip;
  if (law_ == DragLaw::Paper) {
    p.k = paperDragCoefficient_ * (halfRhoArea_ * slip);
  } else if (p.reynolds < kSchillerNaumannUpperReynolds) {
    p.reynoldsPower = (*reynoldsPower_)(squaredReynoldsPerSquaredSpeed_ * squaredSlip);
    p.k = stokes_ * (1.0 + 0.15 * p.reynoldsPower);
  } else {
    p.k = kNewtonDragCoefficient * (halfRhoArea_ * slip);
  }
  if (wall.wallFactor) {
    // K_HS^(α(Re)/α(0)), α(Re) = (3.3 + 0.085 Re)/(1 + 0.1 Re).
    p.k *= std::exp(wall.exponentScale * (3.3 + 0.085 * p.reynolds) / (1.0 + 0.1 * p.reynolds));
  }
  return p;
}

double DragKernel::transcendentalPerUnitSlip(double squaredSlip, const WallTerms& wall) const
{
  return transcendentalPoint(squaredSlip, wall).k;
}

double DragKernel::expandedPerUnitSlip(double squaredSlip,
                                       const WallTerms& wall,
                                       Expansion& e) const
{
  constexpr int N = kExpansionOrder;
  static_assert(N == detail::SlipSeries::kOrder, "one order for the series and the expansion");
  const Point point = transcendentalPoint(squaredSlip, wall);
  const double k = point.k, reynolds = point.reynolds, reynoldsPower = point.reynoldsPower;
  const bool schillerNaumann = law_ == DragLaw::SchillerNaumann;
  e.usable = false;
  if (!(squaredSlip > 0.0 && std::isfinite(k)) ||
      (schillerNaumann && !(reynolds < kMaxExpansionReynolds))) {
    return k;
  }
  const detail::SlipSeries& s = *series_;
  // The law's factor L(δ) = k_law(δ)/k_law(0): Schiller–Naumann's
  // (1 + 0.15 P₁(1 + δ)^q)/(1 + 0.15 P₁), or the Paper law's √(1 + δ).
  double law[N + 1];
  law[0] = 1.0;
  if (schillerNaumann) {
    const double share = 0.15 * reynoldsPower / (1.0 + 0.15 * reynoldsPower);
    for (int n = 1; n <= N; ++n)
      law[n] = share * s.power[n];
  } else {
    for (int n = 1; n <= N; ++n)
      law[n] = s.root[n];
  }
  if (wall.wallFactor) {
    // The wall factor's ratio exp(σ (g(Re) − g(Re₁))), g = (3.3 + 0.085 Re)/(1
    // + 0.1 Re) = 0.85 + 2.45/(1 + 0.1 Re). With Re = Re₁(1 + u), u = √(1 + δ)
    // − 1: g − g₁ = −2.45 z₁ ρu/(1 + ρu), z₁ = 1/(1 + 0.1 Re₁), ρ = 0.1 Re₁ z₁,
    // so the exponent is H = −γ ρu/(1 + ρu) = γ Σ_(m≥1) (−ρ)^m u^m, γ = 2.45 σ
    // z₁, with the powers of u's series tabulated (SlipSeries).
    const double z = 1.0 / (1.0 + 0.1 * reynolds);
    const double gamma = 2.45 * wall.exponentScale * z;
    const double r1 = -0.1 * reynolds * z; // −ρ
    const double r2 = r1 * r1, r3 = r2 * r1, r4 = r2 * r2;
    const double r5 = r4 * r1, r6 = r4 * r2, r7 = r4 * r3;
    const double minusRho[N + 1] = { 1.0, r1, r2, r3, r4, r5, r6, r7 };
    double h[N + 1]; // H_n
    for (int n = 1; n <= N; ++n) {
      double sum = 0.0;
      for (int m = 1; m <= n; ++m)
        sum += minusRho[m] * s.rootStepPowers[m][n];
      h[n] = gamma * sum;
    }
    // exp(H) = exp(H₁δ) · exp(R), R = H₂δ² + … + H₇δ⁷: the first factor's
    // coefficients are H₁ⁿ/n!, the second's 1 + R + R²/2 + R³/6 to δ⁷ (R⁴
    // starts at δ⁸). Shallower than the recurrence n Eₙ = Σ j Hⱼ Eₙ₋ⱼ.
    const double a1 = h[1], a2 = a1 * a1, a3 = a2 * a1, a4 = a2 * a2;
    const double first[N + 1] = { 1.0,
                                  a1,
                                  a2 * 0.5,
                                  a3 * (1.0 / 6.0),
                                  a4 * (1.0 / 24.0),
                                  (a4 * a1) * (1.0 / 120.0),
                                  (a4 * a2) * (1.0 / 720.0),
                                  (a4 * a3) * (1.0 / 5040.0) };
    const double h22 = h[2] * h[2];
    const double rest[N + 1] = { 1.0,
                                 0.0,
                                 h[2],
                                 h[3],
                                 h[4] + 0.5 * h22,
                                 h[5] + h[2] * h[3],
                                 (h[6] + h[2] * h[4]) +
                                   (0.5 * h[3] * h[3] + (1.0 / 6.0) * h22 * h[2]),
                                 (h[7] + h[2] * h[5]) + (h[3] * h[4] + 0.5 * h22 * h[3]) };
    double wallSeries[N + 1];
    for (int n = 0; n <= N; ++n) {
      double sum = first[n];
      for (int j = 2; j <= n; ++j)
        sum += rest[j] * first[n - j];
      wallSeries[n] = sum;
    }
    for (int n = 1; n <= N; ++n) {
      double sum = wallSeries[n];
      for (int j = 1; j <= n; ++j)
        sum += law[j] * wallSeries[n - j];
      e.c[n - 1] = sum;
    }
  } else {
    for (int n = 1; n <= N; ++n)
      e.c[n - 1] = law[n];
  }
  e.k = k;
  e.inverseSquaredSlip = 1.0 / squaredSlip;
  e.usable = true;
  return k;
}

DragKernel::DragKernel(const DragModel& model) : model_(model)
{
  model_.validate();
  const double r = model.sphereRadius_m;
  law_ = model.law;
  paperDragCoefficient_ = model.paperDragCoefficient;
  // The expressions of reynoldsNumber and dragPerUnitSlip_N_s_per_m, so that
  // the Paper and Stokes laws round the same.
  reynoldsPerSpeed_ = 2.0 * r * model.bloodDensity_kg_per_m3 / model.bloodViscosity_Pa_s;
  squaredReynoldsPerSquaredSpeed_ = reynoldsPerSpeed_ * reynoldsPerSpeed_;
  stokes_ = 6.0 * constants::pi * model.bloodViscosity_Pa_s * r;
  halfRhoArea_ = 0.5 * model.bloodDensity_kg_per_m3 * constants::pi * r * r;
  reynoldsPower_ = &schillerNaumannPowerOfSquaredReynolds();
  series_ = &slipSeries();
}

DragKernel::WallTerms DragKernel::checkedWallTerms(double vesselRadius_m) const
{
  WallTerms terms;
  terms.vesselRadius_m = vesselRadius_m;
  terms.sphereRadius_m = model_.sphereRadius_m;
  terms.wallEffect = model_.wallEffect;
  // In the order of SphereDynamics' generic stage (acceleration_m_per_s2):
  // the lag, then the drag's checks of the radius, so that both paths throw
  // the same errors.
  terms.lag = flowLagFactor(model_, vesselRadius_m);
  if (model_.wallEffect) {
    const double lambda = radiusRatio(model_, vesselRadius_m);
    if (lambda > 0.0) {
      terms.wallFactor = true;
      terms.creepingFactor = habermanSayreWallFactor(lambda);
      if (law_ != DragLaw::Stokes)
        terms.exponentScale = std::log(terms.creepingFactor) * (1.0 / diFeliceExponent(0.0));
    }
  }
  return terms;
}

void DragKernel::throwInvalidSlip(double slip)
{
  // reynoldsNumber's message, which the simulator passes on.
  throw std::invalid_argument("slipSpeed_m_per_s must be non-negative, got " +
                              std::to_string(slip));
}

} // namespace mrnav
