#include "SafetyVerdict.h"

#include "RunText.h"

#include <cmath>
#include <cstdio>

namespace mrnav {
namespace {

constexpr double kMilli = 1e3;

template<typename... Values>
std::string Format(const char* pattern, Values... values)
{
  char text[256];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

const char* AxisName(int axis)
{
  return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}

const char* ModeName(PnsMode mode)
{
  return mode == PnsMode::Normal ? "normal" : "first-level";
}

/// When a waveform first reaches `level` on `axis` (by |G|) [s].
double FirstTimeAbove(const GradientWaveform& w, int axis, double level)
{
  for (std::size_t n = 0; n < w.time_s.size(); ++n) {
    if (std::abs(w.gradient_T_per_m[n][axis]) >= level) {
      return w.time_s[n];
    }
  }
  return w.time_s.back();
}

void JudgeHardware(const GradientWaveform& played,
                   const ScannerLimits& limits,
                   SafetyVerdict& verdict)
{
  const double gmax = limits.maxGradient_T_per_m;
  const double allowed = gmax * (1.0 + kSafetyLimitSlack);
  if (limits.clampMode == GradientClampMode::PerAxis) {
    for (int a = 0; a < 3; ++a) {
      const double g = verdict.hardware.maxAbsGradient_T_per_m[a];
      if (g > allowed) {
        verdict.reasons.push_back(
          { "amplitude",
            Format("|G| on %s reaches %.2f mT/m ", AxisName(a), g * kMilli) +
              text::atTime(FirstTimeAbove(played, a, allowed), 3) +
              Format(", above G_max %.2f mT/m (a limit per axis)", gmax * kMilli) });
      }
    }
  } else {
    double worst = 0.0, at = played.time_s.front();
    for (std::size_t n = 0; n < played.time_s.size(); ++n) {
      if (played.gradient_T_per_m[n].norm() > worst) {
        worst = played.gradient_T_per_m[n].norm();
        at = played.time_s[n];
      }
    }
    if (worst > allowed) {
      verdict.reasons.push_back(
        { "amplitude",
          Format("the vector norm |G| reaches %.2f mT/m ", worst * kMilli) + text::atTime(at, 3) +
            Format(", above G_max %.2f mT/m (on the norm)", gmax * kMilli) });
    }
  }
  const std::vector<Eigen::Vector3d> slews = slewRates_T_per_m_per_s(played);
  const double slewAllowed = limits.maxSlewRate_T_per_m_per_s * (1.0 + kSafetyLimitSlack);
  for (int a = 0; a < 3; ++a) {
    const double slew = verdict.hardware.maxAbsSlewRate_T_per_m_per_s[a];
    if (slew > slewAllowed) {
      double at = played.time_s.front();
      for (std::size_t k = 0; k < slews.size(); ++k) {
        if (std::abs(slews[k][a]) > slewAllowed) {
          at = played.time_s[k];
          break;
        }
      }
      verdict.reasons.push_back(
        { "slew",
          Format("slew reaches %.1f T/m/s on %s ", slew, AxisName(a)) + text::atTime(at, 3) +
            Format(", above the limit %.1f T/m/s", limits.maxSlewRate_T_per_m_per_s) });
    }
  }
}

void JudgeRms(const ScannerLimits& limits, SafetyVerdict& verdict)
{
  const RmsReport& rms = verdict.hardware.rms;
  const double level = rmsLimit_T_per_m(limits);
  const double allowed = level * (1.0 + kSafetyLimitSlack);
  // A run shorter than the window can only be judged whole: say so, since
  // it is a milder test than the coil's window.
  const std::string window = rms.wholeRun
                               ? Format("the whole run (%.2f s, shorter than the %g s window)",
                                        rms.window_s,
                                        limits.rmsWindow_s)
                               : Format("%g s", rms.window_s);
  const auto add = [&](const std::string& of, double value, double windowEnd_s) {
    verdict.reasons.push_back(
      { "rms",
        "the RMS of " + of + " over " + window + " reaches " + Format("%.1f mT/m", value * kMilli) +
          (rms.wholeRun ? std::string() : " " + text::atTime(windowEnd_s, 1)) +
          Format(", above %.1f mT/m (%.0f %% of G_max)",
                 level * kMilli,
                 100.0 * limits.maxRmsFraction) });
  };
  if (limits.clampMode == GradientClampMode::PerAxis) {
    for (int a = 0; a < 3; ++a) {
      if (rms.maxPerAxis_T_per_m[a] > allowed) {
        add(AxisName(a), rms.maxPerAxis_T_per_m[a], rms.worstEndPerAxis_s[a]);
      }
    }
  } else if (rms.maxNorm_T_per_m > allowed) {
    add("|G|", rms.maxNorm_T_per_m, rms.worstEndNorm_s);
  }
}

void JudgePns(const PnsReport& report,
              const char* model,
              const ScannerLimits& limits,
              SafetyVerdict& verdict)
{
  if (report.percentOfLimitTotal > 100.0 * (1.0 + 1e-9)) {
    verdict.reasons.push_back({ "pns",
                                Format("PNS reaches %.0f %% of the %s-mode limit ",
                                       report.percentOfLimitTotal,
                                       ModeName(limits.pnsMode)) +
                                  text::atTime(report.worstTime_s, 3) + " (" + model + ")" });
  }
}

void JudgeRun(const std::optional<RunOutcome>& run, SafetyVerdict& verdict)
{
  if (!run) {
    verdict.reasons.push_back(
      { "navigation",
        "no simulated run comes with these gradients: whether the sphere reaches the target "
        "inside the corridor is unknown" });
    return;
  }
  if (!run->reachedTarget) {
    verdict.reasons.push_back(
      { "navigation",
        "the sphere does not reach the target" +
          (run->termination.empty() ? std::string() : " (" + run->termination + ")") });
  }
  if (run->corridorViolations > 0) {
    verdict.reasons.push_back({ "corridor",
                                Format("the sphere leaves the corridor %d time%s",
                                       run->corridorViolations,
                                       run->corridorViolations == 1 ? "" : "s") });
  }
  if (run->saturatedCommands > 0) {
    verdict.reasons.push_back(
      { "saturation",
        Format("the controller asks for more than G_max at %d sample%s (clamped): the sphere "
               "cannot be held on its path there",
               run->saturatedCommands,
               run->saturatedCommands == 1 ? "" : "s") });
  }
}

} // namespace

SafetyVerdict judgeSafety(const GradientWaveform& played,
                          const ScannerLimits& limits,
                          const std::optional<RunOutcome>& run,
                          const NerveResponseOptions& nerveResponse)
{
  played.validate();
  SafetyVerdict verdict;
  verdict.hardware = checkGradientLimits(played, limits);
  verdict.hyperbolicPns = hyperbolicPnsReport(played, limits);
  verdict.nerveResponsePns = nerveResponsePnsReport(played, limits, nerveResponse);

  JudgeHardware(played, limits, verdict);
  JudgeRms(limits, verdict);
  JudgePns(verdict.hyperbolicPns, "IEC hyperbolic law", limits, verdict);
  JudgePns(verdict.nerveResponsePns, "nerve-response model", limits, verdict);
  JudgeRun(run, verdict);
  verdict.safe = verdict.reasons.empty();
  return verdict;
}

std::string joinReasons(const SafetyVerdict& verdict)
{
  std::string text;
  for (const SafetyReason& reason : verdict.reasons) {
    text += (text.empty() ? "" : "; ") + reason.message;
  }
  return text;
}

} // namespace mrnav
