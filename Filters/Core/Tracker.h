#pragma once

// The tracker: the sphere's position and velocity from noisy tracked
// positions, the same way on the simulated clock and on the wall clock.
//
// FiniteDifference (the default, what a position tracker gives): the
// position is the measurement, the velocity the difference of consecutive
// measurements over the time between them (exactly T_p when they are one
// sample apart); the first velocity is the release velocity.
//
// Kalman: a constant-velocity Kalman filter per axis, state (p, v),
//   x_k = F x_{k−1} + w,  F = [1 h; 0 1],  Q = σ_a² [h⁴/4 h³/2; h³/2 h²],
//   z_k = p_k + n,        R = σ_m²,
// with h the time since the previous measurement (a dropped sample widens
// the prediction instead of being mistaken for a jump). σ_a (processNoise)
// is the sphere's unmodelled acceleration between samples: its speed changes
// by ~10 mm/s over a second at release, and v²K ≈ 0.02 m/s² in a 5 mm bend
// at 10 mm/s, hence the default 0.02 m/s². σ_m is the tracking noise. The
// three axes share F, Q and R, so one 2×2 covariance serves them all. The
// filter starts at the first measurement with the release velocity, P₀ =
// diag(σ_m², σ_v²). Both estimates refer to the measurement's own time: the
// tracker does not extrapolate over the latency.

#include <Eigen/Core>

#include <string>

namespace mrnav {

enum class TrackingFilter
{
  FiniteDifference,
  Kalman
};

/// "none" (finite difference) | "kalman".
TrackingFilter parseTrackingFilter(const std::string& name);
std::string trackingFilterName(TrackingFilter filter);

struct TrackerConfig
{
  TrackingFilter filter = TrackingFilter::FiniteDifference;
  double samplePeriod_s = 0.1;                 ///< T_p, the nominal time between measurements [s]
  double measurementNoise_m = 0.1e-3;          ///< σ_m [m] (Kalman)
  double processNoise_m_per_s2 = 0.02;         ///< σ_a [m/s²] (Kalman)
  double initialVelocitySpread_m_per_s = 0.01; ///< σ_v of the release velocity [m/s] (Kalman)

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct TrackedState
{
  double time_s = 0.0; ///< of the measurement the estimate refers to
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
};

class Tracker
{
public:
  explicit Tracker(const TrackerConfig& config);

  /// Forget the past; the sphere is released with releaseVelocity_m_per_s.
  void reset(const Eigen::Vector3d& releaseVelocity_m_per_s);
  /// A measurement taken at time_s (times must increase).
  TrackedState update(double time_s, const Eigen::Vector3d& measured_m);

  bool started() const { return started_; }
  const TrackedState& estimate() const { return estimate_; }
  const TrackerConfig& config() const { return config_; }

private:
  TrackerConfig config_;
  bool started_ = false;
  Eigen::Vector3d release_m_per_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_m_ = Eigen::Vector3d::Zero();
  TrackedState estimate_;
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero(); // per axis, shared (Kalman)
};

} // namespace mrnav
