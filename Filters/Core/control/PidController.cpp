#include "PidController.h"

#include "ParameterChecks.h"

#include "Forces.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

bool inputIsFinite(const ControllerInput& input)
{
  return input.measuredPosition_m.allFinite() && input.measuredVelocity_m_per_s.allFinite() &&
         input.setpointPosition_m.allFinite() && input.setpointVelocity_m_per_s.allFinite() &&
         input.bloodVelocity_m_per_s.allFinite();
}

} // namespace

Eigen::Vector3d PidController::clampGradient(const Eigen::Vector3d& requested,
                                             ControllerOutput& out) const
{
  const double gmax = config_.limits.maxGradient_T_per_m;
  Eigen::Vector3d clamped = requested;
  if (config_.limits.clampMode == GradientClampMode::PerAxis) {
    for (int a = 0; a < 3; ++a)
      clamped[a] = std::clamp(clamped[a], -gmax, gmax);
  } else {
    const double norm = clamped.norm();
    if (norm > gmax)
      clamped *= gmax / norm;
  }
  for (int a = 0; a < 3; ++a)
    out.saturatedAxis[a] = clamped[a] != requested[a];
  out.saturated = out.saturatedAxis[0] || out.saturatedAxis[1] || out.saturatedAxis[2];
  return clamped;
}

PidControllerConfig PidControllerConfig::fromParameters(const ModelParameters& parameters)
{
  parameters.validate();
  PidControllerConfig config;
  config.gains = parameters.gains;
  config.samplePeriod_s = parameters.timing.samplePeriod_s;
  config.gradientUpdatePeriod_s = parameters.timing.gradientUpdatePeriod_s;
  config.limits = parameters.scanner;
  config.drag = DragModel::fromParameters(parameters);
  config.moment_A_m2 = parameters.propulsionMoment_A_m2();
  config.errorToForceMass_kg = parameters.sphere.mass_kg();
  if (parameters.addedMass) {
    config.errorToForceMass_kg +=
      0.5 * parameters.blood.density_kg_per_m3 * parameters.sphere.volume_m3();
  }
  config.gravityForce_N = netGravityForce_N(parameters);
  config.inertialFeedForward =
    parameters.gains.design == GainDesign::Plant && parameters.gains.inertialFeedForward;
  return config;
}

void PidControllerConfig::validate() const
{
  requireNonNegative(gains.kp, "gains.kp");
  requireNonNegative(gains.ki, "gains.ki");
  requireNonNegative(gains.kd, "gains.kd");
  requireNonNegative(gains.positionWeight_per_s, "gains.positionWeight_per_s");
  requirePositive(samplePeriod_s, "samplePeriod_s");
  requirePositive(gradientUpdatePeriod_s, "gradientUpdatePeriod_s");
  requirePositive(limits.maxGradient_T_per_m, "limits.maxGradient_T_per_m");
  requirePositive(limits.maxSlewRate_T_per_m_per_s, "limits.maxSlewRate_T_per_m_per_s");
  drag.validate();
  requirePositive(moment_A_m2, "moment_A_m2");
  requirePositive(errorToForceMass_kg, "errorToForceMass_kg");
  if (!gravityForce_N.allFinite()) {
    throw std::invalid_argument("gravityForce_N must be finite");
  }
}

PidController::PidController(const PidControllerConfig& config) : config_(config)
{
  config_.validate();
}

void PidController::reset(const Eigen::Vector3d& previousGradient_T_per_m)
{
  if (!previousGradient_T_per_m.allFinite()) {
    throw std::invalid_argument("previousGradient_T_per_m must be finite");
  }
  integral_N_.setZero();
  previousError_m_per_s_.setZero();
  lastGradient_T_per_m_ = previousGradient_T_per_m;
  started_ = false;
}

