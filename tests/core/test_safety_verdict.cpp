// The one safety verdict (SafetyVerdict.h): each limit against a hand
// calculation, the run's part, and the property that the waveform filter's
// judgement and the writer's interlock (the same waveform, read back from
// mT/m) agree.
#include "PulseqSequence.h"
#include "SafetyVerdict.h"
#include "WaveformCues.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

namespace {

using mrnav::GradientWaveform;
using mrnav::judgeSafety;
using mrnav::RunOutcome;
using mrnav::ScannerLimits;

RunOutcome reached()
{
  RunOutcome run;
  run.reachedTarget = true;
  return run;
}

/// 0 → amplitude on `axis` in `rise`, held for 10 ms, back to 0 in `rise`.
GradientWaveform trapezoid(int axis, double amplitude_T_per_m, double rise_s)
{
  GradientWaveform w;
  const double times[] = { 0.0, rise_s, rise_s + 10e-3, 2 * rise_s + 10e-3 };
  const double levels[] = { 0.0, amplitude_T_per_m, amplitude_T_per_m, 0.0 };
  for (int n = 0; n < 4; ++n) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    g[axis] = levels[n];
    w.time_s.push_back(times[n]);
    w.gradient_T_per_m.push_back(g);
  }
  return w;
}

bool hasReason(const mrnav::SafetyVerdict& v, const std::string& kind, const std::string& words)
{
  for (const auto& r : v.reasons) {
    if (r.kind == kind && r.message.find(words) != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(SafetyVerdict, QuietWaveformAndFinishedRunAreSafe)
{
  // 10 mT/m in 1 ms: 10 T/m/s slew, 5 T/s at 0.5 m, far below 21.8 T/s.
  const auto v = judgeSafety(trapezoid(1, 10e-3, 1e-3), ScannerLimits{}, reached());
  EXPECT_TRUE(v.safe);
  EXPECT_TRUE(v.reasons.empty());
  EXPECT_EQ(mrnav::joinReasons(v), "");
}

TEST(SafetyVerdict, CommandsClampedExactlyAtTheLimitsPass)
{
  // 40 mT/m reached at exactly 200 T/m/s (0.2 ms) in first-level mode:
  // 100 T/s against r_b (1 + c/τ) = 20 (1 + 0.36/0.2) = 56 T/s would fail
  // PNS, so take the hyperbolic law out with a huge rheobase; amplitude and
  // slew sit on their limits to the last bit and must pass.
  ScannerLimits limits;
  limits.pnsRheobase_T_per_s = 1e6;
  const auto v = judgeSafety(trapezoid(0, 40e-3, 0.2e-3), limits, reached());
  EXPECT_TRUE(v.safe) << mrnav::joinReasons(v);
}

TEST(SafetyVerdict, AmplitudeAboveGmaxIsNamedWithAxisAndValue)
{
  const auto v = judgeSafety(trapezoid(1, 45e-3, 2e-3), ScannerLimits{}, reached());
  EXPECT_FALSE(v.safe);
  EXPECT_TRUE(hasReason(v, "amplitude", "|G| on y reaches 45.00 mT/m")) << mrnav::joinReasons(v);
  EXPECT_TRUE(hasReason(v, "amplitude", "above G_max 40.00 mT/m (a limit per axis)"));
}

TEST(SafetyVerdict, SlewAboveTheLimitIsNamed)
{
  // 20 mT/m in 0.05 ms: 400 T/m/s against 200.
  ScannerLimits limits;
  limits.pnsRheobase_T_per_s = 1e6;
  const auto v = judgeSafety(trapezoid(2, 20e-3, 0.05e-3), limits, reached());
  EXPECT_FALSE(v.safe);
  EXPECT_TRUE(hasReason(v, "slew", "400.0 T/m/s on z")) << mrnav::joinReasons(v);
}

TEST(SafetyVerdict, HyperbolicPnsFromPhysicsMdExample)
{
  // PHYSICS.md: 40 mT/m ramped in 0.2 ms gives 100 T/s at 0.5 m against a
  // normal-mode limit of 0.8 · 20 (1 + 0.36/0.2) = 44.8 T/s: 223 %.
  const auto fails = judgeSafety(trapezoid(1, 40e-3, 0.2e-3), ScannerLimits{}, reached());
  EXPECT_NEAR(fails.hyperbolicPns.percentOfLimitTotal, 100.0 * 100.0 / 44.8, 0.5);
  EXPECT_TRUE(hasReason(fails, "pns", "223 % of the normal-mode limit"))
    << mrnav::joinReasons(fails);
  // Ramped in 1 ms: 20 T/s against 0.8 · 20 · 1.36 = 21.76 T/s: 92 %, passes.
  const auto passes = judgeSafety(trapezoid(1, 40e-3, 1e-3), ScannerLimits{}, reached());
  EXPECT_NEAR(passes.hyperbolicPns.percentOfLimitTotal, 100.0 * 20.0 / 21.76, 0.5);
  EXPECT_TRUE(passes.safe) << mrnav::joinReasons(passes);
}

TEST(SafetyVerdict, NerveResponseModelCountsOnItsOwn)
{
  // The 1 ms ramp passes both models (92 % hyperbolic; the nerve response of
  // a lone ramp on y equals it). Weighting y twice doubles the nerve
  // response only: the verdict must then fail on that model alone.
  const GradientWaveform w = trapezoid(1, 40e-3, 1e-3);
  mrnav::NerveResponseOptions doubled;
  doubled.axisWeights = Eigen::Vector3d(1.6, 2.0, 1.4);
  const auto v = judgeSafety(w, ScannerLimits{}, reached(), doubled);
  EXPECT_LT(v.hyperbolicPns.percentOfLimitTotal, 100.0);
  EXPECT_GT(v.nerveResponsePns.percentOfLimitTotal, 100.0);
  EXPECT_FALSE(v.safe);
  ASSERT_EQ(v.reasons.size(), 1u) << mrnav::joinReasons(v);
  EXPECT_TRUE(hasReason(v, "pns", "nerve-response model"));
}

TEST(SafetyVerdict, TheRunDecidesToo)
{
  const GradientWaveform quiet = trapezoid(1, 5e-3, 1e-3);
  const auto unknown = judgeSafety(quiet, ScannerLimits{}, std::nullopt);
  EXPECT_FALSE(unknown.safe);
  EXPECT_TRUE(hasReason(unknown, "navigation", "no simulated run"));

  RunOutcome run;
  run.reachedTarget = false;
  run.termination = "the time limit of 120 s is reached";
  run.corridorViolations = 2;
  run.saturatedCommands = 3;
  const auto v = judgeSafety(quiet, ScannerLimits{}, run);
  EXPECT_FALSE(v.safe);
  EXPECT_EQ(v.reasons.size(), 3u);
  EXPECT_TRUE(hasReason(v, "navigation", "does not reach the target (the time limit"));
  EXPECT_TRUE(hasReason(v, "corridor", "leaves the corridor 2 times"));
  EXPECT_TRUE(hasReason(v, "saturation", "at 3 samples"));
}

/// `level` on `axis` from 0 to `duration` (2 ms ramps: 15 T/m/s for 30
/// mT/m, 7.5 T/s at 0.5 m, far from any PNS limit), zero at both ends.
GradientWaveform held(int axis, double level_T_per_m, double duration_s)
{
  GradientWaveform w;
  const double ramp = 2e-3;
  const double times[] = { 0.0, ramp, duration_s, duration_s + ramp };
  const double levels[] = { 0.0, level_T_per_m, level_T_per_m, 0.0 };
  for (int n = 0; n < 4; ++n) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    g[axis] = levels[n];
    w.time_s.push_back(times[n]);
    w.gradient_T_per_m.push_back(g);
  }
  return w;
}

ScannerLimits rmsLimits(double fraction)
{
  ScannerLimits limits; // G_max 40 mT/m, window 10 s
  limits.maxRmsFraction = fraction;
  return limits;
}

TEST(SafetyVerdict, RmsAboveItsShareOfGmaxIsNamedWithWindowAndTime)
{
  // 30 mT/m held for 20 s: every 10 s window inside the hold has RMS 30
  // mT/m, first the one ending at 10.002 s. 70 % of 40 mT/m = 28 mT/m: fails.
  const GradientWaveform w = held(1, 30e-3, 20.0);
  const auto fails = judgeSafety(w, rmsLimits(0.7), reached());
  EXPECT_FALSE(fails.safe);
  ASSERT_EQ(fails.reasons.size(), 1u) << mrnav::joinReasons(fails);
  EXPECT_EQ(fails.reasons[0].message,
            "the RMS of y over 10 s reaches 30.0 mT/m at t = 10.0 s, above 28.0 mT/m (70 % of "
            "G_max)");
  EXPECT_NEAR(fails.hardware.rms.maxPerAxis_T_per_m.y(), 30e-3, 1e-15);
  EXPECT_NEAR(fails.hardware.rms.worstEndPerAxis_s.y(), 10.002, 1e-9);
  EXPECT_EQ(fails.hardware.rms.window_s, 10.0);
  EXPECT_FALSE(fails.hardware.rms.wholeRun);
  // 80 % = 32 mT/m: passes; so does the default fraction 1.
  EXPECT_TRUE(judgeSafety(w, rmsLimits(0.8), reached()).safe);
  EXPECT_TRUE(judgeSafety(w, ScannerLimits{}, reached()).safe);
}

TEST(SafetyVerdict, RmsOnItsLimitPasses)
{
  // 30 mT/m against 75 % of 40 mT/m: the limit reached exactly, to the bit
  // or not (0.75 · 0.04 and the integrated RMS both round), passes.
  const auto v = judgeSafety(held(0, 30e-3, 20.0), rmsLimits(0.75), reached());
  EXPECT_TRUE(v.safe) << mrnav::joinReasons(v);
  const auto above = judgeSafety(held(0, 30.001e-3, 20.0), rmsLimits(0.75), reached());
  EXPECT_TRUE(hasReason(above, "rms", "the RMS of x over 10 s reaches 30.0 mT/m"))
    << mrnav::joinReasons(above);
}

TEST(SafetyVerdict, SquareWaveHasTheRmsOfItsDutyCycle)
{
  // 40/0 mT/m, period 1 s, on for half of it (between half heights), 20
  // periods. A window of whole periods holds the same energy wherever it
  // starts: G² (0.5 − r/3) per period for ramps of r = 0.2 ms, RMS
  // 40 √(0.5 − 0.2e-3/3) = 28.282 mT/m (40/√2 = 28.284 with instant steps).
  GradientWaveform w;
  const double r = 0.2e-3;
  for (int period = 0; period < 20; ++period) {
    for (const auto& [t, g] :
         { std::pair{ 0.0, 0.0 }, { r, 40e-3 }, { 0.5, 40e-3 }, { 0.5 + r, 0.0 } }) {
      w.time_s.push_back(period + t);
      w.gradient_T_per_m.push_back(Eigen::Vector3d(0.0, 0.0, g));
    }
  }
  w.time_s.push_back(20.0);
  w.gradient_T_per_m.push_back(Eigen::Vector3d::Zero());
  ScannerLimits limits = rmsLimits(0.7); // 28 mT/m
  limits.pnsRheobase_T_per_s = 1e6;      // 200 T/m/s ramps: PNS is not the point
  const auto fails = judgeSafety(w, limits, reached());
  const double expected = 40e-3 * std::sqrt(0.5 - r / 3.0);
  EXPECT_NEAR(fails.hardware.rms.maxPerAxis_T_per_m.z(), expected, 1e-12);
  EXPECT_NEAR(fails.hardware.rms.maxPerAxis_T_per_m.z(), 28.28e-3, 0.01e-3);
  EXPECT_FALSE(fails.safe);
  EXPECT_TRUE(hasReason(fails, "rms", "RMS of z over 10 s reaches 28.3 mT/m"))
    << mrnav::joinReasons(fails);
  EXPECT_TRUE(hasReason(fails, "rms", "above 28.0 mT/m (70 % of G_max)"));
  limits.maxRmsFraction = 0.71; // 28.4 mT/m
  EXPECT_TRUE(judgeSafety(w, limits, reached()).safe);
}

TEST(SafetyVerdict, RmsOfAShortRunIsOverTheWholeRunAndSaysSo)
{
  // 30 mT/m for 4 s, shorter than the 10 s window: judged over its 4.002 s,
  // RMS 30 √((4 − 2/3 · 2 ms) / 4.002) = 29.985 mT/m.
  const auto v = judgeSafety(held(2, 30e-3, 4.0), rmsLimits(0.7), reached());
  EXPECT_TRUE(v.hardware.rms.wholeRun);
  EXPECT_NEAR(v.hardware.rms.window_s, 4.002, 1e-12);
  EXPECT_NEAR(
    v.hardware.rms.maxPerAxis_T_per_m.z(), 30e-3 * std::sqrt((4.0 - 2e-3 / 3.0) / 4.002), 1e-15);
  EXPECT_TRUE(hasReason(v,
                        "rms",
                        "the RMS of z over the whole run (4.00 s, shorter than the 10 s window) "
                        "reaches 30.0 mT/m, above 28.0 mT/m (70 % of G_max)"))
    << mrnav::joinReasons(v);
}

TEST(SafetyVerdict, RmsInNormModeIsOfTheVector)
{
  // 30 mT/m on x and on y: each axis passes 36 mT/m (60 % of 60), |G| of
  // 42.4 mT/m does not.
  GradientWaveform w = held(0, 30e-3, 20.0);
  for (Eigen::Vector3d& g : w.gradient_T_per_m) {
    g.y() = g.x();
  }
  ScannerLimits limits = rmsLimits(0.6);
  limits.maxGradient_T_per_m = 60e-3;
  EXPECT_TRUE(judgeSafety(w, limits, reached()).safe);
  limits.clampMode = mrnav::GradientClampMode::Norm;
  const auto v = judgeSafety(w, limits, reached());
  EXPECT_FALSE(v.safe);
  EXPECT_TRUE(hasReason(v, "rms", "the RMS of |G| over 10 s reaches 42.4 mT/m"))
    << mrnav::joinReasons(v);
}

TEST(SafetyVerdict, InvalidWaveformThrows)
{
  GradientWaveform w = trapezoid(0, 1e-3, 1e-3);
  w.time_s[2] = w.time_s[1];
  EXPECT_THROW(judgeSafety(w, ScannerLimits{}, reached()), std::invalid_argument);
}

// The filter judges its waveform as a sequence would play it; the writer
// reads that waveform back from the table in mT/m, ramps it to zero and
// judges again. Both must reach the same verdict with the same reasons, for
// safe and unsafe commands alike.
TEST(SafetyVerdict, FilterAndWriterAgreeOnRandomCommands)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> level(-46e-3, 46e-3);
  std::bernoulli_distribution corridor(0.97), saturate(0.03);
  int unsafe = 0, rmsReasons = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ScannerLimits limits;
    limits.maxGradient_T_per_m = trial % 2 ? 40e-3 : 60e-3;
    // Every third trial limits the RMS over sliding 0.5 s windows, every
    // third over a window longer than the run (judged whole).
    if (trial % 3 == 1) {
      limits.maxRmsFraction = 0.5;
      limits.rmsWindow_s = 0.5;
    } else if (trial % 3 == 2) {
      limits.maxRmsFraction = 0.6;
      limits.rmsWindow_s = 5.0;
    }
    std::vector<mrnav::CommandSample> samples;
    for (int n = 0; n < 12; ++n) {
      mrnav::CommandSample s;
      s.time_s = 0.1 * n;
      s.abscissa_m = 1e-3 * n;
      s.gradient_T_per_m = Eigen::Vector3d(level(random), level(random), level(random));
      s.insideCorridor = corridor(random);
      s.saturated = saturate(random);
      samples.push_back(s);
    }
    RunOutcome run = reached();
    run.reachedTarget = trial % 5 != 0;
    const auto filter = mrnav::assessCommands(samples, limits, 1e-5, 0.1, run);

    GradientWaveform readBack = filter.waveform;
    for (Eigen::Vector3d& g : readBack.gradient_T_per_m) {
      g = (g * 1e3) / 1e3;
    }
    RunOutcome recorded = mrnav::completeRunOutcome(run, samples);
    const auto writer = judgeSafety(mrnav::withZeroEnds(readBack, limits, 1e-5), limits, recorded);
    EXPECT_EQ(filter.verdict.safe, writer.safe) << "trial " << trial;
    EXPECT_EQ(mrnav::joinReasons(filter.verdict), mrnav::joinReasons(writer));
    unsafe += filter.verdict.safe ? 0 : 1;
    for (const auto& reason : filter.verdict.reasons) {
      rmsReasons += reason.kind == "rms" ? 1 : 0;
    }

    // Every reason of the verdict has an error cue of its kind (saturation
    // shows as an "amplitude" stretch).
    for (const auto& reason : filter.verdict.reasons) {
      const std::string kind = reason.kind == "saturation" ? "amplitude" : reason.kind;
      bool cued = false;
      for (const auto& cue : filter.cues) {
        cued |= cue.severity == mrnav::CueSeverity::Error && cue.kind == kind;
      }
      EXPECT_TRUE(cued) << "no error cue for: " << reason.message;
    }
  }
  EXPECT_GT(unsafe, 5); // the property was tried on unsafe plans too
  EXPECT_LT(unsafe, 40);
  EXPECT_GT(rmsReasons, 0); // coil heating among them
}

} // namespace
