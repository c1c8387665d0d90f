#include "SimulatedLoop.h"

#include "Drag.h"
#include "RunText.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrnav {

using text::millimetres;
using text::percent;
using text::seconds;

TrackerConfig trackerConfig(const NavigationModel& model)
{
  TrackerConfig config;
  const TrackingParameters& tracking = model.options().tracking;
  config.filter = tracking.filter;
  config.samplePeriod_s = model.parameters().timing.samplePeriod_s;
  config.measurementNoise_m = tracking.kalmanMeasurementNoise_m > 0.0
                                ? tracking.kalmanMeasurementNoise_m
                                : std::max(tracking.noise_m, kMinKalmanMeasurementNoise_m);
  config.processNoise_m_per_s2 = tracking.kalmanProcessNoise_m_per_s2;
  config.forceUncertainty = tracking.kalmanForceUncertainty;
  return config;
}

NavigationSample sampleRow(const NavigationModel& model, const SampleState& state)
{
  NavigationSample row;
  row.time_s = state.time_s;
  row.abscissa_m = state.abscissa_m;
  row.position_m = state.position_m;
  row.measuredPosition_m = state.measuredPosition_m;
  row.velocity_m_per_s = state.velocity_m_per_s;
  row.speed_m_per_s = state.velocity_m_per_s.dot(state.tangent);
  row.setpointAbscissa_m = state.setpointAbscissa_m;
  row.setpointSpeed_m_per_s = state.setpointSpeed_m_per_s;
  row.deviation_m = state.deviation_m;
  row.vesselRadius_m = state.vesselRadius_m;
  row.corridorRadius_m = state.corridorRadius_m;
  row.curvature_per_m = model.curvature().curvature_per_m(state.lumenAbscissa_m);
  // The flow through the lumen at the sphere: a route's branch carries its
  // share of the run's.
  row.flowRate_m3_per_s =
    model.path().flowShare(state.lumenAbscissa_m) *
    model.profile().flowRate_m3_per_s(state.time_s + model.options().flow.timeOffset_s);
  row.gradient_T_per_m = state.gradient_T_per_m;
  row.magneticForce_N = model.parameters().propulsionMoment_A_m2() * state.gradient_T_per_m;
  row.insideCorridor = state.insideCorridor;
  row.saturated = state.saturated;
  return row;
}

TrajectoryPoint trajectoryPointOf(const NavigationSample& row)
{
  TrajectoryPoint point;
  point.time_s = row.time_s;
  point.position_m = row.position_m;
  point.velocity_m_per_s = row.velocity_m_per_s;
  point.abscissa_m = row.abscissa_m;
  point.deviation_m = row.deviation_m;
  point.gradient_T_per_m = row.gradient_T_per_m;
  point.magneticForce_N = row.magneticForce_N;
  point.dragForce_N = row.dragForce_N;
  point.reynolds = row.reynolds;
  point.insideCorridor = row.insideCorridor;
  return point;
}

SimulatedLoop::SimulatedLoop(const NavigationModel& model, std::uint64_t seed)
  : SimulatedLoop(model, seed, model.options().plantMismatch)
{
}

