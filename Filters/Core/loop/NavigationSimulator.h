#pragma once

// Closed-loop simulation of one navigation run along a vessel centre line
// (the core of MRNav Trajectory Simulator): tracking, setpoint, PID + feed-forward,
// gradient coils, sphere dynamics, blood flow and the vessel wall.
//
// Geometry. The path is a PathInterpolant in metres whose radius is the lumen
// radius R(s); travel goes from s = 0 (injection) to s = L (target). The
// corridor (the virtual fixture, for the sphere's centre) has radius
//   R_GC(s) = R(s) − r_s − safetyMargin            (or a caller's function),
// the region in which the centre keeps the sphere's surface safetyMargin off
// the wall. The centre can physically reach R(s) − r_s (wall contact).
//
// Blood. u = sign · u(ρ, t) · T(s): the radial profile (plug, Poiseuille or
// Womersley, RadialVelocityProfile.h) at the sphere's distance ρ from the
// centre line, along the local unit tangent T, sign +1 when blood flows with
// the travel and −1 against it. Where the sphere leaves the ends of the path
// the vessel is continued straight along the end tangent. The local fluid
// acceleration ∂u/∂t is passed to SphereDynamics (pressure-gradient force of
// pulsatile flow, up to ~1 mT/m equivalent in systole); the convective part
// of Du/Dt is neglected.
//
// Setpoint (what the controller tracks). A setpoint abscissa s_sp(t) starts
// at 0 and advances along the path at the speed setpoint,
//   ds_sp/dt = V(s_sp) = speedSetpoint(K(s_sp), R_GC(s_sp), r_s)   (VelocitySetpoint.h),
// integrated once per sample period with the midpoint rule and stopped at L.
// It waits for the sphere: it does not advance while it is more than
// maxSetpointLead_m ahead of the measured abscissa, so a sphere that cannot
// follow is not pulled across bends towards a far-away point. The setpoint
// seen by the controller is expressed at the sphere's measured projection
// s_m (closest centre-line point of the measured position), which makes the
// position error the lateral offset from the centre line plus the lag along
// the path, never a chord across a bend:
//   P_s = r(s_m) + (s_sp − s_m) T(s_m),   V_s = V(s_sp) T(s_a).
// The command is held for one update period, so the velocity setpoint and the
// feed-forward's blood velocity are taken where the sphere is expected in the
// middle of that hold: the tangent at s_a = s_m + V(s_sp)·(latency + delay to
// the next tick + ½ update period), and the blood velocity u(ρ_m) at that
// abscissa averaged over the hold (Simpson, 5 points; the waveform is taken
// as known, as an ECG-gated scanner would predict it). In drag-dominated
// motion the sphere's displacement over a hold is ∫u dt plus the slip the
// held force keeps, so the hold's mean flow is what the force must answer.
// Without this look-ahead a force held for 0.1 s lags the tangent in a bend
// and pushes the sphere outward by a few tenths of a millimetre (the paper's
// gains re-centre it only in seconds), and in pulsatile flow it lags the
// systolic surge (option feedForwardLookAhead turns it off).
// The measured velocity is the finite difference of consecutive measured
// positions over T_p (what a position tracker gives); the first one is the
// release velocity.
//
// Timing. Physics steps of dt (SphereDynamics, RK4); positions measured every
// T_p, each the true position `latency` seconds earlier (linear between
// physics steps) plus independent Gaussian noise of σ per axis; the
// controller updates at each measurement; its command reaches the coils at
// the next gradient update tick (multiples of the update period) and the
// coils ramp to it in ScannerSafety's coilRampTime_s (the slew limit, slower
// for steps that would stimulate nerves; all axes arriving together), then
// hold. Each physics step uses
// the exact mean of the coil waveform over the step. T_p and the update
// period must be integer multiples of dt.
//
// Speed. Per physics step: one RK4 step (four drag evaluations), two
// evaluations of the lumen geometry (at the step's predicted midpoint for the
// flow, at its end for the wall) from a local frame: foot point, r', r'', r'''
// and dR/ds at the last closest point, a third-order Taylor expansion in the
// abscissa offset, refreshed with PathInterpolant::closestPoint(point, hint)
// after frameRefreshDistance_m of travel, on leaving the frame's pchip piece
// (r'' jumps at the nodes) and at every sample; and for pulsatile flow a cubic
// Hermite lookup of Q(t) (or of the Womersley velocity at the sphere's radial
// position, with its radial slope, re-tabulated when the sphere moves by 2 %
// of R across the profile) in a table built once per sample period. Within a
// step the flow's spatial dependence is frozen at the step's predicted
// midpoint x + ½ dt v (second order; the sphere moves ≲ 20 µm per step), its
// time dependence follows the RK4 stages. Nothing is allocated per step.
// Measured (tests): halving dt moves the sampled path by < 1 nm; a 5 µm frame
// refresh instead of 100 µm by < 0.2 µm; the tables reproduce the exact
// profile to 3e-10 relative.
//
// Wall contact: after each step, a centre farther than R(s) − r_s from the
// centre line is projected back onto that tube and the outward normal
// velocity removed (inelastic, frictionless; contacts count the times the
// sphere comes into contact). The drag's wall factor sees at most λ = 0.9
// (the Haberman–Sayre factor diverges as the sphere plugs the vessel and
// would make the 0.1 ms step unstable). Corridor exits (ρ > R_GC) are
// recorded. The run ends at the target (abscissa ≥ L − targetTolerance_m), at
// the time limit, when the sphere falls behind (more than fallBehindDistance_m
// behind the setpoint, or the setpoint waiting for it for stallTimeout_s),
// when the setpoint stops (V = 0: corridor closed), or when the state becomes
// non-finite.
//
// Components (DESIGN.md, "One loop, two clocks"). A run is SimulatedLoop:
// Plant (dynamics, flow, wall), TrackingSensor (noise, latency), Tracker
// (position and velocity estimate: finite difference or Kalman), Controller
// (setpoint and PID + feed-forward), WaveformGenerator (update ticks, coil
// ramps) and FixtureMonitor (corridor, stop decisions), on a counted clock.
// The navigator (Navigator/RealtimeNavigator.h) runs the same components on
// the wall clock. NavigationModel.h holds what they share: the path, the
// parameters (with the gravity direction and designed gains applied), the
// flow profile, the curvature fit and the setpoint formula.
//
// Reproducibility: the noise is drawn from std::mt19937_64 with a Box–Muller
// transform written here (std::normal_distribution differs between standard
// libraries), so the same seed gives bit-identical results on one build.
// run() is const and keeps no state, so runs may proceed in parallel.

#include "NavigationModel.h"
#include "NavigationResult.h"

#include <cstdint>

namespace mrnav {

/// The offline run: the loop's components on a counted clock
/// (SimulatedLoop.h) over one model.
class NavigationSimulator
{
public:
  /// The path must outlive the simulator and carry the lumen radius.
  /// Throws std::invalid_argument on bad parameters or options.
  NavigationSimulator(const PathInterpolant& path,
                      const ModelParameters& parameters,
                      NavigationOptions options = {});
  explicit NavigationSimulator(NavigationModel model);

  /// One run with model().options().tracking.seed.
  NavigationResult run() const;
  /// One run with another noise seed (Monte Carlo members).
  NavigationResult run(std::uint64_t seed) const;
  /// One run with another noise seed and a plant of its own (an ensemble
  /// member: the controller stays nominal).
  NavigationResult run(std::uint64_t seed, const PlantMismatch& mismatch) const;

  const NavigationModel& model() const { return model_; }

private:
  NavigationModel model_;
};

/// Convenience: NavigationSimulator(path, parameters, options).run().
NavigationResult simulateNavigation(const PathInterpolant& path,
                                    const ModelParameters& parameters,
                                    const NavigationOptions& options = {});

} // namespace mrnav
