#include "Ensemble.h"

#include "NavigationModel.h"
#include "SimulatedLoop.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <random>
#include <stdexcept>
#include <thread>

namespace mrnav {

std::string UncertaintySet::text() const
{
  return spread.termsText(false, false);
}

UncertaintySet parseUncertaintySet(const std::string& text)
{
  UncertaintySet set;
  std::vector<MismatchTerm> named;
  const PlantMismatch given = parsePlantMismatch(text, "--uncertainty", &named);
  for (const MismatchTerm term : named) {
    if (given[term] < 0.0) {
      throw std::invalid_argument(std::string("--uncertainty: ") +
                                  namedEntry(kMismatchTermNames, term, "term").name +
                                  " is a spread: not negative");
    }
    set.spread[term] = given[term];
  }
  return set;
}

PlantMismatch ensembleMember(const UncertaintySet& set,
                             const PlantMismatch& base,
                             std::uint64_t seed,
                             int member)
{
  // One generator per member, so a member does not depend on the others or
  // on the order the threads take them in.
  std::seed_seq sequence{ static_cast<std::uint32_t>(seed),
                          static_cast<std::uint32_t>(seed >> 32),
                          static_cast<std::uint32_t>(member),
                          0x6d726e76u };
  std::mt19937_64 generator(sequence);
  PlantMismatch drawn = base;
  for (const auto& entry : kMismatchTermNames) {
    // Uniform in [-1, 1) from the top 53 bits (the same on every library).
    const double u = static_cast<double>(generator() >> 11) * 0x1.0p-52 - 1.0;
    drawn[entry.value] += u * set.spread[entry.value];
  }
  // A draw may not make a factor vanish (a spread near 100 %).
  for (const auto& entry : kMismatchTermNames) {
    if (entry.value != MismatchTerm::FlowPhase)
      drawn[entry.value] = std::max(drawn[entry.value], -0.95);
  }
  return drawn;
}

void wilsonInterval(int successes, int trials, double& low, double& high)
{
  if (trials <= 0) {
    low = 0.0;
    high = 1.0;
    return;
  }
  const double z = 1.959963984540054;
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  low = std::max(0.0, centre - half);
  high = std::min(1.0, centre + half);
}

namespace {

EnsembleMemberOutcome judgeMember(const NavigationModel& model,
                                  const PlanScenario& scenario,
                                  const EnsembleOptions& options,
                                  int member)
{
  EnsembleMemberOutcome outcome;
  outcome.member = member;
  outcome.mismatch =
    ensembleMember(options.uncertainty, scenario.options.plantMismatch, options.seed, member);
  // The tracking noise of member k has its own seed.
  const std::uint64_t noiseSeed =
    scenario.options.tracking.seed + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(member + 1);
  const NavigationResult result = SimulatedLoop(model, noiseSeed, outcome.mismatch).run();
  outcome.maxDeviation_m = result.summary.maxDeviation_m;
  double worst = -1.0;
  for (const NavigationSample& sample : result.samples) {
    if (sample.deviation_m > worst) {
      worst = sample.deviation_m;
      outcome.maxDeviationAbscissa_m = sample.abscissa_m;
    }
  }
  if (result.samples.size() < 2) {
    outcome.reason = "the run ended before its second sample (" + result.summary.message + ")";
    return outcome;
  }
  const SafetyVerdict verdict = assessRun(result, scenario).verdict;
  outcome.succeeded = verdict.safe;
  if (!verdict.safe && !verdict.reasons.empty())
    outcome.reason = verdict.reasons.front().message;
  return outcome;
}

} // namespace

std::vector<EnsembleMemberOutcome> ensemblePlants(const PlanScenario& scenario,
                                                  const EnsembleOptions& options)
{
  std::vector<EnsembleMemberOutcome> outcomes(
    static_cast<std::size_t>(std::max(options.members, 0)));
  for (int k = 0; k < options.members; ++k) {
    outcomes[static_cast<std::size_t>(k)].member = k;
    outcomes[static_cast<std::size_t>(k)].mismatch =
      ensembleMember(options.uncertainty, scenario.options.plantMismatch, options.seed, k);
  }
  return outcomes;
}

std::vector<EnsembleMemberOutcome> judgeEnsembleMembers(const PlanScenario& scenario,
                                                        const EnsembleOptions& options,
                                                        int share,
                                                        int shares)
{
  if (!scenario.path)
    throw std::invalid_argument("judgeEnsemble: the scenario has no path");
  if (options.members < 0)
    throw std::invalid_argument("the ensemble's members must be 0 or more");
  if (shares < 1 || share < 0 || share >= shares)
    throw std::invalid_argument("judgeEnsembleMembers: share " + std::to_string(share) + " of " +
                                std::to_string(shares));
  // The members of the other shares: their plants, not their runs.
  std::vector<EnsembleMemberOutcome> outcomes = ensemblePlants(scenario, options);
  std::vector<int> mine;
  for (int k = share; k < options.members; k += shares)
    mine.push_back(k);
  if (mine.empty())
    return outcomes;
  NavigationOptions runOptions = scenario.options;
  runOptions.trajectoryDecimation = 0; // the verdict reads the samples only
  const NavigationModel model(*scenario.path, scenario.parameters, runOptions);
  std::atomic<std::size_t> next{ 0 };
  std::exception_ptr failure;
  std::atomic<bool> failed{ false };
  const auto work = [&] {
    for (std::size_t i = next++; i < mine.size() && !failed.load(); i = next++) {
      const int k = mine[i];
      try {
        outcomes[static_cast<std::size_t>(k)] = judgeMember(model, scenario, options, k);
      } catch (...) {
        if (!failed.exchange(true))
          failure = std::current_exception();
      }
    }
  };
  const int threads = std::clamp(options.threads, 1, static_cast<int>(mine.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& thread : pool)
    thread.join();
  if (failure)
    std::rethrow_exception(failure);
  return outcomes;
}

EnsembleVerdict summariseEnsemble(std::vector<EnsembleMemberOutcome> outcomes, bool nominalSafe)
{
  EnsembleVerdict verdict;
  verdict.members = static_cast<int>(outcomes.size());
  verdict.outcomes = std::move(outcomes);
  for (const EnsembleMemberOutcome& outcome : verdict.outcomes) {
    verdict.succeeded += outcome.succeeded ? 1 : 0;
    const EnsembleMemberOutcome* worst =
      verdict.worst < 0 ? nullptr : &verdict.outcomes[static_cast<std::size_t>(verdict.worst)];
    const bool worse =
      !worst || (worst->succeeded && !outcome.succeeded) ||
      (worst->succeeded == outcome.succeeded && outcome.maxDeviation_m > worst->maxDeviation_m);
    if (worse)
      verdict.worst = outcome.member;
  }
  verdict.successProbability =
    verdict.members > 0 ? static_cast<double>(verdict.succeeded) / verdict.members : 1.0;
  wilsonInterval(verdict.succeeded, verdict.members, verdict.ci95Low, verdict.ci95High);
  verdict.verdict = !nominalSafe                           ? RobustVerdict::Unsafe
                    : verdict.succeeded == verdict.members ? RobustVerdict::Safe
                                                           : RobustVerdict::Marginal;
  return verdict;
}

EnsembleVerdict judgeEnsemble(const PlanScenario& scenario,
                              bool nominalSafe,
                              const EnsembleOptions& options)
{
  return summariseEnsemble(judgeEnsembleMembers(scenario, options, 0, 1), nominalSafe);
}

} // namespace mrnav
