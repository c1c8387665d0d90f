#pragma once

// The tracker: the sphere's position and velocity from noisy tracked
// positions, the same way on the simulated clock and on the wall clock.
//
// FiniteDifference (the default, what a position tracker gives): the
// position is the measurement, the velocity the difference of consecutive
// measurements over the time between them (exactly T_p when they are one
// sample apart); the first velocity is the release velocity. It ignores any
// expected motion.
//
// Kalman: a Kalman filter with a known input. State x = (p, b) in 3-D: the
// position and a velocity bias b, the part of the sphere's velocity that
// the input u does not predict. The input is what the controller expects the
// sphere to do over the interval that ends at this measurement
// (ExpectedMotion, Controller.h): the plant is drag-dominated (the velocity
// relaxes to its steady slip in m/k ≈ 20 ms ≪ T_p), so over a period the
// sphere moves at the velocity the command in force produces, and the
// sphere's motion between samples, which is mostly the controller's own
// correction, is known to the filter instead of being noise to it:
//   p_k = p_{k−1} + h (u + b_{k−1}) + w_p,   b_k = b_{k−1} + w_b,
//   z_k = p_k + n,  R = σ_m² I,
// with h the time since the previous measurement (a dropped sample widens
// the prediction instead of being mistaken for a jump). Linearised about the
// estimate, F = [I + h G, h I; 0, I], where G = ∂u/∂p is the input's
// velocityGradient: how the flow-carried velocity turns with the path (an
// error δs along a bend of curvature K turns the carried velocity u_f by
// K δs, which at u_f ≈ 60 mm/s and K ≈ 0.2 /mm is ~1 mm of sideways
// prediction error per period per mm of δs; with G the filter knows it).
// Process noise: continuous white noise, integrated over the interval h, so
// that the filter's tuning does not move with T_p (predicting over 2h is
// predicting twice over h, to round-off, where the input's velocity
// gradient G is zero; test_tracker_clock.cpp). Each noise
// is given by its RMS over the reference period τ = 0.1 s (the paper's
// update period; the numbers below were tuned at it): its density is
// q = σ² τ. With f = u_f the flow-carried velocity of the input:
//   bias drive      q_b [h³/3 I, h²/2 I; h²/2 I, h I], q_b = τ (σ_b² I +
//                   κ_fb² f fᵀ) (the along-flow bias drifts faster),
//   white input     κ_f² τ h f fᵀ on the position (the flow speed at the
//   error           sphere is uncertain: the profile's speed is taken at a
//                   radial position known only to the estimate's accuracy).
// (A piecewise-constant acceleration per interval, σ² [h⁴/4, h³/2; h³/2,
// h²], would tie the drift to T_p: at 10 ms the bias would drift a tenth
// as fast per second as at 0.1 s.)
// Across the flow the prediction is the command model's (exact in the
// simulator: 0.1 µm per period measured), so the filter averages the
// position over many samples there; along the flow it trusts the
// measurements more. Both estimates refer to the measurement's own time: the
// tracker does not extrapolate over the latency. The estimate's velocity is
// u + b, the mean velocity over the interval just ended (what the finite
// difference measures, which the gains of GainDesign.h assume).
//
// Inertia. A heavy sphere (the controller's gains designed for its inertia,
// GainDesign.h: a 3 mm steel sphere has m/k ≈ 2 s) is not drag-dominated
// over a period: its velocity lags the command by seconds, and the steady
// slips of a noisy command sequence average to another velocity than the
// sphere's, which feels the mean force. With such an input (ExpectedMotion::
// inertia) the filter carries the velocity as a state, (p, v, b), v relaxing
// towards the steady velocity of the known force with the drag linearised
// at the filter's own velocity, b that steady velocity's bias
// (InertialMotion.h), and an acceleration noise σ_ai for what changes within
// an interval. The estimate's velocity is then v at the measurement's time.
// The lab's semicircle with 1 mm tracking noise: RMS deviation 0.17 mm at
// 100 ms updates and 0.16 mm at 10 ms (with the finite difference 0.92 and
// 0.85 mm, on the wall), NIS 2.97 (test_gain_design.cpp); σ_ai 1e-4, 3e-4,
// 1e-3 m/s²: 0.169/0.152, 0.171/0.157, 0.183/0.186 mm, the larger ones
// robust to what the model gets wrong (magnetisation −5 %: 0.18 mm).
//
// Start. The filter starts at the first measurement with the release
// velocity as its bias (no input has acted yet), P₀ = diag(σ_m² I, σ_v² I).
// The first update that carries an input restarts the bias at zero with
// spread σ_b0 (σ_b0² I + κ_fb0² f fᵀ): the release velocity is forgotten
// within milliseconds of the first command. An update without an input
// keeps the last input (zero before any): with no input ever the filter is
// the constant-velocity filter
//   x_k = F x_{k−1} + w,  F = [1 h; 0 1],  Q = σ_a² τ [h³/3 h²/2; h²/2 h]
// per axis, with σ_a (processNoise) the sphere's acceleration, RMS over τ. That filter's default
// 0.02 m/s² was reasoned for ~10 mm/s and a 5 mm bend (v²K), but flow-carried spheres move faster
// (measured on the S-curve phantom at 0.4 ml/s: up to 74 mm/s, period-mean accelerations median
// 0.04, 90th percentile 0.2, largest 0.9 m/s²), so it lags in the bends (RMS deviation 1.02 mm
// against 0.94 mm for the finite difference on that phantom with 1 mm noise, 16 seeds); and where
// it does not lag it cannot average the position without lagging the controller's corrections (lab
// scenario, straight: 0.57 against 0.51 mm). With an input σ_a is not used.
//
// Defaults (with an input) and why; measured RMS deviations are the lab
// scenario's (tests/core/test_tracker.cpp, 1 mm noise in a 1 mm corridor,
// 16 seeds; finite difference: straight 0.52, curved 0.80 mm).
// σ_b0 = 0.5 mm/s and σ_b = 3e-4 m/s²: what the command model may get wrong
// across the flow at the start and how fast that changes (~1 mm/s in 10 s);
// a larger error is learnt (a 1 mm/s one costs nothing after the first
// 10 s on a synthetic track, tests). They trade trusting the model
// against robustness to its errors. Straight / curved, with σ_b0 = 0.2, 0.5,
// 1, 5 mm/s: 0.41/0.48, 0.45/0.48, 0.47/0.50, 0.49/0.55 mm; with 1 mm/s
// injected into the expected velocity across the vessel 0.62/0.80,
// 0.50/0.58, 0.48/0.53, 0.49/0.55; with 2 mm/s 0.85/1.08, 0.61/0.78,
// 0.51/0.57, 0.49/0.55. So the default suits a model known to ~1 mm/s
// across the flow; on a scanner whose moment or net weight is known only to
// a few per cent (1 % of the weight the coils cancel is ~1.8 mm/s) choose
// σ_b0 of that size. κ_f = 0.3, κ_fb = 1 /s and κ_fb0 = 0.2: the flow speed
// at the sphere is known to tens of per cent (radial position, profile, flow
// rate). Curved / S-curve phantom (0.4 ml/s) with κ_f = 0.15, 0.3, 0.6:
// 0.53/0.78, 0.48/0.76, 0.50/0.78 mm; with κ_fb = 0.3, 1, 3 /s: 0.54/0.81,
// 0.48/0.76, 0.51/0.76 mm (straight 0.45 in all). Tracking noise σ_m as
// given.

