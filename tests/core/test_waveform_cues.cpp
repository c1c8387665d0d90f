// Coil waveforms on the raster and the cues that say whether, and where, the
// scanner can play them.
#include "WaveformCues.h"

#include "RunText.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace {

using mrnav::assessCommands;
using mrnav::CommandSample;
using mrnav::commandWaveform;
using mrnav::CueSeverity;
using mrnav::GradientWaveform;
using mrnav::hyperbolicPnsReport;
using mrnav::pnsSafeRampTime_s;

std::vector<CommandSample> Steps(const std::vector<double>& gy_mT, double period = 0.1)
{
  std::vector<CommandSample> samples;
  for (std::size_t n = 0; n < gy_mT.size(); ++n) {
    CommandSample s;
    s.time_s = n * period;
    s.abscissa_m = n * 1e-3; // 1 mm per sample
    s.gradient_T_per_m = Eigen::Vector3d(0.0, gy_mT[n] * 1e-3, 0.0);
    samples.push_back(s);
  }
  return samples;
}

int CountCues(const mrnav::WaveformAssessment& a, const char* kind, CueSeverity severity)
{
  int count = 0;
  for (const auto& cue : a.cues) {
    count += cue.kind == kind && cue.severity == severity ? 1 : 0;
  }
  return count;
}

TEST(WaveformCues, RasterisedBreakpointsLieOnTheRasterAndRampsDoNotSteepen)
{
  mrnav::GradientWaveform w;
  w.time_s = { 0.0, 0.1, 0.100013, 0.2, 0.2000049 };
  for (double g : { 0.0, 0.0, 2.6e-3, 2.6e-3, 1.6e-3 }) {
    w.gradient_T_per_m.push_back(Eigen::Vector3d(g, 0.0, 0.0));
  }
  const auto r = mrnav::rasteriseWaveform(w, 1e-5);
  ASSERT_EQ(r.time_s.size(), w.time_s.size());
  for (std::size_t n = 0; n < r.time_s.size(); ++n) {
    EXPECT_NEAR(std::remainder(r.time_s[n], 1e-5), 0.0, 1e-12) << n;
    EXPECT_GE(r.time_s[n], w.time_s[n] - 1e-12);
    if (n > 0) {
      EXPECT_GT(r.time_s[n], r.time_s[n - 1]);
    }
  }
  const auto before = mrnav::slewRates_T_per_m_per_s(w);
  const auto after = mrnav::slewRates_T_per_m_per_s(r);
  for (std::size_t n = 0; n < before.size(); ++n) {
    EXPECT_LE(after[n].cwiseAbs().maxCoeff(), before[n].cwiseAbs().maxCoeff() + 1e-9);
  }
}

