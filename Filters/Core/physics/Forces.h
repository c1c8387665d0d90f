#pragma once

// Body forces on the sphere other than drag (PHYSICS.md, "Sphere and
// magnetics"): the magnetic force of the imaging gradients and the net
// weight minus buoyancy.

#include "ModelParameters.h"

#include <Eigen/Core>

namespace mrnav {

/// F = M·V·G [N]: a sphere saturated along B0 in the linear gradient field
/// G = (∂Bz/∂x, ∂Bz/∂y, ∂Bz/∂z) [T/m] (0.22 µN per mT/m for the default sphere).
Eigen::Vector3d magneticForce_N(const SphereParameters& sphere,
                                const Eigen::Vector3d& gradient_T_per_m);

/// The gradient that produces a force: G = F/(M·V) [T/m].
Eigen::Vector3d gradientForForce_T_per_m(const SphereParameters& sphere,
                                         const Eigen::Vector3d& force_N);

/// Weight minus buoyancy (ρ_s − ρ_b)·V·g [N]; g is the gravitational
/// acceleration vector [m/s²].
Eigen::Vector3d netGravityForce_N(const SphereParameters& sphere,
                                  const BloodParameters& blood,
                                  const Eigen::Vector3d& gravity_m_per_s2);

/// The same force as the run sees it: zero when the preset turns gravity off.
Eigen::Vector3d netGravityForce_N(const ModelParameters& parameters);

/// The gradient that holds the sphere against gravity and buoyancy,
/// −(ρ_s − ρ_b)·g/M [T/m]; independent of the radius (≈ 35.5 mT/m, opposite
/// to g, for the default sphere in blood).
Eigen::Vector3d gravityCancellingGradient_T_per_m(const SphereParameters& sphere,
                                                  const BloodParameters& blood,
                                                  const Eigen::Vector3d& gravity_m_per_s2);

} // namespace mrnav
