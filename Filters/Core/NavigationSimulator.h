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
// The navigator (RealtimeNavigator.h) runs the same components on the wall
// clock. This class holds what they share: the path, the parameters (with
// the gravity direction and designed gains applied), the flow profile, the
// curvature fit and the setpoint formula.
//
// Reproducibility: the noise is drawn from std::mt19937_64 with a Box–Muller
// transform written here (std::normal_distribution differs between standard
// libraries), so the same seed gives bit-identical results on one build.
// run() is const and keeps no state, so runs may proceed in parallel.

#include "CurvatureFit.h"
#include "FlowWaveform.h"
#include "ModelParameters.h"
#include "PathInterpolant.h"
#include "PidController.h"
#include "RadialVelocityProfile.h"
#include "Tracker.h"
#include "VelocitySetpoint.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrnav {

enum class FlowDirection
{
  WithTravel,   ///< blood flows from the injection site towards the target
  AgainstTravel ///< the sphere travels upstream
};

/// A corridor narrower than this is closed [m]: the setpoint stops there. One
/// micrometre is far below any tracking precision; it keeps a corridor that is
/// zero up to rounding (3 − 2.9 − 0.1 mm) from crawling at 1e-13 of V0.
constexpr double kClosedCorridor_m = 1e-6;

/// The blood flow of a run.
struct FlowConditions
{
  FlowWaveform waveform = FlowWaveform::constant(); ///< Q(t) [m³/s]; default 1 ml/s
  RadialProfileKind profile = RadialProfileKind::Poiseuille;
  FlowDirection direction = FlowDirection::WithTravel;
  int womersleyHarmonics = RadialVelocityProfile::kDefaultHarmonics;
  double timeOffset_s = 0.0; ///< cardiac phase at t = 0: the run sees Q(t + offset) [s]
};

/// The blood's velocity from the exact radial profile at distance rho_m from
/// the centre line of a lumen of radius vesselRadius_m, along the unit
/// tangent, at t_s, with the flow's direction and cardiac phase [m/s]. The
/// one definition the plant, the controller and the recorded rows use.
inline Eigen::Vector3d exactBloodVelocity(const RadialVelocityProfile& profile,
                                          const FlowConditions& flow,
                                          double rho_m,
                                          double vesselRadius_m,
                                          const Eigen::Vector3d& tangent,
                                          double t_s)
{
  const double sign = flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0;
  const double speed =
    profile.axialVelocity_m_per_s(rho_m, vesselRadius_m, t_s + flow.timeOffset_s);
  return (sign * speed) * tangent;
}

/// The Kalman filter's measurement noise is never taken below this [m]:
/// a noise-free simulation would otherwise make it trust one sample fully.
constexpr double kMinKalmanMeasurementNoise_m = 0.05e-3;

/// The position tracking: the sensor (noise, latency) and the tracker that
/// estimates position and velocity from it (Tracker.h).
struct TrackingParameters
{
  double noise_m = 0.0;   ///< σ of the Gaussian measurement noise, per axis [m]
  double latency_s = 0.0; ///< age of each measurement when the controller gets it [s]
  std::uint64_t seed = 0; ///< std::mt19937_64 seed of the noise
  TrackingFilter filter = TrackingFilter::FiniteDifference;
  /// σ_m of the Kalman filter [m]; 0: noise_m, but at least
  /// kMinKalmanMeasurementNoise_m.
  double kalmanMeasurementNoise_m = 0.0;
  /// σ_a of the Kalman filter [m/s²]
  double kalmanProcessNoise_m_per_s2 = TrackerConfig().processNoise_m_per_s2;
};

/// Everything about a run that is not a model parameter (ModelParameters).
struct NavigationOptions
{
  FlowConditions flow;
  TrackingParameters tracking;

  /// Corridor radius R_GC = R − r_s − safetyMargin_m unless corridorRadius_m
  /// is set [m]. corridorRadius_m(s) is sampled at each frame refresh.
  double safetyMargin_m = 0.0;
  std::function<double(double abscissa_m)> corridorRadius_m;

  /// Gravity direction in LPS (normalised here, magnitude g0); zero keeps
  /// ModelParameters::gravity.acceleration_m_per_s2. The preset decides
  /// whether gravity is on at all.
  Eigen::Vector3d gravityDirection = Eigen::Vector3d::Zero();

  /// Width of the C² fit that the curvature K(s) of the setpoint and of the
  /// samples comes from (CurvatureFit.h) [m]; 0: defaultCurvatureWidth_m.
  double curvatureWidth_m = 0.0;

