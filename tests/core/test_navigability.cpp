// What would make a plan navigable (Navigability.h): each suggestion is a
// grid value that was simulated and judged safe, with the value one grid step
// nearer the plan's judged not safe; a safe plan gets none; a range without
// a passing value gives no value and says why.
//
// Reference numbers: the physical preset's sphere needs (ρs − ρb) g / M =
// 35.5 mT/m to hold it against gravity, so with 20 mT/m it sinks; with D = 0.5
// the mean force halves and the command must be 71 mT/m, beyond 40 mT/m.

#include "Navigability.h"
#include "PatientFrame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace mrnav;

namespace {

constexpr double kRadius_m = 3.1e-3;

// Horizontal straight vessel along +x (gravity along +y crosses it), node
// every mm, with an optional narrowing of the lumen to `narrow_m` over
// [from_m, to_m].
PathInterpolant straightPath(double length_m,
                             double radius_m = kRadius_m,
                             double narrow_m = 0.0,
                             double from_m = 0.0,
                             double to_m = 0.0)
{
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  const int n = static_cast<int>(std::round(length_m / 1e-3));
  for (int i = 0; i <= n; ++i) {
    const double x = length_m * i / n;
    points.emplace_back(x, 0.0, 0.0);
    radii.push_back(narrow_m > 0.0 && x >= from_m - 1e-12 && x <= to_m + 1e-12 ? narrow_m
                                                                               : radius_m);
  }
  return PathInterpolant(points, radii);
}

PlanScenario scenarioOn(const PathInterpolant& path)
{
  PlanScenario scenario;
  scenario.path = &path;
  scenario.parameters = makeModelParameters(Preset::Physical);
  scenario.options.gravityDirection = Eigen::Vector3d::UnitY();
  // Failing runs end early: the sphere falls behind or the setpoint waits.
  scenario.options.timeLimit_s = 6.0;
  scenario.options.stallTimeout_s = 2.0;
  return scenario;
}

const Suggestion& find(const std::vector<Suggestion>& suggestions, const std::string& parameter)
{
  for (const Suggestion& s : suggestions) {
    if (suggestedParameterName(s.parameter) == parameter) {
      return s;
    }
  }
  throw std::runtime_error("no suggestion for " + parameter);
}

struct Timed
{
  std::vector<Suggestion> suggestions;
  std::vector<std::string> lines;
  double seconds = 0.0;
};

Timed suggest(const PlanScenario& scenario, const SuggestionSearch& search = {})
{
  Timed timed;
  const auto start = std::chrono::steady_clock::now();
  timed.suggestions = suggestChanges(scenario, search, [&](const std::string& line) {
    timed.lines.push_back(line);
    std::printf("  %s\n", line.c_str());
  });
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int simulations = 1; // the plan itself
  for (const Suggestion& s : timed.suggestions) {
    simulations += s.simulations;
  }
  std::printf("  %d simulations in %.2f s\n", simulations, timed.seconds);
  return timed;
}

void expectNoValue(const Suggestion& s)
{
  EXPECT_FALSE(s.safeThen) << suggestedParameterName(s.parameter) << ": " << s.note;
  EXPECT_TRUE(std::isnan(s.value)) << suggestedParameterName(s.parameter);
  EXPECT_FALSE(s.note.empty()) << suggestedParameterName(s.parameter);
}

// A suggestion is confirmed by reading the simulated run itself, not by
// judgeScenario (the function the search bisects with, so asking it again
// could not disagree): the sphere reached the target, stayed inside the
// corridor at every controller update, and no command was clamped at G_max
// or exceeded it on any axis.
struct RunReading
{
  bool reached = false;
  bool inside = true;
  bool saturated = false;
  double peakAxis_T_per_m = 0.0;
  double allowed_T_per_m = 0.0;
  std::string summary;