#include "Drag.h"
#include "InertialMotion.h"
#include "ModelParameters.h"
#include "NamedValues.h"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace mrnav {

enum class TrackingFilter
{
  FiniteDifference,
  Kalman
};

/// "none" (finite difference) | "kalman".
inline constexpr NamedValue<TrackingFilter> kTrackingFilterNames[] = {
  { TrackingFilter::FiniteDifference, "none", "none" },
  { TrackingFilter::Kalman, "kalman", "kalman" },
};
TrackingFilter parseTrackingFilter(const std::string& name);
std::string trackingFilterName(TrackingFilter filter);

/// What the controller expects of the sphere over the interval from one
/// measurement to the next (the Kalman filter's input).
struct ExpectedMotion
{
  /// Mean velocity over the interval: the commands in force, each through
  /// the steady slip its force holds, plus the flow [m/s].
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  /// The flow-carried part of it (lag · u at the sphere) [m/s]: along it the
  /// prediction is less certain.
  Eigen::Vector3d flowVelocity_m_per_s = Eigen::Vector3d::Zero();
  /// The part of it the magnetic force makes (the slip it holds against
  /// the drag, linearised) [m/s]: a moment or a gradient a few per cent off
  /// the model's moves the sphere by that share of it.
  Eigen::Vector3d forceVelocity_m_per_s = Eigen::Vector3d::Zero();
  /// ∂velocity/∂position at the estimate [1/s]: how the expected velocity
  /// would differ had the sphere been elsewhere (the flow turning with the
  /// path).
  Eigen::Matrix3d velocityGradient_per_s = Eigen::Matrix3d::Zero();
  /// An inertia-dominated sphere (the controller's gains designed for its
  /// inertia, GainDesign.h): what the filter needs to carry the velocity as
  /// a state of its own (InertialMotion.h); velocity_m_per_s is then not
  /// used. None: drag-dominated.
  struct Inertia
  {
    double mass_kg = 0.0; ///< the sphere's, with the added mass where that is on
    /// The known force over the interval: the commands in force (their
    /// magnetic force, averaged over it), the net weight and the fluid's [N].
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
    DragModel drag;          ///< the drag law, linearised at the filter's own velocity
    double wall_m = kNoWall; ///< the vessel radius for the wall factor [m]
  };
  std::optional<Inertia> inertia;
  bool inertial() const { return inertia.has_value(); }
};

