// Flow waveforms: means, timing after Weissler, user samples without
// overshoot, and Fourier coefficients against independent quadrature.
#include "FlowWaveform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Trapezoid rule over one period: for a periodic C1 piecewise cubic its error
// is O(h^4) times the jumps of Q''', about 1e-18 here.
double periodMean(const mrnav::FlowWaveform& w, int n = 200000)
{
  const double t0 = w.spline().knots().front(), period = w.period_s();
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    sum += w.flowRate_m3_per_s(t0 + period * k / n);
  }
  return sum / n;
}

// (2/T) int Q e^{-i m w t} dt by 16-point Gauss–Legendre on each spline interval
// split in 8, sampling Q through the public interface: independent of the
// closed-form integrals that fourierSeries uses.
std::complex<double> fourierByQuadrature(const mrnav::FlowWaveform& w, int m)
{
  static const double x[8] = { 0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                               0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                               0.9445750230732326, 0.9894009349916499 };
  static const double wt[8] = { 0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                0.0622535239386479, 0.0271524594117541 };
  const std::vector<double>& knots = w.spline().knots();
  const double omega = 2.0 * kPi / w.period_s();
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    for (int p = 0; p < 8; ++p) {
      const double a = knots[k] + (knots[k + 1] - knots[k]) * p / 8.0;
      const double b = knots[k] + (knots[k + 1] - knots[k]) * (p + 1) / 8.0;
      const double c = 0.5 * (a + b), h = 0.5 * (b - a);
      for (int i = 0; i < 8; ++i) {
        for (double s : { -1.0, 1.0 }) {
          const double t = c + s * h * x[i];
          sum += wt[i] * h * w.flowRate_m3_per_s(t) * std::polar(1.0, -m * omega * t);
        }
      }
    }
  }
  return 2.0 / w.period_s() * sum;
}

TEST(FlowWaveform, ConstantIsThePapersOneMillilitrePerSecond)
{
  const mrnav::FlowWaveform w = mrnav::FlowWaveform::constant();
  EXPECT_TRUE(w.isSteady());
  EXPECT_DOUBLE_EQ(w.flowRate_m3_per_s(0.0), 1e-6);
  EXPECT_DOUBLE_EQ(w.flowRate_m3_per_s(123.4), 1e-6);
  EXPECT_DOUBLE_EQ(w.meanFlowRate_m3_per_s(), 1e-6);
  EXPECT_EQ(w.period_s(), 0.0);
  const mrnav::FlowFourierSeries s = w.fourierSeries(10);
  ASSERT_EQ(s.coefficients_m3_per_s.size(), 1u);
  EXPECT_DOUBLE_EQ(s.flowRate_m3_per_s(0.7), 1e-6);
}

TEST(FlowWaveform, PulsatileMeanEqualsRequestedMean)
{
  for (double hr : { 50.0, 60.0, 70.0, 75.0, 120.0, 150.0 }) {
    for (double mean : { 1e-6, 6.5e-6 }) {
      const mrnav::FlowWaveform w =
        hr < 100 ? mrnav::FlowWaveform::normal(mean, hr) : mrnav::FlowWaveform::high(mean, hr);
      EXPECT_NEAR(w.meanFlowRate_m3_per_s(), mean, 1e-12 * mean);
      EXPECT_NEAR(periodMean(w), mean, 1e-9 * mean) << "HR " << hr;
    }
  }
}

