#include "SphereDynamics.h"

#include "Forces.h"
#include "PhysicalConstants.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

constexpr double kAddedMassCoefficient = 0.5; // sphere in unbounded fluid
constexpr double kRk4RealStabilityBound = 2.785;

const ModelParameters& validated(const ModelParameters& parameters)
{
  parameters.validate();
  return parameters;
}

} // namespace

SphereDynamics::SphereDynamics(const ModelParameters& parameters)
  : SphereDynamics(validated(parameters).sphere,
                   parameters.blood,
                   DragModel::fromParameters(parameters),
                   netGravityForce_N(parameters),
                   parameters.addedMass)
{
  // The full moment M·V: an interleaved run's gradient is switched by the
  // caller (InterleaveGate.h), not averaged here.
}

SphereDynamics::SphereDynamics(const SphereParameters& sphere,
                               const BloodParameters& blood,
                               const DragModel& drag,
                               const Eigen::Vector3d& gravityForce_N,
                               bool addedMass)
  : drag_(drag), moment_A_m2_(sphere.moment_A_m2()), gravityForce_N_(gravityForce_N)
{
  if (!(std::isfinite(moment_A_m2_) && moment_A_m2_ > 0.0) || !(sphere.mass_kg() > 0.0) ||
      !std::isfinite(sphere.mass_kg())) {
    throw std::invalid_argument("sphere radius, magnetisation and density must be positive");
  }
  if (!(blood.density_kg_per_m3 > 0.0) || !std::isfinite(blood.density_kg_per_m3)) {
    throw std::invalid_argument("blood.density_kg_per_m3 must be positive and finite");
  }
  if (!gravityForce_N.allFinite()) {
    throw std::invalid_argument("gravityForce_N must be finite");
  }
  const double displaced = blood.density_kg_per_m3 * sphere.volume_m3();
  const double addedMassCoefficient = addedMass ? kAddedMassCoefficient : 0.0;
  inertialMass_kg_ = sphere.mass_kg() + addedMassCoefficient * displaced;
  fluidAccelerationMass_kg_ = (1.0 + addedMassCoefficient) * displaced;
  inverseInertialMass_per_kg_ = 1.0 / inertialMass_kg_;
}

double SphereDynamics::stokesTimeConstant_s() const
{
  return inertialMass_kg_ /
         (6.0 * constants::pi * drag_.model().bloodViscosity_Pa_s * drag_.model().sphereRadius_m);
}

double SphereDynamics::velocityTimeConstant_s(double slipSpeed_m_per_s, double vesselRadius_m) const
{
  return inertialMass_kg_ /
         dragStiffness_N_s_per_m(drag_.model(), slipSpeed_m_per_s, vesselRadius_m);
}

double SphereDynamics::maxStableStep_s(double slipSpeed_m_per_s, double vesselRadius_m) const
{
  return kRk4RealStabilityBound * velocityTimeConstant_s(slipSpeed_m_per_s, vesselRadius_m);
}

Eigen::Vector3d SphereDynamics::acceleration_m_per_s2(const Eigen::Vector3d& velocity_m_per_s,
                                                      const Eigen::Vector3d& gradient_T_per_m,
                                                      const LocalFlow& flow) const
{
  const Eigen::Vector3d magnetic = moment_A_m2_ * gradient_T_per_m;
  return stageAcceleration<false>(
    velocity_m_per_s, magnetic, flow, drag_.wallTerms(flow.vesselRadius_m));
}

void SphereDynamics::requireValidStep(double dt_s)
{
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("dt_s must be positive and finite, got " + std::to_string(dt_s));
  }
}

} // namespace mrnav
