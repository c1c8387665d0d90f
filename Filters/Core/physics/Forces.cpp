#include "Forces.h"

namespace mrnav {

Eigen::Vector3d magneticForce_N(const SphereParameters& sphere,
                                const Eigen::Vector3d& gradient_T_per_m)
{
  return sphere.moment_A_m2() * gradient_T_per_m;
}

Eigen::Vector3d gradientForForce_T_per_m(const SphereParameters& sphere,
                                         const Eigen::Vector3d& force_N)
{
  return force_N / sphere.moment_A_m2();
}

Eigen::Vector3d netGravityForce_N(const SphereParameters& sphere,
                                  const BloodParameters& blood,
                                  const Eigen::Vector3d& gravity_m_per_s2)
{
  return (sphere.density_kg_per_m3 - blood.density_kg_per_m3) * sphere.volume_m3() *
         gravity_m_per_s2;
}

Eigen::Vector3d netGravityForce_N(const ModelParameters& parameters)
{
  if (!parameters.gravity.enabled)
    return Eigen::Vector3d::Zero();
  return netGravityForce_N(
    parameters.sphere, parameters.blood, parameters.gravity.acceleration_m_per_s2);
}

Eigen::Vector3d gravityCancellingGradient_T_per_m(const SphereParameters& sphere,
                                                  const BloodParameters& blood,
                                                  const Eigen::Vector3d& gravity_m_per_s2)
{
  // Written without V so that the radius visibly drops out.
  return -(sphere.density_kg_per_m3 - blood.density_kg_per_m3) * gravity_m_per_s2 /
         sphere.effectiveMagnetisation_A_per_m();
}

} // namespace mrnav
