// The Kalman filter's innovation gate (Tracker.h): outliers are rejected and
// counted, Gaussian noise passes, a real jump is taken after a few samples,
// and a consistent filter's normalised innovations squared sit within χ²₃.

#include "Tracker.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace mrnav;

constexpr double kPeriod_s = 0.1;

TrackerConfig kalman(double noise_m)
{
  TrackerConfig c;
  c.filter = TrackingFilter::Kalman;
  c.samplePeriod_s = kPeriod_s;
  c.measurementNoise_m = noise_m;
  return c;
}

// The sphere moves at 10 mm/s along x, measured with σ per axis; the
// controller expects exactly that motion (the input), so the filter is
// consistent and its innovations are the noise plus the prediction's spread.
struct TrackedRun
{
  explicit TrackedRun(double sigma_m, std::uint64_t seed = 1)
    : tracker(kalman(sigma_m)), sigma(sigma_m), engine(seed)
  {
    tracker.reset(velocity);
    expected.velocity_m_per_s = velocity;
  }
  Eigen::Vector3d truth(int k) const { return k * kPeriod_s * velocity; }
  Eigen::Vector3d noise()
  {
    return sigma * Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
  }
  TrackedState measure(int k, const Eigen::Vector3d& extra = Eigen::Vector3d::Zero())
  {
    return tracker.update(k * kPeriod_s, truth(k) + noise() + extra, expected);
  }
  Tracker tracker;
  double sigma;
  std::mt19937_64 engine;
  std::normal_distribution<double> normal;
  Eigen::Vector3d velocity{ 10e-3, 0.0, 0.0 };
  ExpectedMotion expected;
};

TEST(TrackerGate, AnOutlierIsRejectedCountedAndDoesNotMoveTheEstimate)
{
  TrackedRun run(0.1e-3);
  for (int k = 0; k < 50; ++k)
    run.measure(k);
  EXPECT_EQ(run.tracker.rejectedMeasurements(), 0);
  // A tracker glitch: 5 mm off for one sample.
  const TrackedState glitch = run.measure(50, Eigen::Vector3d(0.0, 5e-3, 0.0));
  EXPECT_EQ(run.tracker.rejectedMeasurements(), 1);
  EXPECT_GT(run.tracker.lastInnovationSquared(), 1000.0);
  EXPECT_LT((glitch.position_m - run.truth(50)).norm(), 0.2e-3);
  const TrackedState after = run.measure(51);
  EXPECT_EQ(run.tracker.rejectedMeasurements(), 1);
  EXPECT_LT((after.position_m - run.truth(51)).norm(), 0.2e-3);
}

TEST(TrackerGate, GaussianNoisePassesAndItsInnovationsAreChiSquared)
{
  // 3000 samples of σ = 1 mm: at the gate's 10⁻⁶ none is rejected, and the
  // mean NIS of a consistent filter is its 3 degrees of freedom (95 % of a
  // χ²₃ sample below 7.81).
  TrackedRun run(1e-3, 7);
  run.measure(0);
  double sum = 0.0;
  int below = 0, count = 0;
  for (int k = 1; k <= 3000; ++k) {
    run.measure(k);
    if (k > 100) {
      const double nis = run.tracker.lastInnovationSquared();
      sum += nis;
      below += nis < 7.815 ? 1 : 0;
      ++count;
    }
  }
  EXPECT_EQ(run.tracker.rejectedMeasurements(), 0);
  EXPECT_NEAR(sum / count, 3.0, 0.2);
  EXPECT_NEAR(double(below) / count, 0.95, 0.015);
}

TEST(TrackerGate, AMoveThatPersistsIsTakenAfterTheAllowedRejections)
{
  // The sphere really is 3 mm off from sample 50 on (a wall contact the
  // model did not foresee): rejected three times, then followed.
  TrackedRun run(0.1e-3);
  for (int k = 0; k < 50; ++k)
    run.measure(k);
  const Eigen::Vector3d jump(0.0, 3e-3, 0.0);
  TrackedState state;
  for (int k = 50; k < 60; ++k)
    state = run.tracker.update(k * kPeriod_s, run.truth(k) + jump, run.expected);
  EXPECT_EQ(run.tracker.rejectedMeasurements(), run.tracker.config().maxConsecutiveRejections);
  EXPECT_LT((state.position_m - (run.truth(59) + jump)).norm(), 0.3e-3);
}

TEST(TrackerGate, AGateOfZeroTakesEveryMeasurement)
{
  TrackerConfig c = kalman(0.1e-3);
  c.innovationGate = 0.0;
  Tracker tracker(c);
  tracker.reset(Eigen::Vector3d::Zero());
  tracker.update(0.0, Eigen::Vector3d::Zero());
  tracker.update(kPeriod_s, Eigen::Vector3d(0.0, 5e-3, 0.0));
  EXPECT_EQ(tracker.rejectedMeasurements(), 0);
  c.maxConsecutiveRejections = -1;
  EXPECT_THROW(Tracker{ c }, std::invalid_argument);
}

} // namespace