  bool held() const
  {
    return reached && inside && !saturated && peakAxis_T_per_m <= allowed_T_per_m * (1 + 1e-9);
  }
};

RunReading readRun(const PlanScenario& scenario)
{
  NavigationOptions options = scenario.options;
  options.trajectoryDecimation = 0;
  const NavigationResult result =
    NavigationSimulator(*scenario.path, scenario.parameters, options).run();
  RunReading reading;
  reading.reached = result.summary.reachedTarget;
  reading.allowed_T_per_m = scenario.parameters.scanner.maxGradient_T_per_m;
  for (const NavigationSample& sample : result.samples) {
    reading.inside = reading.inside && sample.insideCorridor;
    reading.saturated = reading.saturated || sample.saturated;
    reading.peakAxis_T_per_m =
      std::max(reading.peakAxis_T_per_m, sample.gradient_T_per_m.cwiseAbs().maxCoeff());
  }
  reading.summary = std::string(reading.reached ? "reached the target" : "did not reach it") +
                    (reading.inside ? ", inside the corridor" : ", left the corridor") +
                    (reading.saturated ? ", commands clamped" : "") + ", peak command " +
                    std::to_string(reading.peakAxis_T_per_m * 1e3) + " of " +
                    std::to_string(reading.allowed_T_per_m * 1e3) + " mT/m allowed (" +
                    result.summary.message + ")";
  return reading;
}

void expectHeld(const PlanScenario& scenario, const std::string& what)
{
  const RunReading reading = readRun(scenario);
  EXPECT_TRUE(reading.held()) << what << ": " << reading.summary;
}

void expectNotHeld(const PlanScenario& scenario, const std::string& what)
{
  const RunReading reading = readRun(scenario);
  EXPECT_FALSE(reading.held()) << what << ": " << reading.summary;
}

} // namespace

TEST(Navigability, CommandsAreJudgedInTheScannerFrame)
{
  NavigationResult result;
  NavigationSample sample;
  sample.gradient_T_per_m = Eigen::Vector3d(1e-3, 2e-3, 3e-3); // L, P, S
  sample.saturated = true;
  sample.insideCorridor = false;
  result.samples.push_back(sample);
  const std::vector<CommandSample> hfs = commandSamples(result, PatientPosition::HFS);
  EXPECT_EQ(hfs.front().gradient_T_per_m, sample.gradient_T_per_m);
  EXPECT_TRUE(hfs.front().saturated);
  EXPECT_FALSE(hfs.front().insideCorridor);
  // Feet first: x = −L, z = −S (PatientFrame.h).
  const std::vector<CommandSample> ffs = commandSamples(result, PatientPosition::FFS);
  EXPECT_EQ(ffs.front().gradient_T_per_m, Eigen::Vector3d(-1e-3, 2e-3, -3e-3));
}

TEST(Navigability, SafePlanGetsNoSuggestions)
{
  const PathInterpolant path = straightPath(12e-3);
  const PlanScenario scenario = scenarioOn(path);
  ASSERT_TRUE(judgeScenario(scenario).safe) << joinReasons(judgeScenario(scenario));
  int lines = 0;
  EXPECT_TRUE(suggestChanges(scenario, [&](const std::string&) { ++lines; }).empty());
  EXPECT_EQ(lines, 0);
}

