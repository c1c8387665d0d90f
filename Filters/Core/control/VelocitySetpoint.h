#pragma once

// Speed setpoint along the path, V(s), from the local curvature K(s), the
// corridor radius R_GC(s) and the sphere radius R_s (PHYSICS.md,
// "Setpoints and controller"). Two forms:
//
//   PaperAdditive:  V = V0/(1 + K/K0) + (R_s − R_GC)/R0 · v_R
//     as the paper prints it. (R_s − R_GC)/R0 is a pure number, so on its own
//     it cannot be added to a speed; this core reads the paper's numbers in
//     millimetres and mm/s, i.e. the term is that ratio times
//     v_R = additiveRadiusSpeed_m_per_s (default 1 mm/s). The term is negative
//     whenever the corridor is wider than the sphere, so it slows the sphere
//     most where there is most room (likely a sign slip in the paper); kept
//     as printed for the paper preset.
//   ProductCapped:  V = V0/(1 + K/K0) · min(1, R_GC/R0)
//     the lab's earlier product form, with the clearance factor capped at 1
//     so that wide corridors do not speed the sphere beyond V0. The lab's
//     R_GC was the lumen radius and its factor (R_GC − R_s)/R0; here R_GC is
//     the corridor, already the room for the sphere's centre (R − R_s −
//     margin), so the factor is R_GC/R0: the sphere slows as its room closes
//     and stops only where there is none.
//
// Units: K and K0 in 1/m (K0 = 100 1/m is 0.1 1/mm: the speed halves where
// the radius of curvature is 10 mm); R0, R_GC, R_s in m; V0 and V in m/s.
// A negative result (corridor narrower than the sphere, or the additive term
// winning) is clamped to 0 and flagged: the sphere should stop, not reverse.

#include "ModelParameters.h"

#include <Eigen/Core>

namespace mrnav {

struct SpeedSetpoint
{
  double speed_m_per_s = 0.0; ///< ≥ 0
  bool clampedAtZero = false; ///< the formula gave a negative speed
};

/// V(s) at one path point. curvature_per_m ≥ 0, radii > 0.
SpeedSetpoint speedSetpoint(const SetpointParameters& parameters,
                            double curvature_per_m,
                            double corridorRadius_m,
                            double sphereRadius_m);

/// The curvature slow-down 1/(1 + K/K0) ∈ (0, 1] shared by both forms.
double curvatureSlowdown(const SetpointParameters& parameters, double curvature_per_m);

/// Velocity setpoint vector: speed along the (not necessarily unit) tangent.
Eigen::Vector3d velocitySetpoint_m_per_s(double speed_m_per_s, const Eigen::Vector3d& tangent);

} // namespace mrnav