SimulatedLoop::SimulatedLoop(const NavigationModel& model,
                             std::uint64_t seed,
                             const PlantMismatch& mismatch)
  : model_(model), o_(model.options()), plant_(model, mismatch),
    sensor_(model.options().tracking,
            model.parameters().timing.integrationStep_s,
            seed,
            InterleaveGate(model.parameters().operation, model.parameters().scanner)),
    tracker_(trackerConfig(model)), controller_(model),
    waveform_(model.parameters(), model.stepsPerUpdate()), monitor_(model)
{
  const ModelParameters& p = model.parameters();
  dt_s_ = p.timing.integrationStep_s;
  samplePeriod_s_ = p.timing.samplePeriod_s;
  length_m_ = model.path().length_m();
  moment_A_m2_ = p.sphere.moment_A_m2(); // of the gradient as played
  maxSteps_ = static_cast<long>(std::ceil(o_.timeLimit_s / dt_s_ - 1e-9));

  const long window = std::max<long>(1, std::lround(o_.stallTimeout_s / samplePeriod_s_));
  recentSaturation_.assign(static_cast<std::size_t>(window), 0);

  // Reserve for the time limit or the transit at the start's setpoint speed,
  // whichever is shorter (at most 60 s): a generous time limit should not
  // reserve (and page in) tens of megabytes per run; beyond the reserve the
  // vectors grow amortised.
  double expected_s = std::min(o_.timeLimit_s, 60.0);
  const double startSpeed = model.speedSetpointAt(0.0).speed_m_per_s;
  if (startSpeed > 0.0)
    expected_s = std::min(expected_s, 1.5 * length_m_ / startSpeed + 1.0);
  const double expectedSteps = expected_s / dt_s_ + 2.0;
  result_.samples.reserve(static_cast<std::size_t>(expectedSteps / model.stepsPerSample() + 2.0));
  if (o_.trajectoryDecimation > 0) {
    result_.trajectory.reserve(
      static_cast<std::size_t>(expectedSteps / o_.trajectoryDecimation + 2.0));
  }
}

void SimulatedLoop::sample(long n)
{
  const double t = n * dt_s_;
  NavigationSummary& summary = result_.summary;

  // What the controller knows: the tracked position and velocity. The
  // Kalman tracker predicts with what the previous command expected.
  const Eigen::Vector3d measured = sensor_.measure(n, plant_.state().position_m);
  const TrackedState tracked = tracker_.update(t, measured, controller_.expectedMotion());
  // The true state at this instant, for the record (exact geometry).
  plant_.anchorExact();
  const LumenGeometry& geometry = plant_.geometry();
  const SphereState& state = plant_.state();
  const double trueRho = std::sqrt(geometry.squaredDeviation_m2);

  CommandHold hold = waveform_.holdAfter(n);
  if (waveform_.gate().active()) // imaged in the last imaging window, known to the controller
    hold.measurementAge_s = t - waveform_.gate().measurementTime_s(t, o_.tracking.latency_s);
  const ControllerCommand command = controller_.update(t, tracked, hold);
  const ControllerOutput& out = command.output;
  waveform_.submit(out.gradient_T_per_m);

  ++summary.controllerUpdates;
  saturatedUpdates_ += out.saturated;
  slewLimitedUpdates_ += out.slewLimited;
  const std::size_t slot = (summary.controllerUpdates - 1) % recentSaturation_.size();
  recentSaturated_ += int(out.saturated) - int(recentSaturation_[slot]);
  recentSaturation_[slot] = out.saturated;
  summary.maxAbsGradient_T_per_m =
    summary.maxAbsGradient_T_per_m.cwiseMax(out.gradient_T_per_m.cwiseAbs());
  summary.maxGradientNorm_T_per_m =
    std::max(summary.maxGradientNorm_T_per_m, out.gradient_T_per_m.norm());

  const double setpointAbscissa = controller_.setpointAbscissa_m();
  const SpeedSetpoint setpointSpeed = controller_.setpointSpeed();
  SampleState known;
  known.time_s = t;
  known.abscissa_m = geometry.abscissa_m;
  known.lumenAbscissa_m = geometry.abscissa_m;
  known.tangent = geometry.tangent;
  known.position_m = state.position_m;
  known.measuredPosition_m = measured;
  known.velocity_m_per_s = state.velocity_m_per_s;
  known.setpointAbscissa_m = setpointAbscissa;
  known.setpointSpeed_m_per_s = setpointSpeed.speed_m_per_s;
  known.deviation_m = trueRho;
  known.vesselRadius_m = geometry.vesselRadius_m;
  known.corridorRadius_m = plant_.corridorRadius_m();
  known.gradient_T_per_m = out.gradient_T_per_m;
  known.saturated = out.saturated;
  known.insideCorridor = !monitor_.outside();
  NavigationSample row = sampleRow(model_, known);
  // What only the plant knows: the blood at the sphere, the drag, the wall.
  const Eigen::Vector3d blood =
    geometry.flowShare *
    plant_.exactBloodVelocity(
      std::min(trueRho, geometry.flowRadius_m), geometry.flowRadius_m, geometry.tangent, t);
  row.bloodSpeed_m_per_s = blood.dot(geometry.tangent);
  const DragModel& drag = plant_.drag();
  const double rowWall_m = plant_.dragRadius(geometry.vesselRadius_m);
  const Eigen::Vector3d slip = state.velocity_m_per_s - flowLagFactor(drag, rowWall_m) * blood;
  row.dragForce_N = dragForce_N(drag, slip, rowWall_m);
  row.reynolds = reynoldsNumber(drag, slip.norm());
  row.wallContact = plant_.inContact();
  result_.samples.push_back(row);

  plant_.prepareFlow(t);

  // Termination by the setpoint.
  const double sphereAbscissa = geometry.abscissa_m;
  if (const auto stop =
        monitor_.judgeSetpoint(t, setpointAbscissa, setpointSpeed, sphereAbscissa)) {
    finish(stop->reason, stop->message);
    return;
  }
  const double lag = setpointAbscissa - sphereAbscissa;
  controller_.advanceSetpoint(command.seenAbscissa_m);
  if (const auto stop = monitor_.judgeWaiting(controller_.waiting_s(), lag, sphereAbscissa))
    finish(stop->reason, stop->message);
}