TEST(Navigability, TooWeakForGravityNeedsTheGmaxJustAboveTheHoldingGradient)
{
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.scanner.maxGradient_T_per_m = 20e-3;
  ASSERT_FALSE(judgeScenario(scenario).safe);

  const Timed timed = suggest(scenario);
  ASSERT_EQ(timed.suggestions.size(), 7u);
  EXPECT_EQ(timed.lines.size(), 7u); // one per parameter
  const Suggestion& gmax = find(timed.suggestions, "gmax");
  ASSERT_TRUE(gmax.safeThen) << gmax.note;
  EXPECT_EQ(gmax.unit, "mT/m");
  EXPECT_GT(gmax.value, 35.5);
  EXPECT_LT(gmax.value, 45.0);
  EXPECT_DOUBLE_EQ(gmax.value, 0.5 * std::round(gmax.value / 0.5)); // on the grid
  EXPECT_LE(gmax.simulations, 12);

  PlanScenario with = scenario;
  with.parameters.scanner.maxGradient_T_per_m = gmax.value * 1e-3;
  expectHeld(with, "parameters.scanner.maxGradient_T_per_m = gmax.value * 1e-3");
  with.parameters.scanner.maxGradient_T_per_m = (gmax.value - 0.5) * 1e-3;
  expectNotHeld(with, "parameters.scanner.maxGradient_T_per_m = (gmax.value - 0.5) * 1e-3");

  // Gravity's holding gradient does not depend on the radius, the sample
  // period or the flow, the duty cycle is already 1, and the observer has
  // no force the model lacks to answer.
  for (const char* name :
       { "sphere-radius", "tp", "flow-rate", "duty-cycle", "disturbance-observer" }) {
    expectNoValue(find(timed.suggestions, name));
  }
  EXPECT_EQ(find(timed.suggestions, "duty-cycle").simulations, 0);
  EXPECT_NE(find(timed.suggestions, "duty-cycle").note.find("already 1"), std::string::npos);
  EXPECT_NE(find(timed.suggestions, "flow-rate").note.find("not safe even at 0.2 ml/s"),
            std::string::npos)
    << find(timed.suggestions, "flow-rate").note;
  std::printf("G_max found: %.1f mT/m (%s)\n", gmax.value, gmax.note.c_str());
}

TEST(Navigability, HalfDutyCycleNeedsTwiceTheHoldAndTheSearchKeepsTimeToImage)
{
  // Interleaved at D = 0.5 on a 40 mT/m scanner: the hold of 35.5 mT/m
  // needs D ≥ 0.89 on average, and more with the switching ramps' loss and
  // the sinking in the imaging windows; the search stops at 0.9, where the
  // minimum imaging fraction (0.1) is left.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.operation.dutyCycle = 0.5;
  ASSERT_FALSE(judgeScenario(scenario).safe);

  const Timed timed = suggest(scenario);
  const Suggestion& duty = find(timed.suggestions, "duty-cycle");
  EXPECT_FALSE(duty.safeThen) << duty.note;
  EXPECT_NE(duty.note.find("not safe even at 0.9"), std::string::npos) << duty.note;
  EXPECT_NE(duty.note.find("minimum imaging fraction 0.1"), std::string::npos) << duty.note;

  // A scanner strong enough for half the duty: about twice 35.5 mT/m and
  // the ramps' share.
  const Suggestion& gmax = find(timed.suggestions, "gmax");
  ASSERT_TRUE(gmax.safeThen) << gmax.note;
  EXPECT_GT(gmax.value, 71.0);
  EXPECT_LT(gmax.value, 100.0);
  PlanScenario with = scenario;
  with.parameters.scanner.maxGradient_T_per_m = gmax.value * 1e-3;
  expectHeld(with, "parameters.scanner.maxGradient_T_per_m = gmax.value * 1e-3");

  // On a 45 mT/m scanner a duty cycle below 0.9 does it.
  scenario.parameters.scanner.maxGradient_T_per_m = 45e-3;
  const Timed stronger = suggest(scenario);
  const Suggestion& enough = find(stronger.suggestions, "duty-cycle");
  ASSERT_TRUE(enough.safeThen) << enough.note;
  EXPECT_EQ(enough.unit, "1");
  EXPECT_GT(enough.value, 35.5 / 45.0);
  EXPECT_LE(enough.value, 0.9);
  with = scenario;
  with.parameters.operation.dutyCycle = enough.value;
  expectHeld(with, "parameters.operation.dutyCycle = enough.value");
  with.parameters.operation.dutyCycle = enough.value - 0.01;
  expectNotHeld(with, "parameters.operation.dutyCycle = enough.value - 0.01");
  std::printf(
    "G_max found for D = 0.5: %.1f mT/m; on 45 mT/m, D = %.2f\n", gmax.value, enough.value);
}

