#pragma once

// What the components of a navigation share (DESIGN.md, "One loop, two
// clocks"): the path, the parameters with the gravity direction and the
// designed gains applied, the options of the run, the blood's radial
// profile, the curvature fit and the setpoint formula. The plant, the
// tracking sensor, the controller and the fixture monitor each take one; the
// offline run (NavigationSimulator.h) and the navigator (Navigator/) wire
// them to their clocks. Immutable once built, so runs on several threads may
// share one.

#include "CurvatureFit.h"
#include "FlowWaveform.h"
#include "ModelParameters.h"
#include "PathInterpolant.h"
#include "PidController.h"
#include "PlantMismatch.h"
#include "RadialVelocityProfile.h"
#include "Tracker.h"
#include "VelocitySetpoint.h"

#include <Eigen/Core>

#include <cstdint>
#include <functional>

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
  /// κ_m of the Kalman filter: the magnetic force's relative error, one σ
  /// (TrackerConfig::forceUncertainty) [1]
  double kalmanForceUncertainty = TrackerConfig().forceUncertainty;
};

/// Everything about a run that is not a model parameter (ModelParameters).
struct NavigationOptions
{
  FlowConditions flow;
  TrackingParameters tracking;
  /// What the plant of run() knows and the controller does not (none: the
  /// plant is the nominal model).
  PlantMismatch plantMismatch;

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
  /// Localise before moving (Kalman, an inertia-dominated sphere: the
  /// designed gains' inertial case, GainDesign.h): while the tracker's position spread
  /// is above this fraction of the corridor radius at the start, the
  /// controller holds the sphere with its feed-forward alone and the
  /// setpoint waits, at most maxLocalisation_s. 0: off. A sphere tracked
  /// with noise of the corridor's size would otherwise be steered at once
  /// towards where one noisy sample put it.
  double localisationSpreadFraction = 0.2;
  double maxLocalisation_s = 5.0; ///< [s]

  /// Controller choices beyond the model parameters.
  BumplessStart bumplessStart = BumplessStart::SeedIntegrator;
  AntiWindup antiWindup = AntiWindup::ConditionalIntegration;
  bool feedForward = true;
  double errorToForceMass_kg = 0.0; ///< m_e of PidController.h; 0: the sphere's mass

  /// Feed-forward and velocity setpoint from the tangent and the flow where
  /// the sphere is expected in the middle of the coming hold (see above);
  /// off: at the measured position and the sample time.
  bool feedForwardLookAhead = true;
  /// The disturbance observer's gain per sample, in [0, 1]; 0: off. The
  /// velocity the controller's own prediction of the sphere (its expected
  /// motion over the last sample period) does not explain is a force the
  /// model lacks (drift = d / c for a drag-dominated sphere); low-passed with
  /// this gain it is answered by the force that cancels it, c · drift, c the
  /// drag per unit slip at the setpoint. Off by default until it is judged
  /// on every test case (noise enters as √2 σ / T_p per sample).
  double disturbanceObserverGain = 0.0;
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

class NavigationModel
{
public:
  /// The path must outlive the model and carry the lumen radius. The
  /// gravity direction and (GainDesign::Plant) the designed gains are
  /// applied to the parameters here. Throws std::invalid_argument on bad
  /// parameters or options.
  NavigationModel(const PathInterpolant& path,
                  const ModelParameters& parameters,
                  NavigationOptions options = {});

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

} // namespace mrnav