Eigen::Vector3d PidController::feedForwardForce_N(const ControllerInput& input) const
{
  const Eigen::Vector3d setpointSlip =
    input.setpointVelocity_m_per_s -
    flowLagFactor(config_.drag, input.vesselRadius_m) * input.bloodVelocity_m_per_s;
  Eigen::Vector3d need =
    forceToHoldRelativeVelocity_N(config_.drag, setpointSlip, input.vesselRadius_m) -
    config_.gravityForce_N - input.disturbanceForce_N - input.fluidForce_N;
  if (config_.inertialFeedForward)
    need += config_.errorToForceMass_kg * input.setpointAcceleration_m_per_s2;
  return need;
}

ControllerOutput PidController::update(const ControllerInput& input)
{
  if (!inputIsFinite(input)) {
    throw std::invalid_argument("ControllerInput must be finite");
  }
  const ControllerGains& g = config_.gains;
  const double delta = config_.samplePeriod_s;
  const double mass = config_.errorToForceMass_kg;

  ControllerOutput out;
  out.error_m_per_s =
    (input.measuredVelocity_m_per_s - input.setpointVelocity_m_per_s) +
    g.positionWeight_per_s * (input.measuredPosition_m - input.setpointPosition_m);
  const Eigen::Vector3d& e = out.error_m_per_s;
  const Eigen::Vector3d need = feedForwardForce_N(input);
  out.feedForwardForce_N = config_.feedForward ? need : Eigen::Vector3d::Zero();

  const Eigen::Vector3d proportional = -g.kp * mass * e;
  Eigen::Vector3d integralStep = -g.ki * delta * mass * e;
  bool firstUpdate = false;
  if (!started_) {
    started_ = true;
    firstUpdate = true;
    if (config_.bumplessStart != BumplessStart::Off) {
      previousError_m_per_s_ = e; // no derivative kick
      // The integrator carries whatever part of the need feed-forward does not.
      integral_N_ = need - out.feedForwardForce_N;
      if (config_.bumplessStart == BumplessStart::MatchFeedForward)
        integral_N_ -= proportional; // the PID sum starts at zero
      integralStep.setZero();
    }
  }
  const Eigen::Vector3d derivative = -g.kd * mass * (e - previousError_m_per_s_) / delta;
  previousError_m_per_s_ = e;

  const auto request = [&](const Eigen::Vector3d& integral) {
    return Eigen::Vector3d((proportional + integral + derivative + out.feedForwardForce_N) /
                           config_.moment_A_m2);
  };
  out.requestedGradient_T_per_m = request(integral_N_ + integralStep);
  Eigen::Vector3d clamped = clampGradient(out.requestedGradient_T_per_m, out);

  if (config_.antiWindup == AntiWindup::ConditionalIntegration && out.saturated &&
      !(firstUpdate && config_.bumplessStart != BumplessStart::Off)) {
    bool frozen = false;
    for (int a = 0; a < 3; ++a) {
      if (out.saturatedAxis[a] && integralStep[a] * out.requestedGradient_T_per_m[a] > 0.0) {
        integralStep[a] = 0.0;
        frozen = true;
      }
    }
    if (frozen) {
      out.requestedGradient_T_per_m = request(integral_N_ + integralStep);
      clamped = clampGradient(out.requestedGradient_T_per_m, out);
    }
  }
  integral_N_ += integralStep;
  out.feedbackForce_N = proportional + integral_N_ + derivative;

  const double maxStep = config_.limits.maxSlewRate_T_per_m_per_s * config_.gradientUpdatePeriod_s;
  for (int a = 0; a < 3; ++a) {
    const double previous = lastGradient_T_per_m_[a];
    const double limited = std::clamp(clamped[a], previous - maxStep, previous + maxStep);
    out.slewLimited = out.slewLimited || limited != clamped[a];
    out.gradient_T_per_m[a] = limited;
  }
  lastGradient_T_per_m_ = out.gradient_T_per_m;
  return out;
}

} // namespace mrnav