TEST(Navigability, UpstreamAgainstTooMuchFlowGivesTheLargestFlowAndALargerSphere)
{
  // Without gravity: only the drag of 1 ml/s against the travel
  // (66 mm/s on the centre line) must be held, ~15 mT/m at 0.3 mm.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.gravity.enabled = false;
  scenario.parameters.scanner.maxGradient_T_per_m = 8e-3;
  scenario.options.flow.direction = FlowDirection::AgainstTravel;
  ASSERT_FALSE(judgeScenario(scenario).safe);

  const Timed timed = suggest(scenario);
  const Suggestion& flow = find(timed.suggestions, "flow-rate");
  ASSERT_TRUE(flow.safeThen) << flow.note;
  EXPECT_EQ(flow.unit, "ml/s");
  EXPECT_GT(flow.value, 0.0);
  EXPECT_LT(flow.value, 1.0);
  PlanScenario with = scenario;
  with.options.flow.waveform = FlowWaveform::constant(flow.value * 1e-6);
  expectHeld(with, "options.flow.waveform = FlowWaveform::constant(flow.value * 1e-6)");
  with.options.flow.waveform = FlowWaveform::constant((flow.value + 0.05) * 1e-6);
  expectNotHeld(with, "options.flow.waveform = FlowWaveform::constant((flow.value + 0.05) * 1e-6)");

  // The force grows as r³, the drag about as r to r²: a larger sphere holds.
  const Suggestion& radius = find(timed.suggestions, "sphere-radius");
  ASSERT_TRUE(radius.safeThen) << radius.note;
  EXPECT_EQ(radius.unit, "mm");
  EXPECT_GT(radius.value, 0.3);
  EXPECT_LE(radius.value, 0.6);
  with = scenario;
  with.parameters.sphere.radius_m = radius.value * 1e-3;
  expectHeld(with, "parameters.sphere.radius_m = radius.value * 1e-3");
  with.parameters.sphere.radius_m = (radius.value - 0.01) * 1e-3;
  expectNotHeld(with, "parameters.sphere.radius_m = (radius.value - 0.01) * 1e-3");
  std::printf(
    "largest flow: %.2f ml/s; smallest larger sphere: %.2f mm\n", flow.value, radius.value);
}

