#include "Controller.h"

#include "Drag.h"
#include "NavigationModel.h"

#include <algorithm>
#include <cmath>

namespace mrnav {

namespace {

/// The slip w at which the drag balances a held force: k(|w|) w = force, so
/// w ∥ force; Newton's method on |w| from |force| / k(|guess|).
Eigen::Vector3d steadySlip(const DragModel& drag,
                           const Eigen::Vector3d& force_N,
                           double wall_m,
                           double guess_m_per_s)
{
  const double force = force_N.norm();
  if (!(force > 0.0))
    return Eigen::Vector3d::Zero();
  double s = force / dragPerUnitSlip_N_s_per_m(drag, guess_m_per_s, wall_m);
  for (int i = 0; i < 4; ++i) {
    const double step =
      (dragForceMagnitude_N(drag, s, wall_m) - force) / dragStiffness_N_s_per_m(drag, s, wall_m);
    s = std::max(0.5 * s, s - step); // the force is convex in |w|: no overshoot below
    if (std::abs(step) <= 1e-9 * s)
      break;
  }
  return (s / force) * force_N;
}

} // namespace

Controller::Controller(const NavigationModel& model)
  : model_(model), path_(model.path()), p_(model.parameters()), o_(model.options()),
    profile_(model.profile()), pid_(model.controllerConfig())
{
  length_m_ = path_.length_m();
  latency_s_ = o_.tracking.latency_s;
  fluidMass_kg_ = (p_.addedMass ? 1.5 : 1.0) * p_.blood.density_kg_per_m3 * p_.sphere.volume_m3();
  targetAbscissa_m_ = length_m_;
  flowSign_ = o_.flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0;
  steady_ = profile_.waveform().isSteady();
}

void Controller::reset()
{
  measurementHint_m_ = 0.0;
  targetAbscissa_m_ = length_m_;
  setpointAbscissa_m_ = 0.0;
  setpointSpeed_ = model_.speedSetpointAt(0.0);
  waiting_s_ = 0.0;
  pid_.reset();
  // Only an inertia-dominated sphere waits: what a wrong first command
  // gives it, it keeps for seconds. (The drag-dominated sphere of the
  // physical preset with 1 mm noise in the lab's 1 mm corridor: RMS
  // deviation 0.45 → 0.20 mm straight but 0.48 → 0.57 mm in the gentle
  // bend, where its filter's along-flow spread keeps it waiting.)
  localising_ = o_.localisationSpreadFraction > 0.0 && pid_.config().inertialFeedForward;
  localisedAt_s_ = 0.0;
  expectedMotion_.reset();
  schedule_.clear();
  previousMeasured_m_.reset();
  drift_m_per_s_.setZero();
  steadyVelocity_m_per_s_.setZero();
}

ControllerCommand Controller::update(double t, const TrackedState& tracked, const CommandHold& hold)
{
  // What the controller knows: the tracked position and its projection.
  const Eigen::Vector3d& measured = tracked.position_m;
  const ClosestPathPoint seen = path_.closestPoint(measured, measurementHint_m_);
  measurementHint_m_ = seen.abscissa_m;
  const CurveDerivatives atSeen = path_.derivatives(seen.abscissa_m);
  const Eigen::Vector3d seenTangent = atSeen.first.normalized();
  const Eigen::Vector3d seenOffset = measured - atSeen.position;
  const double seenAlong = seenTangent.dot(seenOffset);
  // Beyond the ends the projection continues along the end tangent.
  const bool atEnd = seen.abscissa_m <= 0.0 || seen.abscissa_m >= length_m_;
  const double seenAbscissa = seen.abscissa_m + (atEnd ? seenAlong : 0.0);
  // The flow's profile spans the lumen's area-equivalent radius; the drag's
  // wall is the clearance to the nearest wall.
  const double seenFlowRadius = path_.flowRadius_m(seen.abscissa_m);
  const double seenRho = std::min((seenOffset - seenAlong * seenTangent).norm(), seenFlowRadius);

  // The command will act over the hold that starts at the next gradient
  // update tick; feed-forward and the velocity setpoint are taken where the
  // sphere is expected in the middle of that hold (measurement age + delay to
  // the tick + half the hold), so that a held force neither lags the turning
  // tangent in a bend nor the changing flow.
  double ahead_s = 0.0;
  double holdStart_s = t;
  double holdDuration_s = 0.0;
  if (o_.feedForwardLookAhead) {
    holdStart_s = hold.start_s;
    holdDuration_s = hold.duration_s;
    ahead_s = ageOf(hold) + (holdStart_s - t) + 0.5 * holdDuration_s;
  }
  double aheadAbscissa = seen.abscissa_m;
  Eigen::Vector3d aheadTangent = seenTangent;
  if (ahead_s > 0.0) {
    aheadAbscissa =
      std::clamp(seenAbscissa + ahead_s * setpointSpeed_.speed_m_per_s, 0.0, length_m_);
    aheadTangent = path_.derivatives(aheadAbscissa).first.normalized();
  }
  const double aheadRadius = path_.radius_m(aheadAbscissa);
  const double aheadFlowRadius = ahead_s > 0.0 ? path_.flowRadius_m(aheadAbscissa) : seenFlowRadius;
  // A route through a network crosses branches of different flow.
  const double aheadShare = path_.flowShare(aheadAbscissa);

  if (localising_) {
    const double limit = o_.localisationSpreadFraction * model_.corridorRadius_m(0.0);
    localising_ = tracked.positionSpread_m > limit && t < o_.maxLocalisation_s;
    if (!localising_)
      localisedAt_s_ = t;
  }

  ControllerInput input;
  input.measuredPosition_m = measured;
  input.measuredVelocity_m_per_s = tracked.velocity_m_per_s;
  input.setpointPosition_m =
    atSeen.position + (setpointAbscissa_m_ - seen.abscissa_m) * seenTangent;
  input.setpointVelocity_m_per_s = setpointSpeed_.speed_m_per_s * aheadTangent;
  if (localising_) {
    // Held by the feed-forward alone: no error to answer, no speed asked.
    input.setpointVelocity_m_per_s.setZero();
    input.setpointPosition_m = measured;
    input.measuredVelocity_m_per_s.setZero();
  }
  // Where the path bends, κ n towards the centre (from the C² fit; pchip's
  // second derivative would be noise).
  Eigen::Vector3d bend = Eigen::Vector3d::Zero();
  if (pid_.config().inertialFeedForward || p_.convectiveAcceleration) {
    const double k = model_.curvature().curvature_per_m(aheadAbscissa);
    if (k > 0.0)
      bend = k * model_.curvature().frame(aheadAbscissa).normal;
  }
  if (pid_.config().inertialFeedForward && !localising_) {
    // Along a bend the setpoint turns: V² K towards the centre.
    const double v = setpointSpeed_.speed_m_per_s;
    input.setpointAcceleration_m_per_s2 = v * v * bend;
  }
  const double aheadRho = std::min(seenRho, aheadFlowRadius);
  if (holdDuration_s > 0.0 && !steady_) {
    // Mean blood speed over the hold (Simpson, 4 intervals): in drag-dominated
    // motion the sphere's displacement over a hold is ∫u dt plus the slip the
    // held force keeps, so the mean, not the instantaneous value, is what the
    // held force must answer.
    static constexpr double kWeights[5] = { 1.0, 4.0, 2.0, 4.0, 1.0 };
    double mean = 0.0;
    for (int i = 0; i < 5; ++i) {
      const double ti = holdStart_s + 0.25 * i * holdDuration_s + o_.flow.timeOffset_s;
      mean += kWeights[i] * profile_.axialVelocity_m_per_s(aheadRho, aheadFlowRadius, ti);
    }
    input.bloodVelocity_m_per_s = (flowSign_ * mean / 12.0) * aheadTangent;
  } else {
    input.bloodVelocity_m_per_s =
      exactBloodVelocity(profile_, o_.flow, aheadRho, aheadFlowRadius, aheadTangent, t);
  }
  input.bloodVelocity_m_per_s *= aheadShare;
  input.vesselRadius_m = model_.dragRadius_m(aheadRadius);
  if (p_.convectiveAcceleration) {
    // The blood turning with the bend pushes the sphere towards its centre.
    input.fluidForce_N = (fluidMass_kg_ * input.bloodVelocity_m_per_s.squaredNorm()) * bend;
  }
  if (o_.disturbanceObserverGain > 0.0) {
    // What the last command's expected motion does not explain, over a
    // whole sample period (a dropped sample leaves the estimate as it is).
    const double period = p_.timing.samplePeriod_s;
    if (expectedMotion_ && previousMeasured_m_ &&
        std::abs(t - previousTime_s_ - period) < 1e-6 * period) {
      const Eigen::Vector3d drift =
        (measured - *previousMeasured_m_) / period - expectedMotion_->velocity_m_per_s;
      drift_m_per_s_ += o_.disturbanceObserverGain * (drift - drift_m_per_s_);
    }
    previousMeasured_m_ = measured;
    previousTime_s_ = t;
    const PidControllerConfig& config = pid_.config();
    const Eigen::Vector3d setpointSlip =
      input.setpointVelocity_m_per_s -
      flowLagFactor(config.drag, input.vesselRadius_m) * input.bloodVelocity_m_per_s;
    input.disturbanceForce_N =
      dragPerUnitSlip_N_s_per_m(config.drag, setpointSlip.norm(), input.vesselRadius_m) *
      drift_m_per_s_;
  }

  ControllerCommand command;
  command.output = pid_.update(input);
  command.seenAbscissa_m = seenAbscissa;

  // What the sphere will do until the next measurement (Controller.h).
  const PidControllerConfig& config = pid_.config();
  const double wall = input.vesselRadius_m;
  const double lag = flowLagFactor(config.drag, wall);
  const Eigen::Vector3d flow = lag * input.bloodVelocity_m_per_s;
  const Eigen::Vector3d setpointSlip = input.setpointVelocity_m_per_s - flow;
  const Eigen::Vector3d slip =
    steadySlip(config.drag,
               config.moment_A_m2 * command.output.gradient_T_per_m + config.gravityForce_N,
               wall,
               setpointSlip.norm());
  const Eigen::Vector3d steady = flow + slip;
  // Before the first command the sphere moves as the tracker last saw it.
  const Eigen::Vector3d change =
    (expectedMotion_ ? steadyVelocity_m_per_s_ : tracked.velocity_m_per_s) - steady;
  const double period = p_.timing.samplePeriod_s;
  const double start = hold.duration_s > 0.0 ? hold.start_s : t;
  const double delay = std::clamp(ageOf(hold) + (start - t), 0.0, period);
  double mass = p_.sphere.mass_kg();
  if (p_.addedMass)
    mass += 0.5 * p_.blood.density_kg_per_m3 * p_.sphere.volume_m3();
  const double slipSpeed = slip.norm();
  const double secant = dragPerUnitSlip_N_s_per_m(config.drag, slipSpeed, wall);
  // J⁻¹ of the drag about the slip: its tangent along the slip, its secant
  // across.
  const double tangent =
    slipSpeed > 0.0 ? dragStiffness_N_s_per_m(config.drag, slipSpeed, wall) : secant;
  const auto throughDrag = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d out = x / secant;
    if (slipSpeed > 0.0) {
      const Eigen::Vector3d along = slip / slipSpeed;
      out += (1.0 / tangent - 1.0 / secant) * along.dot(x) * along;
    }
    return out;
  };
  const Eigen::Vector3d relaxation = throughDrag(change); // J⁻¹ Δv
  // The relaxation completes within what is left of the interval (τ = m/k).
  const double relaxed = 1.0 - std::exp(-(period - delay) * secant / mass);
  ExpectedMotion& expected = command.expected;
  expected.velocity_m_per_s =
    steady + (delay / period) * change + (relaxed * mass / period) * relaxation;
  expected.flowVelocity_m_per_s = flow;
  // The magnetic force's part of the slip.
  expected.forceVelocity_m_per_s =
    throughDrag(config.moment_A_m2 * command.output.gradient_T_per_m);
  if (!atEnd) {
    // The carried velocity turns with the path: ∂(|u_f| T(s_a))/∂p = |u_f| K n ⊗ T.
    const Eigen::Vector3d second = path_.derivatives(aheadAbscissa).second;
    const Eigen::Vector3d turning = second - second.dot(aheadTangent) * aheadTangent;
    expected.velocityGradient_per_s = flow.dot(aheadTangent) * turning * seenTangent.transpose();
  }
  if (config.inertialFeedForward) {
    // An inertia-dominated sphere: the tracker carries its velocity under
    // the forces of the commands in force (Controller.h).
    ExpectedMotion::Inertia inertia;
    inertia.mass_kg = mass;
    inertia.force_N =
      scheduleCommand(
        start, config.moment_A_m2 * command.output.gradient_T_per_m, t - ageOf(hold), period) +
      config.gravityForce_N + input.fluidForce_N;
    inertia.drag = config.drag;
    inertia.wall_m = wall;
    expected.inertia = inertia;
  }
  command.steadyVelocity_m_per_s = steady;
  steadyVelocity_m_per_s_ = steady;
  expectedMotion_ = expected;
  return command;
}

