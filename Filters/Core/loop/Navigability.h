#pragma once

// "What would make it navigable": for a plan that is not safe, the smallest
// single change of one parameter that makes it safe, each found with the
// simulator and the verdict themselves (no model of either is assumed).
//
// The verdict (judgeScenario) is the one the waveform filter gives the plan:
// the run's controller samples, rotated into the scanner frame (the frame the
// coils play and the nerve-stimulation weights apply in), go through
// assessCommands with the run's outcome, with the scenario's scanner limits
// as both the controller's clamp and the verdict's limits.
//
// The search (suggestChanges). Each parameter is searched on a grid of
// values a user would type, in one direction away from its current value:
//   gmax           up, 0.5 mT/m steps, to 300 mT/m
//   sphere-radius  both ways, 0.01 mm steps: down to r/2 (room), and up to
//                  2r but leaving at least half of the narrowest corridor's
//                  room (force against flow); the nearer passing value wins
//   tp             down, multiples of the integration step, to 10 ms (the
//                  fastest position tracking an MR scanner gives) or the
//                  integration step when that is longer
//   flow-rate      down, 0.05 ml/s steps of the mean flow (2 % of it below
//                  0.5 ml/s), to half of it (never to no flow: blood flow is
//                  not a setting, and a plan safe only without it is not
//                  navigable); the waveform keeps its shape
//   duty-cycle     up, 0.01 steps, to 1
// G_max, the flow and the duty cycle make a plan safer the further they go:
// the far end of the range is simulated first, and if even it is not safe
// the parameter gets no value and a note. Safety is not monotone in the
// sphere radius (force ∝ r³, drag ∝ r, less room) nor in T_p (fresher
// positions, noisier velocities): their ranges are scanned first on a
// coarse grid of up to 8 values from the near end, and the nearest safe one
// found is refined. Either way the refinement is a bisection between the
// last value known not safe (or the current value) and the nearest value
// known safe; what is reported is always a value that was simulated and
// judged safe, and the grid value one step closer to the current one was
// judged not safe (or is the current one). Between two coarse points the
// verdict is assumed to change once.
//
// Cost: about log2(grid size) + 1 simulations per parameter (10-11 for G_max
// from 40 mT/m); a scanned range adds up to 8 for the coarse grid. The parameters are searched in
// parallel (NavigationSimulator run() is const and thread-safe); options.corridorRadius_m must
// therefore be callable from several threads at once.

#include "ModelParameters.h"
#include "NamedValues.h"
#include "NavigationSimulator.h"
#include "PathInterpolant.h"
#include "SafetyVerdict.h"
#include "WaveformCues.h"

#include <functional>
#include <string>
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

/// The parameters the search changes, one at a time.
enum class SuggestedParameter
{
  MaximumGradient,
  SphereRadius,
  SamplePeriod,
  FlowRate,
  DutyCycle
};

/// Names as every enumeration's (NamedValues.h): the reports, the plan panel
/// and the command line (a suggestion "gmax: 40 mT/m" reads as --gmax 40).
inline constexpr NamedValue<SuggestedParameter> kSuggestedParameterNames[] = {
  { SuggestedParameter::MaximumGradient, "gmax", "maximum gradient" },
  { SuggestedParameter::SphereRadius, "sphere-radius", "sphere radius" },
  { SuggestedParameter::SamplePeriod, "tp", "sample period" },
  { SuggestedParameter::FlowRate, "flow-rate", "flow rate" },
  { SuggestedParameter::DutyCycle, "duty-cycle", "duty cycle" },
};

inline std::string suggestedParameterName(SuggestedParameter parameter)
{
  return namedEntry(kSuggestedParameterNames, parameter, "SuggestedParameter").name;
}

/// One parameter's answer.
struct Suggestion
{
  SuggestedParameter parameter = SuggestedParameter::MaximumGradient;
  double value = 0.0;    ///< in `unit`; NaN when no value on the range is safe
  std::string unit;      ///< "mT/m", "mm", "s", "ml/s", "1"
  bool safeThen = false; ///< the plan with `value` was simulated and judged safe
  std::string note;      ///< how it was found, or why there is no value
  int simulations = 0;   ///< simulator runs the search took
};

/// Grids and ranges of the search (see the top of this file), SI.
struct SuggestionSearch
{
  double gradientStep_T_per_m = 0.5e-3;
  double maxGradient_T_per_m = 300e-3;
  double radiusStep_m = 0.01e-3;
  double minRadiusFactor = 0.5; ///< smallest radius tried, of the current one
  double maxRadiusFactor = 2.0; ///< largest radius tried, of the current one
  /// A larger sphere may take at most this share of the room the current one
  /// leaves in the narrowest corridor: closer to closing the corridor the
  /// setpoint speed (and with it the verdict) would turn again.
  double maxRadiusRoomShare = 0.5;
  double minSamplePeriod_s = 10e-3;
  /// Grid of T_p, rounded to whole integration steps; 0: the integration step.
  double samplePeriodStep_s = 0.0;
  double flowStep_m3_per_s = 0.05e-6;
  /// Lowest mean flow tried, of the current one: a fifth, what a proximal
  /// balloon or a flow-arrest catheter can hold for minutes (> 0: a flow of
  /// zero is no suggestion a clinician can follow, and the sphere must
  /// still be held against the flow's pulses).
  double minFlowFactor = 0.2;
  /// Relative flow step when the mean flow is below ten absolute steps.
  double flowRelativeStep = 0.02;
  double dutyCycleStep = 0.01;
  int threads = 2; ///< 1: all in the calling thread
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
SafetyVerdict judgeScenario(const PlanScenario& scenario);

/// Nothing when the scenario is safe; otherwise one suggestion per parameter
/// (in the order above), with a value where one was found. `progress` gets
/// one line per parameter as its search ends, always from the calling
/// thread. Throws what judgeScenario throws for the scenario itself.
std::vector<Suggestion> suggestChanges(
  const PlanScenario& scenario,
  const std::function<void(const std::string&)>& progress = {});
std::vector<Suggestion> suggestChanges(
  const PlanScenario& scenario,
  const SuggestionSearch& search,
  const std::function<void(const std::string&)>& progress = {});

} // namespace mrnav
