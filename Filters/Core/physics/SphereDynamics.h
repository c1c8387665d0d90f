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
//
// The step is latency bound: four stages in a chain, each |w| → k → force →
// the next stage's w. So the drag comes from DragKernel (Drag.h): the law's
// constants once, the wall terms (flow lag, Haberman–Sayre factor) once per
// vessel radius, and per stage only what depends on the slip. The Paper law
// without wall effect and Stokes step exactly as the textbook form did, bit
// for bit; for Schiller–Naumann and the finite-Re wall factor the first stage
// computes k (a tabulated power, one exp) and its Taylor expansion in the
// squared slip, which the three later stages use (within a few ulp of the
// full law), and the stages' updates are arranged for the shortest chain. A
// caller that steps repeatedly passes a Carry, and the expansion then serves
// the following steps too while the slip stays near it (the plant does so).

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

  /// What a caller that steps a sphere again and again can carry from one
  /// step to the next: the drag's wall terms of the last vessel radius and
  /// the drag's last expansion (DragKernel::Expansion), made anew when a
  /// step's first stage has moved by more than kReexpansionStep from it. With
  /// it, along a vessel of constant radius most steps never evaluate the drag
  /// law's power and exponential; the steps are the same as without, up to
  /// rounding (Paper law without wall effect and Stokes: bit for bit). Starts
  /// empty; a step given the carry of another model starts it afresh.
  struct Carry
  {
    struct Drag
    {
      DragKernel::WallTerms wall;
      DragKernel::Expansion expansion;
    };
    DragModel model; ///< whose drag it is (when filled)
    bool filled = false;
    Drag drag;
  };

  /// One RK4 step of length dt_s with the gradient held and a uniform flow.
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& gradient_T_per_m,
                   const LocalFlow& flow,
                   double dt_s) const
  {
    Carry::Drag drag;
    return integrate(
      state,
      gradient_T_per_m,
      [&flow](int, const Eigen::Vector3d&, double) -> const LocalFlow& { return flow; },
      dt_s,
      drag);
  }
  /// The same, carrying from step to step (see Carry).
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& gradient_T_per_m,
                   const LocalFlow& flow,
                   double dt_s,
                   Carry& carry) const
  {
    return integrate(
      state,
      gradient_T_per_m,
      [&flow](int, const Eigen::Vector3d&, double) -> const LocalFlow& { return flow; },
      dt_s,
      filled(carry));
  }

  /// One RK4 step in a flow that changes in time only (space frozen over the
  /// step): the flow at the step's start, middle (stages 2 and 3) and end.
  /// The same step as the callable form with a flowAt(x, t) that ignores x.
  SphereState step(const SphereState& state,
                   const Eigen::Vector3d& gradient_T_per_m,
                   const LocalFlow& start,
                   const LocalFlow& middle,
                   const LocalFlow& end,
                   double dt_s,
                   Carry& carry) const
  {
    return integrate(
      state,
      gradient_T_per_m,
      [&](int stage, const Eigen::Vector3d&, double) -> const LocalFlow& {
        return stage == 0 ? start : stage == 3 ? end : middle;
      },
      dt_s,
      filled(carry));
  }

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
    Carry::Drag drag;
    return integrate(
      state,
      gradient_T_per_m,
      [&flowAt](int, const Eigen::Vector3d& x, double t) -> LocalFlow { return flowAt(x, t); },
      dt_s,
      drag);
  }