/// The period over which the process noises' RMS values are given: a white
/// noise of density q has RMS √(q/τ) averaged over τ [s].
inline constexpr double kProcessNoiseReferencePeriod_s = 0.1;

struct TrackerConfig
{
  TrackingFilter filter = TrackingFilter::FiniteDifference;
  /// T_p, the nominal time between measurements [s]
  double samplePeriod_s = TimingParameters().samplePeriod_s;
  double measurementNoise_m = 0.1e-3; ///< σ_m [m] (Kalman)
  /// σ_a, without an input [m/s², RMS over kProcessNoiseReferencePeriod_s] (Kalman)
  double processNoise_m_per_s2 = 0.02;
  double initialVelocitySpread_m_per_s = 0.01; ///< σ_v of the release velocity [m/s] (Kalman)
  /// With an input (Kalman; zero turns a term off; the drives and the
  /// white error are RMS over kProcessNoiseReferencePeriod_s):
  double biasProcessNoise_m_per_s2 = 3e-4;   ///< σ_b, drive of the velocity bias [m/s²]
  double initialBiasSpread_m_per_s = 0.5e-3; ///< σ_b0, bias at the first input [m/s]
  double flowSpeedUncertainty = 0.3;         ///< κ_f, white error of the flow part [1]
  double flowBiasProcessNoise_per_s = 1.0;   ///< κ_fb, drive of the along-flow bias [1/s]
  double initialFlowBiasSpread = 0.2;        ///< κ_fb0, along-flow bias at the first input [1]
  /// κ_m, the relative error of the magnetic force (moment times gradient),
  /// one σ [1]: the bias holds κ_m² g gᵀ of it at the first input (g the
  /// input's forceVelocity), and as the command changes, the bias changes
  /// with it: κ_m² Δg Δgᵀ at each change of the command (an approximation:
  /// the change ε Δg is as correlated with the bias as ε is; a state for ε
  /// would be exact). 0 (the default): the force model is
  /// trusted. Then a plant 3 % weaker than the model, held against gravity,
  /// gives innovations 1.7 times as large as the filter expects (mean NIS
  /// 8.3 for χ²₃'s 3; test_tracker_clock.cpp); with the uncertainty set's
  /// κ_m (PHYSICS.md: magnetisation and gradient each uniform within ±5 %,
  /// σ = 5 % · √(2/3) = 4.1 %) 2.4. It costs the exact plant a little: the
  /// lab scenario's RMS deviation 0.45 → 0.47 mm (straight).
  double forceUncertainty = 0.0;
  /// σ_ai, the acceleration of an inertia-dominated sphere that the model
  /// lacks within an interval [m/s², RMS over kProcessNoiseReferencePeriod_s]
  /// (Kalman with an inertial input; the bias takes what persists).
  double inertialAccelerationNoise_m_per_s2 = 3e-4;
  /// Innovation gate (Kalman): a measurement whose normalised innovation
  /// squared νᵀ S⁻¹ ν exceeds this is an outlier and is not used; the
  /// prediction stands. χ²₃ at 10⁻⁶: a consistent filter meets one in a
  /// million samples of Gaussian noise. 0: no gate.
  double innovationGate = 30.66;
  /// After this many outliers in a row the next measurement is taken
  /// whatever its innovation, with the covariance reset to the start's: the
  /// sphere has moved (or the model is wrong) rather than the tracker lied.
  int maxConsecutiveRejections = 3;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct TrackedState
{
  double time_s = 0.0; ///< of the measurement the estimate refers to
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  /// The Kalman filter's RMS position error per axis as it sees it,
  /// √(tr P_pp / 3) [m]; 0 for the finite difference (it keeps no spread).
  double positionSpread_m = 0.0;
};

/// The Kalman filter's continuous noise densities: the drive of the
/// velocity (without an input) or of its bias [m²/s³], and the white
/// velocity error on the position [m²/s].
struct KalmanNoiseDensities
{
  Eigen::Matrix3d drive = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d white = Eigen::Matrix3d::Zero();
};
KalmanNoiseDensities kalmanNoiseDensities(const TrackerConfig& config, const ExpectedMotion* input);

/// The Kalman filter's process noise over an interval of h seconds, on
/// (position, velocity or bias): with the input `input` (the flow's terms),
/// or without any (null: the constant-velocity filter's).
Eigen::Matrix<double, 6, 6> kalmanProcessNoise(const TrackerConfig& config,
                                               const ExpectedMotion* input,
                                               double h);

class Tracker
{
public:
  explicit Tracker(const TrackerConfig& config);