TEST(Navigability, NarrowingTooTightForTheSphereGivesTheLargestRadiusThatPasses)
{
  // The lumen narrows to 0.45 mm over 4-6 mm: a 0.4 mm sphere with a 0.05 mm
  // margin has no room there (the setpoint stops); a 0.1 mm clearance scale
  // keeps the setpoint fast while some room is left. A small artery's slow
  // flow (0.01 ml/s: 2.8 mm/s on the centre line, 31 mm/s in the narrowing).
  const PathInterpolant path = straightPath(10e-3, 1.5e-3, 0.45e-3, 4e-3, 6e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.options.flow.waveform = FlowWaveform::constant(0.01e-6);
  scenario.parameters.sphere.radius_m = 0.4e-3;
  scenario.parameters.setpoint.clearanceScale_m = 0.1e-3;
  scenario.options.safetyMargin_m = 0.05e-3;
  ASSERT_FALSE(judgeScenario(scenario).safe);

  SuggestionSearch search;
  const Timed timed = suggest(scenario, search);
  const Suggestion& radius = find(timed.suggestions, "sphere-radius");
  ASSERT_TRUE(radius.safeThen) << radius.note;
  EXPECT_LT(radius.value, 0.4);
  EXPECT_GE(radius.value, 0.2);
  PlanScenario with = scenario;
  with.parameters.sphere.radius_m = radius.value * 1e-3;
  expectHeld(with, "parameters.sphere.radius_m = radius.value * 1e-3");
  with.parameters.sphere.radius_m = (radius.value + 0.01) * 1e-3;
  expectNotHeld(with, "parameters.sphere.radius_m = (radius.value + 0.01) * 1e-3");

  // A corridor given for the 0.4 mm sphere (R − r − margin) is widened by
  // r_old − r_new for the new one: the same radius is found.
  PlanScenario given = scenario;
  given.options.corridorRadius_m = [&path](double s) { return path.radius_m(s) - 0.45e-3; };
  const Timed again = suggest(given, search);
  EXPECT_DOUBLE_EQ(find(again.suggestions, "sphere-radius").value, radius.value);
  std::printf(
    "largest radius through the narrowing: %.2f mm (%s)\n", radius.value, radius.note.c_str());
}

TEST(Navigability, TooSlowTrackingInBendsGivesTheLongestSamplePeriodThatPasses)
{
  // An S-bend (amplitude 3 mm over 16 mm) of a 1 mm lumen with 0.2 ml/s
  // with the travel: a position once a second lets the sphere be swept off.
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i <= 16; ++i) {
    const double x = 1e-3 * i;
    points.emplace_back(x, 0.0, 3e-3 * std::sin(2.0 * 3.14159265358979 * x / 16e-3));
    radii.push_back(1e-3);
  }
  const PathInterpolant path(points, radii);
  PlanScenario scenario = scenarioOn(path);
  scenario.options.flow.waveform = FlowWaveform::constant(0.2e-6);
  scenario.options.timeLimit_s = 15.0;
  scenario.parameters.timing.samplePeriod_s = 1.0;
  ASSERT_FALSE(judgeScenario(scenario).safe);

  const Timed timed = suggest(scenario);
  const Suggestion& tp = find(timed.suggestions, "tp");
  ASSERT_TRUE(tp.safeThen) << tp.note;
  EXPECT_EQ(tp.unit, "s");
  EXPECT_LT(tp.value, 1.0);
  EXPECT_GE(tp.value, 0.01);
  const double dt = scenario.parameters.timing.integrationStep_s;
  EXPECT_NEAR(tp.value / dt, std::round(tp.value / dt), 1e-6); // whole physics steps
  PlanScenario with = scenario;
  with.parameters.timing.samplePeriod_s = tp.value;
  expectHeld(with, "parameters.timing.samplePeriod_s = tp.value");
  with.parameters.timing.samplePeriod_s = tp.value + dt;
  expectNotHeld(with, "parameters.timing.samplePeriod_s = tp.value + dt");
  std::printf("longest Tp that passes: %.4f s (%s)\n", tp.value, tp.note.c_str());

  // On a coarser grid a user would type, 10 ms: a whole number of them (not
  // necessarily below the finer grid's answer: bisection finds where the
  // verdict turns, and in bends it turns more than once).
  SuggestionSearch coarse;
  coarse.samplePeriodStep_s = 0.01;
  const Timed coarseTimed = suggest(scenario, coarse);
  const Suggestion& typed = find(coarseTimed.suggestions, "tp");
  ASSERT_TRUE(typed.safeThen) << typed.note;
  EXPECT_NEAR(typed.value / 0.01, std::round(typed.value / 0.01), 1e-6);
  with.parameters.timing.samplePeriod_s = typed.value;
  expectHeld(with, "parameters.timing.samplePeriod_s = typed.value");
}

TEST(Navigability, UnreachableTargetGetsNoValueAnywhereInOneOrTwoThreads)
{
  // 12 mm at 10 mm/s cannot be done in 0.5 s, whatever the scanner.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.operation.dutyCycle = 0.5;
  scenario.options.timeLimit_s = 0.5;
  const Timed two = suggest(scenario);
  ASSERT_EQ(two.suggestions.size(), 7u);
  for (const Suggestion& s : two.suggestions) {
    expectNoValue(s);
    // The monotone ones try their far end; the radius (both ways), T_p and
    // the observer's gain scan 8 values each, since their verdicts may turn
    // more than once.
    const int expected = s.parameter == SuggestedParameter::SphereRadius ? 2 * 8
                         : s.parameter == SuggestedParameter::SamplePeriod ||
                             s.parameter == SuggestedParameter::DisturbanceObserver
                           ? 8
                           : 1;
    EXPECT_EQ(s.simulations, expected) << suggestedParameterName(s.parameter);
  }
  EXPECT_NE(find(two.suggestions, "tp").note.find("not safe at any of 8 values scanned"),
            std::string::npos)
    << find(two.suggestions, "tp").note;
  EXPECT_NE(find(two.suggestions, "gmax").note.find("not safe even at 300 mT/m"),
            std::string::npos);

  SuggestionSearch serial;
  serial.threads = 1;
  const Timed one = suggest(scenario, serial);
  ASSERT_EQ(one.suggestions.size(), two.suggestions.size());
  for (std::size_t n = 0; n < one.suggestions.size(); ++n) {
    EXPECT_EQ(one.suggestions[n].parameter, two.suggestions[n].parameter);
    EXPECT_EQ(one.suggestions[n].note, two.suggestions[n].note);
  }
}

