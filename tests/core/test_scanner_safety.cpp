// Scanner limits, dB/dt and PNS against the worked examples of PHYSICS.md:
//   40 mT/m in 0.2 ms: slew 200 T/m/s, dB/dt at 0.5 m = 100 T/s; normal-mode
//   limit 0.8·20·(1 + 0.36/0.2) = 44.8 T/s → 223.2 % (fails).
//   40 mT/m in 1 ms: 40 T/m/s → 20 T/s; limit 0.8·20·(1 + 0.36/1) = 21.76 T/s
//   → 91.9 % (passes).
// The moving-window RMS (coil heating) against integrals of G² done by hand.

#include "ScannerSafety.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace mrnav;

namespace {

// 0 → amplitude on one axis in rampTime, then held until 5 ms.
GradientWaveform singleRamp(int axis, double amplitude_T_per_m, double rampTime_s)
{
  GradientWaveform w;
  Eigen::Vector3d top = Eigen::Vector3d::Zero();
  top[axis] = amplitude_T_per_m;
  w.time_s = { 0.0, rampTime_s, 5e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(), top, top };
  return w;
}

ScannerLimits limitsIn(PnsMode mode)
{
  ScannerLimits limits;
  limits.pnsMode = mode;
  return limits;
}

} // namespace

TEST(ScannerSafety, DbdtIsSlewTimesDistance)
{
  EXPECT_DOUBLE_EQ(dbdt_T_per_s(200.0, 0.5), 100.0);
  EXPECT_DOUBLE_EQ(dbdt_T_per_s(-40.0, 0.5), 20.0);
  EXPECT_DOUBLE_EQ(paperDbdt_T_per_s(40e-3, 0.2e-3, 0.5), 100.0);
  EXPECT_DOUBLE_EQ(paperDbdt_T_per_s(40e-3, 1e-3, 0.5), 20.0);
  EXPECT_THROW(paperDbdt_T_per_s(40e-3, 0.0, 0.5), std::invalid_argument);
  EXPECT_THROW(dbdt_T_per_s(1.0, -0.5), std::invalid_argument);
}

TEST(ScannerSafety, HyperbolicThresholdAndModes)
{
  EXPECT_DOUBLE_EQ(pnsModeFraction(PnsMode::Normal), 0.8);
  EXPECT_DOUBLE_EQ(pnsModeFraction(PnsMode::FirstLevel), 1.0);
  EXPECT_NEAR(pnsThreshold_T_per_s(0.2e-3, 20.0, 0.36e-3), 56.0, 1e-12);
  EXPECT_NEAR(pnsLimit_T_per_s(0.2e-3, limitsIn(PnsMode::Normal)), 44.8, 1e-12);
  EXPECT_NEAR(pnsLimit_T_per_s(1e-3, limitsIn(PnsMode::Normal)), 21.76, 1e-12);
  EXPECT_NEAR(pnsLimit_T_per_s(1e-3, limitsIn(PnsMode::FirstLevel)), 27.2, 1e-12);
  // Long ramps approach the rheobase.
  EXPECT_NEAR(pnsThreshold_T_per_s(1.0, 20.0, 0.36e-3), 20.0072, 1e-9);
  EXPECT_THROW(pnsThreshold_T_per_s(0.0, 20.0, 0.36e-3), std::invalid_argument);
  EXPECT_THROW(pnsThreshold_T_per_s(1e-3, -20.0, 0.36e-3), std::invalid_argument);
}

TEST(ScannerSafety, WorkedExampleFastRampFails)
{
  const PnsReport report = hyperbolicPnsReport(singleRamp(1, 40e-3, 0.2e-3), ScannerLimits{});
  EXPECT_NEAR(report.peakDbdt_T_per_s.y(), 100.0, 1e-9);
  EXPECT_NEAR(report.percentOfLimitPerAxis.y(), 100.0 * 100.0 / 44.8, 1e-9);
  EXPECT_NEAR(report.percentOfLimitTotal, 223.214, 1e-3);
  EXPECT_EQ(report.percentOfLimitPerAxis.x(), 0.0);
  EXPECT_NEAR(report.worstTime_s, 0.2e-3, 1e-15);
  EXPECT_FALSE(report.withinLimit);
}

