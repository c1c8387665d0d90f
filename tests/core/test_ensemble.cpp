// Model error and the verdict: the plant's mismatch (PlantMismatch.h), the
// ensemble of plants drawn from the uncertainty set and the robust verdict
// (Ensemble.h). The controller stays nominal in every member.

#include "Ensemble.h"
#include "NavigationSimulator.h"
#include "PlantMismatch.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace mrnav;

// Horizontal straight vessel along +x, lumen radius 3 mm; gravity along +y
// crosses it, so the coils must hold the sphere up (35.5 mT/m for the
// physical preset's sphere).
PathInterpolant straightVessel(double length_m = 12e-3)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 24; ++i)
    points.emplace_back(length_m * i / 24, 0.0, 0.0);
  return PathInterpolant(points, std::vector<double>(points.size(), 3e-3));
}

PlanScenario gravityHold(const PathInterpolant& path, double gmax_T_per_m)
{
  PlanScenario scenario;
  scenario.path = &path;
  scenario.parameters = makeModelParameters(Preset::Physical);
  scenario.parameters.scanner.maxGradient_T_per_m = gmax_T_per_m;
  scenario.options.gravityDirection = Eigen::Vector3d::UnitY();
  scenario.options.safetyMargin_m = 0.1e-3;
  scenario.options.timeLimit_s = 6.0;
  scenario.options.stallTimeout_s = 2.0;
  return scenario;
}

TEST(PlantMismatch, ParsesTheCommandLinesTermsAndRefusesWhatIsNotOne)
{
  const PlantMismatch m = parsePlantMismatch("magnetisation=-3%,flow-phase=0.05,drag=+0.2");
  EXPECT_DOUBLE_EQ(m.magnetisation, -0.03);
  EXPECT_DOUBLE_EQ(m.flowPhase_s, 0.05);
  EXPECT_DOUBLE_EQ(m.drag, 0.2);
  EXPECT_EQ(m.text(), "magnetisation=-3%,drag=+20%,flow-phase=0.05");
  EXPECT_TRUE(parsePlantMismatch("").isNone());
  EXPECT_TRUE(parsePlantMismatch("none").isNone());
  const auto refused = [](const char* text, const char* said) {
    try {
      parsePlantMismatch(text);
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(said), std::string::npos) << error.what();
      EXPECT_EQ(std::string(error.what()).rfind("--mismatch", 0), 0u) << error.what();
    }
  };
  refused("magnetisation", "is not NAME=VALUE");
  refused("flux=3%", "unknown term 'flux' (expected magnetisation, drag");
  refused("drag=", "has no number");
  refused("flow-phase=5%", "flow-phase is in seconds");
  refused("sphere-radius=-150%", "above -100 %");
}

TEST(PlantMismatch, NoMismatchIsTheNominalRunToTheBit)
{
  const PathInterpolant path = straightVessel();
  PlanScenario scenario = gravityHold(path, 40e-3);
  scenario.options.tracking.noise_m = 0.05e-3;
  const NavigationSimulator simulator(path, scenario.parameters, scenario.options);
  const NavigationResult nominal = simulator.run(7);
  const NavigationResult none = simulator.run(7, PlantMismatch{});
  ASSERT_EQ(nominal.samples.size(), none.samples.size());
  for (std::size_t n = 0; n < nominal.samples.size(); ++n)
    ASSERT_EQ(nominal.samples[n].position_m, none.samples[n].position_m) << n;
}

TEST(PlantMismatch, AGradientErrorActsAsTheSameMagnetisationError)
{
  // Force = M V G: 4 % less gradient and 4 % less magnetisation move the
  // sphere alike (the controller, nominal, commands the same in both).
  const PathInterpolant path = straightVessel();
  const PlanScenario scenario = gravityHold(path, 60e-3);
  const NavigationSimulator simulator(path, scenario.parameters, scenario.options);
  PlantMismatch weakCoils, weakSphere;
  weakCoils.gradient = -0.04;
  weakSphere.magnetisation = -0.04;
  const NavigationResult a = simulator.run(0, weakCoils);
  const NavigationResult b = simulator.run(0, weakSphere);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t n = 0; n < a.samples.size(); ++n)
    ASSERT_LT((a.samples[n].position_m - b.samples[n].position_m).norm(), 1e-12) << n;
  // And the model error shows: the nominal run stays on the line, this one
  // sags under gravity before the integrator catches up.
  const NavigationResult nominal = simulator.run(0);
  EXPECT_LT(nominal.summary.maxDeviation_m, 1e-9);
  EXPECT_GT(a.summary.maxDeviation_m, 10e-6);
}

