#include "TrackingSensor.h"

#include "PhysicalConstants.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

double GaussianSource::next()
{
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  constexpr double scale = 1.0 / 9007199254740992.0;                      // 2^-53
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * scale; // (0, 1]
  const double u2 = static_cast<double>(engine_() >> 11) * scale;         // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = 2.0 * constants::pi * u2;
  spare_ = r * std::sin(theta);
  hasSpare_ = true;
  return r * std::cos(theta);
}

TrackingSensor::TrackingSensor(const TrackingParameters& tracking,
                               double physicsStep_s,
                               std::uint64_t seed,
                               const InterleaveGate& gate)
  : tracking_(tracking), noise_(seed), physicsStep_s_(physicsStep_s), gate_(gate)
{
  latencySteps_ = tracking_.latency_s / physicsStep_s;
  delayed_ = latencySteps_ > 0.0 || gate_.active();
  // The oldest position looked up: the latency, plus up to 1.5 periods back
  // to the middle of the last imaging window.
  const double lookBack =
    latencySteps_ + (gate_.active() ? 1.5 * gate_.period_s() / physicsStep_s : 0.0);
  history_.assign(static_cast<std::size_t>(std::ceil(lookBack)) + 2, Eigen::Vector3d::Zero());
}

void TrackingSensor::reset(const Eigen::Vector3d& position_m)
{
  initialPosition_m_ = position_m;
  std::fill(history_.begin(), history_.end(), position_m);
  historyHead_ = 0;
}

void TrackingSensor::record(const Eigen::Vector3d& position_m)
{
  if (delayed_) {
    if (++historyHead_ == history_.size())
      historyHead_ = 0;
    history_[historyHead_] = position_m; // step n + 1 ≡ historyHead_ (mod size)
  }
}

Eigen::Vector3d TrackingSensor::measure(long n, const Eigen::Vector3d& position_m)
{
  Eigen::Vector3d position = position_m;
  if (delayed_) {
    const double q =
      gate_.active()
        ? gate_.measurementTime_s(double(n) * physicsStep_s_, tracking_.latency_s) / physicsStep_s_
        : double(n) - latencySteps_;
    if (q <= 0.0) {
      position = initialPosition_m_;
    } else {
      const long i0 = static_cast<long>(std::floor(q));
      const double fraction = q - double(i0);
      const std::size_t size = history_.size();
      const Eigen::Vector3d& a = history_[static_cast<std::size_t>(i0) % size];
      const Eigen::Vector3d& b = history_[static_cast<std::size_t>(i0 + 1) % size];
      position = a + fraction * (b - a);
    }
  }
  if (tracking_.noise_m > 0.0) {
    const double sigma = tracking_.noise_m;
    const double nx = noise_.next();
    const double ny = noise_.next();
    const double nz = noise_.next();
    position += sigma * Eigen::Vector3d(nx, ny, nz);
  }
  return position;
}

} // namespace mrnav