TEST(ScannerSafety, WorkedExampleSlowRampPasses)
{
  const PnsReport report = hyperbolicPnsReport(singleRamp(1, 40e-3, 1e-3), ScannerLimits{});
  EXPECT_NEAR(report.peakDbdt_T_per_s.y(), 20.0, 1e-9);
  EXPECT_NEAR(report.percentOfLimitTotal, 100.0 * 20.0 / 21.76, 1e-9); // 91.9 %
  EXPECT_TRUE(report.withinLimit);
  // The same ramp in first-level mode: 20/27.2.
  EXPECT_NEAR(hyperbolicPnsReport(singleRamp(1, 40e-3, 1e-3), limitsIn(PnsMode::FirstLevel))
                .percentOfLimitTotal,
              100.0 * 20.0 / 27.2,
              1e-9);
}

TEST(ScannerSafety, EffectiveDurationOfARampIsStepOverPeakSlew)
{
  // A ramp whose slew halves midway: 20 mT/m in 0.1 ms, then 20 mT/m in
  // 0.2 ms. τ_eff = 40 mT/m / 200 T/m/s = 0.2 ms → limit 44.8 T/s; the fast
  // part gives 100 T/s → 223 %, the slow part 50 T/s → 112 %.
  GradientWaveform w;
  w.time_s = { 0.0, 0.1e-3, 0.3e-3, 1e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(0, 20e-3, 0),
                         Eigen::Vector3d(0, 40e-3, 0),
                         Eigen::Vector3d(0, 40e-3, 0) };
  const PnsReport report = hyperbolicPnsReport(w, ScannerLimits{});
  EXPECT_NEAR(report.percentOfLimitTotal, 100.0 * 100.0 / 44.8, 1e-9);
  EXPECT_NEAR(report.worstTime_s, 0.1e-3, 1e-15);
}

TEST(ScannerSafety, TotalIsRootSumSquareOfAxes)
{
  // Equal 1 ms ramps on x and y: each 91.9 %, total √2 · 91.9 % = 130 %.
  GradientWaveform w;
  w.time_s = { 0.0, 1e-3, 2e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(40e-3, 40e-3, 0),
                         Eigen::Vector3d(40e-3, 40e-3, 0) };
  const PnsReport report = hyperbolicPnsReport(w, ScannerLimits{});
  const double perAxis = 100.0 * 20.0 / 21.76;
  EXPECT_NEAR(report.percentOfLimitPerAxis.x(), perAxis, 1e-9);
  EXPECT_NEAR(report.percentOfLimitPerAxis.y(), perAxis, 1e-9);
  EXPECT_NEAR(report.percentOfLimitTotal, std::sqrt(2.0) * perAxis, 1e-9);
  EXPECT_FALSE(report.withinLimit);
}

TEST(ScannerSafety, NerveResponseReproducesTheHyperbolicLawOnY)
{
  // A ramp of duration τ at dB/dt D peaks at D τ/(c + τ) = threshold ratio.
  for (double ramp : { 0.05e-3, 0.2e-3, 1e-3, 3e-3 }) {
    const GradientWaveform w = singleRamp(1, 40e-3, ramp);
    const double hyperbolic = hyperbolicPnsReport(w, ScannerLimits{}).percentOfLimitTotal;
    const PnsReport nerve = nerveResponsePnsReport(w, ScannerLimits{});
    EXPECT_NEAR(nerve.percentOfLimitTotal, hyperbolic, 1e-9 * hyperbolic) << ramp;
    EXPECT_NEAR(nerve.worstTime_s, ramp, 1e-15);
  }
  EXPECT_FALSE(nerveResponsePnsReport(singleRamp(1, 40e-3, 0.2e-3), ScannerLimits{}).withinLimit);
  EXPECT_TRUE(nerveResponsePnsReport(singleRamp(1, 40e-3, 1e-3), ScannerLimits{}).withinLimit);
}

TEST(ScannerSafety, NerveResponseAxisWeights)
{
  const double onY =
    nerveResponsePnsReport(singleRamp(1, 40e-3, 0.2e-3), ScannerLimits{}).percentOfLimitTotal;
  const PnsReport onX = nerveResponsePnsReport(singleRamp(0, 40e-3, 0.2e-3), ScannerLimits{});
  const PnsReport onZ = nerveResponsePnsReport(singleRamp(2, 40e-3, 0.2e-3), ScannerLimits{});
  EXPECT_NEAR(onX.percentOfLimitTotal, 0.8 * onY, 1e-9);
  EXPECT_NEAR(onX.percentOfLimitPerAxis.x(), 0.8 * onY, 1e-9);
  EXPECT_NEAR(onZ.percentOfLimitTotal, 0.7 * onY, 1e-9);
}