  /// Forget the past; the sphere is released with releaseVelocity_m_per_s.
  void reset(const Eigen::Vector3d& releaseVelocity_m_per_s);
  /// A measurement taken at time_s (times must increase), with what the
  /// controller expected of the interval that ends here (the previous
  /// command's Controller::expectedMotion()); none: the last one is kept.
  /// FiniteDifference ignores it.
  TrackedState update(double time_s,
                      const Eigen::Vector3d& measured_m,
                      const std::optional<ExpectedMotion>& expected = std::nullopt);

  bool started() const { return started_; }
  /// Measurements the innovation gate rejected since reset().
  int rejectedMeasurements() const { return rejected_; }
  /// The last update's normalised innovation squared (Kalman; 0 before).
  double lastInnovationSquared() const { return lastInnovationSquared_; }
  /// Innovations used as they came since reset() (Kalman: neither the
  /// start's measurement, nor the gate's outliers, nor the jump taken after
  /// them; 0 for FiniteDifference) and their mean normalised square: about 3 (the
  /// mean of χ²₃) when the filter's model of the noise is right, more when it
  /// is overconfident, less when too cautious.
  long innovations() const { return innovations_; }
  double meanInnovationSquared() const
  {
    return innovations_ > 0 ? innovationSquaredSum_ / static_cast<double>(innovations_) : 0.0;
  }
  const TrackedState& estimate() const { return estimate_; }
  const TrackerConfig& config() const { return config_; }

private:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;

  /// The measurement update of a state whose first three entries are the
  /// position, with the innovation gate (a rejected measurement leaves the
  /// prediction in state and covariance).
  template<int N>
  void correct(Eigen::Matrix<double, N, 1>& state,
               Eigen::Matrix<double, N, N>& covariance,
               const Eigen::Vector3d& measured);
  /// The first input of an inertia-dominated sphere: the constant-velocity
  /// filter's (p, v) become the inertial filter's, the bias starts at zero.
  void startInertial(const Matrix6& constantVelocity);
  void predictInertial(double h);

  TrackerConfig config_;
  bool started_ = false;
  Eigen::Vector3d release_m_per_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_m_ = Eigen::Vector3d::Zero();
  TrackedState estimate_;
  // Kalman: the bias, the input in force and the covariance of (p, b).
  Eigen::Vector3d bias_m_per_s_ = Eigen::Vector3d::Zero();
  ExpectedMotion input_;
  bool inputSeen_ = false;
  Matrix6 covariance_ = Matrix6::Zero();
  // Inertial (ExpectedMotion::inertial()): (p, v, b), b in bias_m_per_s_.
  bool inertial_ = false;
  Eigen::Vector3d velocity_m_per_s_ = Eigen::Vector3d::Zero();
  InertialMatrix inertialCovariance_ = InertialMatrix::Zero();
  int rejected_ = 0;
  int rejectedInARow_ = 0;
  double lastInnovationSquared_ = 0.0;
  long innovations_ = 0;
  double innovationSquaredSum_ = 0.0;
};

} // namespace mrnav