  double timeLimit_s = 120.0;        ///< simulated time at most [s]
  double targetTolerance_m = 0.5e-3; ///< reached when s ≥ L − tolerance [m]
  /// Release velocity along T(0) [m/s] (0: released at rest by the catheter).
  double initialSpeed_m_per_s = 0.0;
  /// Start offset from r(0) [m] (e.g. lateral, to test re-centring).
  Eigen::Vector3d initialOffset_m = Eigen::Vector3d::Zero();

  double maxSetpointLead_m = 5e-3;     ///< the setpoint waits beyond this lead [m]
  double fallBehindDistance_m = 20e-3; ///< lag that ends the run [m]
  double stallTimeout_s = 5.0;         ///< setpoint waiting this long ends the run [s]

  /// Controller choices beyond the model parameters.
  BumplessStart bumplessStart = BumplessStart::SeedIntegrator;
  AntiWindup antiWindup = AntiWindup::ConditionalIntegration;
  bool feedForward = true;
  double errorToForceMass_kg = 0.0; ///< m_e of PidController.h; 0: the sphere's mass

  /// Feed-forward and velocity setpoint from the tangent and the flow where
  /// the sphere is expected in the middle of the coming hold (see above);
  /// off: at the measured position and the sample time.
  bool feedForwardLookAhead = true;
  /// The coils carry the first command at the release (t = 0) instead of
  /// ramping up from zero then (which lets the sphere drop ~35 µm under
  /// gravity during the 0.18 ms ramp to 35.5 mT/m).
  bool coilsStartAtFirstCommand = true;
  bool fluidAcceleration = true;          ///< pass ∂u/∂t of pulsatile flow to the dynamics
  double frameRefreshDistance_m = 100e-6; ///< local lumen frame refreshed after this travel [m]
  /// Node spacing of the per-sample Q(t) table (plug, Poiseuille) [s]. The
  /// table is a cubic Hermite interpolant of the waveform's own values and
  /// slopes; its error is where a waveform knot falls between two nodes
  /// (~1e-4 of Q at 1 ms for the template waveforms).
  double flowTableStep_s = 1e-3;
  /// Node spacing of the Womersley table at the sphere's radius [s]. Its
  /// input is a trigonometric polynomial (64 harmonics, coefficients falling
  /// as n⁻³), for which Hermite interpolation at 2.5 ms errs by ~1e-6 of the
  /// velocity at 70 bpm.
  double womersleyTableStep_s = 2.5e-3;
  /// Dense trajectory: one point every this many physics steps (0: none).
  int trajectoryDecimation = 10;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// One row per controller sample: the columns of timeseries.csv (CLI.md) in SI.
struct NavigationSample
{
  double time_s = 0.0;
  double abscissa_m = 0.0;                                      ///< sphere's projection on the path
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();         ///< true centre
  Eigen::Vector3d measuredPosition_m = Eigen::Vector3d::Zero(); ///< what the controller got
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double speed_m_per_s = 0.0;         ///< v · T, signed along travel
  double setpointAbscissa_m = 0.0;    ///< s_sp
  double setpointSpeed_m_per_s = 0.0; ///< V(s_sp)
  double bloodSpeed_m_per_s = 0.0;    ///< u · T at the sphere; < 0 against travel
  double deviation_m = 0.0;           ///< centre to centre line
  double vesselRadius_m = 0.0;        ///< R at the sphere's abscissa
  double corridorRadius_m = 0.0;      ///< R_GC there
  double curvature_per_m = 0.0;       ///< K at the sphere's abscissa (of the C² fit)
  double flowRate_m3_per_s = 0.0;     ///< Q(t) (unsigned, as the waveform)
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< command of this update
  Eigen::Vector3d magneticForce_N = Eigen::Vector3d::Zero();  ///< M V G of the command
  Eigen::Vector3d dragForce_N = Eigen::Vector3d::Zero();      ///< on the sphere, now
  double reynolds = 0.0;                                      ///< particle Re of the slip
  bool insideCorridor = true;
  bool saturated = false;   ///< the command was clamped at G_max
  bool wallContact = false; ///< the sphere touches the wall
};

/// The dense physics trajectory, decimated (NavigationOptions::trajectoryDecimation).
struct TrajectoryPoint
{
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  double abscissa_m = 0.0;
  double deviation_m = 0.0;
  Eigen::Vector3d gradient_T_per_m = Eigen::Vector3d::Zero(); ///< what the coils carry
  Eigen::Vector3d magneticForce_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d dragForce_N = Eigen::Vector3d::Zero();
  double reynolds = 0.0;
  bool insideCorridor = true;
};

enum class TerminationReason
{
  ReachedTarget,
  TimeLimit,
  FellBehind,      ///< too far behind the setpoint, or the setpoint waited too long
  SetpointStalled, ///< V(s_sp) = 0: the corridor closes (or the formula says stop)
  NonFinite,       ///< the state stopped being finite (a bug or absurd parameters)
  // The navigator's stops (RealtimeNavigator.h); the offline run never ends so.
  TrackingLoss, ///< no tracked position for more than 2·T_p
  CorridorExit, ///< the tracked sphere left the corridor
  Disconnect,   ///< the scanner link dropped
  Abort,        ///< the operator aborted (or Ctrl-C)
  Interlock,    ///< a command failed the safety verdict: it was not sent
  RefusedStart  ///< the first tracked position is not in the corridor at the path's start
};

/// "reached-target" | "time-limit" | "fell-behind" | "setpoint-stalled" |
/// "non-finite" | "tracking-loss" | "corridor-exit" | "disconnect" | "abort" |
/// "interlock" | "refused-start".
std::string terminationReasonName(TerminationReason reason);

struct NavigationSummary
{
  bool reachedTarget = false;
  std::optional<double> transitTime_s; ///< when the target was reached
  TerminationReason termination = TerminationReason::TimeLimit;
  std::string message; ///< one line saying why the run ended
  double simulatedTime_s = 0.0;
  double pathLength_m = 0.0;
  double finalAbscissa_m = 0.0;
  double finalLag_m = 0.0; ///< s_sp − s at the end