void SimulatedLoop::recordTrajectoryPoint(double t_s)
{
  // The blood as the physics sees it (the flow table, not the exact profile:
  // a Womersley evaluation per point would cost more than the steps between).
  const LumenGeometry& g = plant_.geometry();
  const SphereState& state = plant_.state();
  const double rho = std::sqrt(g.squaredDeviation_m2);
  const Eigen::Vector3d blood = plant_.physicsFlow(t_s).bloodVelocity_m_per_s;
  TrajectoryPoint point;
  point.time_s = t_s;
  point.position_m = state.position_m;
  point.velocity_m_per_s = state.velocity_m_per_s;
  point.abscissa_m = g.abscissa_m;
  point.deviation_m = rho;
  point.gradient_T_per_m = waveform_.playedAt(t_s);
  point.magneticForce_N = moment_A_m2_ * point.gradient_T_per_m;
  const DragModel& drag = plant_.drag();
  const double wall_m = plant_.dragRadius(g.vesselRadius_m);
  const Eigen::Vector3d slip = state.velocity_m_per_s - flowLagFactor(drag, wall_m) * blood;
  point.dragForce_N = dragForce_N(drag, slip, wall_m);
  point.reynolds = reynoldsNumber(drag, slip.norm());
  point.insideCorridor = !monitor_.outside();
  result_.trajectory.push_back(point);
}

void SimulatedLoop::finish(TerminationReason reason, const std::string& message)
{
  done_ = true;
  NavigationSummary& summary = result_.summary;
  summary.termination = reason;
  summary.reachedTarget = reason == TerminationReason::ReachedTarget;
  summary.message = message;
}