TEST(ScannerSafety, LongRampAtRheobaseGivesOneHundredPercent)
{
  // dB/dt = r_b = 20 T/s at 0.5 m: slew 40 T/m/s held for 1 s. The response
  // reaches 20 (1 − c/(c + 1 s)) T/s: 100 % of the threshold within 0.036 %.
  GradientWaveform w;
  w.time_s = { 0.0, 1.0 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 40.0, 0) };
  NerveResponseOptions options;
  options.memory_s = 10.0;
  const double expected = 100.0 * (1.0 - 0.36e-3 / (0.36e-3 + 1.0));
  EXPECT_NEAR(nerveResponsePnsReport(w, limitsIn(PnsMode::FirstLevel), options).percentOfLimitTotal,
              expected,
              1e-9);
  EXPECT_NEAR(nerveResponsePnsReport(w, limitsIn(PnsMode::Normal), options).percentOfLimitTotal,
              expected / 0.8,
              1e-9);
}

TEST(ScannerSafety, ConvolutionIsExactForPiecewiseLinearWaveforms)
{
  // Compare with brute-force quadrature of ∫ dG/dt(t') r c/(c + t − t')² dt'.
  GradientWaveform w;
  w.time_s = { 0.0, 0.3e-3, 0.8e-3, 1.1e-3, 1.5e-3, 2.6e-3, 3.0e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d(0, 0, 0),
                         Eigen::Vector3d(10e-3, -20e-3, 5e-3),
                         Eigen::Vector3d(10e-3, 30e-3, 5e-3),
                         Eigen::Vector3d(-5e-3, 30e-3, 0),
                         Eigen::Vector3d(-5e-3, 0, 0),
                         Eigen::Vector3d(20e-3, 10e-3, -10e-3),
                         Eigen::Vector3d(0, 0, 0) };
  const ScannerLimits limits;
  const auto response = nerveResponse_T_per_s(w, limits);
  const auto slews = slewRates_T_per_m_per_s(w);
  const double c = limits.pnsChronaxie_s;
  const Eigen::Vector3d weights(0.8, 1.0, 0.7);
  for (std::size_t n = 1; n < w.time_s.size(); ++n) {
    const double t = w.time_s[n];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      const int pieces = 20000;
      const double h = (w.time_s[k + 1] - w.time_s[k]) / pieces;
      for (int i = 0; i < pieces; ++i) {
        const double tp = w.time_s[k] + (i + 0.5) * h;
        sum += slews[k] * (c / ((c + t - tp) * (c + t - tp))) * h;
      }
    }
    const Eigen::Vector3d expected = sum.cwiseProduct(weights) * 0.5;
    EXPECT_LT((response[n] - expected).norm(), 1e-6 * expected.norm()) << "sample " << n;
  }
  EXPECT_EQ(response[0].norm(), 0.0);
}

TEST(ScannerSafety, MemoryDropsOnlyTinyTails)
{
  // A 1 ms ramp followed by 3 s of hold and a second identical ramp: with a
  // 1 s memory the first ramp is forgotten; its tail at the second ramp's
  // end would have been ≤ D · c/(c + 3 s), 0.012 % of D.
  GradientWaveform w;
  w.time_s = { 0.0, 1e-3, 3.001, 3.002 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(0, 20e-3, 0),
                         Eigen::Vector3d(0, 20e-3, 0),
                         Eigen::Vector3d(0, 40e-3, 0) };
  NerveResponseOptions shortMemory;
  shortMemory.memory_s = 1.0;
  NerveResponseOptions longMemory;
  longMemory.memory_s = 100.0;
  const auto a = nerveResponse_T_per_s(w, ScannerLimits{}, shortMemory);
  const auto b = nerveResponse_T_per_s(w, ScannerLimits{}, longMemory);
  const double dbdt = 20e-3 / 1e-3 * 0.5; // 10 T/s
  EXPECT_LT((a.back() - b.back()).norm(), dbdt * 0.36e-3 / 3.0);
  EXPECT_GT((a.back() - b.back()).norm(), 0.0);
  EXPECT_NEAR(a.back().y(), dbdt * 1e-3 / (0.36e-3 + 1e-3), 1e-12);
}

