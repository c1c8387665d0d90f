#pragma once

// A plan as the simulator and the waveform filter see it, and its verdict.
// The verdict (judgeScenario) is the one the waveform filter gives the plan:
// the run's controller samples, rotated into the scanner frame (the frame the
// coils play and the nerve-stimulation weights apply in), go through
// assessCommands with the run's outcome, with the scenario's scanner limits
// as both the controller's clamp and the verdict's limits. The suggestion
// search (Navigability.h) and the ensemble (Ensemble.h) judge with it.

#include "ModelParameters.h"
#include "NavigationSimulator.h"
#include "PathInterpolant.h"
#include "SafetyVerdict.h"
#include "WaveformCues.h"

#include <vector>

namespace mrnav {

/// A plan as the simulator and the waveform filter see it.
struct PlanScenario
{
  const PathInterpolant* path = nullptr; ///< not owned: must outlive the calls
  ModelParameters parameters;
  NavigationOptions options;
  double raster_s = kDefaultGradientRaster_s; ///< the waveform filter's gradient raster [s]
  double controlMargin =
    kDefaultControlMargin; ///< the waveform filter's share of G_max kept for control [1]
};

/// The run's controller samples as the waveform filter reads them: time,
/// abscissa, the gradient command turned into the scanner frame of
/// `position`, and the clamped and corridor flags.
std::vector<CommandSample> commandSamples(const NavigationResult& result, PatientPosition position);

/// What the verdict needs of the run, as the trajectory filter records it.
RunOutcome runOutcome(const NavigationSummary& summary);

/// The waveform filter's assessment of a simulated run. Throws
/// std::invalid_argument when the run has fewer than two samples.
WaveformAssessment assessRun(const NavigationResult& result, const PlanScenario& scenario);

/// The plan's verdict: simulate, then assessRun. A run that ends before its
/// second controller sample is not safe (reason "navigation"). Throws
/// std::invalid_argument when the scenario cannot be simulated (no path,
/// invalid parameters or options).
/// `run`, when given, gets the simulated run the verdict was made on.
SafetyVerdict judgeScenario(const PlanScenario& scenario, NavigationResult* run = nullptr);

} // namespace mrnav