  double maxDeviation_m = 0.0; ///< over physics steps
  double rmsDeviation_m = 0.0; ///< over physics steps (time average)

  int corridorViolations = 0; ///< exits from the corridor
  std::optional<double> firstViolationTime_s;
  std::optional<double> firstViolationAbscissa_m;
  double timeOutsideCorridor_s = 0.0;

  int wallContacts = 0; ///< times the sphere came into contact with the wall
  double wallContactTime_s = 0.0;

  Eigen::Vector3d maxAbsGradient_T_per_m = Eigen::Vector3d::Zero(); ///< of the commands
  double maxGradientNorm_T_per_m = 0.0;
  double saturationFraction = 0.0; ///< share of controller updates clamped at G_max
  double slewLimitedFraction = 0.0;
  /// The run failed while the command was clamped at G_max in at least half
  /// of the updates of its last stallTimeout_s: the scanner is too weak for
  /// the flow (or gravity) there.
  bool saturationLimited = false;

  std::size_t physicsSteps = 0;
  std::size_t controllerUpdates = 0;
};

struct NavigationResult
{
  std::vector<NavigationSample> samples;
  std::vector<TrajectoryPoint> trajectory;
  NavigationSummary summary;
};

class NavigationSimulator
{
public:
  /// The path must outlive the simulator and carry the lumen radius.
  /// Throws std::invalid_argument on bad parameters or options.
  NavigationSimulator(const PathInterpolant& path,
                      const ModelParameters& parameters,
                      NavigationOptions options = {});

  /// One run with options().tracking.seed.
  NavigationResult run() const;
  /// One run with another noise seed (Monte Carlo members).
  NavigationResult run(std::uint64_t seed) const;

  /// R_GC(s) as the run uses it [m].
  double corridorRadius_m(double abscissa_m) const;
  /// V(s) and whether the formula asked for a stop (corridor closed).
  SpeedSetpoint speedSetpointAt(double abscissa_m) const;

  const ModelParameters& parameters() const { return parameters_; }
  const NavigationOptions& options() const { return options_; }
  const PathInterpolant& path() const { return path_; }
  const RadialVelocityProfile& profile() const { return profile_; }
  /// K(s) and τ(s) as the run uses them: from a C² fit, not from pchip.
  const CurvatureFit& curvature() const { return curvature_; }
  /// The PID configuration the run's controller uses.
  const PidControllerConfig& controllerConfig() const { return controllerConfig_; }
  /// T_p and the gradient update period in physics steps.
  long stepsPerSample() const { return stepsPerSample_; }
  long stepsPerUpdate() const { return stepsPerUpdate_; }
  /// The wall radius the drag's wall factor sees at a lumen radius: at least
  /// r_s / 0.9 (Haberman–Sayre diverges as the sphere plugs the vessel).
  double dragRadius_m(double vesselRadius_m) const;

private:
  const PathInterpolant& path_;
  ModelParameters parameters_; ///< with the gravity direction applied
  NavigationOptions options_;
  RadialVelocityProfile profile_;
  PidControllerConfig controllerConfig_;
  CurvatureFit curvature_;
  long stepsPerSample_ = 0;
  long stepsPerUpdate_ = 0;
};

/// Convenience: NavigationSimulator(path, parameters, options).run().
NavigationResult simulateNavigation(const PathInterpolant& path,
                                    const ModelParameters& parameters,
                                    const NavigationOptions& options = {});

} // namespace mrnav