TEST(ScannerSafety, SlewRatesAndHardwareLimits)
{
  GradientWaveform w;
  w.time_s = { 0.0, 0.1e-3, 0.3e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(),
                         Eigen::Vector3d(10e-3, -15e-3, 0),
                         Eigen::Vector3d(10e-3, 35e-3, 0) };
  const auto slews = slewRates_T_per_m_per_s(w);
  ASSERT_EQ(slews.size(), 2u);
  EXPECT_TRUE(slews[0].isApprox(Eigen::Vector3d(100.0, -150.0, 0.0), 1e-12));
  EXPECT_TRUE(slews[1].isApprox(Eigen::Vector3d(0.0, 250.0, 0.0), 1e-12));

  const GradientLimitsReport report = checkGradientLimits(w, ScannerLimits{});
  EXPECT_NEAR(report.maxAbsGradient_T_per_m.y(), 35e-3, 1e-15);
  EXPECT_NEAR(report.maxAbsSlewRate_T_per_m_per_s.y(), 250.0, 1e-9);
  EXPECT_TRUE(report.amplitudeWithinLimit); // 35 ≤ 40 mT/m per axis
  EXPECT_FALSE(report.slewWithinLimit);     // 250 > 200 T/m/s

  ScannerLimits norm;
  norm.clampMode = GradientClampMode::Norm;
  norm.maxGradient_T_per_m = 36e-3; // |(10, 35)| = 36.4 mT/m
  EXPECT_FALSE(checkGradientLimits(w, norm).amplitudeWithinLimit);
}

TEST(ScannerSafety, CommandWaveformRampsAtTheSlewLimitAndHolds)
{
  // Commands every 0.1 s; 40 mT/m at 200 T/m/s takes 0.2 ms.
  const std::vector<double> times = { 0.0, 0.1, 0.2 };
  const std::vector<Eigen::Vector3d> commands = { Eigen::Vector3d(0, 40e-3, 0),
                                                  Eigen::Vector3d(20e-3, 40e-3, 0),
                                                  Eigen::Vector3d(0, 0, 0) };
  const GradientWaveform w = commandWaveform(times, commands, 200.0, 0.3);
  ASSERT_EQ(w.time_s.size(), 7u);
  EXPECT_NEAR(w.time_s[1], 0.2e-3, 1e-15);
  EXPECT_TRUE(w.gradient_T_per_m[1].isApprox(commands[0]));
  EXPECT_NEAR(w.time_s[3], 0.1 + 0.1e-3, 1e-15); // 20 mT/m step on x
  EXPECT_NEAR(w.time_s[5], 0.2 + 0.2e-3, 1e-15);
  EXPECT_TRUE(w.gradient_T_per_m.back().isZero());
  const GradientLimitsReport limits = checkGradientLimits(w, ScannerLimits{});
  EXPECT_NEAR(limits.maxAbsSlewRate_T_per_m_per_s.maxCoeff(), 200.0, 1e-6);
  EXPECT_TRUE(limits.slewWithinLimit);

  // A ramp cut short by the next command continues from where it was.
  EXPECT_TRUE(
    rampedGradient_T_per_m(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 40e-3, 20e-3), 200.0, 0.1e-3)
      .isApprox(Eigen::Vector3d(0, 20e-3, 10e-3)));
  const GradientWaveform cut = commandWaveform(
    { 0.0, 0.1e-3 }, { Eigen::Vector3d(0, 40e-3, 0), Eigen::Vector3d::Zero() }, 200.0, 1e-3);
  EXPECT_TRUE(cut.gradient_T_per_m[1].isApprox(Eigen::Vector3d(0, 20e-3, 0)));
  EXPECT_NEAR(cut.time_s[2], 0.2e-3, 1e-15);
}

