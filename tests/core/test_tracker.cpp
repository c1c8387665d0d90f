// The tracker (Tracker.h): finite difference exactly as the simulator always
// had it (and deaf to the expected motion), the Kalman filter without an
// input (constant velocity) and with the controller's expected motion as its
// input on synthetic tracks (noise reduction, large σ_a, dropped samples, a
// manoeuvre, a wrong input, the flow's direction, the bend's coupling,
// configuration), and both in the closed loop through NavigationSimulator: a
// 1 mm corridor with 1 mm tracking noise (the lab's scenario).
#include "NavigationSimulator.h"
#include "PhysicalConstants.h"
#include "StraightVessel.h"
#include "Tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace mrnav;

namespace {

constexpr double kPeriod_s = 0.1;

TrackerConfig config(TrackingFilter filter,
                     double noise_m = 1e-3,
                     double processNoise_m_per_s2 = 0.02)
{
  TrackerConfig c;
  c.filter = filter;
  c.samplePeriod_s = kPeriod_s;
  c.measurementNoise_m = noise_m;
  c.processNoise_m_per_s2 = processNoise_m_per_s2;
  return c;
}

// A constant-velocity track measured every T_p with Gaussian noise σ per axis.
struct Track
{
  Eigen::Vector3d start_m{ 1e-3, 2e-3, -3e-3 };
  Eigen::Vector3d velocity_m_per_s{ 10e-3, -4e-3, 3e-3 };
  Eigen::Vector3d at(double time_s) const { return start_m + time_s * velocity_m_per_s; }
};

class Noise
{
public:
  Noise(double sigma_m, std::uint64_t seed) : sigma_m_(sigma_m), engine_(seed) {}
  Eigen::Vector3d next()
  {
    return Eigen::Vector3d(normal_(engine_), normal_(engine_), normal_(engine_)) * sigma_m_;
  }

private:
  double sigma_m_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
};

struct Errors
{
  double position_m = 0.0; ///< RMS per axis
  double velocity_m_per_s = 0.0;
  double fromMeasurement_m = 0.0; ///< RMS per axis of estimate − measurement
};

// RMS errors of the tracker's estimate on `samples` measurements of the
// track, those before `settle` left out (convergence from the release).
Errors trackErrors(const TrackerConfig& c,
                   double sigma_m,
                   std::uint64_t seed,
                   int samples,
                   int settle)
{
  const Track track;
  Noise noise(sigma_m, seed);
  Tracker tracker(c);
  tracker.reset(Eigen::Vector3d::Zero()); // released "at rest": the filter must converge
  double p2 = 0.0, v2 = 0.0, m2 = 0.0;
  int count = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * kPeriod_s;
    const Eigen::Vector3d z = track.at(t) + noise.next();
    const TrackedState s = tracker.update(t, z);
    if (k < settle)
      continue;
    p2 += (s.position_m - track.at(t)).squaredNorm();
    v2 += (s.velocity_m_per_s - track.velocity_m_per_s).squaredNorm();
    m2 += (s.position_m - z).squaredNorm();
    ++count;
  }
  Errors e;
  e.position_m = std::sqrt(p2 / (3.0 * count));
  e.velocity_m_per_s = std::sqrt(v2 / (3.0 * count));
  e.fromMeasurement_m = std::sqrt(m2 / (3.0 * count));
  return e;
}

// A Kalman tracker that has followed the noise-free track for 300 samples
// (its error has decayed to rounding).
Tracker convergedKalman(const Track& track, double* lastTime_s)
{
  Tracker tracker(config(TrackingFilter::Kalman));
  tracker.reset(Eigen::Vector3d::Zero());
  double t = 0.0;
  for (int k = 0; k < 300; ++k) {
    t = k * kPeriod_s;
    tracker.update(t, track.at(t));
  }
  *lastTime_s = t;
  return tracker;
}

// The share of an innovation d that the next update puts into the position:
// the measurement is the tracker's own prediction plus d (noise-free).
double positionGainAfter(Tracker tracker, double gap_s)
{
  const TrackedState before = tracker.estimate();
  const double t = before.time_s + gap_s;
  const Eigen::Vector3d predicted = before.position_m + gap_s * before.velocity_m_per_s;
  const Eigen::Vector3d d(0.1e-3, 0.0, 0.0);
  const TrackedState after = tracker.update(t, predicted + d);
  return (after.position_m - predicted).x() / d.x();
}

} // namespace

// ---------------------------------------------------------------- finite difference

TEST(Tracker, FiniteDifferenceIsTheMeasurementAndTheDifferenceOverTp)
{
  Tracker tracker(config(TrackingFilter::FiniteDifference));
  const Eigen::Vector3d release(7.5e-3, 0.0, -1e-3);
  tracker.reset(release);
  EXPECT_FALSE(tracker.started());
  const std::vector<Eigen::Vector3d> z = { { 0.1e-3, 0.2e-3, 0.3e-3 },
                                           { 1.3e-3, -0.7e-3, 0.35e-3 },
                                           { 2.9e-3, -0.1e-3, 0.2e-3 },
                                           { 3.7e-3, 0.4e-3, -0.6e-3 } };
  const TrackedState first = tracker.update(0.0, z[0]);
  EXPECT_TRUE(tracker.started());
  EXPECT_EQ(first.position_m, z[0]);
  EXPECT_EQ(first.velocity_m_per_s, release); // the release velocity, not a difference
  for (std::size_t k = 1; k < z.size(); ++k) {
    // k · 0.1 is not a multiple of 0.1 in binary (0.30000000000000004):
    // one sample apart still divides by T_p itself.
    const TrackedState s = tracker.update(static_cast<double>(k) * kPeriod_s, z[k]);
    EXPECT_EQ(s.position_m, z[k]) << k;
    const Eigen::Vector3d expected = (z[k] - z[k - 1]) / kPeriod_s;
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(s.velocity_m_per_s[a], expected[a]) << "sample " << k << " axis " << a;
  }
}

