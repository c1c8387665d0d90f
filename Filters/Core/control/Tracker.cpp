#include "Tracker.h"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace mrnav {

TrackingFilter parseTrackingFilter(const std::string& name)
{
  return parseNamed(kTrackingFilterNames, name, "tracking filter");
}

std::string trackingFilterName(TrackingFilter filter)
{
  return namedEntry(kTrackingFilterNames, filter, "tracking filter").name;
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
  const auto nonNegative = [](double value, const char* name) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      throw std::invalid_argument(std::string("TrackerConfig::") + name +
                                  " must be non-negative and finite, got " + std::to_string(value));
    }
  };
  nonNegative(biasProcessNoise_m_per_s2, "biasProcessNoise_m_per_s2");
  nonNegative(initialBiasSpread_m_per_s, "initialBiasSpread_m_per_s");
  nonNegative(flowSpeedUncertainty, "flowSpeedUncertainty");
  nonNegative(flowBiasProcessNoise_per_s, "flowBiasProcessNoise_per_s");
  nonNegative(initialFlowBiasSpread, "initialFlowBiasSpread");
  nonNegative(forceUncertainty, "forceUncertainty");
  nonNegative(innovationGate, "innovationGate");
  if (maxConsecutiveRejections < 0) {
    throw std::invalid_argument("TrackerConfig::maxConsecutiveRejections must be >= 0");
  }
}

Eigen::Matrix<double, 6, 6> kalmanProcessNoise(const TrackerConfig& config,
                                               const ExpectedMotion* input,
                                               double h)
{
  using Matrix3 = Eigen::Matrix3d;
  // Densities of continuous white noise, each from its RMS over the
  // reference period: q = σ² τ.
  const double tau = kProcessNoiseReferencePeriod_s;
  Matrix3 drive = Matrix3::Identity(); // of the velocity, or of its bias [m²/s³]
  Matrix3 white = Matrix3::Zero();     // of the position [m²/s]
  if (input) {
    const Eigen::Vector3d& flow = input->flowVelocity_m_per_s;
    const Matrix3 flowFlow = flow * flow.transpose();
    const double sb = config.biasProcessNoise_m_per_s2, sf = config.flowBiasProcessNoise_per_s;
    drive = tau * (sb * sb * Matrix3::Identity() + sf * sf * flowFlow);
    const double kf = config.flowSpeedUncertainty;
    white = (kf * kf * tau) * flowFlow;
  } else {
    drive *= tau * config.processNoise_m_per_s2 * config.processNoise_m_per_s2;
  }
  // Integrated over the interval: per axis q [h³/3 h²/2; h²/2 h], and the
  // white velocity error's q h on the position.
  const double h2 = h * h;
  Eigen::Matrix<double, 6, 6> q;
  q.topLeftCorner<3, 3>() = (h2 * h / 3.0) * drive + h * white;
  q.topRightCorner<3, 3>() = (0.5 * h2) * drive;
  q.bottomLeftCorner<3, 3>() = (0.5 * h2) * drive;
  q.bottomRightCorner<3, 3>() = h * drive;
  return q;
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
  bias_m_per_s_.setZero();
  input_ = ExpectedMotion();
  inputSeen_ = false;
  rejected_ = 0;
  rejectedInARow_ = 0;
  lastInnovationSquared_ = 0.0;
  innovations_ = 0;
  innovationSquaredSum_ = 0.0;
}

