// The Kalman filter's clock (Tracker.h): its process noise is continuous
// white noise, so predicting over 2h is predicting twice over h; its
// innovations are consistent (normalised innovation squared, NIS, with the
// mean of χ²₃) on a track drawn from its own model at every sample period
// with one tuning; and it stays consistent in the closed loop when the
// plant is not the controller's model.
#include "NavigationSimulator.h"
#include "PlantMismatch.h"
#include "Tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

namespace {

using namespace mrnav;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 transition(double h)
{
  Matrix6 f = Matrix6::Identity();
  f.topRightCorner<3, 3>().diagonal().setConstant(h);
  return f;
}

double relativeDifference(const Matrix6& a, const Matrix6& b)
{
  return (a - b).norm() / b.norm();
}

ExpectedMotion flowInput()
{
  ExpectedMotion input;
  input.velocity_m_per_s = Eigen::Vector3d(30e-3, 2e-3, 0.0);
  input.flowVelocity_m_per_s = Eigen::Vector3d(25e-3, 0.0, 5e-3);
  return input;
}

TEST(TrackerClock, PredictingOverTwoIntervalsIsPredictingOverTheirSum)
{
  const TrackerConfig config;
  const ExpectedMotion input = flowInput();
  for (const ExpectedMotion* motion : { static_cast<const ExpectedMotion*>(nullptr), &input }) {
    for (double h : { 1e-3, 0.01, 0.05, 0.1, 0.4 }) {
      const Matrix6 once = kalmanProcessNoise(config, motion, h);
      const Matrix6 f = transition(h);
      const Matrix6 twice = f * once * f.transpose() + once;
      EXPECT_LT(relativeDifference(twice, kalmanProcessNoise(config, motion, 2 * h)), 1e-12)
        << (motion ? "with" : "without") << " an input, h = " << h;
      // Ten steps of h/10 as well.
      Matrix6 steps = Matrix6::Zero();
      const Matrix6 tenth = kalmanProcessNoise(config, motion, h / 10);
      const Matrix6 g = transition(h / 10);
      for (int k = 0; k < 10; ++k)
        steps = g * steps * g.transpose() + tenth;
      EXPECT_LT(relativeDifference(steps, kalmanProcessNoise(config, motion, h)), 1e-12);
    }
  }
}

TEST(TrackerClock, AtTheReferencePeriodTheDriftIsTheTunedOne)
{
  // The noises are RMS values over τ = 0.1 s: over that interval the bias
  // (or velocity) spreads by σ τ per axis, as the tuning at T_p = 0.1 s had it.
  TrackerConfig config;
  config.flowBiasProcessNoise_per_s = 0.0;
  config.flowSpeedUncertainty = 0.0;
  const double tau = kProcessNoiseReferencePeriod_s;
  const ExpectedMotion input = flowInput();
  const Matrix6 with = kalmanProcessNoise(config, &input, tau);
  const double sb = config.biasProcessNoise_m_per_s2;
  EXPECT_NEAR(with(3, 3), sb * sb * tau * tau, 1e-12 * sb * sb * tau * tau);
  EXPECT_NEAR(with(0, 3), 0.5 * sb * sb * tau * tau * tau, 1e-12 * sb * sb * tau * tau * tau);
  const Matrix6 without = kalmanProcessNoise(config, nullptr, tau);
  const double sa = config.processNoise_m_per_s2;
  EXPECT_NEAR(without(4, 4), sa * sa * tau * tau, 1e-12 * sa * sa * tau * tau);
  // The along-flow terms act along the flow only.
  TrackerConfig alongFlow;
  alongFlow.biasProcessNoise_m_per_s2 = 0.0;
  const Matrix6 q = kalmanProcessNoise(alongFlow, &input, tau);
  const Eigen::Vector3d across = Eigen::Vector3d(0.0, 1.0, 0.0);
  EXPECT_NEAR((q.bottomRightCorner<3, 3>() * across).norm(), 0.0, 1e-18);
  EXPECT_NEAR((q.topLeftCorner<3, 3>() * across).norm(), 0.0, 1e-18);
}

// A track drawn from the filter's own model: a known input velocity u, a
// bias b that is continuous white noise's integral (densities σ_b² τ across,
// plus κ_fb² τ f fᵀ along the flow), and white velocity noise along the flow
// (κ_f² τ f fᵀ), integrated every millisecond; measured every T_p with σ_m.
// Returns the tracker's mean NIS over the samples after the first second.
double meanInnovationSquaredOnItsOwnModel(const TrackerConfig& config,
                                          double period_s,
                                          double duration_s,
                                          std::uint64_t seed)
{
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal;
  const auto gaussian3 = [&] {
    return Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
  };
  const ExpectedMotion input = flowInput();
  const double tau = kProcessNoiseReferencePeriod_s, dt = 1e-3;
  const Eigen::Vector3d f = input.flowVelocity_m_per_s;
  const Eigen::Vector3d fHat = f.normalized();
  const double biasAcross = config.biasProcessNoise_m_per_s2 * std::sqrt(tau * dt);
  const double biasAlong = config.flowBiasProcessNoise_per_s * f.norm() * std::sqrt(tau * dt);
  const double whiteAlong = config.flowSpeedUncertainty * f.norm() * std::sqrt(tau * dt);

  TrackerConfig c = config;
  c.filter = TrackingFilter::Kalman;
  c.samplePeriod_s = period_s;
  c.innovationGate = 0.0; // every innovation counts
  Tracker tracker(c);
  tracker.reset(Eigen::Vector3d::Zero());
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // The bias starts within the filter's initial spread of it.
  Eigen::Vector3d bias = config.initialBiasSpread_m_per_s * gaussian3() +
                         config.initialFlowBiasSpread * f.norm() * normal(engine) * fHat;
  const long stepsPerSample = std::lround(period_s / dt);
  const long samples = std::lround(duration_s / period_s);
  double sum = 0.0;
  long counted = 0;
  tracker.update(0.0, position + config.measurementNoise_m * gaussian3(), input);
  for (long k = 1; k <= samples; ++k) {
    for (long step = 0; step < stepsPerSample; ++step) {
      // The bias moves within the step (continuous), the position with it.
      const Eigen::Vector3d before = bias;
      bias += biasAcross * gaussian3() + biasAlong * normal(engine) * fHat;
      position +=
        dt * (input.velocity_m_per_s + 0.5 * (before + bias)) + whiteAlong * normal(engine) * fHat;
    }
    const double t = k * period_s;
    tracker.update(t, position + config.measurementNoise_m * gaussian3(), input);
    if (t > 1.0) {
      sum += tracker.lastInnovationSquared();
      ++counted;
    }
  }
  return sum / static_cast<double>(counted);
}

TEST(TrackerClock, OneTuningIsConsistentAtEverySamplePeriod)
{
  // A drift that matters against the measurement noise: σ_b = 3 mm/s² RMS
  // over 0.1 s, so the bias spreads about 0.95 mm/s in a second across the
  // flow; the measurement noise is 0.05 mm.
  TrackerConfig config;
  config.measurementNoise_m = 0.05e-3;
  config.biasProcessNoise_m_per_s2 = 3e-3;
  for (double period : { 0.1, 0.02, 0.01 }) {
    double mean = 0.0;
    const int seeds = 4;
    for (int seed = 1; seed <= seeds; ++seed)
      mean += meanInnovationSquaredOnItsOwnModel(config, period, 40.0, seed) / seeds;
    // N samples of χ²₃: mean 3, standard deviation √(6/N); 4 of them.
    const double n = seeds * (40.0 - 1.0) / period;
    const double bound = 4.0 * std::sqrt(6.0 / n);
    std::cout << "T_p " << period << " s: mean NIS " << mean << " (3 +- " << bound << ")\n";
    EXPECT_NEAR(mean, 3.0, bound) << "T_p = " << period;
  }
}

// Horizontal straight vessel along +x, lumen radius 3 mm, gravity along +y:
// the coils hold the sphere up.
PathInterpolant straightVessel()
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 60; ++i)
    points.emplace_back(60e-3 * i / 60, 0.0, 0.0);
  return PathInterpolant(points, std::vector<double>(points.size(), 3e-3));
}