TEST(WaveformCues, LargeStepsAreRampedBelowTheSlewLimitToStayWithinThePnsLimit)
{
  mrnav::ScannerLimits limits;
  limits.maxGradient_T_per_m = 80e-3;
  limits.maxSlewRate_T_per_m_per_s = 200.0;
  // At full slew, 40 mT/m in 0.2 ms gives 100 T/s at 0.5 m: 223 % (PHYSICS.md).
  const GradientWaveform fullSlew =
    commandWaveform({ 0.0 }, { Eigen::Vector3d(0, 40e-3, 0) }, 200.0, 0.1);
  // The limit for τ = 0.2 ms: 0.8 · 20 (1 + 0.36/0.2) = 44.8 T/s; 100/44.8 = 223.2 %.
  EXPECT_NEAR(hyperbolicPnsReport(fullSlew, limits).percentOfLimitTotal, 223.21, 0.01);
  // The assessed coil waveform ramps it in |ΔG| r / (0.95 · 0.8 r_b) − c
  // = 0.02 / 15.2 − 0.36 ms = 0.956 ms instead, at 95 % of the limit.
  const double tau = 0.02 / 15.2 - 0.36e-3;
  EXPECT_NEAR(pnsSafeRampTime_s(Eigen::Vector3d(0, 40e-3, 0), limits), tau, 1e-12);
  const auto large = assessCommands(Steps({ 0, 40, 40, 40 }), limits);
  EXPECT_NEAR(large.hyperbolicPns.percentOfLimitTotal, 95.0, 1.0);
  EXPECT_NEAR(large.hyperbolicPns.peakDbdt_T_per_s.y(), 0.5 * 40e-3 / tau, 0.5);
  EXPECT_EQ(CountCues(large, "pns", CueSeverity::Error), 0);
  // A step the PNS law allows at any speed still ramps at the slew limit:
  // 5 mT/m in 25 µs, stretched to whole 10 µs raster steps.
  EXPECT_EQ(pnsSafeRampTime_s(Eigen::Vector3d(0, 5e-3, 0), limits), 0.0);
  // The coils (simulator, assessment, export) take the longer of the two.
  EXPECT_NEAR(mrnav::coilRampTime_s(Eigen::Vector3d(0, 5e-3, 0), limits), 25e-6, 1e-15);
  EXPECT_NEAR(mrnav::coilRampTime_s(Eigen::Vector3d(0, 40e-3, 0), limits), tau, 1e-15);
  const auto small = assessCommands(Steps({ 0, 5, 5, 5 }), limits);
  EXPECT_LE(small.limits.maxAbsSlewRate_T_per_m_per_s.y(), 200.0 + 1e-9);
  EXPECT_GE(small.limits.maxAbsSlewRate_T_per_m_per_s.y(), 5e-3 / 40e-6 - 1e-9);
  // First-level mode allows 100 % instead of 80 %: shorter ramps.
  limits.pnsMode = mrnav::PnsMode::FirstLevel;
  EXPECT_NEAR(
    pnsSafeRampTime_s(Eigen::Vector3d(0, 40e-3, 0), limits), 0.02 / 19.0 - 0.36e-3, 1e-12);
}

// The PNS cue of each model (IEC hyperbolic law, nerve-response model) for
// the coil waveform the assessment builds, with PHYSICS.md's numbers.
const mrnav::Cue* PnsCue(const mrnav::WaveformAssessment& a, const char* model)
{
  for (const auto& cue : a.cues) {
    if (cue.kind == "pns" && cue.message.find(model) != std::string::npos) {
      return &cue;
    }
  }
  return nullptr;
}

void ExpectPnsCues(const mrnav::WaveformAssessment& a,
                   CueSeverity severity,
                   double hyperbolicPercent,
                   double nerveResponsePercent)
{
  EXPECT_NEAR(a.hyperbolicPns.percentOfLimitTotal, hyperbolicPercent, 0.05);
  EXPECT_NEAR(a.nerveResponsePns.percentOfLimitTotal, nerveResponsePercent, 0.05);
  for (const auto& [model, percent] :
       { std::pair{ "IEC hyperbolic law", hyperbolicPercent },
         std::pair{ "nerve-response model", nerveResponsePercent } }) {
    const mrnav::Cue* cue = PnsCue(a, model);
    ASSERT_NE(cue, nullptr) << model;
    EXPECT_EQ(cue->severity, severity) << model << ": " << cue->message;
    char expected[64];
    std::snprintf(expected, sizeof(expected), "PNS %.0f %% of the normal-mode limit", percent);
    EXPECT_NE(cue->message.find(expected), std::string::npos) << cue->message;
  }
}

