#include "Navigability.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace mrnav {
namespace {

constexpr double kMilli = 1e3;
constexpr double kMillilitresPerCubicMetre = 1e6;
// Grid indices from ratios that should be whole: a value already on the grid
// must count as on it despite rounding.
constexpr double kGridTolerance = 1e-9;

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// " mT/m", or nothing for a ratio.
std::string inUnit(const std::string& unit)
{
  return unit == "1" ? std::string() : " " + unit;
}

std::string seconds(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", value);
  return text;
}

/// One direction of one parameter: grid values ordered from the one next to
/// the current value to the far end, in the suggestion's unit.
struct Range
{
  SuggestedParameter parameter = SuggestedParameter::MaximumGradient;
  std::string label; ///< as a sentence names it: "G_max", "the sphere radius"
  std::string unit;
  double current = 0.0; ///< in `unit`
  int count = 0;
  std::function<double(int)> value;
  std::function<PlanScenario(double)> apply;
  std::string grid;      ///< "0.5 mT/m steps up to 300 mT/m"
  std::string emptyNote; ///< why there is nothing to search (count == 0)
  /// Safety may turn more than once along the range (the sphere radius: force
  /// ∝ r³, drag ∝ r, less room; T_p: fresher positions, noisier
  /// velocities): scan it on a coarse grid from the near end first.
  bool scan = false;
};

/// Coarse points of a scanned range: at most this many, the far end last.
constexpr int kScanPoints = 8;

Range scanned(Range range)
{
  range.scan = true;
  return range;
}

struct RangeResult
{
  int found = -1; ///< index of the value judged safe, −1: none
  int simulations = 0;
  std::string farEndReason; ///< the far end's first reason when it is not safe
  double seconds = 0.0;
  Suggestion::Proof proof; ///< of the value found
};

/// A candidate's verdict: the nominal run's, then every ensemble member's
/// (run in this thread); the first reason it is not safe, and for a safe one
/// its proof (Suggestion::Proof).
struct Judgement
{
  bool safe = false;
  std::string reason;
  Suggestion::Proof proof;
};

Judgement judgeCandidate(const PlanScenario& scenario,
                         const EnsembleOptions& ensemble,
                         int& simulations)
{
  ++simulations;
  Judgement j;
  NavigationResult run;
  const SafetyVerdict verdict = judgeScenario(scenario, &run);
  j.reason = verdict.reasons.empty() ? std::string() : verdict.reasons.front().message;
  if (!verdict.safe)
    return j;
  // The margins of the nominal run (safe: it has samples and an assessment).
  Suggestion::Proof& proof = j.proof;
  proof.gradientMargin = 1.0 - verdict.hardware.maxAbsGradient_T_per_m.maxCoeff() /
                                 scenario.parameters.scanner.maxGradient_T_per_m;
  proof.pnsMargin = 1.0 - 0.01 * std::max(verdict.hyperbolicPns.percentOfLimitTotal,
                                          verdict.nerveResponsePns.percentOfLimitTotal);
  proof.corridorMargin_m = std::numeric_limits<double>::infinity();
  for (const NavigationSample& sample : run.samples)
    proof.corridorMargin_m =
      std::min(proof.corridorMargin_m, sample.corridorRadius_m - sample.deviation_m);
  EnsembleOptions inThisThread = ensemble;
  inThisThread.threads = 1; // the search's threads run the parameters
  proof.robust = judgeEnsemble(scenario, true, inThisThread);
  simulations += ensemble.members;
  j.safe = proof.robust.verdict == RobustVerdict::Safe;
  if (!j.safe) {
    const EnsembleVerdict& robust = proof.robust;
    const EnsembleMemberOutcome& worst = robust.outcomes[static_cast<std::size_t>(robust.worst)];
    j.reason = std::to_string(robust.members - robust.succeeded) + " of " +
               std::to_string(robust.members) + " plant members fail (member " +
               std::to_string(worst.member) + ", " + worst.mismatch.text() + ": " + worst.reason +
               ")";
  }
  return j;
}

RangeResult bisect(const Range& range, const EnsembleOptions& ensemble)
{
  const auto start = std::chrono::steady_clock::now();
  RangeResult result;
  std::string lastReason;
  auto safe = [&](int index) {
    try {
      Judgement j = judgeCandidate(range.apply(range.value(index)), ensemble, result.simulations);
      lastReason = std::move(j.reason);
      // hi moves only to a safe index: the last safe one judged is the found one.
      if (j.safe)
        result.proof = std::move(j.proof);
      return j.safe;
    } catch (const std::exception& error) {
      // A value the simulator refuses cannot be played either.
      lastReason = error.what();
      return false;
    }
  };
  // Invariant of the refinement: lo is not safe (−1 is the current value),
  // hi is safe.
  int lo = -1, hi = -1;
  if (range.count > 0 && range.scan) {
    // The nearest safe point of the coarse grid, then the boundary before it.
    const int points = std::min(range.count, kScanPoints);
    for (int j = 0; j < points && hi < 0; ++j) {
      const int index = static_cast<int>(std::lround(double(j + 1) * range.count / points)) - 1;
      if (safe(index))
        hi = index;
      else
        lo = index;
    }
    if (hi < 0)
      result.farEndReason = lastReason;
  } else if (range.count > 0) {
    if (safe(range.count - 1))
      hi = range.count - 1;
    else
      result.farEndReason = lastReason;
  }
  if (hi >= 0) {
    while (hi - lo > 1) {
      const int mid = lo + (hi - lo) / 2;
      (safe(mid) ? hi : lo) = mid;
    }
    result.found = hi;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string foundNote(const Range& range, const RangeResult& result)
{
  const double closer = result.found > 0 ? range.value(result.found - 1) : range.current;
  return range.label + " " + number(range.value(result.found)) + inUnit(range.unit) + " is safe, " +
         number(closer) + inUnit(range.unit) + " is not (" + range.grid + ", " +
         std::to_string(result.simulations) + " simulations)";
}

std::string noneNote(const Range& range, const RangeResult& result)
{
  if (range.count == 0) {
    return range.emptyNote;
  }
  const std::string why = result.farEndReason.empty() ? std::string() : ": " + result.farEndReason;
  if (range.scan) {
    return "not safe at any of " + std::to_string(std::min(range.count, kScanPoints)) +
           " values scanned up to " + number(range.value(range.count - 1)) + inUnit(range.unit) +
           " (" + range.grid + ")" + why;
  }
  return "not safe even at " + number(range.value(range.count - 1)) + inUnit(range.unit) +
         ", the far end of the search (" + range.grid + ")" + why;
}

Suggestion fromRange(const Range& range, const RangeResult& result)
{
  Suggestion s;
  s.parameter = range.parameter;
  s.unit = range.unit;
  s.simulations = result.simulations;
  if (result.found >= 0) {
    s.value = range.value(result.found);
    s.safeThen = true;
    s.note = foundNote(range, result);
    s.proof = result.proof;
  } else {
    s.value = std::numeric_limits<double>::quiet_NaN();
    s.note = noneNote(range, result);
  }
  return s;
}

double minimumCorridor_m(const PlanScenario& scenario)
{
  const PathInterpolant& path = *scenario.path;
  const NavigationOptions& options = scenario.options;
  // The grid the trajectory filter reports the narrowest corridor on.
  const int steps = std::max(2, static_cast<int>(path.length_m() * 1e4));
  double narrowest = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= steps; ++n) {
    const double s = path.length_m() * n / steps;
    const double corridor =
      options.corridorRadius_m
        ? options.corridorRadius_m(s)
        : path.radius_m(s) - scenario.parameters.sphere.radius_m - options.safetyMargin_m;
    narrowest = std::min(narrowest, corridor);
  }
  return narrowest;
}

enum class Toward
{
  Up,
  Down
};

/// Where a range's grid goes: the values k·step (k whole) from the one next
/// to the current value toward `farEnd`, never past it.
struct Grid
{
  double step = 0.0;
  Toward toward = Toward::Up;
  double farEnd = 0.0;
  long fewestSteps = 1; ///< down: the smallest k searched (1: never down to 0)
  bool open = true;     ///< false: nothing to search (no room, no flow)
};

/// What a range says of its grid and of having nothing to search.
struct Wording
{
  std::string grid;
  std::string emptyNote;
};

/// The range of `grid` from `current`; `wording` gets the grid's far end (the
/// last value the search would reach).
Range gridRange(SuggestedParameter parameter,
                const std::string& label,
                const std::string& unit,
                double current,
                const Grid& grid,
                std::function<PlanScenario(double)> apply,
                const std::function<Wording(double farValue)>& wording)
{
  Range r;
  r.parameter = parameter;
  r.label = label;
  r.unit = unit;
  r.current = current;
  const double step = grid.step;
  const bool up = grid.toward == Toward::Up;
  long next = 0, far = 0; // grid indices: the value next to the current one, the far end
  if (grid.open) {
    if (up) {
      next = static_cast<long>(std::floor(current / step + kGridTolerance)) + 1;
      far = static_cast<long>(std::floor(grid.farEnd / step + kGridTolerance));
    } else {
      next = static_cast<long>(std::ceil(current / step - kGridTolerance)) - 1;
      far = std::max(grid.fewestSteps,
                     static_cast<long>(std::ceil(grid.farEnd / step - kGridTolerance)));
    }
  }
  const long sign = up ? 1 : -1;
  r.count = grid.open ? static_cast<int>(std::max(0L, sign * (far - next) + 1)) : 0;
  r.value = [next, sign, step](int i) { return static_cast<double>(next + sign * i) * step; };
  r.apply = std::move(apply);
  Wording words = wording(static_cast<double>(far) * step);
  r.grid = std::move(words.grid);
  r.emptyNote = std::move(words.emptyNote);
  return r;
}

Range gmaxRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const double step = search.gradientStep_T_per_m * kMilli;
  const double top = search.maxGradient_T_per_m * kMilli;
  const double current = scenario.parameters.scanner.maxGradient_T_per_m * kMilli;
  return gridRange(
    SuggestedParameter::MaximumGradient,
    "G_max",
    "mT/m",
    current,
    { step, Toward::Up, top },
    [scenario](double value) {
      PlanScenario s = scenario;
      // The controller's clamp and the verdict's limit are both this one.
      s.parameters.scanner.maxGradient_T_per_m = value / kMilli;
      return s;
    },
    [&](double) {
      return Wording{ number(step) + " mT/m steps up to " + number(top) + " mT/m",
                      "G_max is already " + number(current) + " mT/m, at or above the " +
                        number(top) + " mT/m the search goes to" };
    });
}

std::function<PlanScenario(double)> radiusApplier(const PlanScenario& scenario)
{
  return [scenario](double value_mm) {
    PlanScenario s = scenario;
    const double previous = s.parameters.sphere.radius_m;
    const double radius = value_mm / kMilli;
    s.parameters.sphere.radius_m = radius;
    if (s.options.corridorRadius_m) {
      // A corridor given for the old sphere is R − r_old − margin: the
      // centre of the new one has r_old − r_new more room.
      s.options.corridorRadius_m = [old = scenario.options.corridorRadius_m,
                                    more = previous - radius](double abscissa_m) {
        return old(abscissa_m) + more;
      };
    }
    return s;
  };
}

Range radiusDownRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const double step = search.radiusStep_m * kMilli;
  const double current = scenario.parameters.sphere.radius_m * kMilli;
  return gridRange(SuggestedParameter::SphereRadius,
                   "the sphere radius",
                   "mm",
                   current,
                   { step, Toward::Down, search.minRadiusFactor * current },
                   radiusApplier(scenario),
                   [&](double lowest) {
                     return Wording{ number(step) + " mm steps down to " + number(lowest) + " mm",
                                     "no smaller sphere on the " + number(step) + " mm grid" };
                   });
}