TEST(Tracker, FiniteDifferenceOverAGapDividesByTheGap)
{
  Tracker tracker(config(TrackingFilter::FiniteDifference));
  tracker.reset(Eigen::Vector3d::Zero());
  const Eigen::Vector3d z0(0.0, 0.0, 0.0), z1(1e-3, 0.5e-3, 0.0), z3(3e-3, 1.5e-3, -0.2e-3);
  tracker.update(0.0, z0);
  tracker.update(0.1, z1);
  // Sample 2 is dropped: the next one is 2 T_p later.
  const TrackedState s = tracker.update(0.3, z3);
  EXPECT_EQ(s.position_m, z3);
  const Eigen::Vector3d expected = (z3 - z1) / (0.3 - 0.1);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(s.velocity_m_per_s[a], expected[a]) << a;
    EXPECT_NEAR(s.velocity_m_per_s[a], (z3[a] - z1[a]) / (2.0 * kPeriod_s), 1e-15) << a;
  }
  EXPECT_NEAR(s.velocity_m_per_s.x(), 10e-3, 1e-15); // not 20 mm/s: no jump
}

TEST(Tracker, RepeatedOrEarlierTimeChangesNothing)
{
  for (TrackingFilter filter : { TrackingFilter::FiniteDifference, TrackingFilter::Kalman }) {
    Tracker tracker(config(filter));
    tracker.reset(Eigen::Vector3d(1e-3, 0.0, 0.0));
    tracker.update(0.0, Eigen::Vector3d::Zero());
    const TrackedState s = tracker.update(0.1, Eigen::Vector3d(1e-4, 0.0, 0.0));
    for (double t : { 0.1, 0.05 }) {
      const TrackedState again = tracker.update(t, Eigen::Vector3d(5e-3, 5e-3, 5e-3));
      EXPECT_EQ(again.time_s, s.time_s) << trackingFilterName(filter);
      EXPECT_EQ(again.position_m, s.position_m) << trackingFilterName(filter);
      EXPECT_EQ(again.velocity_m_per_s, s.velocity_m_per_s) << trackingFilterName(filter);
    }
  }
}

TEST(Tracker, ResetForgetsThePast)
{
  Tracker tracker(config(TrackingFilter::FiniteDifference));
  tracker.reset(Eigen::Vector3d::Zero());
  tracker.update(0.0, Eigen::Vector3d::Zero());
  tracker.update(0.1, Eigen::Vector3d(1e-3, 0.0, 0.0));
  const Eigen::Vector3d release(0.0, 2e-3, 0.0);
  tracker.reset(release);
  EXPECT_FALSE(tracker.started());
  const TrackedState s = tracker.update(5.0, Eigen::Vector3d(9e-3, 0.0, 0.0));
  EXPECT_EQ(s.velocity_m_per_s, release);
  EXPECT_EQ(s.time_s, 5.0);
}

// ---------------------------------------------------------------- Kalman on synthetic tracks

TEST(Tracker, KalmanStartsAtTheFirstMeasurementWithTheReleaseVelocity)
{
  Tracker tracker(config(TrackingFilter::Kalman));
  const Eigen::Vector3d release(10e-3, 0.0, 0.0);
  tracker.reset(release);
  const Eigen::Vector3d z(1e-3, -2e-3, 0.5e-3);
  const TrackedState s = tracker.update(0.0, z);
  EXPECT_EQ(s.position_m, z);
  EXPECT_EQ(s.velocity_m_per_s, release);
}

TEST(Tracker, KalmanOnAConstantVelocityTrackBeatsTheMeasurementAndTheFiniteDifference)
{
  // σ = 1 mm (the lab's tracking noise), σ_a the default 0.02 m/s²: tracking
  // index σ_a T_p² / σ = 0.2. Released at rest on a track moving at 11 mm/s.
  const double sigma = 1e-3;
  const int samples = 3000, settle = 100;
  for (std::uint64_t seed : { 1u, 2u, 3u }) {
    const Errors kalman =
      trackErrors(config(TrackingFilter::Kalman, sigma), sigma, seed, samples, settle);
    const Errors difference =
      trackErrors(config(TrackingFilter::FiniteDifference, sigma), sigma, seed, samples, settle);
    const double differenceVelocity = std::sqrt(2.0) * sigma / kPeriod_s; // 14.1 mm/s
    std::cout << std::setprecision(3) << "seed " << seed << ": RMS position error per axis "
              << kalman.position_m * 1e3 << " mm Kalman, " << difference.position_m * 1e3
              << " mm finite difference (sigma 1 mm); RMS velocity error "
              << kalman.velocity_m_per_s * 1e3 << " mm/s Kalman, "
              << difference.velocity_m_per_s * 1e3 << " mm/s finite difference (sqrt(2) sigma/Tp "
              << differenceVelocity * 1e3 << ")\n";
    // The finite difference is what its formula says: the measurement's σ
    // and √2 σ / T_p.
    EXPECT_NEAR(difference.position_m, sigma, 0.05 * sigma);
    EXPECT_NEAR(difference.velocity_m_per_s, differenceVelocity, 0.05 * differenceVelocity);
    EXPECT_LT(kalman.position_m, 0.75 * sigma);
    EXPECT_LT(kalman.velocity_m_per_s, 0.15 * differenceVelocity);
  }
}