NavigationResult SimulatedLoop::run()
{
  NavigationSummary& summary = result_.summary;
  summary.pathLength_m = length_m_;

  const CurveDerivatives start = model_.path().derivatives(0.0);
  const Eigen::Vector3d initialPosition = plant_.reset(
    start.position + o_.initialOffset_m, o_.initialSpeed_m_per_s * start.first.normalized());
  sensor_.reset(initialPosition);
  tracker_.reset(plant_.state().velocity_m_per_s);
  controller_.reset();
  waveform_.reset();
  monitor_.reset();

  const long stepsPerSample = model_.stepsPerSample();
  const long stepsPerUpdate = model_.stepsPerUpdate();
  const int decimation = o_.trajectoryDecimation;
  // Count-downs instead of n % period: an integer division per test would
  // cost more than the rest of the loop's bookkeeping.
  long toSample = 0, toUpdate = 0, toPoint = 0;
  std::string failure;
  long n = 0;
  for (;;) {
    if (n >= maxSteps_) {
      std::string message = "time limit " + seconds(o_.timeLimit_s) +
                            " reached at s = " + millimetres(plant_.geometry().abscissa_m) +
                            " of " + millimetres(length_m_);
      finish(TerminationReason::TimeLimit, message);
      break;
    }
    const double t = n * dt_s_;
    if (toSample == 0) {
      toSample = stepsPerSample;
      sample(n);
      if (done_)
        break;
    }
    if (decimation > 0 && toPoint == 0) {
      toPoint = decimation;
      recordTrajectoryPoint(t);
    }
    if (n == 0 && o_.coilsStartAtFirstCommand)
      waveform_.energiseAtRelease();
    if (toUpdate == 0) {
      toUpdate = stepsPerUpdate;
      waveform_.onUpdateTick(t);
    }
    --toSample;
    --toUpdate;
    --toPoint;
    try {
      plant_.step(n, waveform_.playedMeanOver(t, t + dt_s_));
    } catch (const std::invalid_argument& error) {
      // The drag law rejects a non-finite slip before the state shows it.
      failure = std::string(": ") + error.what();
      n += 1;
      finish(TerminationReason::NonFinite,
             "the sphere's state became non-finite at t = " + seconds(n * dt_s_) + failure);
      break;
    }
    ++n;
    const SphereState& state = plant_.state();
    if (!state.position_m.allFinite() || !state.velocity_m_per_s.allFinite()) {
      finish(TerminationReason::NonFinite,
             "the sphere's state became non-finite at t = " + seconds(n * dt_s_) + failure);
      break;
    }
    const LumenGeometry& g = plant_.geometry();
    monitor_.observe(
      state.time_s, g.abscissa_m, g.squaredDeviation_m2, plant_.corridorRadius_m(), dt_s_);
    sensor_.record(state.position_m);
    if (g.abscissa_m >= length_m_ - o_.targetTolerance_m) {
      summary.transitTime_s = n * dt_s_;
      finish(TerminationReason::ReachedTarget, "reached the target after " + seconds(n * dt_s_));
      break;
    }
  }
  summary.physicsSteps = static_cast<std::size_t>(n);
  summary.rejectedPositions = tracker_.rejectedMeasurements();
  summary.trackerInnovations = tracker_.innovations();
  summary.meanInnovationSquared = tracker_.meanInnovationSquared();
  summary.localisationTime_s =
    controller_.localising() ? summary.simulatedTime_s : controller_.localisedAt_s();
  summary.simulatedTime_s = n * dt_s_;
  if (decimation > 0 && summary.termination != TerminationReason::NonFinite &&
      (result_.trajectory.empty() || result_.trajectory.back().time_s < summary.simulatedTime_s))
    recordTrajectoryPoint(summary.simulatedTime_s);

  summary.finalAbscissa_m = plant_.geometry().abscissa_m;
  summary.finalLag_m = controller_.setpointAbscissa_m() - plant_.geometry().abscissa_m;
  summary.corridorViolations = monitor_.violations();
  summary.firstViolationTime_s = monitor_.firstViolationTime_s();
  summary.firstViolationAbscissa_m = monitor_.firstViolationAbscissa_m();
  summary.timeOutsideCorridor_s = monitor_.timeOutside_s();
  summary.wallContacts = plant_.wallContacts();
  summary.wallContactTime_s = plant_.wallContactTime_s();
  if (n > 0) {
    summary.maxDeviation_m = std::sqrt(monitor_.maxSquaredDeviation_m2());
    summary.rmsDeviation_m = std::sqrt(monitor_.sumSquaredDeviation_m2() / double(n));
  }
  if (summary.controllerUpdates > 0) {
    summary.saturationFraction = double(saturatedUpdates_) / double(summary.controllerUpdates);
    summary.slewLimitedFraction = double(slewLimitedUpdates_) / double(summary.controllerUpdates);
    const std::size_t window =
      std::min<std::size_t>(recentSaturation_.size(), summary.controllerUpdates);
    const double recent = double(recentSaturated_) / double(window);
    summary.saturationLimited = !summary.reachedTarget && recent >= 0.5;
    if (summary.saturationLimited) {
      summary.message += "; the gradient was saturated at G_max in " + percent(recent) +
                         " of the updates of the last " + seconds(window * samplePeriod_s_) + " (" +
                         percent(summary.saturationFraction) +
                         " of the run): G_max is too small for the flow here";
    }
  }
  return std::move(result_);
}

} // namespace mrnav