Range radiusUpRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const double step = search.radiusStep_m * kMilli;
  const double current = scenario.parameters.sphere.radius_m * kMilli;
  const double room = minimumCorridor_m(scenario) * kMilli;
  Grid grid{ step,
             Toward::Up,
             std::min(search.maxRadiusFactor * current,
                      current + search.maxRadiusRoomShare * room) };
  grid.open = room > 0.0;
  return gridRange(SuggestedParameter::SphereRadius,
                   "the sphere radius",
                   "mm",
                   current,
                   grid,
                   radiusApplier(scenario),
                   [&](double largest) {
                     return Wording{ number(step) + " mm steps up to " + number(largest) + " mm",
                                     room > 0.0
                                       ? "no room for a larger sphere: the narrowest corridor "
                                         "leaves " +
                                           number(room) + " mm"
                                       : "the corridor closes somewhere along the path: no room "
                                         "for a larger sphere" };
                   });
}

Range samplePeriodRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const TimingParameters& timing = scenario.parameters.timing;
  const double dt = timing.integrationStep_s;
  // T_p must stay a whole number of physics steps (NavigationSimulator).
  const long per = std::max(1L, std::lround(search.samplePeriodStep_s / dt));
  const double step = static_cast<double>(per) * dt;
  return gridRange(
    SuggestedParameter::SamplePeriod,
    "Tp",
    "s",
    timing.samplePeriod_s,
    { step, Toward::Down, search.minSamplePeriod_s },
    [scenario](double value) {
      PlanScenario s = scenario;
      s.parameters.timing.samplePeriod_s = value;
      return s;
    },
    [&](double fewest) {
      return Wording{ (per == 1 ? "multiples of the " + number(dt) + " s integration step"
                                : number(step) + " s steps") +
                        " down to " + number(fewest) + " s",
                      "Tp is already " + number(timing.samplePeriod_s) + " s, at or below the " +
                        number(fewest) + " s the search goes to" };
    });
}