Eigen::Vector3d Controller::scheduleCommand(double start_s,
                                            const Eigen::Vector3d& force_N,
                                            double from_s,
                                            double duration_s)
{
  // A command issued for the same tick as the last one replaces it (only
  // the last before a tick is played).
  if (!schedule_.empty() && schedule_.back().start_s >= start_s)
    schedule_.back() = ScheduledCommand{ start_s, force_N };
  else
    schedule_.push_back(ScheduledCommand{ start_s, force_N });
  // The one in force when the interval starts, and those after it.
  while (schedule_.size() >= 2 && schedule_[1].start_s <= from_s)
    schedule_.pop_front();
  const double to_s = from_s + duration_s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < schedule_.size(); ++i) {
    // Before the first command the sphere is taken to move as under it (the
    // coils are energised with the first command at the release).
    const double begin = i == 0 ? from_s : std::max(from_s, schedule_[i].start_s);
    const double end = i + 1 < schedule_.size() ? std::min(to_s, schedule_[i + 1].start_s) : to_s;
    if (end > begin)
      sum += (end - begin) * schedule_[i].force_N;
  }
  return sum / duration_s;
}

void Controller::advanceSetpoint(double seenAbscissa_m)
{
  if (localising_)
    return; // the setpoint waits for the sphere to be found, not for it to move
  const double h = p_.timing.samplePeriod_s;
  const double start = setpointAbscissa_m_;
  const double end = targetAbscissa_m_;
  const double mid = std::min(end, start + 0.5 * h * setpointSpeed_.speed_m_per_s);
  const double advanced = std::min(end, start + h * model_.speedSetpointAt(mid).speed_m_per_s);
  const double leash = seenAbscissa_m + o_.maxSetpointLead_m;
  double next = advanced;
  if (advanced > leash) {
    next = std::max(start, leash);
    waiting_s_ += h;
  } else {
    waiting_s_ = 0.0;
  }
  if (next != start) {
    setpointAbscissa_m_ = next;
    setpointSpeed_ = model_.speedSetpointAt(next);
  }
}

void Controller::setTargetAbscissa(double abscissa_m)
{
  targetAbscissa_m_ = std::clamp(abscissa_m, 0.0, length_m_);
  setpointAbscissa_m_ = std::min(setpointAbscissa_m_, targetAbscissa_m_);
  setpointSpeed_ = model_.speedSetpointAt(setpointAbscissa_m_);
}

void Controller::setSetpointAbscissa(double abscissa_m)
{
  setpointAbscissa_m_ = std::clamp(abscissa_m, 0.0, length_m_);
  setpointSpeed_ = model_.speedSetpointAt(setpointAbscissa_m_);
  waiting_s_ = 0.0;
}

} // namespace mrnav