TEST(Tracker, KalmanWithLargeProcessNoiseFollowsTheMeasurement)
{
  // The larger σ_a, the more the filter believes the measurement; at
  // 1000 m/s² (tracking index 1e4) the estimate is the measurement.
  const double sigma = 1e-3;
  double previous = std::numeric_limits<double>::infinity();
  for (double processNoise : { 0.02, 0.2, 2.0, 20.0, 1000.0 }) {
    const Errors e =
      trackErrors(config(TrackingFilter::Kalman, sigma, processNoise), sigma, 7, 1000, 100);
    std::cout << "sigma_a " << processNoise << " m/s^2: RMS estimate - measurement "
              << e.fromMeasurement_m * 1e3 << " mm per axis\n";
    EXPECT_LT(e.fromMeasurement_m, previous) << processNoise;
    previous = e.fromMeasurement_m;
  }
  EXPECT_LT(previous, 1e-4 * sigma);
}

TEST(Tracker, KalmanBridgesADroppedSampleWithoutAJump)
{
  // Noise-free constant-velocity track: the converged filter predicts it
  // exactly, so a measurement after a gap of 2 T_p (one sample dropped) is
  // no surprise. A filter that took the gap for T_p would see a 1.1 mm jump.
  const Track track;
  double t = 0.0;
  Tracker tracker = convergedKalman(track, &t);
  ASSERT_LT((tracker.estimate().position_m - track.at(t)).norm(), 1e-12);
  for (double gap : { 2.0 * kPeriod_s, 5.0 * kPeriod_s }) {
    t += gap;
    const TrackedState s = tracker.update(t, track.at(t));
    EXPECT_LT((s.position_m - track.at(t)).norm(), 1e-12) << gap;
    EXPECT_LT((s.velocity_m_per_s - track.velocity_m_per_s).norm(), 1e-10) << gap;
    EXPECT_EQ(s.time_s, t);
  }
}

TEST(Tracker, KalmanCovarianceGrowsOverAGap)
{
  // Seen through the gain: after a longer prediction the filter trusts its
  // state less and puts more of an innovation into the position.
  const Track track;
  double t = 0.0;
  const Tracker converged = convergedKalman(track, &t);
  const double oneSample = positionGainAfter(converged, kPeriod_s);
  const double twoSamples = positionGainAfter(converged, 2.0 * kPeriod_s);
  const double fiveSamples = positionGainAfter(converged, 5.0 * kPeriod_s);
  std::cout << "position gain after T_p " << oneSample << ", 2 T_p " << twoSamples << ", 5 T_p "
            << fiveSamples << "\n";
  EXPECT_GT(oneSample, 0.0);
  EXPECT_GT(twoSamples, oneSample + 0.05);
  EXPECT_GT(fiveSamples, twoSamples + 0.05);
  EXPECT_LT(fiveSamples, 1.0);
  // A time that is T_p up to rounding counts as T_p.
  EXPECT_NEAR(positionGainAfter(converged, kPeriod_s * (1.0 + 1e-9)), oneSample, 1e-6);
}

TEST(Tracker, KalmanOfTheNoiseFreeTrackAfterASampleDropIsRecoveredByTheNextSample)
{
  // Noisy track with one dropped sample in every 10: the errors stay those
  // of the undisturbed track (no jump accumulates), within 20 %.
  const double sigma = 1e-3;
  const Track track;
  Noise noise(sigma, 11);
  Tracker tracker(config(TrackingFilter::Kalman, sigma));
  tracker.reset(track.velocity_m_per_s);
  double p2 = 0.0;
  int count = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d n = noise.next();
    if (k % 10 == 5)
      continue; // dropped
    const double t = k * kPeriod_s;
    const TrackedState s = tracker.update(t, track.at(t) + n);
    if (k >= 100) {
      p2 += (s.position_m - track.at(t)).squaredNorm();
      ++count;
    }
  }
  const double withDrops = std::sqrt(p2 / (3.0 * count));
  const double without =
    trackErrors(config(TrackingFilter::Kalman, sigma), sigma, 11, 3000, 100).position_m;
  std::cout << "RMS position error per axis " << withDrops * 1e3 << " mm with a drop every 10, "
            << without * 1e3 << " mm without\n";
  EXPECT_LT(withDrops, 1.2 * without);
  EXPECT_LT(withDrops, 0.75 * sigma);
}

// ---------------------------------------------------------------- Kalman with the expected motion

