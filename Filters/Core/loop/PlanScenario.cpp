#include "PlanScenario.h"

#include "PatientFrame.h"

#include <stdexcept>

namespace mrnav {

std::vector<CommandSample> commandSamples(const NavigationResult& result, PatientPosition position)
{
  const Eigen::Matrix3d toScanner = scannerFromPatient(position);
  std::vector<CommandSample> samples;
  samples.reserve(result.samples.size());
  for (const NavigationSample& n : result.samples) {
    CommandSample c;
    c.time_s = n.time_s;
    c.abscissa_m = n.abscissa_m;
    c.gradient_T_per_m = toScanner * n.gradient_T_per_m;
    c.saturated = n.saturated;
    c.insideCorridor = n.insideCorridor;
    samples.push_back(c);
  }
  return samples;
}

RunOutcome runOutcome(const NavigationSummary& summary)
{
  RunOutcome run;
  run.reachedTarget = summary.reachedTarget;
  run.corridorViolations = summary.corridorViolations;
  // Counted from the samples by completeRunOutcome, as for the filter's table.
  run.saturatedCommands = 0;
  run.termination = summary.message;
  return run;
}

WaveformAssessment assessRun(const NavigationResult& result, const PlanScenario& scenario)
{
  return assessCommands(commandSamples(result, scenario.parameters.operation.patientPosition),
                        scenario.parameters.scanner,
                        scenario.raster_s,
                        scenario.controlMargin,
                        runOutcome(result.summary),
                        InterleaveGate(scenario.parameters.operation, scenario.parameters.scanner));
}

SafetyVerdict judgeScenario(const PlanScenario& scenario, NavigationResult* run)
{
  if (!scenario.path) {
    throw std::invalid_argument("judgeScenario: the scenario has no path");
  }
  NavigationOptions options = scenario.options;
  // The verdict reads the controller samples only: no dense trajectory.
  options.trajectoryDecimation = 0;
  const NavigationSimulator simulator(*scenario.path, scenario.parameters, options);
  NavigationResult own;
  NavigationResult& result = run ? *run : own;
  result = simulator.run();
  if (result.samples.size() < 2) {
    SafetyVerdict verdict;
    verdict.safe = false;
    verdict.reasons.push_back(
      { "navigation",
        "the run ended before its second controller sample (" + result.summary.message + ")" });
    return verdict;
  }
  return assessRun(result, scenario).verdict;
}

} // namespace mrnav