TEST(WaveformCues, PnsCueSeverityAndPercentFollowTheHandCalculation)
{
  mrnav::ScannerLimits limits; // normal mode, r_b 20 T/s, c 0.36 ms, r 0.5 m, 40 mT/m
  // 40 mT/m at a slew limit of 40 T/m/s ramps in 1 ms (longer than the
  // PNS-safe 0.956 ms): 20 T/s at 0.5 m against 0.8 · 20 (1 + 0.36/1) =
  // 21.76 T/s, 91.9 %. It passes, but above 80 % it is a warning. The
  // nerve-response model peaks at 20 · 1/(0.36 + 1) = 14.71 T/s, the same 91.9 %.
  limits.maxGradient_T_per_m = 80e-3; // no amplitude cue
  limits.maxSlewRate_T_per_m_per_s = 40.0;
  ExpectPnsCues(
    assessCommands(Steps({ 0, 40, 40, 40 }), limits), CueSeverity::Warning, 91.91, 91.91);

  // At 200 T/m/s the step ramps PNS-safely in τ1 = 0.02/15.2 − 0.36 ms =
  // 0.9558 ms (41.85 T/m/s), but commands every 0.8 ms interrupt it at
  // 33.48 mT/m. The remaining 6.52 mT/m needs no PNS stretch (below
  // 0.36 ms · 15.2 / 0.5 = 10.9 mT/m), so it ramps at the slew limit: 32.6 µs,
  // 40 µs on the 10 µs raster, 163.0 T/m/s. The whole 40 mT/m ramp then has
  // τ_eff = 40 mT/m / 163.0 T/m/s = 0.2454 ms, limit 16 (1 + 0.36/0.2454) =
  // 39.47 T/s against 81.50 T/s: 206.5 %, an error. The nerve response at the
  // ramp's end: 20.93 · 0.36 (1/0.4 − 1/1.2) + 81.50 (1 − 0.36/0.4) =
  // 20.70 T/s, 129.4 % of 16 T/s: an error too.
  limits.maxSlewRate_T_per_m_per_s = 200.0;
  ExpectPnsCues(
    assessCommands(Steps({ 0, 40, 40, 40 }, 0.8e-3), limits), CueSeverity::Error, 206.47, 129.41);

  // A quiet, paper-sized waveform: 2 mT/m in 10 µs (one raster step),
  // 100 T/s against 16 (1 + 36) = 592 T/s: 16.9 %, only an info cue.
  const auto quiet = assessCommands(Steps({ 0, 2, 2, 2 }), limits);
  ExpectPnsCues(quiet, CueSeverity::Info, 16.89, 16.89);
  EXPECT_EQ(CountCues(quiet, "pns", CueSeverity::Warning), 0);
  EXPECT_EQ(CountCues(quiet, "pns", CueSeverity::Error), 0);
}

TEST(WaveformCues, FindingsLessThanTwoMillimetresApartAreOneStretch)
{
  mrnav::ScannerLimits limits;
  limits.maxSlewRate_T_per_m_per_s = 10.0; // gentle ramps: no PNS finding
  // Near-limit commands at 1, 3 mm (2 mm apart: one stretch) and at 7 mm
  // (4 mm further: its own).
  const auto a = assessCommands(Steps({ 10, 38, 10, 38, 10, 10, 10, 38, 10 }), limits);
  std::vector<std::pair<double, double>> stretches;
  for (const auto& cue : a.cues) {
    if (cue.kind == "amplitude") {
      stretches.emplace_back(cue.from_m, cue.to_m);
    }
  }
  ASSERT_EQ(stretches.size(), 2u);
  EXPECT_DOUBLE_EQ(stretches[0].first, 1e-3);
  EXPECT_DOUBLE_EQ(stretches[0].second, 3e-3);
  EXPECT_DOUBLE_EQ(stretches[1].first, 7e-3);
  EXPECT_DOUBLE_EQ(stretches[1].second, 7e-3);
}