namespace {

// A track driven like the loop drives the sphere: every T_p a new velocity
// (what the command produces), known to the controller up to `inputError`,
// measured with noise σ. Returns the RMS position error per axis of the
// samples from `settle` on; with `useInput` false the filter gets no input.
struct DrivenTrack
{
  double sigma_m = 1e-3;
  double commandSpread_m_per_s = 5e-3; ///< sd of each period's velocity per axis
  Eigen::Vector3d inputError_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d flow_m_per_s = Eigen::Vector3d::Zero(); ///< reported as the flow part
  int samples = 600, settle = 100;
};

Errors drivenErrors(const DrivenTrack& d, TrackingFilter filter, bool useInput, std::uint64_t seed)
{
  Noise noise(d.sigma_m, seed);
  Noise commands(d.commandSpread_m_per_s, seed + 1000);
  Tracker tracker(config(filter, d.sigma_m));
  tracker.reset(Eigen::Vector3d::Zero());
  Eigen::Vector3d truth(1e-3, -2e-3, 0.5e-3);
  std::optional<ExpectedMotion> input;
  double p2 = 0.0, v2 = 0.0;
  int count = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  for (int k = 0; k < d.samples; ++k) {
    const double t = k * kPeriod_s;
    const TrackedState s = tracker.update(t, truth + noise.next(), useInput ? input : std::nullopt);
    if (k > 0 && k >= d.settle) {
      p2 += (s.position_m - truth).squaredNorm();
      v2 += (s.velocity_m_per_s - velocity).squaredNorm();
      ++count;
    }
    // The next period's velocity and what the controller expects of it.
    velocity = commands.next();
    ExpectedMotion expected;
    expected.velocity_m_per_s = velocity - d.inputError_m_per_s;
    expected.flowVelocity_m_per_s = d.flow_m_per_s;
    input = expected;
    truth += kPeriod_s * velocity;
  }
  Errors e;
  e.position_m = std::sqrt(p2 / (3.0 * count));
  e.velocity_m_per_s = std::sqrt(v2 / (3.0 * count));
  return e;
}

} // namespace

TEST(Tracker, FiniteDifferenceIgnoresTheExpectedMotion)
{
  Tracker plain(config(TrackingFilter::FiniteDifference));
  Tracker given(config(TrackingFilter::FiniteDifference));
  plain.reset(Eigen::Vector3d(1e-3, 0.0, 0.0));
  given.reset(Eigen::Vector3d(1e-3, 0.0, 0.0));
  Noise noise(1e-3, 5);
  for (int k = 0; k < 50; ++k) {
    const double t = k * kPeriod_s;
    const Eigen::Vector3d z = noise.next();
    ExpectedMotion expected;
    expected.velocity_m_per_s = 1e3 * noise.next(); // nonsense, on purpose
    expected.flowVelocity_m_per_s = 1e3 * noise.next();
    expected.velocityGradient_per_s = Eigen::Matrix3d::Constant(3.0);
    const TrackedState a = plain.update(t, z);
    const TrackedState b = given.update(t, z, expected);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a.position_m[i], b.position_m[i]) << k;
      EXPECT_EQ(a.velocity_m_per_s[i], b.velocity_m_per_s[i]) << k;
    }
  }
}

TEST(Tracker, KalmanWithTheExpectedMotionFollowsTheCommandsTheConstantVelocityFilterLags)
{
  // Each period a new velocity (sd 5 mm/s per axis, a loop's corrections):
  // the constant-velocity filter takes it for noise or lags it; with the
  // commands as its input the filter averages the position over many
  // samples. σ = 1 mm.
  const DrivenTrack track;
  for (std::uint64_t seed : { 1u, 2u, 3u }) {
    const Errors withInput = drivenErrors(track, TrackingFilter::Kalman, true, seed);
    const Errors without = drivenErrors(track, TrackingFilter::Kalman, false, seed);
    const Errors difference = drivenErrors(track, TrackingFilter::FiniteDifference, true, seed);
    std::cout << std::setprecision(3) << "seed " << seed << ": RMS position error per axis "
              << withInput.position_m * 1e3 << " mm with the input, " << without.position_m * 1e3
              << " mm without, " << difference.position_m * 1e3
              << " mm finite difference; velocity " << withInput.velocity_m_per_s * 1e3 << " / "
              << without.velocity_m_per_s * 1e3 << " / " << difference.velocity_m_per_s * 1e3
              << " mm/s\n";
    EXPECT_NEAR(difference.position_m, track.sigma_m, 0.1 * track.sigma_m);
    EXPECT_LT(withInput.position_m, 0.35 * track.sigma_m);
    EXPECT_LT(withInput.position_m, 0.6 * without.position_m);
    EXPECT_LT(withInput.velocity_m_per_s, 0.25 * without.velocity_m_per_s);
  }
}

TEST(Tracker, KalmanLearnsAConstantErrorOfTheExpectedVelocity)
{
  // The command model is off by 1 mm/s (twice σ_b0) on every axis: the bias
  // takes it up, and after the first 10 s the estimate is as good as with a
  // right model.
  DrivenTrack right;
  DrivenTrack wrong;
  wrong.inputError_m_per_s = Eigen::Vector3d(1e-3, -1e-3, 1e-3);
  for (std::uint64_t seed : { 1u, 2u, 3u }) {
    const Errors good = drivenErrors(right, TrackingFilter::Kalman, true, seed);
    const Errors biased = drivenErrors(wrong, TrackingFilter::Kalman, true, seed);
    std::cout << std::setprecision(3) << "seed " << seed << ": RMS position error per axis "
              << biased.position_m * 1e3 << " mm with a 1 mm/s error of the input, "
              << good.position_m * 1e3 << " mm without; velocity " << biased.velocity_m_per_s * 1e3
              << " / " << good.velocity_m_per_s * 1e3 << " mm/s\n";
    EXPECT_LT(biased.position_m, 1.15 * good.position_m);
    EXPECT_LT(biased.velocity_m_per_s, 0.5e-3); // the 1 mm/s is gone
  }
}

