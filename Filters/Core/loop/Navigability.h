#pragma once

// "What would make it navigable": for a plan that is not safe, the smallest
// single change of one parameter that makes it safe, each found with the
// simulator and the verdict themselves (no model of either is assumed).
//
// Each candidate is judged as the plan is (PlanScenario.h: judgeScenario),
// and, with an ensemble (SuggestionSearch::ensemble), over its members too:
// a candidate is safe only when the nominal run and every member pass.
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
//   update-period  down, 10 ms steps (whole interleave periods when
//                  interleaved), to 10 ms, Tp lowered with it: the loop
//                  runs at the slower of the two, so a faster Tp alone does
//                  not make the loop faster; what rejects a force the model
//                  lacks before the sphere drifts far is a faster loop
//   flow-rate      down, 0.05 ml/s steps of the mean flow (2 % of it below
//                  0.5 ml/s), to half of it (never to no flow: blood flow is
//                  not a setting, and a plan safe only without it is not
//                  navigable); the waveform keeps its shape
//   duty-cycle     up, 0.01 steps, to 1
//   disturbance-observer
//                  up, 0.05 steps of its gain per sample, to 1 (a controller
//                  setting: it answers a force the model lacks, which is
//                  what fails a plan judged over an ensemble)
// G_max, the flow and the duty cycle make a plan safer the further they go:
// the far end of the range is simulated first, and if even it is not safe
// the parameter gets no value and a note. Safety is not monotone in the
// sphere radius (force ∝ r³, drag ∝ r, less room), in T_p and the update period (fresher
// positions, noisier velocities) nor in the observer's gain (it answers an
// unknown force faster, and lags one that changes within the cardiac
// cycle more): their ranges are scanned first on a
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

#include "Ensemble.h"
#include "NamedValues.h"
#include "PlanScenario.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mrnav {

/// The parameters the search changes, one at a time.
enum class SuggestedParameter
{
  MaximumGradient,
  SphereRadius,
  SamplePeriod,
  UpdatePeriod,
  FlowRate,
  DutyCycle,
  DisturbanceObserver
};

/// Names as every enumeration's (NamedValues.h): the reports, the plan panel
/// and the command line (a suggestion "gmax: 40 mT/m" reads as --gmax 40).
inline constexpr NamedValue<SuggestedParameter> kSuggestedParameterNames[] = {
  { SuggestedParameter::MaximumGradient, "gmax", "maximum gradient" },
  { SuggestedParameter::SphereRadius, "sphere-radius", "sphere radius" },
  { SuggestedParameter::SamplePeriod, "tp", "sample period" },
  { SuggestedParameter::UpdatePeriod, "update-period", "gradient update period" },
  { SuggestedParameter::FlowRate, "flow-rate", "flow rate" },
  { SuggestedParameter::DutyCycle, "duty-cycle", "duty cycle" },
  { SuggestedParameter::DisturbanceObserver, "disturbance-observer", "disturbance observer" },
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

  /// The proof of a value (safeThen): the plan planned with it, as the
  /// search judged it: its nominal run and its ensemble, run whole
  /// (members 0: none).
  struct Proof
  {
    EnsembleVerdict robust;
    /// What is left of each limit on the nominal run: 1 − the largest
    /// per-axis |G| of the played waveform over G_max, 1 − the worse nerve-
    /// stimulation model's share of its limit, and the smallest clearance of
    /// the sphere's centre to the corridor's edge (corridor radius −
    /// deviation, at the controller samples) [m].
    double gradientMargin = 0.0;
    double pnsMargin = 0.0;
    double corridorMargin_m = 0.0;
  };
  std::optional<Proof> proof;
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
  double minSamplePeriod_s = 10e-3;  ///< and the fewest seconds between gradient updates
  double updatePeriodStep_s = 10e-3; ///< interleaved: the interleave period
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
  double observerGainStep = 0.05;
  int threads = 2; ///< 1: all in the calling thread
  /// Every candidate the nominal run finds safe is judged over this
  /// ensemble too, and must pass in every member (members 0: the nominal
  /// run alone). The search's threads run its members, one per parameter.
  EnsembleOptions ensemble;
};

/// Nothing when the scenario is safe (with the ensemble, every member too);
/// otherwise one suggestion per parameter (in the order above), with a value
/// where one was found, each with its proof. `progress` gets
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