TEST(PlantMismatch, TheFlowAmplitudeScalesTheBloodThePlantSees)
{
  const PathInterpolant path = straightVessel();
  PlanScenario scenario = gravityHold(path, 60e-3);
  scenario.parameters.gravity.enabled = false;
  scenario.options.flow.waveform = FlowWaveform::constant(1e-6);
  const NavigationSimulator simulator(path, scenario.parameters, scenario.options);
  PlantMismatch faster;
  faster.flowAmplitude = 0.2;
  const NavigationResult nominal = simulator.run(0);
  const NavigationResult run = simulator.run(0, faster);
  // Poiseuille on the axis: 2 Q / (π R²) in the model, 20 % more in this
  // plant (the rows record the plant's blood).
  const double axis = 2.0 * 1e-6 / (M_PI * 3e-3 * 3e-3);
  EXPECT_NEAR(nominal.samples[5].bloodSpeed_m_per_s, axis, 1e-3 * axis);
  EXPECT_NEAR(run.samples[5].bloodSpeed_m_per_s, 1.2 * axis, 1e-3 * axis);
}

TEST(Ensemble, WilsonIntervalsMatchTheirFormula)
{
  double low = 0.0, high = 0.0;
  wilsonInterval(32, 32, low, high);
  EXPECT_NEAR(low, 32.0 / (32.0 + 1.959963984540054 * 1.959963984540054), 1e-12);
  EXPECT_DOUBLE_EQ(high, 1.0);
  wilsonInterval(16, 32, low, high);
  EXPECT_NEAR(low, 0.336312, 1e-5);
  EXPECT_NEAR(high, 0.663688, 1e-5);
  wilsonInterval(0, 10, low, high);
  EXPECT_DOUBLE_EQ(low, 0.0);
  EXPECT_NEAR(high, 0.277533, 1e-5);
}

TEST(Ensemble, MembersAreDrawnWithinTheSpreadAndDoNotDependOnTheOrder)
{
  const UncertaintySet set;
  PlantMismatch base;
  base.magnetisation = -0.03;
  double lowest = 1.0, highest = -1.0;
  for (int k = 0; k < 200; ++k) {
    const PlantMismatch m = ensembleMember(set, base, 11, k);
    EXPECT_LE(std::abs(m.magnetisation + 0.03), 0.05 + 1e-15);
    EXPECT_LE(std::abs(m.drag), 0.20 + 1e-15);
    EXPECT_LE(std::abs(m.flowPhase_s), 0.05 + 1e-15);
    lowest = std::min(lowest, m.drag);
    highest = std::max(highest, m.drag);
  }
  EXPECT_LT(lowest, -0.15); // the draw covers the set
  EXPECT_GT(highest, 0.15);
  EXPECT_EQ(ensembleMember(set, base, 11, 5).drag, ensembleMember(set, base, 11, 5).drag);
  EXPECT_NE(ensembleMember(set, base, 11, 5).drag, ensembleMember(set, base, 12, 5).drag);
  const UncertaintySet narrow = parseUncertaintySet("drag=2%,flow-phase=0.01");
  EXPECT_DOUBLE_EQ(narrow.spread.drag, 0.02);
  EXPECT_DOUBLE_EQ(narrow.spread.flowPhase_s, 0.01);
  EXPECT_DOUBLE_EQ(narrow.spread.magnetisation, 0.05); // the rest kept
  EXPECT_THROW(parseUncertaintySet("drag=-2%"), std::invalid_argument);
}