TEST(Tracker, KalmanTrustsItsPredictionLessAlongTheFlow)
{
  // The flow part of the input (60 mm/s along x) is uncertain: an innovation
  // along the flow moves the estimate more than one across it.
  DrivenTrack track;
  track.flow_m_per_s = Eigen::Vector3d(60e-3, 0.0, 0.0);
  track.samples = 200;
  Tracker tracker(config(TrackingFilter::Kalman));
  tracker.reset(Eigen::Vector3d::Zero());
  ExpectedMotion expected;
  expected.velocity_m_per_s = track.flow_m_per_s;
  expected.flowVelocity_m_per_s = track.flow_m_per_s;
  double t = 0.0;
  for (int k = 0; k < track.samples; ++k) {
    t = k * kPeriod_s;
    tracker.update(t, t * track.flow_m_per_s, expected);
  }
  const auto gainOf = [&](const Eigen::Vector3d& d) {
    Tracker copy = tracker;
    const Eigen::Vector3d predicted = (t + kPeriod_s) * track.flow_m_per_s;
    const TrackedState s = copy.update(t + kPeriod_s, predicted + d, expected);
    return (s.position_m - predicted).dot(d) / d.squaredNorm();
  };
  const double along = gainOf(Eigen::Vector3d(0.1e-3, 0.0, 0.0));
  const double across = gainOf(Eigen::Vector3d(0.0, 0.1e-3, 0.0));
  std::cout << "position gain along the flow " << along << ", across " << across << "\n";
  EXPECT_GT(along, 0.5);
  EXPECT_LT(across, 0.2);
  EXPECT_GT(across, 0.0);
}

TEST(Tracker, KalmanVelocityGradientLetsASidewaysDriftCorrectTheAlongTrackEstimate)
{
  // In a bend the carried velocity turns with the path: an along-track error
  // δx makes the sphere drift sideways at u K δx (G = u K ŷ ⊗ x̂). With G the
  // filter couples the axes: a sideways innovation also corrects x; without
  // G the axes stay independent.
  const Eigen::Vector3d flow(60e-3, 0.0, 0.0);
  const double curvature_per_m = 0.2e3; // a 5 mm bend
  const auto converged = [&](bool withGradient) {
    Tracker tracker(config(TrackingFilter::Kalman));
    tracker.reset(Eigen::Vector3d::Zero());
    ExpectedMotion expected;
    expected.velocity_m_per_s = flow;
    expected.flowVelocity_m_per_s = flow;
    if (withGradient)
      expected.velocityGradient_per_s(1, 0) = flow.x() * curvature_per_m;
    for (int k = 0; k < 100; ++k) {
      const double t = k * kPeriod_s;
      tracker.update(t, t * flow, expected);
    }
    const double t = 100 * kPeriod_s;
    const Eigen::Vector3d predicted = t * flow;
    const TrackedState s =
      tracker.update(t, predicted + Eigen::Vector3d(0.0, 0.1e-3, 0.0), expected);
    return Eigen::Vector3d((s.position_m - predicted) / 0.1e-3);
  };
  const Eigen::Vector3d coupled = converged(true);
  const Eigen::Vector3d independent = converged(false);
  std::cout << "share of a sideways innovation put into x: " << coupled.x() << " with G, "
            << independent.x() << " without\n";
  EXPECT_GT(std::abs(coupled.x()), 0.05);
  EXPECT_LT(std::abs(independent.x()), 1e-12);
  EXPECT_GT(coupled.y(), independent.y()); // and the sideways drift is expected to be larger
}

TEST(Tracker, KalmanFirstInputForgetsTheReleaseVelocity)
{
  // Released at 10 mm/s; the first command says 2 mm/s along y. The
  // prediction is the command's, so a measurement exactly there is no
  // surprise: the estimate is that point and the command's velocity.
  Tracker tracker(config(TrackingFilter::Kalman));
  tracker.reset(Eigen::Vector3d(10e-3, 0.0, 0.0));
  const Eigen::Vector3d z0(1e-3, 1e-3, 1e-3);
  tracker.update(0.0, z0);
  ExpectedMotion expected;
  expected.velocity_m_per_s = Eigen::Vector3d(0.0, 2e-3, 0.0);
  const Eigen::Vector3d z1 = z0 + kPeriod_s * expected.velocity_m_per_s;
  const TrackedState s = tracker.update(kPeriod_s, z1, expected);
  EXPECT_LT((s.position_m - z1).norm(), 1e-15);
  EXPECT_LT((s.velocity_m_per_s - expected.velocity_m_per_s).norm(), 1e-15);
  // An update without an input keeps the last one.
  const Eigen::Vector3d z2 = z1 + kPeriod_s * expected.velocity_m_per_s;
  const TrackedState again = tracker.update(2.0 * kPeriod_s, z2);
  EXPECT_LT((again.position_m - z2).norm(), 1e-15);
  EXPECT_LT((again.velocity_m_per_s - expected.velocity_m_per_s).norm(), 1e-15);
}

// ---------------------------------------------------------------- configuration

