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
  const double l = radiusRatio;
  const double l3 = l * l * l;
  const double l5 = l3 * l * l;
  const double l6 = l5 * l;
  return (1.0 - 0.75857 * l5) / (1.0 - 2.1050 * l + 2.0865 * l3 - 1.7068 * l5 + 0.72603 * l6);
}

double habermanSayreLag(double radiusRatio)
{
  if (!(radiusRatio >= 0.0 && radiusRatio < 1.0)) {
    throw std::invalid_argument("radiusRatio (sphere/vessel) must lie in [0, 1), got " +
                                std::to_string(radiusRatio));
  }
  const double l2 = radiusRatio * radiusRatio;
  const double l5 = l2 * l2 * radiusRatio;
  return (1.0 - 2.0 / 3.0 * l2 - 0.20217 * l5) / (1.0 - 0.75857 * l5);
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

} // namespace mrnav