TEST(FlowWaveform, PeriodAndSystoleFollowHeartRate)
{
  for (double hr : { 45.0, 60.0, 73.0, 90.0, 120.0, 180.0 }) {
    const mrnav::FlowWaveform w = mrnav::FlowWaveform::normal(6e-6, hr);
    EXPECT_NEAR(w.period_s(), 60.0 / hr, 1e-14);
    EXPECT_NEAR(w.heartRate_bpm(), hr, 1e-10);
    const double lvet = 0.266 - 0.0009 * (hr - 73.0);
    EXPECT_NEAR(w.systolicDuration_s(), lvet, 1e-15);

    // The dicrotic notch (the one local minimum inside the period) sits at
    // the end of ejection, and the systolic peak moves with systole only.
    const int n = 60000;
    const double dt = w.period_s() / n;
    std::vector<double> minima;
    double peakTime = 0.0, peak = -1.0;
    for (int k = 1; k < n; ++k) {
      const double q = w.flowRate_m3_per_s(k * dt);
      if (q > peak) {
        peak = q;
        peakTime = k * dt;
      }
      if (w.flowRateDerivative_m3_per_s2((k - 0.5) * dt) < 0.0 &&
          w.flowRateDerivative_m3_per_s2((k + 0.5) * dt) >= 0.0) {
        minima.push_back(k * dt);
      }
    }
    ASSERT_EQ(minima.size(), 1u) << "HR " << hr;
    EXPECT_NEAR(minima[0], lvet, dt);
    EXPECT_NEAR(peakTime, 0.110 * lvet / 0.266, dt);
    // C1 at the notch and across the seam although systole and diastole are
    // stretched differently.
    // (A C0-only join would jump by about mean/period there.)
    const double slopeScale = 6e-6 / w.period_s();
    EXPECT_NEAR(w.flowRateDerivative_m3_per_s2(lvet - 1e-12),
                w.flowRateDerivative_m3_per_s2(lvet + 1e-12),
                1e-7 * slopeScale);
    EXPECT_NEAR(w.flowRateDerivative_m3_per_s2(-1e-12),
                w.flowRateDerivative_m3_per_s2(1e-12),
                1e-7 * slopeScale);
  }
  // Diastole takes up the change: at 120 bpm systole is 0.2237 s of 0.5 s.
  const mrnav::FlowWaveform high = mrnav::FlowWaveform::high(6e-6);
  EXPECT_NEAR(high.systolicDuration_s(), 0.2237, 1e-12);
  EXPECT_NEAR(high.period_s() - high.systolicDuration_s(), 0.2763, 1e-12);
  EXPECT_EQ(high.kind(), mrnav::FlowWaveformKind::High);
  EXPECT_THROW(mrnav::FlowWaveform::normal(6e-6, 10.0), std::invalid_argument);
  EXPECT_THROW(mrnav::FlowWaveform::high(6e-6, 400.0), std::invalid_argument);
}

TEST(FlowWaveform, PulsatileShapeIsPhysiological)
{
  const mrnav::FlowWaveform w = mrnav::FlowWaveform::normal(6.5e-6, 70.0);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 10000; ++k) {
    const double q = w.flowRate_m3_per_s(w.period_s() * k / 10000.0);
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
  EXPECT_GT(lo, 0.0); // forward flow throughout, as in the carotid
  EXPECT_NEAR(hi / 6.5e-6, 2.4, 0.1);
  EXPECT_NEAR((hi - lo) / 6.5e-6, 1.87, 0.1);
  // Periodic in time, also for negative times.
  EXPECT_NEAR(w.flowRate_m3_per_s(0.3), w.flowRate_m3_per_s(0.3 + 5 * w.period_s()), 1e-18);
  EXPECT_NEAR(w.flowRate_m3_per_s(0.3), w.flowRate_m3_per_s(0.3 - 3 * w.period_s()), 1e-18);
}

TEST(FlowWaveform, UserSamplesAreReproducedWithoutOvershoot)
{
  // A spiky waveform with reverse flow, like a femoral artery, in ml/s -> m^3/s.
  const std::vector<double> t = { 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.7, 0.9, 1.1 };
  std::vector<double> q = { 1.0, 12.0, 14.0, 2.0, -4.0, -1.0, 1.5, 1.5, 0.5, 1.0 };
  for (double& v : q) {
    v *= 1e-6;
  }
  const mrnav::FlowWaveform w = mrnav::FlowWaveform::fromSamples(t, q);
  EXPECT_EQ(w.kind(), mrnav::FlowWaveformKind::Samples);
  EXPECT_NEAR(w.period_s(), 1.0, 1e-15);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(w.flowRate_m3_per_s(t[k]), q[k], 1e-20);
    EXPECT_NEAR(w.flowRate_m3_per_s(t[k] + 2.0), q[k], 1e-18);
  }
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double lo = std::min(q[k], q[k + 1]), hi = std::max(q[k], q[k + 1]);
    for (int i = 1; i < 100; ++i) {
      const double v = w.flowRate_m3_per_s(t[k] + (t[k + 1] - t[k]) * i / 100.0);
      EXPECT_GE(v, lo - 1e-20);
      EXPECT_LE(v, hi + 1e-20);
    }
  }
  // Mean: the spline's exact integral against independent quadrature.
  EXPECT_NEAR(w.meanFlowRate_m3_per_s(), periodMean(w), 1e-9 * 1e-6);
}