TEST(Tracker, BadConfigurationThrowsNamingTheField)
{
  const double bad[] = { 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity() };
  struct Field
  {
    const char* name;
    double TrackerConfig::*member;
  };
  const Field fields[] = { { "samplePeriod_s", &TrackerConfig::samplePeriod_s },
                           { "measurementNoise_m", &TrackerConfig::measurementNoise_m },
                           { "processNoise_m_per_s2", &TrackerConfig::processNoise_m_per_s2 },
                           { "initialVelocitySpread_m_per_s",
                             &TrackerConfig::initialVelocitySpread_m_per_s } };
  EXPECT_NO_THROW(TrackerConfig().validate());
  for (const Field& field : fields) {
    for (double value : bad) {
      for (TrackingFilter filter : { TrackingFilter::FiniteDifference, TrackingFilter::Kalman }) {
        TrackerConfig c = config(filter);
        c.*field.member = value;
        try {
          Tracker tracker(c);
          ADD_FAILURE() << field.name << " = " << value << " accepted";
        } catch (const std::invalid_argument& error) {
          EXPECT_NE(std::string(error.what()).find(field.name), std::string::npos) << error.what();
        }
        EXPECT_THROW(c.validate(), std::invalid_argument) << field.name << " = " << value;
      }
    }
  }
}

TEST(Tracker, InputNoisesMayBeZeroButNotNegative)
{
  struct Field
  {
    const char* name;
    double TrackerConfig::*member;
  };
  const Field fields[] = {
    { "biasProcessNoise_m_per_s2", &TrackerConfig::biasProcessNoise_m_per_s2 },
    { "initialBiasSpread_m_per_s", &TrackerConfig::initialBiasSpread_m_per_s },
    { "flowSpeedUncertainty", &TrackerConfig::flowSpeedUncertainty },
    { "flowBiasProcessNoise_per_s", &TrackerConfig::flowBiasProcessNoise_per_s },
    { "initialFlowBiasSpread", &TrackerConfig::initialFlowBiasSpread }
  };
  for (const Field& field : fields) {
    TrackerConfig c = config(TrackingFilter::Kalman);
    c.*field.member = 0.0;
    EXPECT_NO_THROW(c.validate()) << field.name;
    for (double value : { -1e-3, std::nan(""), std::numeric_limits<double>::infinity() }) {
      c.*field.member = value;
      try {
        c.validate();
        ADD_FAILURE() << field.name << " = " << value << " accepted";
      } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find(field.name), std::string::npos) << error.what();
      }
    }
  }
}

TEST(Tracker, FilterNamesRoundTripAndUnknownNamesThrow)
{
  for (TrackingFilter filter : { TrackingFilter::FiniteDifference, TrackingFilter::Kalman })
    EXPECT_EQ(parseTrackingFilter(trackingFilterName(filter)), filter);
  EXPECT_EQ(trackingFilterName(TrackingFilter::FiniteDifference), "none");
  EXPECT_EQ(trackingFilterName(TrackingFilter::Kalman), "kalman");
  for (const char* name : { "", "kalmann", "finite-difference", "Kalman " }) {
    try {
      parseTrackingFilter(name);
      ADD_FAILURE() << "'" << name << "' accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(std::string("'") + name + "'"), std::string::npos)
        << error.what();
    }
  }
}

TEST(Tracker, SimulatorOptionsReachTheTrackerAndBadOnesThrow)
{
  const PathInterpolant path = mrnav_test::straightVessel(10e-3, 1.5e-3);
  const ModelParameters p = makeModelParameters(Preset::Physical);
  NavigationOptions options;
  options.tracking.filter = TrackingFilter::Kalman;
  for (double bad : { -1e-3, std::nan("") }) {
    NavigationOptions o = options;
    o.tracking.kalmanMeasurementNoise_m = bad;
    try {
      NavigationSimulator simulator(path, p, o);
      ADD_FAILURE() << "kalmanMeasurementNoise_m " << bad << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("kalmanMeasurementNoise_m"), std::string::npos)
        << error.what();
    }
  }
  for (double bad : { 0.0, -1.0, std::numeric_limits<double>::infinity() }) {
    NavigationOptions o = options;
    o.tracking.kalmanProcessNoise_m_per_s2 = bad;
    try {
      NavigationSimulator simulator(path, p, o);
      ADD_FAILURE() << "kalmanProcessNoise_m_per_s2 " << bad << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("kalmanProcessNoise_m_per_s2"), std::string::npos)
        << error.what();
    }
  }
  // The filter chosen is the one the run uses. Without noise the Kalman
  // filter, whose prediction is the plant's own answer to the command,
  // gives the finite difference's commands to within 1e-6 T/m (measured
  // 1.8e-7); with 0.1 mm of noise they differ.
  options.flow.waveform = FlowWaveform::constant(0.25e-6);
  const auto largestDifference = [&](double noise_m) {
    NavigationOptions o = options;
    o.tracking.noise_m = noise_m;
    o.tracking.filter = TrackingFilter::Kalman;
    const NavigationResult kalman = NavigationSimulator(path, p, o).run();
    o.tracking.filter = TrackingFilter::FiniteDifference;
    const NavigationResult difference = NavigationSimulator(path, p, o).run();
    EXPECT_TRUE(kalman.summary.reachedTarget) << kalman.summary.message;
    EXPECT_TRUE(difference.summary.reachedTarget) << difference.summary.message;
    double largest = 0.0;
    for (std::size_t i = 0; i < std::min(kalman.samples.size(), difference.samples.size()); ++i) {
      largest = std::max(
        largest,
        (kalman.samples[i].gradient_T_per_m - difference.samples[i].gradient_T_per_m).norm());
    }
    return largest;
  };
  const double noiseFree = largestDifference(0.0), noisy = largestDifference(0.1e-3);
  std::cout << "largest command difference Kalman - finite difference: " << noiseFree
            << " T/m without noise, " << noisy << " T/m with 0.1 mm\n";
  EXPECT_LT(noiseFree, 1e-6);
  EXPECT_GT(noisy, 2e-5);
}