Range updatePeriodRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const TimingParameters& timing = scenario.parameters.timing;
  const double dt = timing.integrationStep_s;
  // Interleaved, the gradients change at the start of a propulsion window:
  // a whole number of interleave periods; else whole physics steps.
  const bool interleaved = scenario.parameters.operation.dutyCycle < 1.0;
  const double wanted =
    interleaved ? scenario.parameters.operation.interleavePeriod_s : search.updatePeriodStep_s;
  const double step = static_cast<double>(std::max(1L, std::lround(wanted / dt))) * dt;
  return gridRange(
    SuggestedParameter::UpdatePeriod,
    "the gradient update period",
    "s",
    timing.gradientUpdatePeriod_s,
    { step, Toward::Down, search.minSamplePeriod_s },
    [scenario](double value) {
      PlanScenario s = scenario;
      s.parameters.timing.gradientUpdatePeriod_s = value;
      // The loop runs at the slower of the two periods (GainDesign.h).
      s.parameters.timing.samplePeriod_s = std::min(value, s.parameters.timing.samplePeriod_s);
      return s;
    },
    [&](double fewest) {
      return Wording{ number(step) + " s steps" + (interleaved ? " (interleave periods)" : "") +
                        " down to " + number(fewest) + " s, Tp lowered to it where longer",
                      "the gradients are already updated every " +
                        number(timing.gradientUpdatePeriod_s) + " s, at or below the " +
                        number(fewest) + " s the search goes to" };
    });
}