TEST(Navigability, ScenarioWithoutAPathIsRefused)
{
  PlanScenario scenario;
  EXPECT_THROW(judgeScenario(scenario), std::invalid_argument);
  EXPECT_THROW(suggestChanges(scenario), std::invalid_argument);
}

TEST(Navigability, WithAnEnsembleEveryCandidateMustPassInEveryMember)
{
  // The straight gravity hold at G_max 37 mT/m: safe on its nominal run
  // (the hold needs 35.5 mT/m), so the nominal search suggests nothing; but
  // members with a weaker magnet cannot be held. Judged over the ensemble
  // the search runs, and its G_max passes in every member; the value just
  // below it does not. Its proof carries the success share and the
  // margins left on the nominal run. The disturbance observer answers the
  // members' unknown forces (without it a member with a 4 % weaker magnet
  // sags out of the corridor at any G_max: the search says so, naming it).
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.scanner.maxGradient_T_per_m = 37e-3;
  scenario.options.disturbanceObserverGain = 0.8;
  ASSERT_TRUE(judgeScenario(scenario).safe);
  EXPECT_TRUE(suggestChanges(scenario).empty());

  SuggestionSearch search;
  search.ensemble.members = 8;
  const Timed timed = suggest(scenario, search);
  ASSERT_EQ(timed.suggestions.size(), 7u);
  const Suggestion& gmax = find(timed.suggestions, "gmax");
  ASSERT_TRUE(gmax.safeThen) << gmax.note;
  EXPECT_GT(gmax.value, 37.0);
  ASSERT_TRUE(gmax.proof.has_value());
  const EnsembleVerdict& robust = gmax.proof->robust;
  EXPECT_EQ(robust.members, 8);
  EXPECT_EQ(robust.succeeded, 8);
  EXPECT_EQ(robust.verdict, RobustVerdict::Safe);
  EXPECT_DOUBLE_EQ(robust.successProbability, 1.0);
  EXPECT_LT(robust.ci95Low, 1.0); // Wilson: 8 of 8 is not certainty
  EXPECT_GT(gmax.proof->gradientMargin, 0.0);
  EXPECT_LT(gmax.proof->gradientMargin, 1.0);
  EXPECT_GT(gmax.proof->pnsMargin, 0.0);
  EXPECT_GT(gmax.proof->corridorMargin_m, 0.0);
  EXPECT_NE(timed.lines[0].find("in 8 of 8 plant members"), std::string::npos) << timed.lines[0];
  // One step below, some member fails.
  PlanScenario below = scenario;
  below.parameters.scanner.maxGradient_T_per_m = (gmax.value - 0.5) * 1e-3;
  EnsembleOptions ensemble = search.ensemble;
  EXPECT_NE(judgeEnsemble(below, judgeScenario(below).safe, ensemble).verdict, RobustVerdict::Safe);
  // A nominal search's proof has no members but the same margins' kind.
  PlanScenario weak = scenario;
  weak.parameters.scanner.maxGradient_T_per_m = 20e-3;
  const Suggestion nominal = find(suggestChanges(weak), "gmax");
  ASSERT_TRUE(nominal.proof.has_value());
  EXPECT_EQ(nominal.proof->robust.members, 0);
  EXPECT_GT(nominal.proof->corridorMargin_m, 0.0);
  std::printf("G_max over 8 members: %.1f mT/m, margins G %.3f, PNS %.3f, corridor %.3f mm\n",
              gmax.value,
              gmax.proof->gradientMargin,
              gmax.proof->pnsMargin,
              gmax.proof->corridorMargin_m * 1e3);
}

