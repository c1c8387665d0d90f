#include "GainDesign.h"

#include "Drag.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

PlantGainDesign designPlantGains(const ModelParameters& parameters,
                                 const PlantOperatingPoint& operatingPoint)
{
  parameters.validate();
  if (!(operatingPoint.vesselRadius_m > 0.0)) {
    throw std::invalid_argument("operating point: vessel radius must be positive, got " +
                                std::to_string(operatingPoint.vesselRadius_m));
  }
  if (!(std::isfinite(operatingPoint.slipSpeed_m_per_s) &&
        operatingPoint.slipSpeed_m_per_s >= 0.0)) {
    throw std::invalid_argument("operating point: slip speed must be finite and non-negative");
  }
  PlantGainDesign design;
  const DragModel drag = DragModel::fromParameters(parameters);
  // The wall factor diverges as the sphere plugs the vessel; the simulator
  // caps λ at 0.9 for the same reason.
  const double wall = std::max(operatingPoint.vesselRadius_m, parameters.sphere.radius_m / 0.9);
  design.dragPerUnitSlip_N_s_per_m =
    dragPerUnitSlip_N_s_per_m(drag, operatingPoint.slipSpeed_m_per_s, wall);
  design.errorToForceMass_kg = parameters.sphere.mass_kg();
  if (parameters.addedMass) {
    design.errorToForceMass_kg +=
      0.5 * parameters.blood.density_kg_per_m3 * parameters.sphere.volume_m3();
  }
  design.controlPeriod_s =
    std::max(parameters.timing.samplePeriod_s, parameters.timing.gradientUpdatePeriod_s);
  design.positionGainPerPeriod = kDesignPositionGainPerPeriod;
  design.velocityFeedbackRatio = kDesignVelocityFeedbackRatio;

  const double c = design.dragPerUnitSlip_N_s_per_m;
  const double a = design.positionGainPerPeriod;
  const double beta = design.velocityFeedbackRatio;
  const double T = design.controlPeriod_s;
  const double m = design.errorToForceMass_kg;
  const double omega = a / T;
  const double kx = std::max(a * c / T, m * omega * omega);
  const double kv = std::max(beta * c, 2.0 * kDesignInertialDamping * std::sqrt(kx * m) - c);
  design.positionStiffness_N_per_m = kx;
  design.velocityFeedback_N_s_per_m = kv;
  design.inertial = kx > a * c / T || kv > beta * c;
  ControllerGains& g = design.gains;
  g.design = GainDesign::Plant;
  g.kp = kv / m;
  // The drag design's own expression, so that its gains stay to the bit.
  g.positionWeight_per_s = design.inertial ? kx / kv : a / (beta * T);
  g.ki = g.kp / (kDesignIntegralPeriods * T);
  g.kd = 0.0;
  g.inertialFeedForward = design.inertial;
  if (!design.inertial) {
    // z² − (1 − β − a) z − β = 0: the larger root.
    const double b = 1.0 - beta - a;
    design.dominantPole = 0.5 * (b + std::sqrt(b * b + 4.0 * beta));
  } else {
    // m s² + (c + κ_v) s + κ_x = 0: the slower root, over one period.
    const double damping = (c + kv) / (2.0 * m);
    const double discriminant = damping * damping - kx / m;
    const double slowest = discriminant > 0.0 ? damping - std::sqrt(discriminant) : damping;
    design.dominantPole = std::exp(-slowest * T);
  }
  return design;
}

} // namespace mrnav