Range flowRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const FlowWaveform waveform = scenario.options.flow.waveform;
  const double current = waveform.meanFlowRate_m3_per_s() * kMillilitresPerCubicMetre;
  const double absolute = search.flowStep_m3_per_s * kMillilitresPerCubicMetre;
  const double step = current >= 10.0 * absolute ? absolute : search.flowRelativeStep * current;
  Grid grid{ step, Toward::Down, search.minFlowFactor * current };
  grid.open = current > 0.0;
  return gridRange(
    SuggestedParameter::FlowRate,
    "the mean flow rate",
    "ml/s",
    current,
    grid,
    [scenario](double value) {
      PlanScenario s = scenario;
      s.options.flow.waveform =
        scenario.options.flow.waveform.scaledToMean(value / kMillilitresPerCubicMetre);
      return s;
    },
    [&](double lowest) {
      return Wording{ number(step) + " ml/s steps down to " + number(lowest) + " ml/s (" +
                        number(100.0 * search.minFlowFactor) + " % of the mean flow)",
                      "the mean flow is " + number(current) + " ml/s: there is no flow to reduce" };
    });
}

Range dutyCycleRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const double step = search.dutyCycleStep;
  // An interleaved plan keeps its imaging windows: D stays within 1 − the
  // minimum imaging fraction (D = 1 would be another tracking, from outside
  // the gradients, which is the user's choice to make, not the search's).
  const ScannerOperation& operation = scenario.parameters.operation;
  const double top = operation.interleaved() ? 1.0 - operation.minImagingFraction : 1.0;
  Range r = gridRange(
    SuggestedParameter::DutyCycle,
    "the duty cycle",
    "1",
    operation.dutyCycle,
    { step, Toward::Up, top },
    [scenario](double value) {
      PlanScenario s = scenario;
      s.parameters.operation.dutyCycle = value;
      return s;
    },
    [&, top](double) {
      if (!operation.interleaved())
        return Wording{ number(step) + " steps up to 1",
                        "the duty cycle is already 1: there is nothing to raise" };
      return Wording{ number(step) + " steps up to " + number(top) +
                        " (the minimum imaging fraction " + number(operation.minImagingFraction) +
                        " kept)",
                      "the duty cycle is already " + number(operation.dutyCycle) +
                        ", the most that keeps the minimum imaging fraction " +
                        number(operation.minImagingFraction) };
    });
  // A step a rounding off from dividing the top puts the last value just above it.
  r.value = [onGrid = r.value, top](int i) { return std::min(top, onGrid(i)); };
  return r;
}