TEST(Ensemble, AGravityHoldAtTheScannersLimitIsNotSafeAndWithMarginItIs)
{
  // The straight vessel at 37 mT/m: the nominal hold needs 35.5 and passes,
  // but a sphere with 5 % less magnetisation needs 37.4: the plan is not safe
  // under the model's own errors. The drag's uncertainty alone (along the
  // path, where the setpoint waits for the sphere) leaves it safe.
  const PathInterpolant path = straightVessel();
  EnsembleOptions options;
  options.members = 16;
  options.uncertainty = parseUncertaintySet(
    "magnetisation=5%,drag=0,sphere-radius=0,flow-amplitude=0,flow-phase=0,gradient=0");
  const PlanScenario tight = gravityHold(path, 37e-3);
  const bool tightNominal = judgeScenario(tight).safe;
  ASSERT_TRUE(tightNominal);
  const EnsembleVerdict atLimit = judgeEnsemble(tight, tightNominal, options);
  EXPECT_EQ(atLimit.verdict, RobustVerdict::Marginal);
  EXPECT_LT(atLimit.succeeded, atLimit.members);
  EXPECT_LT(atLimit.ci95High, 1.0);
  ASSERT_GE(atLimit.worst, 0);
  const EnsembleMemberOutcome& worst = atLimit.outcomes[static_cast<std::size_t>(atLimit.worst)];
  EXPECT_FALSE(worst.succeeded);
  EXPECT_FALSE(worst.reason.empty());
  EXPECT_LT(worst.mismatch.magnetisation, 0.0) << worst.mismatch.text();

  PlanScenario weak = tight;
  weak.options.plantMismatch.magnetisation = -0.05;
  EXPECT_FALSE(judgeScenario(weak).safe);

  EnsembleOptions dragOnly = options;
  dragOnly.uncertainty = parseUncertaintySet(
    "magnetisation=0,drag=20%,sphere-radius=0,flow-amplitude=0,flow-phase=0,gradient=0");
  const EnsembleVerdict alongThePath = judgeEnsemble(tight, tightNominal, dragOnly);
  EXPECT_EQ(alongThePath.verdict, RobustVerdict::Safe);
  EXPECT_EQ(alongThePath.succeeded, alongThePath.members);
  EXPECT_DOUBLE_EQ(alongThePath.successProbability, 1.0);

  // Threads change nothing.
  EnsembleOptions serial = options;
  serial.threads = 1;
  const EnsembleVerdict again = judgeEnsemble(tight, tightNominal, serial);
  ASSERT_EQ(again.outcomes.size(), atLimit.outcomes.size());
  for (std::size_t k = 0; k < again.outcomes.size(); ++k) {
    EXPECT_EQ(again.outcomes[k].succeeded, atLimit.outcomes[k].succeeded) << k;
    EXPECT_EQ(again.outcomes[k].maxDeviation_m, atLimit.outcomes[k].maxDeviation_m) << k;
  }
}

TEST(Ensemble, TheDesignedIntegratorAloneDoesNotRejectAForceItDoesNotKnow)
{
  // PHYSICS.md: 3 % less magnetisation than the controller assumes is ~1 mT/m
  // of unknown force against gravity; the designed integrator (a pole at
  // 0.978) lets the sphere sag by millimetres before it recovers. This is the
  // model error the ensemble exists to show, and the disturbance observer
  // answers (below).
  const PathInterpolant path = straightVessel();
  const PlanScenario scenario = gravityHold(path, 40e-3);
  const NavigationSimulator simulator(path, scenario.parameters, scenario.options);
  PlantMismatch weaker;
  weaker.magnetisation = -0.03;
  const NavigationResult run = simulator.run(0, weaker);
  EXPECT_GT(run.summary.maxDeviation_m, 1e-3);
}

TEST(DisturbanceObserver, RejectsTheBiasWithinTheIssuesBoundsAtAFastLoop)
{
  // The issue's bias case: --mismatch magnetisation=-3% on the straight
  // vessel at 40 mT/m, max deviation at most 0.3 mm and back under 0.05 mm
  // within 1 s. The sphere sinks at the unknown force's drift (about 5 mm/s)
  // until the first measurement shows it, so at T_p = 0.1 s it has sunk
  // 0.5-0.7 mm before any feedback can act: measured 0.69 mm with the
  // observer at 0.8, 2.57 mm without. At a 20 ms loop (positions and
  // gradient updates) the observer holds it: 0.18 mm, under 0.05 mm after
  // 0.16 s (10 ms: 0.10 mm, 0.08 s); without it 0.53 mm.
  const PathInterpolant path = straightVessel();
  const PlantMismatch weaker = parsePlantMismatch("magnetisation=-3%");
  const auto run = [&](double period_s, double gain) {
    PlanScenario scenario = gravityHold(path, 40e-3);
    scenario.parameters.timing.samplePeriod_s = period_s;
    scenario.parameters.timing.gradientUpdatePeriod_s = period_s;
    scenario.options.disturbanceObserverGain = gain;
    return NavigationSimulator(path, scenario.parameters, scenario.options).run(0, weaker);
  };
  const auto settled_s = [](const NavigationResult& result) {
    double last = 0.0;
    for (const NavigationSample& s : result.samples) {
      if (s.deviation_m > 0.05e-3)
        last = s.time_s;
    }
    return last;
  };
  for (double period : { 0.02, 0.01 }) {
    const NavigationResult fast = run(period, 0.8);
    EXPECT_TRUE(fast.summary.reachedTarget) << period;
    EXPECT_LE(fast.summary.maxDeviation_m, 0.3e-3) << period;
    EXPECT_LT(settled_s(fast), 1.0) << period;
    EXPECT_GT(run(period, 0.0).summary.maxDeviation_m, 2.0 * fast.summary.maxDeviation_m) << period;
  }
  // At 0.1 s the first period's sag alone is above the bound.
  EXPECT_GT(run(0.1, 0.8).summary.maxDeviation_m, 0.5e-3);
}