// ---------------------------------------------------------------- the lab's scenario

namespace {

// The lab's vessel: lumen radius 1.5 mm, sphere 0.3 mm, margin 0.2 mm, so the
// corridor (for the sphere's centre) has a clearance of 1 mm; the wall is
// 1.2 mm from the centre line for the centre. Blood: the carotid's mean
// speed (1 ml/s through a 3.1 mm radius) in this lumen, 0.234 ml/s.
constexpr double kLabRadius_m = 1.5e-3;
constexpr double kLabMargin_m = 0.2e-3;
constexpr double kLabClearance_m = 1e-3;
constexpr double kLabLength_m = 60e-3;
const double kLabFlow_m3_per_s = 1e-6 * (1.5 / 3.1) * (1.5 / 3.1);

// One sine period of amplitude 2 mm over 60 mm in the horizontal x–z plane
// (curvature at most 0.022 1/mm: a radius of 46 mm), a node every mm with
// the extremes of z on nodes.
PathInterpolant gentlyCurvedVessel()
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 60; ++i) {
    const double x = 1e-3 * i;
    points.emplace_back(x, 0.0, 2e-3 * std::sin(2.0 * constants::pi * x / kLabLength_m));
    radii.push_back(kLabRadius_m);
  }
  return PathInterpolant(points, radii);
}

struct Spread
{
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
};

Spread spread(const std::vector<double>& values)
{
  Spread s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  for (double v : values)
    s.mean += v / values.size();
  for (double v : values)
    s.sd += (v - s.mean) * (v - s.mean) / (values.size() - 1);
  s.sd = std::sqrt(s.sd);
  return s;
}

struct LabRuns
{
  std::vector<double> rms_m, max_m, jitter_T_per_m;
  int reached = 0, exits = 0, contacts = 0;
  std::vector<std::string> failures;
};

// `seeds` runs with 1 mm tracking noise; jitter is the RMS over the run of
// the change of the command from one update to the next (|ΔG|).
LabRuns labRuns(const PathInterpolant& path, TrackingFilter filter, int seeds)
{
  NavigationOptions options;
  options.safetyMargin_m = kLabMargin_m;
  options.flow.waveform = FlowWaveform::constant(kLabFlow_m3_per_s);
  options.tracking.noise_m = 1e-3;
  options.tracking.filter = filter;
  options.trajectoryDecimation = 0;
  const NavigationSimulator simulator(path, makeModelParameters(Preset::Physical), options);
  EXPECT_NEAR(simulator.model().corridorRadius_m(0.5 * path.length_m()), kLabClearance_m, 1e-12);
  LabRuns runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    const NavigationResult result = simulator.run(static_cast<std::uint64_t>(seed));
    const NavigationSummary& s = result.summary;
    runs.rms_m.push_back(s.rmsDeviation_m);
    runs.max_m.push_back(s.maxDeviation_m);
    double sum2 = 0.0;
    for (std::size_t i = 1; i < result.samples.size(); ++i) {
      sum2 +=
        (result.samples[i].gradient_T_per_m - result.samples[i - 1].gradient_T_per_m).squaredNorm();
    }
    runs.jitter_T_per_m.push_back(
      std::sqrt(sum2 / std::max<std::size_t>(1, result.samples.size() - 1)));
    runs.exits += s.corridorViolations;
    runs.contacts += s.wallContacts;
    if (s.reachedTarget)
      ++runs.reached;
    else
      runs.failures.push_back("seed " + std::to_string(seed) + ": " + s.message);
  }
  return runs;
}

void printRuns(const char* vessel, TrackingFilter filter, const LabRuns& runs)
{
  const Spread rms = spread(runs.rms_m), max = spread(runs.max_m),
               jitter = spread(runs.jitter_T_per_m);
  std::cout << std::fixed << std::setprecision(3) << vessel << ", filter "
            << trackingFilterName(filter) << ": RMS deviation mean " << rms.mean * 1e3 << " mm (sd "
            << rms.sd * 1e3 << ", " << rms.min * 1e3 << "-" << rms.max * 1e3
            << "); max deviation mean " << max.mean * 1e3 << " mm (sd " << max.sd * 1e3
            << ", largest " << max.max * 1e3 << "); command step RMS mean " << jitter.mean * 1e3
            << " mT/m (sd " << jitter.sd * 1e3 << "); corridor exits " << runs.exits
            << ", wall contacts " << runs.contacts << "; reached " << runs.reached << " of "
            << runs.rms_m.size() << "\n"
            << std::defaultfloat;
}

} // namespace

