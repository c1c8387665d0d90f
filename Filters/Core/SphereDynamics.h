#pragma once

// The sphere's equation of motion in blood,
//   m_i dv/dt = M V G + F_drag(v − u) + (ρ_s − ρ_b) V g + ρ_b V (1 + C_a) Du/Dt,
//   dx/dt = v,
// with m_i = m_s (+ C_a ρ_b V, C_a = ½, the added mass of a sphere, when
// enabled). The last term (pressure gradient that accelerates the fluid, plus
// the added mass's share of it) needs the blood's acceleration, which only the
// caller's flow model knows; it is zero unless LocalFlow supplies it. The
// Basset history force and Faxén corrections are neglected.
//
// Integrator: classical fourth-order Runge–Kutta on (x, v), fixed step
// (default 1e-4 s), flow sampled at each stage's position and time. Why an
// explicit scheme is safe here: the velocity relaxes with time constant
// τ = m_i/(d|F_drag|/d|w|). In creeping flow τ = m_s/(6πμ r_s) = 46.4 ms for
// the default sphere (49.4 ms with added mass). Schiller–Naumann drag at
// 0.1 m/s slip (Re = 18) shortens it to 16 ms, the wall factor at λ = 0.5 to
// 8 ms, and both at 0.5 m/s slip (beyond what 40 mT/m can drive) to 4.2 ms;
// the quadratic Cd 0.47 law lengthens it to 67 ms at 0.1 m/s and to seconds
// at mm/s slips. RK4 is stable for dt < 2.785 τ, so the 0.1 ms step keeps a
// margin of over a hundred, and an implicit or exponential scheme would buy
// nothing. maxStableStep_s() computes the bound for a given slip and vessel
// so callers can check a larger step.

#include "Drag.h"
#include "ModelParameters.h"

#include <Eigen/Core>

#include <functional>
#include <type_traits>

namespace mrnav {

struct SphereState
{
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double time_s = 0.0;
};

/// The blood around the sphere, as the caller's flow model gives it.
struct LocalFlow
{
  Eigen::Vector3d bloodVelocity_m_per_s = Eigen::Vector3d::Zero();
  /// Du/Dt of the blood at the sphere [m/s²]; zero = neglected.
  Eigen::Vector3d bloodAcceleration_m_per_s2 = Eigen::Vector3d::Zero();
  double vesselRadius_m = kNoWall; ///< for the wall factor
};

/// A flow field the caller plugs in: blood at a position [m] and time [s].
using FlowField = std::function<LocalFlow(const Eigen::Vector3d& position_m, double time_s)>;

class SphereDynamics
{
public:
  /// The run's physics: drag law, gravity on/off, added mass on/off.
  explicit SphereDynamics(const ModelParameters& parameters);
  SphereDynamics(const SphereParameters& sphere,
                 const BloodParameters& blood,
                 const DragModel& drag,
                 const Eigen::Vector3d& gravityForce_N,
                 bool addedMass);

  /// m_s (+ ½ ρ_b V) [kg].
  double inertialMass_kg() const { return inertialMass_kg_; }
  /// m_i/(6πμ r_s) [s]: velocity time constant in creeping flow, no wall.
  double stokesTimeConstant_s() const;
  /// m_i/(d|F|/d|w|) [s] at a slip speed and vessel radius.
  double velocityTimeConstant_s(double slipSpeed_m_per_s, double vesselRadius_m = kNoWall) const;
  /// RK4's real-axis stability bound 2.785 τ at that slip and vessel [s].
  double maxStableStep_s(double slipSpeed_m_per_s, double vesselRadius_m = kNoWall) const;

  /// dv/dt [m/s²] for a velocity in a gradient and flow.
  Eigen::Vector3d acceleration_m_per_s2(const Eigen::Vector3d& velocity_m_per_s,
                                        const Eigen::Vector3d& gradient_T_per_m,
                                        const LocalFlow& flow) const;

  /// One RK4 step of length dt_s with the gradient held and a uniform flow.
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& gradient_T_per_m,
                   const LocalFlow& flow,
                   double dt_s) const;

  /// One RK4 step with the flow sampled by flowAt(position_m, time_s) at each
  /// stage (any callable returning LocalFlow, FlowField included).
  template<class FlowAt,
           class = std::enable_if_t<
             std::is_invocable_r_v<LocalFlow, const FlowAt&, const Eigen::Vector3d&, double>>>
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& gradient_T_per_m,
                   const FlowAt& flowAt,
                   double dt_s) const
  {
    requireValidStep(dt_s);
    const double half = 0.5 * dt_s;
    const Eigen::Vector3d& x0 = state.position_m;
    const Eigen::Vector3d& v0 = state.velocity_m_per_s;
    const double t0 = state.time_s;

    const Eigen::Vector3d a1 = acceleration_m_per_s2(v0, gradient_T_per_m, flowAt(x0, t0));
    const Eigen::Vector3d x2 = x0 + half * v0;
    const Eigen::Vector3d v2 = v0 + half * a1;
    const Eigen::Vector3d a2 = acceleration_m_per_s2(v2, gradient_T_per_m, flowAt(x2, t0 + half));
    const Eigen::Vector3d x3 = x0 + half * v2;
    const Eigen::Vector3d v3 = v0 + half * a2;
    const Eigen::Vector3d a3 = acceleration_m_per_s2(v3, gradient_T_per_m, flowAt(x3, t0 + half));
    const Eigen::Vector3d x4 = x0 + dt_s * v3;
    const Eigen::Vector3d v4 = v0 + dt_s * a3;
    const Eigen::Vector3d a4 = acceleration_m_per_s2(v4, gradient_T_per_m, flowAt(x4, t0 + dt_s));

    SphereState next;
    next.position_m = x0 + dt_s / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    next.velocity_m_per_s = v0 + dt_s / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    next.time_s = t0 + dt_s;
    return next;
  }

private:
  static void requireValidStep(double dt_s);

  DragModel drag_;
  double moment_A_m2_ = 0.0;
  double inertialMass_kg_ = 0.0;
  double inverseInertialMass_per_kg_ = 0.0; ///< multiplies in the hot loop
  double fluidAccelerationMass_kg_ = 0.0;   ///< ρ_b V (1 + C_a)
  Eigen::Vector3d gravityForce_N_ = Eigen::Vector3d::Zero();
};

} // namespace mrnav