TEST(DisturbanceObserver, AnswersTheForceTheModelLacks)
{
  // The same 3 % weaker magnet with the observer at 0.8 per sample: the
  // unexplained drift is measured after one period and cancelled, so the sag
  // stays under 0.7 mm (2.5 mm without). The first period's sag (the drift
  // d / c over T_p plus the delay to the next tick) no feedback can avoid.
  const PathInterpolant path = straightVessel();
  PlanScenario scenario = gravityHold(path, 40e-3);
  const PlantMismatch weaker = parsePlantMismatch("magnetisation=-3%");
  const NavigationResult without =
    NavigationSimulator(path, scenario.parameters, scenario.options).run(0, weaker);
  scenario.options.disturbanceObserverGain = 0.8;
  const NavigationSimulator simulator(path, scenario.parameters, scenario.options);
  const NavigationResult with = simulator.run(0, weaker);
  EXPECT_GT(without.summary.maxDeviation_m, 2.0e-3);
  EXPECT_LT(with.summary.maxDeviation_m, 0.7e-3);
  EXPECT_GT(with.summary.maxDeviation_m, 0.3e-3); // the first period's sag
  EXPECT_TRUE(with.summary.reachedTarget);
  // Without model error there is nothing to answer: the nominal run stays
  // on the line.
  EXPECT_LT(simulator.run(0).summary.maxDeviation_m, 1e-9);
  // And the ensemble of PHYSICS.md's set, which today's gains fail in more
  // than half the members, passes whole.
  EnsembleOptions options;
  options.members = 16;
  const bool nominal = judgeScenario(scenario).safe;
  ASSERT_TRUE(nominal);
  EXPECT_EQ(judgeEnsemble(scenario, nominal, options).verdict, RobustVerdict::Safe);
  EXPECT_THROW(
    {
      NavigationOptions bad = scenario.options;
      bad.disturbanceObserverGain = 1.5;
      bad.validate();
    },
    std::invalid_argument);
}

} // namespace

TEST(Ensemble, SharesOfTheMembersMergeIntoTheWholeVerdict)
{
  // What MPI ranks do (each a share, k mod ranks): merged, the outcomes and
  // the verdict are the ensemble's on one process, member by member.
  const PathInterpolant path = straightVessel();
  const PlanScenario scenario = gravityHold(path, 37e-3);
  EnsembleOptions options;
  options.members = 7;
  const EnsembleVerdict whole = judgeEnsemble(scenario, true, options);
  std::vector<EnsembleMemberOutcome> merged(7);
  for (int share = 0; share < 3; ++share) {
    const std::vector<EnsembleMemberOutcome> part =
      judgeEnsembleMembers(scenario, options, share, 3);
    ASSERT_EQ(part.size(), 7u);
    for (int k = share; k < 7; k += 3)
      merged[static_cast<std::size_t>(k)] = part[static_cast<std::size_t>(k)];
    // The other shares' members carry their plants only.
    const int other = (share + 1) % 3;
    EXPECT_FALSE(part[static_cast<std::size_t>(other)].succeeded);
    EXPECT_EQ(part[static_cast<std::size_t>(other)].mismatch.text(),
              whole.outcomes[static_cast<std::size_t>(other)].mismatch.text());
  }
  const EnsembleVerdict again = summariseEnsemble(merged, true);
  EXPECT_EQ(again.succeeded, whole.succeeded);
  EXPECT_EQ(again.worst, whole.worst);
  EXPECT_EQ(again.verdict, whole.verdict);
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(again.outcomes[k].maxDeviation_m, whole.outcomes[k].maxDeviation_m) << k;
    EXPECT_EQ(again.outcomes[k].reason, whole.outcomes[k].reason) << k;
  }
  EXPECT_THROW(judgeEnsembleMembers(scenario, options, 3, 3), std::invalid_argument);
}