Range observerRange(const PlanScenario& scenario, const SuggestionSearch& search)
{
  const double step = search.observerGainStep;
  const double current = scenario.options.disturbanceObserverGain;
  return gridRange(
    SuggestedParameter::DisturbanceObserver,
    "the disturbance observer's gain",
    "1",
    current,
    { step, Toward::Up, 1.0 },
    [scenario](double value) {
      PlanScenario s = scenario;
      s.options.disturbanceObserverGain = std::min(1.0, value);
      return s;
    },
    [&](double) {
      return Wording{ number(step) + " steps up to 1",
                      "the disturbance observer's gain is already " + number(current) +
                        ", the most it takes" };
    });
}

/// The radius: the passing value nearer to the current one, of the two
/// directions.
Suggestion combineRadius(const Range& down,
                         const RangeResult& downResult,
                         const Range& up,
                         const RangeResult& upResult)
{
  const bool smaller = downResult.found >= 0, larger = upResult.found >= 0;
  Suggestion s;
  if (smaller && (!larger || downResult.found <= upResult.found)) {
    s = fromRange(down, downResult);
    s.note = "the largest smaller radius that passes (room): " + s.note;
    if (larger) {
      s.note += "; a larger sphere of " + number(up.value(upResult.found)) + " mm passes too";
    }
  } else if (larger) {
    s = fromRange(up, upResult);
    s.note = "the smallest larger radius that passes (force): " + s.note;
    if (smaller) {
      s.note += "; a smaller sphere of " + number(down.value(downResult.found)) + " mm passes too";
    }
  } else {
    s = fromRange(down, downResult);
    s.note = "smaller: " + noneNote(down, downResult) + "; larger: " + noneNote(up, upResult);
  }
  s.simulations = downResult.simulations + upResult.simulations;
  return s;
}

std::string progressLine(const Suggestion& s, double elapsed_s)
{
  const std::string cost = std::to_string(s.simulations) + " simulations, " + seconds(elapsed_s);
  if (s.safeThen) {
    std::string robust;
    if (s.proof && s.proof->robust.members > 0) {
      robust = ", in " + std::to_string(s.proof->robust.succeeded) + " of " +
               std::to_string(s.proof->robust.members) + " plant members";
    }
    return suggestedParameterName(s.parameter) + ": " + number(s.value) + inUnit(s.unit) +
           " would be safe" + robust + " (" + cost + ")";
  }
  return suggestedParameterName(s.parameter) + ": no value (" + cost + "): " + s.note;
}

} // namespace

