#include "WaveformCues.h"

#include "ParameterChecks.h"
#include "PulseqSequence.h"
#include "RunText.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace mrnav {
namespace {

constexpr double kMilli = 1e3;

using text::alongPath;

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0)
{
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b, c, d);
  return text;
}

// "%.Nf" of `value` and `limit` with the fewest decimals (1 to 3) at which
// the value reads as above the limit: "needs 36.0, above 36.0" says nothing.
std::pair<std::string, std::string> AboveLimitTexts(double value, double limit)
{
  int decimals = 1;
  for (double scale = 10.0; decimals < 3; ++decimals, scale *= 10.0) {
    if (std::round(value * scale) > std::round(limit * scale))
      break;
  }
  return { text::fixed(value, decimals), text::fixed(limit, decimals) };
}

// Consecutive samples where `flagged` holds, as abscissa ranges.
template<class Predicate>
/// Flagged samples as runs [first, last]; runs closer than kCueMergeGap_m
/// along the path are one: a clinician reads stretches of the path, not
/// controller samples.
std::vector<std::pair<std::size_t, std::size_t>> Runs(const std::vector<CommandSample>& samples,
                                                      Predicate flagged)
{
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    if (!flagged(samples[n])) {
      continue;
    }
    if (!runs.empty() && (runs.back().second + 1 == n ||
                          std::abs(samples[n].abscissa_m -
                                   samples[runs.back().second].abscissa_m) <= kCueMergeGap_m)) {
      runs.back().second = n;
    } else {
      runs.push_back({ n, n });
    }
  }
  return runs;
}

const char* AxisName(int axis)
{
  return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

} // namespace

const char* cueSeverityName(CueSeverity severity)
{
  switch (severity) {
    case CueSeverity::Info:
      return "info";
    case CueSeverity::Warning:
      return "warning";
    case CueSeverity::Error:
      return "error";
  }
  return "info";
}

GradientWaveform rasteriseWaveform(const GradientWaveform& waveform, double raster_s)
{
  requirePositive(raster_s, "gradient raster time");
  waveform.validate();
  GradientWaveform out;
  for (std::size_t n = 0; n < waveform.time_s.size(); ++n) {
    // Tolerance: a time already on the raster must stay there.
    double t = std::ceil(waveform.time_s[n] / raster_s - 1e-9) * raster_s;
    if (!out.time_s.empty() && t <= out.time_s.back() + 0.5 * raster_s) {
      t = out.time_s.back() + raster_s;
    }
    out.time_s.push_back(t);
    out.gradient_T_per_m.push_back(waveform.gradient_T_per_m[n]);
  }
  return out;
}

RunOutcome completeRunOutcome(RunOutcome run, const std::vector<CommandSample>& samples)
{
  int saturated = 0, exits = 0;
  for (std::size_t n = 0; n < samples.size(); ++n) {
    saturated += samples[n].saturated ? 1 : 0;
    exits += !samples[n].insideCorridor && (n == 0 || samples[n - 1].insideCorridor) ? 1 : 0;
  }
  run.saturatedCommands = std::max(run.saturatedCommands, saturated);
  run.corridorViolations = std::max(run.corridorViolations, exits);
  return run;
}