TEST(WaveformCues, ClampedCommandsAreErrorsNearLimitOnesWarningsWithTheirRange)
{
  mrnav::ScannerLimits limits;
  limits.maxSlewRate_T_per_m_per_s = 10.0; // gentle ramps: no PNS finding
  auto samples = Steps({ 10, 38, 38, 10, 40, 40, 40, 10 });
  for (std::size_t n = 4; n <= 6; ++n) {
    samples[n].saturated = true;
  }
  const auto a = assessCommands(samples, limits);
  ASSERT_EQ(CountCues(a, "amplitude", CueSeverity::Error), 1);
  ASSERT_EQ(CountCues(a, "amplitude", CueSeverity::Warning), 1);
  for (const auto& cue : a.cues) {
    if (cue.kind == "amplitude" && cue.severity == CueSeverity::Error) {
      EXPECT_DOUBLE_EQ(cue.from_m, 4e-3);
      EXPECT_DOUBLE_EQ(cue.to_m, 6e-3);
      EXPECT_NE(cue.message.find("4-6 mm"), std::string::npos) << cue.message;
    }
    if (cue.kind == "amplitude" && cue.severity == CueSeverity::Warning) {
      EXPECT_NE(cue.message.find("38.0 mT/m"), std::string::npos) << cue.message;
    }
  }
}

namespace {

// The near-limit warning for two commands of `needed` mT/m (40 mT/m, a 10 %
// control margin), or "" when there is none.
std::string NearLimitWarning(double needed)
{
  mrnav::ScannerLimits limits;
  limits.maxSlewRate_T_per_m_per_s = 10.0; // gentle ramps: no PNS finding
  const auto a = assessCommands(Steps({ 10, needed, needed, 10, 10 }), limits, 1e-5, 0.1);
  for (const auto& cue : a.cues) {
    if (cue.kind == "amplitude" && cue.severity == CueSeverity::Warning)
      return cue.message;
  }
  return "";
}

} // namespace

TEST(WaveformCues, NearLimitCueStatesTheControlMarginInNumbers)
{
  EXPECT_EQ(NearLimitWarning(36.6),
            "segment 1-2 mm: needs 36.6 mT/m on y, above G_max 40 mT/m minus the 10 % control "
            "margin (36.0 mT/m)");
  // 36.04 mT/m against 36 mT/m: at one decimal both would read 36.0.
  EXPECT_EQ(NearLimitWarning(36.04),
            "segment 1-2 mm: needs 36.04 mT/m on y, above G_max 40 mT/m minus the 10 % control "
            "margin (36.00 mT/m)");
}

TEST(WaveformCues, RangesAndTimesAreRoundedOnceWithoutNegativeZeroOrEmptyRanges)
{
  using namespace mrnav::text;
  EXPECT_EQ(alongPath(-2.2e-3, 5.1e-3), "segment 0-5 mm");  // not "-2-5"
  EXPECT_EQ(alongPath(10.2e-3, 9.8e-3), "at 10 mm");        // not "10-10"
  EXPECT_EQ(alongPath(-0.3e-3, -0.1e-3), "at 0 mm");        // not "-0"
  EXPECT_EQ(alongPath(12.0e-3, 4.0e-3), "segment 4-12 mm"); // in order
  EXPECT_EQ(seconds(-0.001), "0.00 s");                     // not "-0.00"
  EXPECT_EQ(atTime(-0.0004, 3), "at t = 0.000 s");
  EXPECT_EQ(atTime(-0.01, 2), "on the ramp up before the run"); // the ramp from rest
  EXPECT_EQ(atTime(1.234, 2), "at t = 1.23 s");
  EXPECT_EQ(millimetres(-1e-6), "0.00 mm");

  // A stretch whose samples round to one millimetre is "at", and one that
  // starts behind the path's first point starts at 0 mm.
  mrnav::ScannerLimits limits;
  limits.maxSlewRate_T_per_m_per_s = 10.0;
  auto samples = Steps({ 10, 39, 10, 10, 10, 10 });
  samples[0].abscissa_m = -2e-3;
  samples[1].abscissa_m = -1.5e-3;
  samples[1].saturated = true;
  for (const auto& cue : assessCommands(samples, limits).cues) {
    EXPECT_EQ(cue.message.find("-0"), std::string::npos) << cue.message;
    EXPECT_EQ(cue.message.find("segment -"), std::string::npos) << cue.message;
    if (cue.kind == "amplitude") {
      EXPECT_EQ(cue.message.rfind("at 0 mm: ", 0), 0u) << cue.message;
    }
  }
}