TEST(ScannerSafety, RejectsMalformedWaveforms)
{
  GradientWaveform w;
  w.time_s = { 0.0, 1e-3 };
  w.gradient_T_per_m = { Eigen::Vector3d::Zero() };
  EXPECT_THROW(w.validate(), std::invalid_argument);
  w.gradient_T_per_m.push_back(Eigen::Vector3d::Zero());
  EXPECT_NO_THROW(w.validate());
  w.time_s[1] = 0.0;
  EXPECT_THROW(hyperbolicPnsReport(w, ScannerLimits{}), std::invalid_argument);
  w.time_s[1] = 1e-3;
  w.gradient_T_per_m[1].x() = std::nan("");
  EXPECT_THROW(nerveResponsePnsReport(w, ScannerLimits{}), std::invalid_argument);
  ScannerLimits bad;
  bad.pnsChronaxie_s = 0.0;
  w.gradient_T_per_m[1].x() = 0.0;
  EXPECT_THROW(hyperbolicPnsReport(w, bad), std::invalid_argument);
}

namespace {

/// Piecewise-linear waveform on one axis through (time, level) corners.
GradientWaveform corners(int axis, const std::vector<std::pair<double, double>>& points)
{
  GradientWaveform w;
  for (const auto& [t, g] : points) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[axis] = g;
    w.time_s.push_back(t);
    w.gradient_T_per_m.push_back(v);
  }
  return w;
}

} // namespace

TEST(ScannerSafety, MovingRmsPeaksBetweenBreakpointsExactly)
{
  // A triangle 0 → 40 mT/m in 20 s and back in 20 s (g = 2t mT/m on the way
  // up). Over 10 s the heaviest window is the symmetric one, [15, 25] s:
  // ∫ g² = 2 · 4 (20³ − 15³)/3 = 12333.3 (mT/m)² s, RMS √1233.3 = 35.119
  // mT/m, ending at 25 s, where no breakpoint of G(t) or G(t − 10 s) lies.
  // The windows that end on breakpoints ([10, 20], [20, 30]) give only
  // √(4 (20³ − 10³)/3 / 10) = 30.55 mT/m.
  const GradientWaveform w = corners(1, { { 0.0, 0.0 }, { 20.0, 40e-3 }, { 40.0, 0.0 } });
  const MovingRms rms = movingRmsGradient(w, 10.0, 1);
  EXPECT_FALSE(rms.wholeRun);
  EXPECT_EQ(rms.window_s, 10.0);
  const auto peak = std::max_element(rms.rms_T_per_m.begin(), rms.rms_T_per_m.end());
  EXPECT_NEAR(*peak, std::sqrt(8.0 * (8000.0 - 3375.0) / 3.0 / 10.0) * 1e-3, 1e-12);
  EXPECT_NEAR(rms.windowEnd_s[peak - rms.rms_T_per_m.begin()], 25.0, 1e-9);
  // The first window, [0, 10] s: √(4 · 10³/3 / 10) = 11.55 mT/m.
  EXPECT_NEAR(rms.rms_T_per_m.front(), std::sqrt(4.0 * 1000.0 / 3.0 / 10.0) * 1e-3, 1e-12);
  const auto at20 = std::find(rms.windowEnd_s.begin(), rms.windowEnd_s.end(), 20.0);
  ASSERT_NE(at20, rms.windowEnd_s.end());
  EXPECT_NEAR(rms.rms_T_per_m[at20 - rms.windowEnd_s.begin()],
              std::sqrt(4.0 * 7000.0 / 3.0 / 10.0) * 1e-3,
              1e-12);

  // The other axes carry nothing; |G| is the y axis here.
  EXPECT_EQ(movingRmsGradient(w, 10.0, 0).rms_T_per_m.front(), 0.0);
  ScannerLimits limits;
  const RmsReport report = rmsGradientReport(w, limits);
  EXPECT_NEAR(report.maxPerAxis_T_per_m.y(), *peak, 1e-15);
  EXPECT_NEAR(report.maxNorm_T_per_m, *peak, 1e-15);
  EXPECT_NEAR(report.worstEndPerAxis_s.y(), 25.0, 1e-9);
  EXPECT_TRUE(report.withinLimit); // fraction 1: 35.1 ≤ 40 mT/m
  limits.maxRmsFraction = 0.85;    // 34 mT/m
  EXPECT_FALSE(rmsGradientReport(w, limits).withinLimit);
  EXPECT_FALSE(checkGradientLimits(w, limits).rms.withinLimit);
}