TEST(FlowWaveform, OpenSamplesWithExplicitPeriod)
{
  const mrnav::FlowWaveform w =
    mrnav::FlowWaveform::fromSamples({ 0.0, 0.2, 0.4 }, { 2e-6, 5e-6, 3e-6 }, 0.8);
  EXPECT_NEAR(w.period_s(), 0.8, 1e-15);
  EXPECT_NEAR(w.flowRate_m3_per_s(0.8), 2e-6, 1e-20);
  EXPECT_NEAR(w.flowRate_m3_per_s(0.4), 3e-6, 1e-20);
  for (int i = 1; i < 100; ++i) { // closing interval 0.4 -> 0.8 stays between 3 and 2
    const double v = w.flowRate_m3_per_s(0.4 + 0.4 * i / 100.0);
    EXPECT_GE(v, 2e-6 - 1e-20);
    EXPECT_LE(v, 3e-6 + 1e-20);
  }
}

TEST(FlowWaveform, RejectsBadSamples)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using W = mrnav::FlowWaveform;
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5, 1.0 }, { 1.0, 2.0, 1.5 }), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5, 0.5, 1.0 }, { 1, 2, 3, 1 }), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, nan, 1.0 }, { 1, 2, 1 }), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5, 1.0 }, { 1, nan, 1 }), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5, 1.0 }, { 1, 2, 3 }, 0.9), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5 }, { 1, 2 }), std::invalid_argument);
  EXPECT_THROW(W::fromSamples({ 0.0, 0.5 }, { 1, 2, 3 }, 1.0), std::invalid_argument);
  EXPECT_THROW(W::constant(1e-6).flowRate_m3_per_s(nan), std::invalid_argument);
}

TEST(FlowWaveform, ScaledToMeanKeepsShape)
{
  const mrnav::FlowWaveform w = mrnav::FlowWaveform::normal(1e-6);
  const mrnav::FlowWaveform s = w.scaledToMean(6.5e-6);
  EXPECT_NEAR(s.meanFlowRate_m3_per_s(), 6.5e-6, 1e-20);
  EXPECT_NEAR(s.flowRate_m3_per_s(0.37), 6.5 * w.flowRate_m3_per_s(0.37), 1e-18);
  EXPECT_EQ(s.systolicDuration_s(), w.systolicDuration_s());
}

TEST(FlowWaveform, FourierCoefficientsMatchQuadratureAndRebuildTheWaveform)
{
  const std::vector<double> t = { 0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.85 };
  const std::vector<double> q = { 1e-6, 4e-6, 6e-6, 2e-6, 2.5e-6, 1.5e-6, 1e-6 };
  for (const mrnav::FlowWaveform& w :
       { mrnav::FlowWaveform::normal(6e-6, 70.0), mrnav::FlowWaveform::fromSamples(t, q) }) {
    const mrnav::FlowFourierSeries s = w.fourierSeries(40);
    ASSERT_EQ(s.coefficients_m3_per_s.size(), 41u);
    EXPECT_NEAR(s.angularFrequency_rad_per_s, 2 * kPi / w.period_s(), 1e-12);
    EXPECT_EQ(s.coefficients_m3_per_s[0], w.meanFlowRate_m3_per_s());
    for (int m : { 1, 2, 5, 13, 40 }) {
      const std::complex<double> expected = fourierByQuadrature(w, m);
      EXPECT_LT(std::abs(s.coefficients_m3_per_s[m] - expected), 1e-12 * w.meanFlowRate_m3_per_s())
        << "harmonic " << m;
    }
    // The series converges to Q(t): C1 with n^-3 coefficients, so the error
    // of a truncation at N harmonics falls roughly as N^-2.
    auto maxError = [&](int harmonics) {
      const mrnav::FlowFourierSeries series = w.fourierSeries(harmonics);
      double e = 0.0;
      for (int k = 0; k < 500; ++k) {
        const double time = t[0] + w.period_s() * k / 500.0;
        e = std::max(e, std::abs(series.flowRate_m3_per_s(time) - w.flowRate_m3_per_s(time)));
      }
      return e / w.meanFlowRate_m3_per_s();
    };
    const double e25 = maxError(25), e100 = maxError(100), e400 = maxError(400);
    EXPECT_LT(e100, e25 / 8.0);
    EXPECT_LT(e400, e100 / 8.0);
    EXPECT_LT(e400, 1e-4);
  }
  EXPECT_THROW(mrnav::FlowWaveform::normal().fourierSeries(-1), std::invalid_argument);
}

} // namespace
