// Cost of the real-time pieces: one controller update (PID + feed-forward +
// clamp + anti-windup + slew limit), one RK4 physics step (on its own, and
// carrying the drag's wall terms and expansion from step to step as the
// simulator's plant does), and a closed-loop straight-line run as long as
// the paper's shown path (8380 steps of 1e-4 s).
// Targets (issue 3): an update well under 1 µs; a run ≥ 1000× faster than
// real time.

#include "PidController.h"
#include "SphereDynamics.h"

#include <benchmark/benchmark.h>

using namespace mrnav;

namespace {

ControllerInput typicalInput(int i)
{
  ControllerInput input;
  input.measuredPosition_m = Eigen::Vector3d(1e-3 + 1e-7 * (i & 15), 2e-4, -1e-4);
  input.measuredVelocity_m_per_s = Eigen::Vector3d(9.5e-3, 1e-4, 0.0);
  input.setpointPosition_m = Eigen::Vector3d(1e-3, 0.0, 0.0);
  input.setpointVelocity_m_per_s = Eigen::Vector3d(10e-3, 0.0, 0.0);
  input.bloodVelocity_m_per_s = Eigen::Vector3d(0.066, 0.0, 0.0);
  input.vesselRadius_m = 3.1e-3;
  return input;
}

void BM_ControllerUpdate(benchmark::State& state)
{
  const Preset preset = state.range(0) == 0 ? Preset::Paper : Preset::Physical;
  PidController controller(PidControllerConfig::fromParameters(makeModelParameters(preset)));
  int i = 0;
  for (auto _ : state) {
    const ControllerOutput out = controller.update(typicalInput(i++));
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(presetName(preset));
}
BENCHMARK(BM_ControllerUpdate)->Arg(0)->Arg(1);

/// One physics step in a typical state: the aorta's blood speed, the
/// gravity hold; with a carry, as the plant steps (Paper preset: the same).
template<bool Carried>
void PhysicsStep(benchmark::State& state)
{
  const Preset preset = state.range(0) == 0 ? Preset::Paper : Preset::Physical;
  const SphereDynamics dynamics(makeModelParameters(preset));
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.066, 0.0, 0.0);
  flow.vesselRadius_m = 3.1e-3;
  const Eigen::Vector3d gradient(-1e-3, -35.5e-3, 0.0);
  SphereState s;
  s.velocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
  SphereDynamics::Carry carry;
  for (auto _ : state) {
    if constexpr (Carried) {
      s = dynamics.step(s, gradient, flow, 1e-4, carry);
    } else {
      s = dynamics.step(s, gradient, flow, 1e-4);
    }
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(presetName(preset));
}

void BM_PhysicsStep(benchmark::State& state)
{
  PhysicsStep<false>(state);
}
BENCHMARK(BM_PhysicsStep)->Arg(0)->Arg(1);

void BM_PhysicsStepCarried(benchmark::State& state)
{
  // In a vessel of constant radius the drag law's power and exponential are
  // evaluated only when the slip has moved.
  PhysicsStep<true>(state);
}
BENCHMARK(BM_PhysicsStepCarried)->Arg(0)->Arg(1);

void BM_PhysicsStepWithFlowField(benchmark::State& state)
{
  // Poiseuille in a straight tube along x, through a std::function as a
  // path/lumen model would plug in (four samples per step).
  const SphereDynamics dynamics(makeModelParameters(Preset::Physical));
  const double radius = 3.1e-3;
  const FlowField poiseuille = [radius](const Eigen::Vector3d& x, double) {
    LocalFlow flow;
    const double rho2 = (x.y() * x.y() + x.z() * x.z()) / (radius * radius);
    flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.066 * (1.0 - rho2), 0.0, 0.0);
    flow.vesselRadius_m = radius;
    return flow;
  };
  const Eigen::Vector3d gradient(-1e-3, -35.5e-3, 0.0);
  SphereState s;
  for (auto _ : state) {
    s = dynamics.step(s, gradient, poiseuille, 1e-4);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_PhysicsStepWithFlowField);

void BM_ClosedLoopPaperLengthRun(benchmark::State& state)
{
  // 8380 physics steps (0.838 s simulated) with an update every 1000 steps.
  const Preset preset = state.range(0) == 0 ? Preset::Paper : Preset::Physical;
  const ModelParameters p = makeModelParameters(preset);
  const SphereDynamics dynamics(p);
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = Eigen::Vector3d(0.066, 0.0, 0.0);
  flow.vesselRadius_m = 3.1e-3;
  constexpr int kSteps = 8380;
  constexpr int kStepsPerUpdate = 1000;
  for (auto _ : state) {
    PidController controller(PidControllerConfig::fromParameters(p));
    SphereState s;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    for (int i = 0; i < kSteps; ++i) {
      if (i % kStepsPerUpdate == 0) {
        ControllerInput input;
        input.measuredPosition_m = s.position_m;
        input.measuredVelocity_m_per_s = s.velocity_m_per_s;
        input.setpointPosition_m = Eigen::Vector3d(0.01 * s.time_s, 0.0, 0.0);
        input.setpointVelocity_m_per_s = Eigen::Vector3d(0.01, 0.0, 0.0);
        input.bloodVelocity_m_per_s = flow.bloodVelocity_m_per_s;
        input.vesselRadius_m = flow.vesselRadius_m;
        gradient = controller.update(input).gradient_T_per_m;
      }
      s = dynamics.step(s, gradient, flow, p.timing.integrationStep_s);
    }
    benchmark::DoNotOptimize(s);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
    kSteps * p.timing.integrationStep_s * state.iterations(), benchmark::Counter::kIsRate);
  state.SetLabel(presetName(preset));
}
BENCHMARK(BM_ClosedLoopPaperLengthRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

} // namespace
