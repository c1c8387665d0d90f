#include "Tracker.h"

#include <Eigen/LU>

#include <algorithm>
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
  nonNegative(inertialAccelerationNoise_m_per_s2, "inertialAccelerationNoise_m_per_s2");
  nonNegative(innovationGate, "innovationGate");
  if (maxConsecutiveRejections < 0) {
    throw std::invalid_argument("TrackerConfig::maxConsecutiveRejections must be >= 0");
  }
}

KalmanNoiseDensities kalmanNoiseDensities(const TrackerConfig& config, const ExpectedMotion* input)
{
  using Matrix3 = Eigen::Matrix3d;
  // Densities of continuous white noise, each from its RMS over the
  // reference period: q = σ² τ.
  const double tau = kProcessNoiseReferencePeriod_s;
  KalmanNoiseDensities q;
  if (input) {
    const Eigen::Vector3d& flow = input->flowVelocity_m_per_s;
    const Matrix3 flowFlow = flow * flow.transpose();
    const double sb = config.biasProcessNoise_m_per_s2, sf = config.flowBiasProcessNoise_per_s;
    q.drive = tau * (sb * sb * Matrix3::Identity() + sf * sf * flowFlow);
    const double kf = config.flowSpeedUncertainty;
    q.white = (kf * kf * tau) * flowFlow;
  } else {
    q.drive =
      Matrix3::Identity() * (tau * config.processNoise_m_per_s2 * config.processNoise_m_per_s2);
  }
  return q;
}

Eigen::Matrix<double, 6, 6> kalmanProcessNoise(const TrackerConfig& config,
                                               const ExpectedMotion* input,
                                               double h)
{
  const KalmanNoiseDensities densities = kalmanNoiseDensities(config, input);
  const Eigen::Matrix3d& drive = densities.drive;
  const Eigen::Matrix3d& white = densities.white;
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
  inertial_ = false;
  rejected_ = 0;
  rejectedInARow_ = 0;
  lastInnovationSquared_ = 0.0;
  innovations_ = 0;
  innovationSquaredSum_ = 0.0;
}

void Tracker::startInertial(const Matrix6& constantVelocity)
{
  // The constant-velocity filter's velocity is the sphere's; its (p, v)
  // covariance carries over, and the bias starts at zero with the spread just
  // set in covariance_'s bias block (uncorrelated with p and v).
  inertial_ = true;
  velocity_m_per_s_ = estimate_.velocity_m_per_s;
  inertialCovariance_.setZero();
  inertialCovariance_.topLeftCorner<6, 6>() = constantVelocity;
  inertialCovariance_.bottomRightCorner<3, 3>() = covariance_.bottomRightCorner<3, 3>();
}

void Tracker::predictInertial(double h)
{
  // The drag linearised at the filter's own velocity (not at each command's
  // steady slip: a heavy sphere feels the mean of the commands' forces, and
  // the steady slips of a noisy command sequence average to another
  // velocity where the drag is not linear), J = k I + (k' − k) ŵŵᵀ, and
  // what the velocity relaxes to under the known force:
  //   s = v + J⁻¹ (F − k ŵ),   ŵ = v − lag u.
  const ExpectedMotion::Inertia& inertia = *input_.inertia;
  const Eigen::Vector3d slip = velocity_m_per_s_ - input_.flowVelocity_m_per_s;
  const double slipSpeed = slip.norm();
  const double secant = dragPerUnitSlip_N_s_per_m(inertia.drag, slipSpeed, inertia.wall_m);
  const double tangent =
    slipSpeed > 0.0 ? dragStiffness_N_s_per_m(inertia.drag, slipSpeed, inertia.wall_m) : secant;
  VelocityRelaxation relaxation;
  relaxation.across_s = inertia.mass_kg / secant;
  relaxation.along_s = inertia.mass_kg / tangent;
  relaxation.slipDirection = slip;
  const Eigen::Vector3d unbalanced = inertia.force_N - secant * slip;
  Eigen::Vector3d steady = velocity_m_per_s_ + unbalanced / secant;
  if (slipSpeed > 0.0) {
    const Eigen::Vector3d along = slip / slipSpeed;
    steady += (1.0 / tangent - 1.0 / secant) * along.dot(unbalanced) * along;
  }
  const Eigen::Vector3d target = steady + bias_m_per_s_;
  const Eigen::Vector3d away = velocity_m_per_s_ - target;
  estimate_.position_m += h * target + relaxation.decayIntegral(h) * away;
  velocity_m_per_s_ = target + relaxation.decay(h) * away;

  // The drag-dominated model's bias drive and white position error, and
  // the acceleration the model lacks.
  const KalmanNoiseDensities drag = kalmanNoiseDensities(config_, &input_);
  InertialNoiseDensities densities;
  densities.biasDrive = drag.drive;
  densities.position = drag.white;
  const double sa = config_.inertialAccelerationNoise_m_per_s2;
  densities.acceleration = (sa * sa * kProcessNoiseReferencePeriod_s) * Eigen::Matrix3d::Identity();
  const InertialMatrix f = inertialTransition(relaxation, input_.velocityGradient_per_s, h);
  inertialCovariance_ =
    propagateCovariance(f, inertialCovariance_) + inertialProcessNoise(relaxation, densities, h);
}

