#pragma once

// The verdict under model error (PHYSICS.md, "Model error and the verdict"):
// the plan judged over members whose plants are drawn from an uncertainty
// set while every controller stays nominal. Member k's plant is the plan's
// own mismatch plus a draw, uniform within ±spread per term, from a seeded
// generator; its tracking noise has a seed of its own. A member succeeds
// when its run passes the same verdict as the plan (assessRun: the target
// reached inside the corridor, every scanner limit kept). The plan is
//   safe      when the nominal run and every member succeed,
//   marginal  when the nominal run succeeds and some member fails,
//   unsafe    when the nominal run fails.
// Members share the model (path, fit, profile, corridor) and run on
// `threads` threads; the result does not depend on how many.

#include "NamedValues.h"
#include "PlanScenario.h"
#include "PlantMismatch.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mrnav {

/// Half-widths of the uniform draw per term (PHYSICS.md's set by default).
struct UncertaintySet
{
  PlantMismatch spread{ 0.05, 0.20, 0.05, 0.20, 0.05, 0.05 };

  /// "magnetisation=5%,drag=20%,..." (every term).
  std::string text() const;
};

/// Parses "--uncertainty NAME=SPREAD,...": the terms given replace the
/// default set's ("" keeps it); spreads are non-negative.
UncertaintySet parseUncertaintySet(const std::string& text);

struct EnsembleOptions
{
  /// 0: the nominal run alone (the GUI's default, where every Apply would
  /// run them all; the CLI judges 32 unless told, as CLI.md says).
  int members = 0;
  int threads = 2; ///< 1: all in the calling thread
  std::uint64_t seed = 0;
  UncertaintySet uncertainty;
};

/// Member k's plant: base plus a draw from the set (deterministic in seed, k).
PlantMismatch ensembleMember(const UncertaintySet& set,
                             const PlantMismatch& base,
                             std::uint64_t seed,
                             int member);

struct EnsembleMemberOutcome
{
  int member = 0;
  PlantMismatch mismatch;
  bool succeeded = false;
  double maxDeviation_m = 0.0;
  double maxDeviationAbscissa_m = 0.0; ///< where, at the controller samples
  std::string reason;                  ///< why it failed; empty when it succeeded
};

enum class RobustVerdict
{
  Safe,
  Marginal,
  Unsafe
};

inline constexpr NamedValue<RobustVerdict> kRobustVerdictNames[] = {
  { RobustVerdict::Safe, "safe", "safe" },
  { RobustVerdict::Marginal, "marginal", "marginal" },
  { RobustVerdict::Unsafe, "unsafe", "unsafe" },
};

struct EnsembleVerdict
{
  int members = 0;
  int succeeded = 0;
  double successProbability = 0.0; ///< succeeded / members (1 with no members)
  double ci95Low = 0.0;            ///< Wilson score interval, 95 %
  double ci95High = 1.0;
  /// The worst member: the failed one with the largest deviation, or, when
  /// all succeed, the one with the largest deviation (-1: no members).
  int worst = -1;
  std::vector<EnsembleMemberOutcome> outcomes; ///< by member
  RobustVerdict verdict = RobustVerdict::Unsafe;
};

/// The Wilson score interval of k successes in n trials at z = 1.96.
void wilsonInterval(int successes, int trials, double& low, double& high);

/// Judges the scenario's nominal run (nominalSafe, as the plan judged it)
/// and `options.members` members. Throws what judgeScenario throws.
EnsembleVerdict judgeEnsemble(const PlanScenario& scenario,
                              bool nominalSafe,
                              const EnsembleOptions& options);

/// Every member with its plant and nothing judged (not succeeded): what
/// judgeEnsembleMembers fills, or another process's judgements do.
std::vector<EnsembleMemberOutcome> ensemblePlants(const PlanScenario& scenario,
                                                  const EnsembleOptions& options);

/// The members k with k mod shares = share run (one share of several, e.g.
/// an MPI rank's); every outcome carries its member and plant, the others
/// nothing more (not succeeded). Throws what judgeEnsemble throws.
std::vector<EnsembleMemberOutcome> judgeEnsembleMembers(const PlanScenario& scenario,
                                                        const EnsembleOptions& options,
                                                        int share,
                                                        int shares);
/// The verdict of all members' outcomes (by member) and the nominal run's.
EnsembleVerdict summariseEnsemble(std::vector<EnsembleMemberOutcome> outcomes, bool nominalSafe);

} // namespace mrnav