TrackedState Tracker::update(double time_s,
                             const Eigen::Vector3d& measured_m,
                             const std::optional<ExpectedMotion>& expected)
{
  if (!started_) {
    started_ = true;
    previous_m_ = measured_m;
    estimate_.time_s = time_s;
    estimate_.position_m = measured_m;
    estimate_.velocity_m_per_s = release_m_per_s_;
    const double sm = config_.measurementNoise_m, sv = config_.initialVelocitySpread_m_per_s;
    covariance_.setZero();
    covariance_.topLeftCorner<3, 3>().diagonal().setConstant(sm * sm);
    covariance_.bottomRightCorner<3, 3>().diagonal().setConstant(sv * sv);
    bias_m_per_s_ = release_m_per_s_; // no input has acted: the bias is the velocity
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
    using Matrix3 = Eigen::Matrix3d;
    if (expected) {
      if (!inputSeen_) {
        // The first command: the release velocity is gone within
        // milliseconds, what remains is the command model's bias.
        inputSeen_ = true;
        bias_m_per_s_.setZero();
        const double sb = config_.initialBiasSpread_m_per_s;
        const double sf = config_.initialFlowBiasSpread;
        const Eigen::Vector3d& flow = expected->flowVelocity_m_per_s;
        covariance_.topRightCorner<3, 3>().setZero();
        covariance_.bottomLeftCorner<3, 3>().setZero();
        const Eigen::Vector3d& force = expected->forceVelocity_m_per_s;
        const double km = config_.forceUncertainty;
        covariance_.bottomRightCorner<3, 3>() = sb * sb * Matrix3::Identity() +
                                                sf * sf * flow * flow.transpose() +
                                                km * km * force * force.transpose();
      } else {
        // The force's share of the bias follows the command.
        const Eigen::Vector3d change =
          expected->forceVelocity_m_per_s - input_.forceVelocity_m_per_s;
        const double km = config_.forceUncertainty;
        covariance_.bottomRightCorner<3, 3>() += km * km * change * change.transpose();
      }
      input_ = *expected;
    }
    // Predict: p⁻ = p + h (u + b), b⁻ = b; F = [I + hG, hI; 0, I].
    Matrix6 f = Matrix6::Identity();
    f.topRightCorner<3, 3>().diagonal().setConstant(h);
    if (inputSeen_) {
      f.topLeftCorner<3, 3>() += h * input_.velocityGradient_per_s;
    }
    Matrix6 predicted = f * covariance_ * f.transpose() +
                        kalmanProcessNoise(config_, inputSeen_ ? &input_ : nullptr, h);
    const Eigen::Vector3d position =
      estimate_.position_m + h * (input_.velocity_m_per_s + bias_m_per_s_);
    // Update with the measurement of the position (H = [I 0]).
    const double r = config_.measurementNoise_m * config_.measurementNoise_m;
    Matrix3 innovationCovariance = predicted.topLeftCorner<3, 3>() + r * Matrix3::Identity();
    Matrix3 inverseInnovation = innovationCovariance.inverse();
    const Eigen::Vector3d innovation = measured_m - position;
    lastInnovationSquared_ = innovation.dot(inverseInnovation * innovation);
    if (config_.innovationGate > 0.0 && lastInnovationSquared_ > config_.innovationGate) {
      if (rejectedInARow_ < config_.maxConsecutiveRejections) {
        // An outlier: the prediction stands, its spread grown by a period.
        ++rejected_;
        ++rejectedInARow_;
        estimate_.position_m = position;
        estimate_.velocity_m_per_s = input_.velocity_m_per_s + bias_m_per_s_;
        covariance_ = predicted;
        estimate_.time_s = time_s;
        return estimate_;
      }
      // Too many in a row: the sphere has moved, or the model is wrong.
      // The prediction's spread widens to the jump, so the filter takes it.
      predicted.topLeftCorner<3, 3>() += innovation.squaredNorm() * Matrix3::Identity();
      innovationCovariance = predicted.topLeftCorner<3, 3>() + r * Matrix3::Identity();
      inverseInnovation = innovationCovariance.inverse();
    }
    if (rejectedInARow_ == 0) {
      // The statistic of the measurements used as they came: outliers and
      // the jump taken after them would swamp it.
      ++innovations_;
      innovationSquaredSum_ += lastInnovationSquared_;
    }
    rejectedInARow_ = 0;
    const Eigen::Matrix<double, 6, 3> gain = predicted.leftCols<3>() * inverseInnovation;
    const Eigen::Matrix<double, 6, 1> correction = gain * innovation;
    estimate_.position_m = position + correction.head<3>();
    bias_m_per_s_ += correction.tail<3>();
    estimate_.velocity_m_per_s = input_.velocity_m_per_s + bias_m_per_s_;
    Matrix6 i = Matrix6::Identity();
    i.leftCols<3>() -= gain;
    covariance_ = i * predicted;
    covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval(); // keep it symmetric
  }
  previous_m_ = measured_m;
  estimate_.time_s = time_s;
  return estimate_;
}

} // namespace mrnav
