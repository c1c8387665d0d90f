// The one answer to "may the scanner play this?". Every place that says
// whether a plan is safe — the waveform filter's Feasible, report.json's
// feasible, the Plan panel, the sweep and the Pulseq writer's interlock —
// asks this function, with one set of limits, so that they cannot disagree.
//
// A plan is safe when the waveform the coils would play (ramped from and to
// zero, as a sequence must be) keeps every axis within G_max and the slew
// limit, its RMS over every window of rmsWindow_s within maxRmsFraction ·
// G_max (coil heating), both nerve-stimulation models stay within the operating mode's
// limit, and the simulated run reached the target without leaving the
// corridor and without the controller asking for more than G_max.
#pragma once

#include "ScannerSafety.h"

#include <optional>
#include <string>
#include <vector>

namespace mrnav {

/// What the simulated run contributes to the verdict.
struct RunOutcome
{
  bool reachedTarget = false;
  int corridorViolations = 0; ///< exits from the corridor
  int saturatedCommands = 0;  ///< controller samples clamped at G_max
  std::string termination;    ///< why the run ended, for the message
};

/// One reason a plan is not safe: its kind ("amplitude", "slew", "rms",
/// "pns", "corridor", "saturation", "navigation") and a sentence with the
/// numbers.
struct SafetyReason
{
  std::string kind;
  std::string message;
};

struct SafetyVerdict
{
  bool safe = true;
  std::vector<SafetyReason> reasons; ///< empty exactly when safe
  GradientLimitsReport hardware;     ///< of the played waveform, its RMS included
  PnsReport hyperbolicPns;
  PnsReport nerveResponsePns;
};

/// Relative slack on G_max, the slew limit and the RMS limit: commands
/// clamped at G_max, ramps made at the slew limit and an RMS on its limit
/// pass after a round trip through mT/m text.
constexpr double kSafetyLimitSlack = 1e-6;

/// The verdict on `played` (the coil waveform as it would be played, zero at
/// both ends: see withZeroEnds) and on the run that made it. Without a run
/// (no simulated outcome came with the commands) the plan is not safe: whether
/// the sphere stays in the corridor is unknown. Throws std::invalid_argument
/// on an invalid waveform or limits.
SafetyVerdict judgeSafety(const GradientWaveform& played,
                          const ScannerLimits& limits,
                          const std::optional<RunOutcome>& run,
                          const NerveResponseOptions& nerveResponse = {});

/// The reasons as one line: "reason; reason; ..." (empty when safe).
std::string joinReasons(const SafetyVerdict& verdict);

} // namespace mrnav
