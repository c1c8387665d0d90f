#include "NavigationModel.h"

#include "Drag.h"
#include "GainDesign.h"
#include "PhysicalConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrnav {

namespace {

constexpr double kPi = constants::pi;

// Haberman–Sayre grows without bound as the sphere plugs the vessel
// (λ → 1): at λ = 0.99 it is ~550, which makes the velocity time constant
// shorter than the 0.1 ms step and RK4 unstable. The drag therefore sees at
// most λ = 0.9 (factor ~100, time constant ~0.4 ms); a vessel that narrow is
// flagged by the corridor long before.
constexpr double kMaxDragRadiusRatio = 0.9;

void requirePositive(double value, const char* name)
{
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("NavigationOptions::") + name +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

void requireNonNegative(double value, const char* name)
{
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument(std::string("NavigationOptions::") + name +
                                " must be non-negative and finite, got " + std::to_string(value));
  }
}

// period/dt as an integer, or throw: the loop counts steps, it does not
// compare accumulated times.
long stepsPer(double period_s, double dt_s, const char* name)
{
  const double ratio = period_s / dt_s;
  const double rounded = std::round(ratio);
  if (!(rounded >= 1.0) || std::abs(ratio - rounded) > 1e-6 * rounded) {
    throw std::invalid_argument(std::string("timing.") + name +
                                " must be an integer multiple of timing.integrationStep_s (" +
                                std::to_string(period_s) + " s / " + std::to_string(dt_s) + " s)");
  }
  return static_cast<long>(rounded);
}

} // namespace

// ---------------------------------------------------------------------------

void NavigationOptions::validate() const
{
  if (!(std::isfinite(curvatureWidth_m) && curvatureWidth_m >= 0.0)) {
    throw std::invalid_argument("NavigationOptions::curvatureWidth_m must be finite and "
                                "non-negative (0: automatic)");
  }
  if (flow.womersleyHarmonics < 1) {
    throw std::invalid_argument("NavigationOptions::flow.womersleyHarmonics must be at least 1");
  }
  if (!std::isfinite(flow.timeOffset_s)) {
    throw std::invalid_argument("NavigationOptions::flow.timeOffset_s must be finite");
  }
  plantMismatch.validate();
  requireNonNegative(tracking.noise_m, "tracking.noise_m");
  requireNonNegative(tracking.latency_s, "tracking.latency_s");
  requireNonNegative(tracking.kalmanMeasurementNoise_m, "tracking.kalmanMeasurementNoise_m");
  requirePositive(tracking.kalmanProcessNoise_m_per_s2, "tracking.kalmanProcessNoise_m_per_s2");
  requireNonNegative(tracking.kalmanForceUncertainty, "tracking.kalmanForceUncertainty");
  requireNonNegative(safetyMargin_m, "safetyMargin_m");
  if (!gravityDirection.allFinite()) {
    throw std::invalid_argument("NavigationOptions::gravityDirection must be finite");
  }
  requirePositive(timeLimit_s, "timeLimit_s");
  requireNonNegative(targetTolerance_m, "targetTolerance_m");
  if (!std::isfinite(initialSpeed_m_per_s)) {
    throw std::invalid_argument("NavigationOptions::initialSpeed_m_per_s must be finite");
  }
  if (!initialOffset_m.allFinite()) {
    throw std::invalid_argument("NavigationOptions::initialOffset_m must be finite");
  }
  requirePositive(maxSetpointLead_m, "maxSetpointLead_m");
  requirePositive(fallBehindDistance_m, "fallBehindDistance_m");
  requirePositive(stallTimeout_s, "stallTimeout_s");
  requireNonNegative(localisationSpreadFraction, "localisationSpreadFraction");
  requireNonNegative(maxLocalisation_s, "maxLocalisation_s");
  requireNonNegative(errorToForceMass_kg, "errorToForceMass_kg");
  if (!(disturbanceObserverGain >= 0.0 && disturbanceObserverGain <= 1.0)) {
    throw std::invalid_argument("NavigationOptions::disturbanceObserverGain must be in [0, 1]");
  }
  requirePositive(frameRefreshDistance_m, "frameRefreshDistance_m");
  requirePositive(flowTableStep_s, "flowTableStep_s");
  requirePositive(womersleyTableStep_s, "womersleyTableStep_s");
  if (trajectoryDecimation < 0) {
    throw std::invalid_argument("NavigationOptions::trajectoryDecimation must be >= 0");
  }
}

