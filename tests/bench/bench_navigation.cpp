// Whole simulated navigation runs (NavigationSimulator): the paper's scenario
// of 8380 physics steps of 1e-4 s (0.838 s simulated, PHYSICS.md "Anchors")
// on a curved pchip path with constant flow, for the paper and the physical
// presets, and longer runs on a 34 mm S-curve with constant and pulsatile
// (Womersley) flow, and the lab's heavy-sphere semicircle (22 s simulated to
// its target, Kalman tracking of 1 mm noise). Reported: time per run,
// physics steps, and the real-time factor (simulated time / CPU time).
// Target: ≥ 1000× real time.

#include "LabSemicircle.h"
#include "NavigationSimulator.h"
#include "PhysicalConstants.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace mrnav;

namespace {

constexpr double kCarotidRadius_m = 3.1e-3;

// A circular arc of radius 20 mm (K = 0.05 1/mm) in the x–z plane, pchip
// nodes every 0.5 mm.
PathInterpolant arc(double length_m)
{
  const double radius = 20e-3;
  const int nodes = std::max(2, static_cast<int>(std::ceil(length_m / 0.5e-3)) + 1);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int i = 0; i < nodes; ++i) {
    const double angle = length_m / radius * i / (nodes - 1);
    points.emplace_back(radius * std::sin(angle), 0.0, radius * (1.0 - std::cos(angle)));
    radii.push_back(kCarotidRadius_m);
  }
  return PathInterpolant(points, radii);
}

// The paper's scenario for a preset: 1 ml/s constant Poiseuille flow with the
// travel, the sphere released at the setpoint speed, on an arc whose length
// is what the run covers in 8380 steps (found by one time-limited run on a
// longer arc), so that reaching the target takes ≈ 8380 steps.
struct Scenario
{
  PathInterpolant path;
  NavigationOptions options;
};

Scenario makeScenario(Preset preset)
{
  const ModelParameters p = makeModelParameters(preset);
  NavigationOptions options;
  const PathInterpolant probe = arc(20e-3);
  options.initialSpeed_m_per_s =
    NavigationModel(probe, p, options).speedSetpointAt(0.0).speed_m_per_s;
  NavigationOptions timed = options;
  timed.timeLimit_s = 8380 * p.timing.integrationStep_s;
  timed.trajectoryDecimation = 0;
  const double covered = simulateNavigation(probe, p, timed).summary.finalAbscissa_m;
  return { arc(covered + options.targetTolerance_m), options };
}

const Scenario& scenario(Preset preset)
{
  static const Scenario paper = makeScenario(Preset::Paper);
  static const Scenario physical = makeScenario(Preset::Physical);
  return preset == Preset::Paper ? paper : physical;
}

const PathInterpolant& sCurvePath()
{
  static const PathInterpolant path = [] {
    std::vector<Eigen::Vector3d> points;
    std::vector<double> radii;
    for (int i = 0; i <= 32; ++i) {
      const double x = 1e-3 * i;
      points.emplace_back(x, 0.0, 3e-3 * std::sin(2.0 * constants::pi * x / 32e-3));
      radii.push_back(kCarotidRadius_m);
    }
    return PathInterpolant(points, radii);
  }();
  return path;
}

void runBenchmark(benchmark::State& state,
                  const PathInterpolant& path,
                  const ModelParameters& parameters,
                  const NavigationOptions& options)
{
  const NavigationSimulator simulator(path, parameters, options);
  double simulated_s = 0.0;
  std::size_t steps = 0;
  bool reached = true;
  for (auto _ : state) {
    const NavigationResult result = simulator.run();
    benchmark::DoNotOptimize(result.summary.maxDeviation_m);
    simulated_s += result.summary.simulatedTime_s;
    steps = result.summary.physicsSteps;
    reached = reached && result.summary.reachedTarget;
  }
  state.counters["physics_steps"] = static_cast<double>(steps);
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  // CPU seconds per physics step, printed with an SI prefix ("190n" = 190 ns).
  state.counters["time_per_step"] =
    benchmark::Counter(static_cast<double>(steps) * static_cast<double>(state.iterations()),
                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(presetName(parameters.preset) + (reached ? "" : " NOT REACHED"));
}

void BM_PaperScenarioRun(benchmark::State& state)
{
  // Paper preset: Cd 0.47, no gravity, additive setpoint (≈ 5.6 mm/s here).
  const Scenario& run = scenario(Preset::Paper);
  runBenchmark(state, run.path, makeModelParameters(Preset::Paper), run.options);
}
BENCHMARK(BM_PaperScenarioRun)->Unit(benchmark::kMillisecond);

void BM_PhysicalScenarioRun(benchmark::State& state)
{
  // Physical preset: Schiller–Naumann + wall factor, gravity along +y held at
  // −35.5 mT/m, product setpoint (≈ 6.7 mm/s here).
  const Scenario& run = scenario(Preset::Physical);
  runBenchmark(state, run.path, makeModelParameters(Preset::Physical), run.options);
}
BENCHMARK(BM_PhysicalScenarioRun)->Unit(benchmark::kMillisecond);

void BM_SCurveRun(benchmark::State& state)
{
  // 34 mm S-curve against the flow: Poiseuille constant (arg 0) or a normal
  // 70 bpm waveform with the Womersley profile (arg 1); preset by arg 2.
  const bool womersley = state.range(0) == 1;
  const ModelParameters p =
    makeModelParameters(state.range(1) == 0 ? Preset::Paper : Preset::Physical);
  NavigationOptions options;
  options.flow.direction = FlowDirection::AgainstTravel;
  if (womersley) {
    options.flow.waveform = FlowWaveform::normal(1e-6);
    options.flow.profile = RadialProfileKind::Womersley;
  }
  runBenchmark(state, sCurvePath(), p, options);
}
BENCHMARK(BM_SCurveRun)
  ->ArgsProduct({ { 0, 1 }, { 0, 1 } })
  ->ArgNames({ "womersley", "physical" })
  ->Unit(benchmark::kMillisecond);

// The lab's published heavy-sphere scenario (tests/core/LabSemicircle.h,
// tests/pvpython/test_heavy_sphere_cli.py), with 1 mm tracking noise through
// the Kalman filter and a 0.1 mm safety margin.
void BM_LabSemicircleRun(benchmark::State& state)
{
  // Arg: the gradient update period in ms (100: the lab's; 10).
  static const PathInterpolant path = mrnav_test::labSemicircle();
  NavigationOptions options;
  options.flow.waveform = FlowWaveform::constant(0.0503e-6);
  options.safetyMargin_m = 0.1e-3;
  options.timeLimit_s = 60.0;
  options.tracking.noise_m = 1e-3;
  options.tracking.filter = TrackingFilter::Kalman;
  options.tracking.seed = 1;
  runBenchmark(
    state, path, mrnav_test::labSphere(1e-3 * static_cast<double>(state.range(0))), options);
}
BENCHMARK(BM_LabSemicircleRun)->Arg(100)->Arg(10)->Unit(benchmark::kMillisecond);

} // namespace