template<int N>
void Tracker::correct(Eigen::Matrix<double, N, 1>& state,
                      Eigen::Matrix<double, N, N>& predicted,
                      const Eigen::Vector3d& measured)
{
  using Matrix3 = Eigen::Matrix3d;
  // Update with the measurement of the position (H = [I 0]).
  const double r = config_.measurementNoise_m * config_.measurementNoise_m;
  Matrix3 innovationCovariance = predicted.template topLeftCorner<3, 3>() + r * Matrix3::Identity();
  Matrix3 inverseInnovation = innovationCovariance.inverse();
  const Eigen::Vector3d innovation = measured - state.template head<3>();
  lastInnovationSquared_ = innovation.dot(inverseInnovation * innovation);
  if (config_.innovationGate > 0.0 && lastInnovationSquared_ > config_.innovationGate) {
    if (rejectedInARow_ < config_.maxConsecutiveRejections) {
      // An outlier: the prediction stands, its spread grown by a period.
      ++rejected_;
      ++rejectedInARow_;
      return;
    }
    // Too many in a row: the sphere has moved, or the model is wrong.
    // The prediction's spread widens to the jump, so the filter takes it.
    predicted.template topLeftCorner<3, 3>() += innovation.squaredNorm() * Matrix3::Identity();
    innovationCovariance = predicted.template topLeftCorner<3, 3>() + r * Matrix3::Identity();
    inverseInnovation = innovationCovariance.inverse();
  }
  if (rejectedInARow_ == 0) {
    // The statistic of the measurements used as they came: outliers and
    // the jump taken after them would swamp it.
    ++innovations_;
    innovationSquaredSum_ += lastInnovationSquared_;
  }
  rejectedInARow_ = 0;
  const Eigen::Matrix<double, N, 3> gain = predicted.template leftCols<3>() * inverseInnovation;
  state += gain * innovation;
  Eigen::Matrix<double, N, N> i = Eigen::Matrix<double, N, N>::Identity();
  i.template leftCols<3>() -= gain;
  if constexpr (N == 9) {
    // (I − K H) P with the zeros of I − K H left out: row r has the gain's
    // three columns and, below them, its own diagonal 1. Eigen's 9 × 9
    // product sums over k in ascending order from 0, and a left-out term is
    // an exact ±0, so these are its bits (for a finite P).
    Eigen::Matrix<double, N, N> updated;
    for (int c = 0; c < N; ++c) {
      for (int r = 0; r < N; ++r) {
        double sum = 0.0;
        for (int k = 0; k < 3; ++k)
          sum += i(r, k) * predicted(k, c);
        if (r >= 3)
          sum += i(r, r) * predicted(r, c);
        updated(r, c) = sum;
      }
    }
    predicted = updated;
  } else {
    predicted = (i * predicted).eval();
  }
  predicted = 0.5 * (predicted + predicted.transpose()).eval(); // keep it symmetric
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
    if (config_.filter == TrackingFilter::Kalman)
      estimate_.positionSpread_m = sm;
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
        const Matrix6 constantVelocity = covariance_;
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
        if (expected->inertial())
          startInertial(constantVelocity);
      } else {
        // The force's share of the bias follows the command.
        const Eigen::Vector3d change =
          expected->forceVelocity_m_per_s - input_.forceVelocity_m_per_s;
        const double km = config_.forceUncertainty;
        const Matrix3 spread = km * km * change * change.transpose();
        if (inertial_)
          inertialCovariance_.bottomRightCorner<3, 3>() += spread;
        else
          covariance_.bottomRightCorner<3, 3>() += spread;
      }
      input_ = *expected;
    }
    if (inertial_) {
      predictInertial(h);
      Eigen::Matrix<double, 9, 1> state;
      state << estimate_.position_m, velocity_m_per_s_, bias_m_per_s_;
      correct<9>(state, inertialCovariance_, measured_m);
      estimate_.position_m = state.head<3>();
      velocity_m_per_s_ = state.segment<3>(3);
      bias_m_per_s_ = state.tail<3>();
      estimate_.velocity_m_per_s = velocity_m_per_s_;
    } else {
      // Predict: p⁻ = p + h (u + b), b⁻ = b; F = [I + hG, hI; 0, I].
      Matrix6 f = Matrix6::Identity();
      f.topRightCorner<3, 3>().diagonal().setConstant(h);
      if (inputSeen_) {
        f.topLeftCorner<3, 3>() += h * input_.velocityGradient_per_s;
      }
      covariance_ = f * covariance_ * f.transpose() +
                    kalmanProcessNoise(config_, inputSeen_ ? &input_ : nullptr, h);
      Eigen::Matrix<double, 6, 1> state;
      state << estimate_.position_m + h * (input_.velocity_m_per_s + bias_m_per_s_), bias_m_per_s_;
      correct<6>(state, covariance_, measured_m);
      estimate_.position_m = state.head<3>();
      bias_m_per_s_ = state.tail<3>();
      estimate_.velocity_m_per_s = input_.velocity_m_per_s + bias_m_per_s_;
    }
    const double trace = inertial_ ? inertialCovariance_.topLeftCorner<3, 3>().trace()
                                   : covariance_.topLeftCorner<3, 3>().trace();
    estimate_.positionSpread_m = std::sqrt(std::max(0.0, trace) / 3.0);
  }
  previous_m_ = measured_m;
  estimate_.time_s = time_s;
  return estimate_;
}

} // namespace mrnav