private:
  static void requireValidStep(double dt_s);

  // dv/dt of one stage; magnetic = M V G of the step, wall = the drag's terms
  // of flow.vesselRadius_m. The operations and their order are those of
  // acceleration_m_per_s2 (force = M V G + drag + weight + fluid term, then
  // times 1/m_i), so that for the Paper and Stokes laws both give the same
  // bits. Algebraic: the model does not expand() (nothing called).
  template<bool Algebraic>
  Eigen::Vector3d stageAcceleration(const Eigen::Vector3d& velocity_m_per_s,
                                    const Eigen::Vector3d& magnetic_N,
                                    const LocalFlow& flow,
                                    const DragKernel::WallTerms& wall) const
  {
    const Eigen::Vector3d slip = velocity_m_per_s - wall.lag * flow.bloodVelocity_m_per_s;
    const double k = Algebraic ? drag_.algebraicPerUnitSlip(slip.squaredNorm(), wall)
                               : drag_.perUnitSlip(slip.squaredNorm(), wall);
    const Eigen::Vector3d force = magnetic_N + (-k) * slip + gravityForce_N_ +
                                  fluidAccelerationMass_kg_ * flow.bloodAcceleration_m_per_s2;
    return inverseInertialMass_per_kg_ * force;
  }

  // The wall terms follow the stage's vessel radius (the plant's steps keep
  // it, so they are computed once per step at most). Whether they changed.
  bool followRadius(DragKernel::WallTerms& wall, double vesselRadius_m) const
  {
    if (drag_.holds(wall, vesselRadius_m))
      return false;
    wall = drag_.wallTerms(vesselRadius_m);
    return true;
  }

  // A caller's carry, made this model's.
  Carry::Drag& filled(Carry& carry) const
  {
    if (!(carry.filled && drag_.isFor(carry.model))) {
      carry = Carry{};
      carry.model = drag_.model();
      carry.filled = true;
    }
    return carry.drag;
  }

  // Classical RK4; flowAt(stage, x, t) is the flow of stage 0..3.
  template<class StageFlow>
  SphereState integrate(const SphereState& state,
                        const Eigen::Vector3d& gradient_T_per_m,
                        const StageFlow& flowAt,
                        double dt_s,
                        Carry::Drag& drag) const
  {
    return drag_.expands() ? integrateExpanding(state, gradient_T_per_m, flowAt, dt_s, drag)
                           : integrateInOrder(state, gradient_T_per_m, flowAt, dt_s, drag.wall);
  }

  // RK4 for the laws whose k needs a power or an exponential: the later
  // stages take k from the first stage's expansion (DragKernel::Expansion),
  // and each stage's slip is formed as w' = B − (h k/m_i) w, B = v₀ +
  // h (M V G + weight + fluid term)/m_i − lag·u', so that three operations
  // (not eight) separate one stage's k from the next stage's |w|². The same
  // step as integrateInOrder up to rounding.
  template<class StageFlow>
  SphereState integrateExpanding(const SphereState& state,
                                 const Eigen::Vector3d& gradient_T_per_m,
                                 const StageFlow& flowAt,
                                 double dt_s,
                                 Carry::Drag& carry) const
  {
    requireValidStep(dt_s);
    const double half = 0.5 * dt_s;
    const double m = inverseInertialMass_per_kg_;
    const Eigen::Vector3d& x0 = state.position_m;
    const Eigen::Vector3d& v0 = state.velocity_m_per_s;
    const double t0 = state.time_s;
    const Eigen::Vector3d body = moment_A_m2_ * gradient_T_per_m + gravityForce_N_;
    // dv/dt without the drag, in a stage's flow.
    const auto withoutDrag = [&](const LocalFlow& f) -> Eigen::Vector3d {
      return m * (body + fluidAccelerationMass_kg_ * f.bloodAcceleration_m_per_s2);
    };
    DragKernel::WallTerms& wall = carry.wall;
    DragKernel::Expansion& expansion = carry.expansion;
    // A stage's flow of another radius: other wall terms, no expansion.
    const auto follow = [&](const LocalFlow& f) {
      if (followRadius(wall, f.vesselRadius_m))
        expansion.usable = false;
    };
    // k/m_i of a later stage: from the expansion, else computed.
    const auto laterStage = [&](double squaredSlip) {
      return m * drag_.perUnitSlipNear(squaredSlip, wall, expansion);
    };

    const auto& f1 = flowAt(0, x0, t0);
    follow(f1);
    const Eigen::Vector3d w1 = v0 - wall.lag * f1.bloodVelocity_m_per_s;
    const double y1 = w1.squaredNorm();
    double k1, step1;
    if (!DragKernel::expandedPerUnitSlip(y1, expansion, k1, step1) ||
        std::abs(step1) > DragKernel::kReexpansionStep) {
      k1 = drag_.perUnitSlip(y1, wall, expansion); // a new expansion, here
    }
    k1 *= m;
    const Eigen::Vector3d c1 = withoutDrag(f1);
    const Eigen::Vector3d a1 = c1 - k1 * w1;

    const Eigen::Vector3d x2 = x0 + half * v0;
    const Eigen::Vector3d v2 = v0 + half * a1;
    const auto& f2 = flowAt(1, x2, t0 + half);
    follow(f2);
    const Eigen::Vector3d w2 =
      ((v0 + half * c1) - wall.lag * f2.bloodVelocity_m_per_s) - (half * k1) * w1;
    const double k2 = laterStage(w2.squaredNorm());
    const Eigen::Vector3d c2 = withoutDrag(f2);
    const Eigen::Vector3d a2 = c2 - k2 * w2;

    const Eigen::Vector3d x3 = x0 + half * v2;
    const Eigen::Vector3d v3 = v0 + half * a2;
    const auto& f3 = flowAt(2, x3, t0 + half);
    follow(f3);
    const Eigen::Vector3d w3 =
      ((v0 + half * c2) - wall.lag * f3.bloodVelocity_m_per_s) - (half * k2) * w2;
    const double k3 = laterStage(w3.squaredNorm());
    const Eigen::Vector3d c3 = withoutDrag(f3);
    const Eigen::Vector3d a3 = c3 - k3 * w3;

    const Eigen::Vector3d x4 = x0 + dt_s * v3;
    const Eigen::Vector3d v4 = v0 + dt_s * a3;
    const auto& f4 = flowAt(3, x4, t0 + dt_s);
    follow(f4);
    const Eigen::Vector3d w4 =
      ((v0 + dt_s * c3) - wall.lag * f4.bloodVelocity_m_per_s) - (dt_s * k3) * w3;
    const double k4 = laterStage(w4.squaredNorm());
    const Eigen::Vector3d a4 = withoutDrag(f4) - k4 * w4;

    SphereState next;
    next.position_m = x0 + dt_s / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    next.velocity_m_per_s = v0 + dt_s / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    next.time_s = t0 + dt_s;
    return next;
  }

  // RK4 for the Paper law without wall effect and Stokes, with the
  // operations in acceleration_m_per_s2's order (bit for bit its steps).
  template<class StageFlow>
  SphereState integrateInOrder(const SphereState& state,
                               const Eigen::Vector3d& gradient_T_per_m,
                               const StageFlow& flowAt,
                               double dt_s,
                               DragKernel::WallTerms& carriedWall) const
  {
    requireValidStep(dt_s);
    DragKernel::WallTerms wall = carriedWall; // a local: kept in registers
    const double half = 0.5 * dt_s;
    const Eigen::Vector3d& x0 = state.position_m;
    const Eigen::Vector3d& v0 = state.velocity_m_per_s;
    const double t0 = state.time_s;
    const Eigen::Vector3d magnetic = moment_A_m2_ * gradient_T_per_m;

    const auto& f1 = flowAt(0, x0, t0);
    followRadius(wall, f1.vesselRadius_m);
    const Eigen::Vector3d a1 = stageAcceleration<true>(v0, magnetic, f1, wall);
    const Eigen::Vector3d x2 = x0 + half * v0;
    const Eigen::Vector3d v2 = v0 + half * a1;
    const auto& f2 = flowAt(1, x2, t0 + half);
    followRadius(wall, f2.vesselRadius_m);
    const Eigen::Vector3d a2 = stageAcceleration<true>(v2, magnetic, f2, wall);
    const Eigen::Vector3d x3 = x0 + half * v2;
    const Eigen::Vector3d v3 = v0 + half * a2;
    const auto& f3 = flowAt(2, x3, t0 + half);
    followRadius(wall, f3.vesselRadius_m);
    const Eigen::Vector3d a3 = stageAcceleration<true>(v3, magnetic, f3, wall);
    const Eigen::Vector3d x4 = x0 + dt_s * v3;
    const Eigen::Vector3d v4 = v0 + dt_s * a3;
    const auto& f4 = flowAt(3, x4, t0 + dt_s);
    followRadius(wall, f4.vesselRadius_m);
    const Eigen::Vector3d a4 = stageAcceleration<true>(v4, magnetic, f4, wall);

    carriedWall = wall;
    SphereState next;
    next.position_m = x0 + dt_s / 6.0 * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    next.velocity_m_per_s = v0 + dt_s / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    next.time_s = t0 + dt_s;
    return next;
  }

  DragKernel drag_;
  double moment_A_m2_ = 0.0;
  double inertialMass_kg_ = 0.0;
  double inverseInertialMass_per_kg_ = 0.0; ///< multiplies in the hot loop
  double fluidAccelerationMass_kg_ = 0.0;   ///< ρ_b V (1 + C_a)
  Eigen::Vector3d gravityForce_N_ = Eigen::Vector3d::Zero();
};

} // namespace mrnav
