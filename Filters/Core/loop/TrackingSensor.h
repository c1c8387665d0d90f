#pragma once

// The position sensor of a simulated scanner: what the tracking sequence
// reports of the sphere's true position. Each measurement is the true
// position `latency` seconds earlier (linear between physics steps) plus
// independent Gaussian noise of σ per axis. Interleaved with propulsion
// (InterleaveGate.h), the position is the one imaged in the middle of the
// last imaging window that ended by then. The offline simulator and the
// scanner simulator both measure through it, so a seed means the same noise
// on either clock.

#include "InterleaveGate.h"
#include "NavigationModel.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <vector>

namespace mrnav {

/// Standard normal deviates from std::mt19937_64 (fully specified by the
/// standard) with a Box–Muller transform written here, so that a seed means
/// the same noise whatever the standard library.
class GaussianSource
{
public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

class TrackingSensor
{
public:
  /// physicsStep_s: the plant's step, which positions are recorded at.
  TrackingSensor(const TrackingParameters& tracking,
                 double physicsStep_s,
                 std::uint64_t seed,
                 const InterleaveGate& gate = {});

  /// The sphere starts at position_m (also what the sensor saw before t = 0).
  void reset(const Eigen::Vector3d& position_m);
  /// The true position after physics step n (call once per step, in order).
  void record(const Eigen::Vector3d& position_m);
  /// The measurement taken at step n: position_m is the true position now.
  Eigen::Vector3d measure(long n, const Eigen::Vector3d& position_m);

private:
  TrackingParameters tracking_;
  GaussianSource noise_;
  std::vector<Eigen::Vector3d> history_; // true positions of the last steps, a ring
  std::size_t historyHead_ = 0;          // slot of the latest step
  double latencySteps_ = 0.0;
  double physicsStep_s_ = 0.0;
  InterleaveGate gate_;
  bool delayed_ = false; // a latency or imaging windows: positions are looked up
  Eigen::Vector3d initialPosition_m_ = Eigen::Vector3d::Zero();
};

} // namespace mrnav
