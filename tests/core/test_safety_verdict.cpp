// The one safety verdict (SafetyVerdict.h): each limit against a hand
// calculation, the run's part, and the property that the waveform filter's
// judgement and the writer's interlock (the same waveform, read back from
// mT/m) agree.
#include "PulseqSequence.h"
#include "SafetyVerdict.h"
#include "WaveformCues.h"

#include <gtest/gtest.h>

#include <random>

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
  EXPECT_TRUE(hasReason(v, "amplitude", "45.00 mT/m on y")) << mrnav::joinReasons(v);
  EXPECT_TRUE(hasReason(v, "amplitude", "above G_max 40.00 mT/m"));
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
  int unsafe = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ScannerLimits limits;
    limits.maxGradient_T_per_m = trial % 2 ? 40e-3 : 60e-3;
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
}

} // namespace