namespace {

ModelParameters withGravityDirection(ModelParameters parameters, const Eigen::Vector3d& direction)
{
  if (!direction.allFinite()) {
    throw std::invalid_argument("NavigationOptions::gravityDirection must be finite");
  }
  if (direction.squaredNorm() > 0.0) {
    parameters.gravity.acceleration_m_per_s2 =
      constants::standardGravity_m_per_s2 * direction.normalized();
  }
  parameters.validate();
  return parameters;
}

NavigationOptions validated(NavigationOptions options)
{
  options.validate(); // before the flow profile is built from it
  return options;
}

// The operating point of the gain design: the median lumen radius of the
// path, and the slip of a sphere moving at V0 on the axis of the mean flow
// there (centre-line speed, Haberman–Sayre lag included), so the drag the
// design linearises is the drag the run meets.
PlantOperatingPoint operatingPoint(const PathInterpolant& path,
                                   const ModelParameters& parameters,
                                   const NavigationOptions& options)
{
  std::vector<double> radii, flowRadii;
  for (double s : path.nodeAbscissas_m()) {
    radii.push_back(path.radius_m(s));
    flowRadii.push_back(path.flowRadius_m(s));
  }
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  std::nth_element(flowRadii.begin(), flowRadii.begin() + flowRadii.size() / 2, flowRadii.end());
  PlantOperatingPoint point;
  point.vesselRadius_m = radii[radii.size() / 2];
  const double flowRadius = flowRadii[flowRadii.size() / 2];
  double meanSpeed =
    std::abs(options.flow.waveform.meanFlowRate_m3_per_s()) / (kPi * flowRadius * flowRadius);
  double shareSign = 1.0;
  if (path.hasFlowShare()) {
    // A route through branches of different flow: the median share (signed:
    // a route mostly against the flow is designed against it).
    std::vector<double> shares;
    for (double s : path.nodeAbscissas_m())
      shares.push_back(path.flowShare(s));
    std::nth_element(shares.begin(), shares.begin() + shares.size() / 2, shares.end());
    const double share = shares[shares.size() / 2];
    meanSpeed *= std::abs(share);
    shareSign = share < 0.0 ? -1.0 : 1.0;
  }
  const double centreSpeed =
    options.flow.profile == RadialProfileKind::Plug ? meanSpeed : 2.0 * meanSpeed;
  const DragModel drag = DragModel::fromParameters(parameters);
  const double blood =
    shareSign * (options.flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0) * centreSpeed *
    flowLagFactor(drag, std::max(point.vesselRadius_m, parameters.sphere.radius_m / 0.9));
  point.slipSpeed_m_per_s = std::abs(parameters.setpoint.baseSpeed_m_per_s - blood);
  return point;
}

ModelParameters withDesignedGains(ModelParameters parameters,
                                  const PathInterpolant& path,
                                  const NavigationOptions& options)
{
  if (parameters.gains.design == GainDesign::Plant && path.hasRadius()) {
    options.validate();
    parameters.gains =
      designPlantGains(parameters, operatingPoint(path, parameters, options)).gains;
  }
  return parameters;
}

} // namespace

NavigationModel::NavigationModel(const PathInterpolant& path,
                                 const ModelParameters& parameters,
                                 NavigationOptions options)
  : path_(path),
    parameters_(
      withDesignedGains(withGravityDirection(parameters, options.gravityDirection), path, options)),
    options_(validated(std::move(options))), profile_(options_.flow.profile,
                                                      options_.flow.waveform,
                                                      parameters_.blood.density_kg_per_m3,
                                                      parameters_.blood.viscosity_Pa_s,
                                                      options_.flow.womersleyHarmonics),
    controllerConfig_(PidControllerConfig::fromParameters(parameters_)),
    curvature_(path,
               options_.curvatureWidth_m > 0.0 ? options_.curvatureWidth_m
                                               : defaultCurvatureWidth_m(path))
{
  if (!path_.hasRadius()) {
    throw std::invalid_argument("NavigationModel: the path carries no lumen radius");
  }
  const TimingParameters& timing = parameters_.timing;
  stepsPerSample_ = stepsPer(timing.samplePeriod_s, timing.integrationStep_s, "samplePeriod_s");
  stepsPerUpdate_ =
    stepsPer(timing.gradientUpdatePeriod_s, timing.integrationStep_s, "gradientUpdatePeriod_s");
  controllerConfig_.bumplessStart = options_.bumplessStart;
  controllerConfig_.antiWindup = options_.antiWindup;
  controllerConfig_.feedForward = options_.feedForward;
  if (options_.errorToForceMass_kg > 0.0)
    controllerConfig_.errorToForceMass_kg = options_.errorToForceMass_kg;
  controllerConfig_.validate();
}

double NavigationModel::corridorRadius_m(double abscissa_m) const
{
  if (options_.corridorRadius_m)
    return options_.corridorRadius_m(abscissa_m);
  return path_.radius_m(abscissa_m) - parameters_.sphere.radius_m - options_.safetyMargin_m;
}

SpeedSetpoint NavigationModel::speedSetpointAt(double abscissa_m) const
{
  const double corridor = corridorRadius_m(abscissa_m);
  if (!(corridor >= kClosedCorridor_m)) {
    SpeedSetpoint closed;
    closed.clampedAtZero = true; // the corridor has closed: stop
    return closed;
  }
  return speedSetpoint(parameters_.setpoint,
                       curvature_.curvature_per_m(abscissa_m),
                       corridor,
                       parameters_.sphere.radius_m);
}

double NavigationModel::dragRadius_m(double vesselRadius_m) const
{
  return std::max(vesselRadius_m, parameters_.sphere.radius_m / kMaxDragRadiusRatio);
}

} // namespace mrnav