// What the Kalman filter does for the lab: 1 mm tracking noise in a 1 mm
// corridor, physical preset, 16 seeds, a straight and a gently curved vessel.
//
// Measured (Release, seeds 1-16; mean over seeds, sd in brackets; none /
// kalman):
//   straight: RMS deviation 0.517 (0.063) / 0.446 (0.098) mm, 0.86 x; the
//             seed-by-seed gain 0.071 mm (sd 0.058, standard error 0.014),
//             better on 14 of 16 seeds; max deviation 1.052 / 0.764 mm;
//             command step 7.40 / 1.26 mT/m; corridor exits 15 / 4;
//   curved:   RMS deviation 0.798 (0.058) / 0.484 (0.119) mm, 0.61 x; gain
//             0.314 mm (standard error 0.027), better on all 16; max
//             deviation 1.200 (the wall, R − r_s) / 0.937 mm; wall contacts
//             989 / 6; command step 7.24 / 1.71 mT/m.
// Seeds 1-8 alone: straight 0.513 / 0.410 mm (0.80 x), curved 0.802 /
// 0.475 mm. Before the filter had the command as its input (a plain
// constant-velocity model, seeds 1-8): 0.572 mm straight, 0.684 mm curved,
// i.e. no gain: the designed gains (GainDesign.h: a = 0.2 per period, β =
// 0.05) make the deviation the loop's answer to position noise, and the
// sphere's motion between samples is the controller's own correction, which
// that filter could only lag. With the expected motion (Controller.h) the
// sideways prediction is exact in this simulator, and the filter averages
// the position over many samples. What is left on the straight vessel is the
// start: the filter begins at the first 1 mm measurement and its error falls
// only as ~σ/√k (RMS deviation 0.55 mm in the first second, 0.41-0.44 mm
// from 3 s on), and the bias it must allow for a command model that is not
// exact (Tracker.h: σ_b0 = 0.2 mm/s would give 0.41 mm, but a 1 mm/s model
// error would then cost more than the finite difference). So the 8-s
// straight run gains ~14 %, the curved one ~40 % (the bend is where the
// finite difference does worst: its noisy positions move the feed-forward's
// tangent and Poiseuille speed, which push the sphere sideways).
TEST(Tracker, LabScenarioOneMillimetreNoiseInAOneMillimetreCorridor)
{
  const int seeds = 16;
  const PathInterpolant straight = mrnav_test::straightVessel(kLabLength_m, kLabRadius_m);
  const PathInterpolant curved = gentlyCurvedVessel();
  for (const auto& [name, path] :
       { std::pair<const char*, const PathInterpolant*>{ "straight", &straight },
         { "curved", &curved } }) {
    const LabRuns difference = labRuns(*path, TrackingFilter::FiniteDifference, seeds);
    const LabRuns kalman = labRuns(*path, TrackingFilter::Kalman, seeds);
    printRuns(name, TrackingFilter::FiniteDifference, difference);
    printRuns(name, TrackingFilter::Kalman, kalman);
    // Both trackers bring the sphere to the target on every seed.
    EXPECT_EQ(difference.reached, seeds)
      << name << ": " << ::testing::PrintToString(difference.failures);
    EXPECT_EQ(kalman.reached, seeds) << name << ": " << ::testing::PrintToString(kalman.failures);

    // The deviation is measurably smaller with the Kalman filter. The same
    // seed is the same noise for both trackers, so the seed-by-seed
    // difference is the filter's doing: its mean must exceed three standard
    // errors, most seeds must gain, and the mean must fall by 10 % (straight)
    // or 30 % (curved); in the bend, by more than the two spreads together.
    const Spread rmsNone = spread(difference.rms_m), rmsKalman = spread(kalman.rms_m);
    std::vector<double> gains;
    int better = 0;
    for (int i = 0; i < seeds; ++i) {
      gains.push_back(difference.rms_m[i] - kalman.rms_m[i]);
      better += kalman.rms_m[i] < difference.rms_m[i];
    }
    const Spread gain = spread(gains);
    std::cout << std::fixed << std::setprecision(3) << name << ": RMS deviation, Kalman "
              << rmsKalman.mean / rmsNone.mean << " x the finite difference; paired gain "
              << gain.mean * 1e3 << " mm (sd " << gain.sd * 1e3 << ", standard error "
              << gain.sd / std::sqrt(double(seeds)) * 1e3 << "), better on " << better << " of "
              << seeds << " seeds\n"
              << std::defaultfloat;
    EXPECT_GT(gain.mean, 3.0 * gain.sd / std::sqrt(double(seeds))) << name;
    EXPECT_GE(better, seeds * 3 / 4) << name;
    const bool bend = std::string(name) == "curved";
    EXPECT_LT(rmsKalman.mean, (bend ? 0.7 : 0.9) * rmsNone.mean) << name;
    if (bend)
      EXPECT_GT(rmsNone.mean - rmsKalman.mean, rmsNone.sd + rmsKalman.sd) << name;

    // The largest deviation too; nothing leaves the lumen (the wall is
    // R − r_s); in the bend the wall is touched far less often.
    const Spread maxNone = spread(difference.max_m), maxKalman = spread(kalman.max_m);
    EXPECT_LT(maxKalman.mean, maxNone.mean) << name;
    EXPECT_LE(maxKalman.max, kLabRadius_m - 0.3e-3 + 1e-9) << name;
    EXPECT_LE(maxNone.max, kLabRadius_m - 0.3e-3 + 1e-9) << name;
    if (bend)
      EXPECT_LT(kalman.contacts, difference.contacts / 10 + 1);

    // The command is far quieter: by more than half, and by more than the
    // seed-to-seed spread of either.
    const Spread jitterNone = spread(difference.jitter_T_per_m);
    const Spread jitterKalman = spread(kalman.jitter_T_per_m);
    EXPECT_LT(jitterKalman.mean, 0.5 * jitterNone.mean) << name;
    EXPECT_GT(jitterNone.mean - jitterKalman.mean, jitterNone.sd + jitterKalman.sd) << name;
  }
}