TEST(ScannerSafety, MovingRmsOfARunShorterThanTheWindowIsTheWholeRun)
{
  // 0 → 40 → 0 mT/m over 4 s: RMS 40/√3 = 23.09 mT/m, over 4 s, not 10.
  const GradientWaveform w = corners(2, { { 0.0, 0.0 }, { 2.0, 40e-3 }, { 4.0, 0.0 } });
  const RmsReport report = rmsGradientReport(w, ScannerLimits{});
  EXPECT_TRUE(report.wholeRun);
  EXPECT_DOUBLE_EQ(report.window_s, 4.0);
  EXPECT_NEAR(report.maxPerAxis_T_per_m.z(), 40e-3 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(report.worstEndPerAxis_s.z(), 4.0, 0.0);
}

TEST(ScannerSafety, RmsNormCombinesTheAxes)
{
  // 30 mT/m on x and on y for 20 s: 30 mT/m per axis, 42.43 mT/m of |G|.
  GradientWaveform w;
  w.time_s = { 0.0, 1e-3, 20.0, 20.001 };
  const Eigen::Vector3d on(30e-3, 30e-3, 0.0);
  w.gradient_T_per_m = { Eigen::Vector3d::Zero(), on, on, Eigen::Vector3d::Zero() };
  ScannerLimits limits;
  limits.maxGradient_T_per_m = 60e-3;
  limits.maxRmsFraction = 0.6; // 36 mT/m
  RmsReport report = rmsGradientReport(w, limits);
  EXPECT_NEAR(report.maxPerAxis_T_per_m.x(), 30e-3, 1e-15);
  EXPECT_NEAR(report.maxNorm_T_per_m, std::sqrt(2.0) * 30e-3, 1e-15);
  EXPECT_TRUE(report.withinLimit);
  limits.clampMode = GradientClampMode::Norm;
  EXPECT_FALSE(rmsGradientReport(w, limits).withinLimit);
}

TEST(ScannerSafety, RmsExcessesCoverThePlayedStretchOfTheWindowsAboveTheLevel)
{
  // 40 mT/m from 10 to 15 s (0.2 ms ramps), zero otherwise, to 25 s. A 10 s
  // window holds 40 √(overlap/10) mT/m: above 20 mT/m while it overlaps the
  // burst by more than 2.5 s, i.e. for windows ending from 12.5 to 22.5 s,
  // which cover 2.5-22.5 s. Peak 40/√2 = 28.28 mT/m, first for the window
  // ending at 15 s (to the ramps).
  const GradientWaveform w = corners(0,
                                     { { 0.0, 0.0 },
                                       { 10.0, 0.0 },
                                       { 10.0002, 40e-3 },
                                       { 15.0, 40e-3 },
                                       { 15.0002, 0.0 },
                                       { 25.0, 0.0 } });
  const std::vector<RmsExcess> excesses = rmsExcesses(w, 10.0, 0, 20e-3);
  ASSERT_EQ(excesses.size(), 1u);
  EXPECT_NEAR(excesses[0].firstEnd_s, 12.5, 1e-3);
  EXPECT_NEAR(excesses[0].lastEnd_s, 22.5, 1e-3);
  EXPECT_NEAR(excesses[0].from_s, 2.5, 1e-3);
  EXPECT_NEAR(excesses[0].to_s, 22.5, 1e-3);
  EXPECT_NEAR(excesses[0].peak_T_per_m, 40e-3 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(excesses[0].peakEnd_s, 15.0, 1e-3);
  EXPECT_TRUE(rmsExcesses(w, 10.0, 0, 29e-3).empty());
  EXPECT_TRUE(rmsExcesses(w, 10.0, 1, 1e-6).empty());
}

TEST(ScannerSafety, RmsRejectsBadWindowsAndAxes)
{
  const GradientWaveform w = corners(0, { { 0.0, 0.0 }, { 1.0, 1e-3 } });
  EXPECT_THROW(movingRmsGradient(w, 0.0, 0), std::invalid_argument);
  EXPECT_THROW(movingRmsGradient(w, 1.0, 3), std::invalid_argument);
  ScannerLimits limits;
  limits.maxRmsFraction = 0.0;
  EXPECT_THROW(rmsGradientReport(w, limits), std::invalid_argument);
  limits.maxRmsFraction = 0.5;
  limits.rmsWindow_s = -1.0;
  EXPECT_THROW(checkGradientLimits(w, limits), std::invalid_argument);
}
