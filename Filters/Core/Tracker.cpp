#include "Tracker.h"

#include <cmath>
#include <stdexcept>

namespace mrnav {

TrackingFilter parseTrackingFilter(const std::string& name)
{
  if (name == "none")
    return TrackingFilter::FiniteDifference;
  if (name == "kalman")
    return TrackingFilter::Kalman;
  throw std::invalid_argument("unknown tracking filter '" + name + "' (none or kalman)");
}

std::string trackingFilterName(TrackingFilter filter)
{
  return filter == TrackingFilter::Kalman ? "kalman" : "none";
}

void TrackerConfig::validate() const
{
  const auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0)) {
      throw std::invalid_argument(std::string("TrackerConfig::") + name +
                                  " must be positive and finite, got " + std::to_string(value));
    }
  };
  positive(samplePeriod_s, "samplePeriod_s");
  positive(measurementNoise_m, "measurementNoise_m");
  positive(processNoise_m_per_s2, "processNoise_m_per_s2");
  positive(initialVelocitySpread_m_per_s, "initialVelocitySpread_m_per_s");
}

Tracker::Tracker(const TrackerConfig& config) : config_(config)
{
  config_.validate();
}

void Tracker::reset(const Eigen::Vector3d& releaseVelocity_m_per_s)
{
  started_ = false;
  release_m_per_s_ = releaseVelocity_m_per_s;
  estimate_ = TrackedState();
}

TrackedState Tracker::update(double time_s, const Eigen::Vector3d& measured_m)
{
  if (!started_) {
    started_ = true;
    previous_m_ = measured_m;
    estimate_.time_s = time_s;
    estimate_.position_m = measured_m;
    estimate_.velocity_m_per_s = release_m_per_s_;
    const double sm = config_.measurementNoise_m, sv = config_.initialVelocitySpread_m_per_s;
    covariance_ << sm * sm, 0.0, 0.0, sv * sv;
    return estimate_;
  }
  const double period = config_.samplePeriod_s;
  double h = time_s - estimate_.time_s;
  // One sample apart: exactly T_p, so that the simulated clock's counted
  // times give the finite difference over T_p itself.
  if (std::abs(h - period) <= 1e-6 * period)
    h = period;
  if (!(h > 0.0))
    return estimate_; // a repeated or out-of-order time: nothing new

  if (config_.filter == TrackingFilter::FiniteDifference) {
    estimate_.velocity_m_per_s = Eigen::Vector3d((measured_m - previous_m_) / h);
    estimate_.position_m = measured_m;
  } else {
    // Predict.
    Eigen::Matrix2d f;
    f << 1.0, h, 0.0, 1.0;
    const double a2 = config_.processNoise_m_per_s2 * config_.processNoise_m_per_s2;
    const double h2 = h * h;
    Eigen::Matrix2d q;
    q << 0.25 * h2 * h2, 0.5 * h2 * h, 0.5 * h2 * h, h2;
    const Eigen::Matrix2d predicted = f * covariance_ * f.transpose() + a2 * q;
    const Eigen::Vector3d position = estimate_.position_m + h * estimate_.velocity_m_per_s;
    // Update with the measurement of the position.
    const double r = config_.measurementNoise_m * config_.measurementNoise_m;
    const double innovationVariance = predicted(0, 0) + r;
    const Eigen::Vector2d gain = predicted.col(0) / innovationVariance;
    const Eigen::Vector3d innovation = measured_m - position;
    estimate_.position_m = position + gain(0) * innovation;
    estimate_.velocity_m_per_s += gain(1) * innovation;
    Eigen::Matrix2d i = Eigen::Matrix2d::Identity();
    i.col(0) -= gain;
    covariance_ = i * predicted;
    covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval(); // keep it symmetric
  }
  previous_m_ = measured_m;
  estimate_.time_s = time_s;
  return estimate_;
}

} // namespace mrnav