std::vector<Suggestion> suggestChanges(const PlanScenario& scenario,
                                       const std::function<void(const std::string&)>& progress)
{
  return suggestChanges(scenario, SuggestionSearch{}, progress);
}

std::vector<Suggestion> suggestChanges(const PlanScenario& scenario,
                                       const SuggestionSearch& search,
                                       const std::function<void(const std::string&)>& progress)
{
  {
    int simulations = 0;
    if (judgeCandidate(scenario, search.ensemble, simulations).safe)
      return {};
  }
  const std::vector<Range> ranges = { gmaxRange(scenario, search),
                                      scanned(radiusDownRange(scenario, search)),
                                      scanned(radiusUpRange(scenario, search)),
                                      scanned(samplePeriodRange(scenario, search)),
                                      scanned(updatePeriodRange(scenario, search)),
                                      flowRange(scenario, search),
                                      dutyCycleRange(scenario, search),
                                      scanned(observerRange(scenario, search)) };
  // Ranges of each suggestion, in the order they are returned.
  const std::vector<std::vector<std::size_t>> parameters = { { 0 }, { 1, 2 }, { 3 }, { 4 },
                                                             { 5 }, { 6 },    { 7 } };

  std::vector<RangeResult> results(ranges.size());
  std::vector<std::exception_ptr> failures(ranges.size());
  std::vector<Suggestion> suggestions(parameters.size());
  std::vector<bool> done(ranges.size(), false);
  auto suggestionOf = [&](std::size_t p) {
    const std::vector<std::size_t>& own = parameters[p];
    return own.size() == 2
             ? combineRadius(ranges[own[0]], results[own[0]], ranges[own[1]], results[own[1]])
             : fromRange(ranges[own[0]], results[own[0]]);
  };
  // Called on the calling thread only, so that a GUI may update from it.
  auto finish = [&](std::size_t finished) {
    done[finished] = true;
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      const std::vector<std::size_t>& own = parameters[p];
      if (std::find(own.begin(), own.end(), finished) == own.end() ||
          !std::all_of(own.begin(), own.end(), [&](std::size_t r) { return done[r]; })) {
        continue;
      }
      suggestions[p] = suggestionOf(p);
      double elapsed = 0.0;
      for (std::size_t r : own) {
        elapsed += results[r].seconds;
      }
      if (progress) {
        progress(progressLine(suggestions[p], elapsed));
      }
    }
  };

  const int threads = std::min<int>(std::max(1, search.threads), static_cast<int>(ranges.size()));
  if (threads <= 1) {
    for (std::size_t r = 0; r < ranges.size(); ++r) {
      results[r] = bisect(ranges[r], search.ensemble);
      finish(r);
    }
    return suggestions;
  }
  std::atomic<std::size_t> next{ 0 };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::size_t> finished;
  auto work = [&] {
    for (std::size_t r = next++; r < ranges.size(); r = next++) {
      try {
        results[r] = bisect(ranges[r], search.ensemble);
      } catch (...) {
        failures[r] = std::current_exception();
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        finished.push_back(r);
      }
      changed.notify_one();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back(work);
  }
  std::exception_ptr failure;
  for (std::size_t count = 0; count < ranges.size(); ++count) {
    std::size_t r = 0;
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return !finished.empty(); });
      r = finished.front();
      finished.pop_front();
    }
    if (failures[r]) {
      failure = failure ? failure : failures[r];
      continue;
    }
    if (!failure) {
      try {
        finish(r);
      } catch (...) {
        // A throwing progress callback stops the reports, not the workers,
        // which must be joined before the exception may leave.
        failure = std::current_exception();
      }
    }
  }
  for (std::thread& worker : workers) {
    worker.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  return suggestions;
}

} // namespace mrnav