// Mean NIS over four seeds of the straight vessel's run with the plant
// `mismatch`, the filter allowing for forceUncertainty of the magnetic force.
struct LoopConsistency
{
  double mean = 0.0;
  double bound = 0.0; // four standard errors of the mean of χ²₃
};

LoopConsistency loopConsistency(const char* mismatch, double forceUncertainty)
{
  const PathInterpolant path = straightVessel();
  NavigationOptions options;
  options.gravityDirection = Eigen::Vector3d::UnitY();
  options.safetyMargin_m = 0.1e-3;
  options.timeLimit_s = 20.0;
  options.tracking.filter = TrackingFilter::Kalman;
  options.tracking.noise_m = 0.2e-3;
  options.tracking.kalmanMeasurementNoise_m = 0.2e-3;
  options.tracking.kalmanForceUncertainty = forceUncertainty;
  const NavigationSimulator simulator(path, makeModelParameters(Preset::Physical), options);
  double sum = 0.0;
  long innovations = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const NavigationResult run = simulator.run(seed, parsePlantMismatch(mismatch));
    EXPECT_EQ(run.summary.termination, TerminationReason::ReachedTarget) << mismatch;
    sum += run.summary.meanInnovationSquared * static_cast<double>(run.summary.trackerInnovations);
    innovations += run.summary.trackerInnovations;
  }
  EXPECT_GT(innovations, 200);
  LoopConsistency out;
  out.mean = sum / static_cast<double>(std::max(innovations, 1L));
  out.bound = 4.0 * std::sqrt(6.0 / static_cast<double>(std::max(innovations, 1L)));
  std::cout << mismatch << ", force uncertainty " << forceUncertainty * 100 << " %: mean NIS "
            << out.mean << " over " << innovations << " innovations (3 +- " << out.bound << ")\n";
  return out;
}

TEST(TrackerClock, InTheLoopAPlantWeakerThanTheModelIsAllowedFor)
{
  // Measured (mean NIS): trusting the force model, the exact plant 2.07 and
  // a 3 % weaker one 8.3 (overconfident: its innovations 1.7 times the
  // size it expects); allowing the model-error set's 4.1 %, 2.07 and 2.36.
  // Below 3 on the low side: along the flow the filter is cautious on
  // purpose (κ_f, the flow speed at an estimated radial position).
  const double kForce = 0.0408;
  for (const char* plant : { "none", "magnetisation=-3%", "drag=+20%,sphere-radius=-5%" }) {
    const LoopConsistency c = loopConsistency(plant, kForce);
    EXPECT_LT(c.mean, 3.0 + c.bound) << plant;
    EXPECT_GT(c.mean, 1.5) << plant; // not blind to its measurements
  }
  const LoopConsistency trusting = loopConsistency("magnetisation=-3%", 0.0);
  EXPECT_GT(trusting.mean, 3.0 + trusting.bound);
}

} // namespace