TEST(Navigability, AMarginalPlanIsToldTheObserverGainThatPassesInEveryMember)
{
  // The straight gravity hold at 40 mT/m without the observer: safe on its
  // nominal run, but members with a weaker magnet sag out of the corridor
  // under the designed integrator alone. More G_max does not help them; the
  // observer does, and the search finds the gain, which passes in every
  // member; the grid value below it does not.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.scanner.maxGradient_T_per_m = 40e-3;
  ASSERT_TRUE(judgeScenario(scenario).safe);
  SuggestionSearch search;
  search.ensemble.members = 8;
  ASSERT_NE(judgeEnsemble(scenario, true, search.ensemble).verdict, RobustVerdict::Safe);
  const Timed timed = suggest(scenario, search);
  const Suggestion& observer = find(timed.suggestions, "disturbance-observer");
  ASSERT_TRUE(observer.safeThen) << observer.note;
  EXPECT_GT(observer.value, 0.0);
  EXPECT_LE(observer.value, 1.0);
  ASSERT_TRUE(observer.proof.has_value());
  EXPECT_EQ(observer.proof->robust.succeeded, 8);
  PlanScenario below = scenario;
  below.options.disturbanceObserverGain = observer.value - 0.05;
  EXPECT_NE(judgeEnsemble(below, judgeScenario(below).safe, search.ensemble).verdict,
            RobustVerdict::Safe);
  std::printf("observer gain found: %.2f (%s)\n", observer.value, observer.note.c_str());
}

TEST(Navigability, AMarginalPlanIsToldTheFasterLoopThatPassesInEveryMember)
{
  // The same marginal hold: a member's unknown force drifts the sphere at
  // millimetres per second, more than a 0.1 s loop answers before it has
  // sagged out. A faster gradient update (T_p lowered with it: the loop runs
  // at the slower of the two) passes in every member; the grid value one
  // step slower does not.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.scanner.maxGradient_T_per_m = 40e-3;
  ASSERT_DOUBLE_EQ(scenario.parameters.timing.gradientUpdatePeriod_s, 0.1);
  SuggestionSearch search;
  search.ensemble.members = 8;
  ASSERT_NE(judgeEnsemble(scenario, true, search.ensemble).verdict, RobustVerdict::Safe);
  const Timed timed = suggest(scenario, search);
  const Suggestion& faster = find(timed.suggestions, "update-period");
  ASSERT_TRUE(faster.safeThen) << faster.note;
  EXPECT_EQ(faster.unit, "s");
  EXPECT_LT(faster.value, 0.1);
  EXPECT_GE(faster.value, search.minSamplePeriod_s - 1e-12);
  ASSERT_TRUE(faster.proof.has_value());
  EXPECT_EQ(faster.proof->robust.succeeded, 8);
  // The candidate as the search planned it, and the one step slower.
  const auto atPeriod = [&](double period) {
    PlanScenario s = scenario;
    s.parameters.timing.gradientUpdatePeriod_s = period;
    s.parameters.timing.samplePeriod_s = std::min(period, s.parameters.timing.samplePeriod_s);
    return judgeEnsemble(s, judgeScenario(s).safe, search.ensemble).verdict;
  };
  EXPECT_EQ(atPeriod(faster.value), RobustVerdict::Safe);
  if (faster.value + search.updatePeriodStep_s < 0.1 - 1e-9) {
    EXPECT_NE(atPeriod(faster.value + search.updatePeriodStep_s), RobustVerdict::Safe);
  }
  std::printf("update period found: %.3f s (%s)\n", faster.value, faster.note.c_str());
}

TEST(Navigability, AnInterleavedLoopIsSpedUpByWholeInterleavePeriods)
{
  // Interleaved, the gradients change at the start of a propulsion window:
  // every update period tried is a whole number of interleave periods.
  const PathInterpolant path = straightPath(12e-3);
  PlanScenario scenario = scenarioOn(path);
  scenario.parameters.scanner.maxGradient_T_per_m = 20e-3; // too weak: searched
  scenario.parameters.operation.dutyCycle = 0.8;
  scenario.parameters.operation.interleavePeriod_s = 0.025;
  const Suggestion faster = find(suggestChanges(scenario), "update-period");
  EXPECT_NE(faster.note.find("0.025 s steps (interleave periods)"), std::string::npos)
    << faster.note;
}