WaveformAssessment assessCommands(const std::vector<CommandSample>& samples,
                                  const ScannerLimits& limits,
                                  double raster_s,
                                  double controlMargin,
                                  const std::optional<RunOutcome>& run,
                                  const InterleaveGate& gate)
{
  if (samples.size() < 2) {
    throw std::invalid_argument("gradient waveform: at least two commands are needed");
  }
  requireNonNegative(controlMargin, "control margin");
  std::vector<double> times;
  std::vector<Eigen::Vector3d> commands;
  for (const CommandSample& s : samples) {
    if (!std::isfinite(s.time_s) || !s.gradient_T_per_m.allFinite()) {
      throw std::invalid_argument("gradient waveform: a command is not finite");
    }
    times.push_back(s.time_s);
    commands.push_back(s.gradient_T_per_m);
  }
  const double end = times.back() + (times.back() - times[times.size() - 2]);
  WaveformAssessment result;
  result.waveform = rasteriseWaveform(
    gate.play(pnsSafeCommandWaveform(times, commands, limits, end, commands.front())), raster_s);
  // Judged as a sequence plays it: from rest and back to rest.
  if (run) {
    result.run = completeRunOutcome(*run, samples);
  }
  const GradientWaveform played = withZeroEnds(result.waveform, limits, raster_s);
  result.verdict = judgeSafety(played, limits, result.run);
  result.limits = result.verdict.hardware;
  result.hyperbolicPns = result.verdict.hyperbolicPns;
  result.nerveResponsePns = result.verdict.nerveResponsePns;

  const double gmax = limits.maxGradient_T_per_m;
  auto addRuns = [&](CueSeverity severity,
                     const char* kind,
                     auto flagged,
                     const std::function<std::string(std::size_t, std::size_t)>& describe) {
    for (const auto& [first, last] : Runs(samples, flagged)) {
      result.cues.push_back({ severity,
                              kind,
                              samples[first].abscissa_m,
                              samples[last].abscissa_m,
                              describe(first, last) });
    }
  };
  auto peak = [&](std::size_t first, std::size_t last, int& axis) {
    double worst = 0.0;
    for (std::size_t n = first; n <= last; ++n) {
      for (int a = 0; a < 3; ++a) {
        if (std::abs(samples[n].gradient_T_per_m[a]) > worst) {
          worst = std::abs(samples[n].gradient_T_per_m[a]);
          axis = a;
        }
      }
    }
    return worst;
  };
  addRuns(
    CueSeverity::Error,
    "amplitude",
    [](const CommandSample& s) { return s.saturated; },
    [&](std::size_t first, std::size_t last) {
      int axis = 0;
      peak(first, last, axis);
      return alongPath(samples[first].abscissa_m, samples[last].abscissa_m) +
             Format(": the controller asks for more than G_max %.0f mT/m (clamped on ",
                    gmax * kMilli) +
             AxisName(axis) + "); the sphere cannot be held on its path there";
    });
  addRuns(
    CueSeverity::Warning,
    "amplitude",
    [&](const CommandSample& s) {
      return !s.saturated &&
             s.gradient_T_per_m.cwiseAbs().maxCoeff() > (1.0 - controlMargin) * gmax;
    },
    [&](std::size_t first, std::size_t last) {
      int axis = 0;
      const double worst = peak(first, last, axis);
      const auto [needed, allowed] =
        AboveLimitTexts(worst * kMilli, (1.0 - controlMargin) * gmax * kMilli);
      return alongPath(samples[first].abscissa_m, samples[last].abscissa_m) + ": needs " + needed +
             " mT/m on " + AxisName(axis) +
             Format(", above G_max %.0f mT/m minus the %.0f %% control margin (",
                    gmax * kMilli,
                    100.0 * controlMargin) +
             allowed + " mT/m)";
    });
  addRuns(
    CueSeverity::Error,
    "corridor",
    [](const CommandSample& s) { return !s.insideCorridor; },
    [&](std::size_t first, std::size_t last) {
      return alongPath(samples[first].abscissa_m, samples[last].abscissa_m) +
             ": the sphere leaves the corridor (t = " + text::fixed(samples[first].time_s, 1) +
             " s)";
    });

  auto abscissaAt = [&](double time_s) {
    auto it = std::lower_bound(times.begin(), times.end(), time_s);
    const std::size_t n = std::min<std::size_t>(it - times.begin(), samples.size() - 1);
    return samples[n].abscissa_m;
  };
  // The verdict's reasons that no stretch of the path above shows (slew, the
  // target not reached, amplitude beyond G_max without clamped commands):
  // cued over the whole path.
  const bool clamped =
    std::any_of(samples.begin(), samples.end(), [](const CommandSample& s) { return s.saturated; });
  for (const SafetyReason& reason : result.verdict.reasons) {
    if (reason.kind == "slew" || reason.kind == "navigation" ||
        (reason.kind == "amplitude" && !clamped)) {
      result.cues.push_back(
        { CueSeverity::Error, reason.kind, 0.0, samples.back().abscissa_m, reason.message });
    }
  }
  // Coil heating: where the windows above the RMS limit lie along the path,
  // with the same limit and slack as the verdict, so that every "rms" reason
  // has its stretch (the verdict's maximum is one of the windows looked at).
  const auto commandAt = [&](double time_s) {
    const auto after = std::upper_bound(times.begin(), times.end(), time_s);
    return samples[after == times.begin() ? 0 : (after - times.begin()) - 1].abscissa_m;
  };
  const RmsReport& rms = result.limits.rms;
  const double rmsLevel = rmsLimit_T_per_m(limits);
  const double rmsAllowed = rmsLevel * (1.0 + kSafetyLimitSlack);
  const bool perAxis = limits.clampMode == GradientClampMode::PerAxis;
  for (int axis : { 0, 1, 2, kRmsOfNorm }) {
    const double peak = axis == kRmsOfNorm ? rms.maxNorm_T_per_m : rms.maxPerAxis_T_per_m[axis];
    if ((axis == kRmsOfNorm) == perAxis || !(peak > rmsAllowed)) {
      continue;
    }
    const std::string of = axis == kRmsOfNorm ? "|G|" : AxisName(axis);
    const std::string window = rms.wholeRun
                                 ? Format("the whole run (%.2f s, shorter than the %g s window)",
                                          rms.window_s,
                                          limits.rmsWindow_s)
                                 : Format("%g s", rms.window_s);
    for (const RmsExcess& e : rmsExcesses(played, limits.rmsWindow_s, axis, rmsAllowed)) {
      const double from = rms.wholeRun ? 0.0 : commandAt(e.from_s);
      const double to = rms.wholeRun ? samples.back().abscissa_m : commandAt(e.to_s);
      result.cues.push_back({ CueSeverity::Error,
                              "rms",
                              from,
                              to,
                              alongPath(from, to) + ": the RMS of " + of + " over " + window +
                                Format(" exceeds %.1f mT/m (%.0f %% of G_max), up to %.1f mT/m",
                                       rmsLevel * kMilli,
                                       100.0 * limits.maxRmsFraction,
                                       e.peak_T_per_m * kMilli) +
                                (rms.wholeRun ? std::string()
                                              : " (t = " + text::fixed(std::max(e.from_s, 0.0), 1) +
                                                  "-" + text::fixed(e.to_s, 1) + " s)") });
    }
  }

  const char* mode = limits.pnsMode == PnsMode::Normal ? "normal" : "first-level";
  for (const PnsReport* report : { &result.hyperbolicPns, &result.nerveResponsePns }) {
    const bool hyperbolic = report == &result.hyperbolicPns;
    const double percent = report->percentOfLimitTotal;
    const double at = abscissaAt(report->worstTime_s);
    const CueSeverity severity = percent > 100.0  ? CueSeverity::Error
                                 : percent > 80.0 ? CueSeverity::Warning
                                                  : CueSeverity::Info;
    result.cues.push_back({ severity,
                            "pns",
                            at,
                            at,
                            Format("PNS %.0f %% of the ", percent) + mode + "-mode limit " +
                              text::atTime(report->worstTime_s, 2) + " (" +
                              (hyperbolic ? "IEC hyperbolic law" : "nerve-response model") + ")" });
  }
  return result;
}

} // namespace mrnav