TEST(WaveformCues, RmsCueSpansThePathPlayedDuringTheWindowsAboveTheLimit)
{
  // 30 mT/m on y from 10.0 to 15.0 s (samples 100-149), zero otherwise, to
  // 25 s, 1 mm per 0.1 s. Limit 50 % of 40 = 20 mT/m over 10 s: a window
  // overlapping the burst by d holds 30 √(d/10) mT/m, above 20 for d > 4.444
  // s, i.e. windows ending from 14.444 to 20.556 s, which play 4.444-20.556
  // s of the run: the commands of 44 to 205 mm. The worst holds the whole
  // burst: 30/√2 = 21.2 mT/m.
  std::vector<double> gy(250, 0.0);
  std::fill(gy.begin() + 100, gy.begin() + 150, 30.0);
  mrnav::ScannerLimits limits;
  limits.maxRmsFraction = 0.5;
  const auto a = assessCommands(Steps(gy), limits);
  ASSERT_EQ(CountCues(a, "rms", CueSeverity::Error), 1);
  for (const auto& cue : a.cues) {
    if (cue.kind != "rms") {
      continue;
    }
    EXPECT_DOUBLE_EQ(cue.from_m, 44e-3);
    EXPECT_DOUBLE_EQ(cue.to_m, 205e-3);
    EXPECT_EQ(cue.message,
              "segment 44-205 mm: the RMS of y over 10 s exceeds 20.0 mT/m (50 % of G_max), up "
              "to 21.2 mT/m (t = 4.4-20.6 s)");
  }
  EXPECT_NEAR(a.limits.rms.maxPerAxis_T_per_m.y(), 30e-3 / std::sqrt(2.0), 2e-6);
  bool reasoned = false;
  for (const auto& reason : a.verdict.reasons) {
    reasoned |= reason.kind == "rms";
  }
  EXPECT_TRUE(reasoned);

  // At 55 % (22 mT/m) no window exceeds: no cue, no reason.
  limits.maxRmsFraction = 0.55;
  const auto passes = assessCommands(Steps(gy), limits);
  EXPECT_EQ(CountCues(passes, "rms", CueSeverity::Error), 0);
  for (const auto& reason : passes.verdict.reasons) {
    EXPECT_NE(reason.kind, "rms") << reason.message;
  }

  // A run shorter than the window is judged whole: the cue covers the path.
  limits.maxRmsFraction = 0.5;
  limits.rmsWindow_s = 60.0;
  std::vector<double> steady(50, 30.0);
  steady[0] = 0.0;
  const auto whole = assessCommands(Steps(steady), limits);
  ASSERT_EQ(CountCues(whole, "rms", CueSeverity::Error), 1);
  for (const auto& cue : whole.cues) {
    if (cue.kind == "rms") {
      EXPECT_EQ(cue.from_m, 0.0);
      EXPECT_DOUBLE_EQ(cue.to_m, 49e-3);
      EXPECT_NE(cue.message.find("over the whole run (5.00 s, shorter than the 60 s window)"),
                std::string::npos)
        << cue.message;
    }
  }
}

TEST(WaveformCues, RejectsTooFewOrNonFiniteCommands)
{
  mrnav::ScannerLimits limits;
  EXPECT_THROW(assessCommands(Steps({ 1 }), limits), std::invalid_argument);
  auto samples = Steps({ 1, 2 });
  samples[1].gradient_T_per_m.x() = std::nan("");
  EXPECT_THROW(assessCommands(samples, limits), std::invalid_argument);
}

} // namespace
