#include "NavigationSimulator.h"

#include "Drag.h"
#include "GainDesign.h"
#include "PhysicalConstants.h"
#include "ScannerSafety.h"
#include "SphereDynamics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <random>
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

// Womersley's radial derivative by central difference in x = ρ/R.
constexpr double kWomersleyDx = 1e-4;
// The cached Womersley velocity is re-tabulated when the sphere's x or the
// vessel radius moved this far from where it was tabulated.
constexpr double kWomersleyMaxDx = 0.02;
constexpr double kWomersleyMaxRadiusChange = 0.01; // relative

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

std::string millimetres(double metres)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f mm", metres * 1e3);
  return buffer;
}

std::string seconds(double s)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", s);
  return buffer;
}

std::string percent(double fraction)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", 100.0 * fraction);
  return buffer;
}

// Standard normal deviates from std::mt19937_64 (fully specified by the
// standard) with Box–Muller, so that a seed means the same noise whatever the
// standard library.
class GaussianSource
{
public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}

  double next()
  {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    constexpr double scale = 1.0 / 9007199254740992.0;                      // 2^-53
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * scale; // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * scale;         // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double theta = 2.0 * kPi * u2;
    spare_ = r * std::sin(theta);
    hasSpare_ = true;
    return r * std::cos(theta);
  }

private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

// The coils: ramp from `from` to `to` starting at `start` in coilRampTime_s
// (the slew limit, slower for steps that would stimulate nerves; all axes
// arrive together), then hold: the waveform that is assessed and exported.
struct CoilRamp
{
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  double start_s = 0.0;
  double duration_s = 0.0;

  // ∫_start^t of the ramp fraction.
  double fractionIntegral(double t) const
  {
    const double elapsed = t - start_s;
    if (elapsed <= 0.0)
      return 0.0;
    if (elapsed < duration_s)
      return 0.5 * elapsed * elapsed / duration_s;
    return elapsed - 0.5 * duration_s;
  }

  Eigen::Vector3d valueAt(double t) const
  {
    if (t >= start_s + duration_s)
      return to;
    if (t <= start_s)
      return from;
    return from + (to - from) * ((t - start_s) / duration_s);
  }

  // Exact mean over [t0, t1]: the impulse a held gradient must carry in one step.
  Eigen::Vector3d meanOver(double t0, double t1) const
  {
    if (t0 >= start_s + duration_s)
      return to;
    const double fraction = (fractionIntegral(t1) - fractionIntegral(t0)) / (t1 - t0);
    return from + (to - from) * fraction;
  }

  void restart(const Eigen::Vector3d& target, double t, const ScannerLimits& limits)
  {
    from = valueAt(t);
    to = target;
    start_s = t;
    duration_s = coilRampTime_s(to - from, limits);
  }
};

// The lumen around the sphere from a local frame at the last closest point.
struct LumenGeometry
{
  double abscissa_m = 0.0;
  Eigen::Vector3d foot_m = Eigen::Vector3d::Zero();   // centre-line point
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX(); // unit (to second order)
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero(); // centre − foot
  double squaredDeviation_m2 = 0.0;
  double vesselRadius_m = 1.0;
};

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
  requireNonNegative(tracking.noise_m, "tracking.noise_m");
  requireNonNegative(tracking.latency_s, "tracking.latency_s");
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
  requireNonNegative(errorToForceMass_kg, "errorToForceMass_kg");
  requirePositive(frameRefreshDistance_m, "frameRefreshDistance_m");
  requirePositive(flowTableStep_s, "flowTableStep_s");
  requirePositive(womersleyTableStep_s, "womersleyTableStep_s");
  if (trajectoryDecimation < 0) {
    throw std::invalid_argument("NavigationOptions::trajectoryDecimation must be >= 0");
  }
}

std::string terminationReasonName(TerminationReason reason)
{
  switch (reason) {
    case TerminationReason::ReachedTarget:
      return "reached-target";
    case TerminationReason::TimeLimit:
      return "time-limit";
    case TerminationReason::FellBehind:
      return "fell-behind";
    case TerminationReason::SetpointStalled:
      return "setpoint-stalled";
    case TerminationReason::NonFinite:
      return "non-finite";
  }
  throw std::invalid_argument("terminationReasonName: invalid TerminationReason value");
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
  std::vector<double> radii;
  for (double s : path.nodeAbscissas_m())
    radii.push_back(path.radius_m(s));
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  PlantOperatingPoint point;
  point.vesselRadius_m = radii[radii.size() / 2];
  const double meanSpeed = std::abs(options.flow.waveform.meanFlowRate_m3_per_s()) /
                           (kPi * point.vesselRadius_m * point.vesselRadius_m);
  const double centreSpeed =
    options.flow.profile == RadialProfileKind::Plug ? meanSpeed : 2.0 * meanSpeed;
  const DragModel drag = DragModel::fromParameters(parameters);
  const double blood =
    (options.flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0) * centreSpeed *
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

NavigationSimulator::NavigationSimulator(const PathInterpolant& path,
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
    throw std::invalid_argument("NavigationSimulator: the path carries no lumen radius");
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

double NavigationSimulator::corridorRadius_m(double abscissa_m) const
{
  if (options_.corridorRadius_m)
    return options_.corridorRadius_m(abscissa_m);
  return path_.radius_m(abscissa_m) - parameters_.sphere.radius_m - options_.safetyMargin_m;
}

SpeedSetpoint NavigationSimulator::speedSetpointAt(double abscissa_m) const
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

// ---------------------------------------------------------------------------
// One run: all the mutable state, allocated up front.

class NavigationRun
{
public:
  NavigationRun(const NavigationSimulator& simulator, std::uint64_t seed);
  NavigationResult execute();

private:
  // Local frame at the closest point of a position (searched from a hint),
  // or at a given abscissa.
  void refreshFrame(const Eigen::Vector3d& position_m, double hintAbscissa_m);
  void refreshFrameAt(double abscissa_m);
  LumenGeometry geometryAt(const Eigen::Vector3d& position_m) const;
  void updateGeometry(); // geometry_ of state_, refreshing the frame when needed
  double corridorRadiusAt(const LumenGeometry& g) const
  {
    return customCorridor_ ? frameCorridor_m_ : g.vesselRadius_m - sphereRadius_m_ - margin_m_;
  }
  double dragRadius(double vesselRadius_m) const
  {
    return std::max(vesselRadius_m, sphereRadius_m_ / kMaxDragRadiusRatio);
  }

  // Flow.
  // Table over [t0_s, end_s] (a sample period, or the rest of it when the
  // sphere has moved across the Womersley profile).
  void buildFlowTable(double t0_s, double end_s, const LumenGeometry& g);
  // The table's quantity (Q, or Womersley's Φ corrected to the sphere's x =
  // ρ/R) and its time derivative at t_s, by cubic Hermite interpolation.
  void tableFlow(double t_s, double x, double& speed, double& acceleration) const;
  LocalFlow steadyFlow(const LumenGeometry& g) const;
  // Pulsatile blood at one radial position and vessel radius, at any time of
  // the current table: what the RK4 stages of one step sample.
  struct PulsatileFlowAt
  {
    const NavigationRun* run = nullptr;
    double shape = 0.0; // radial shape factor [1/m²]: u = shape · table value
    double x = 0.0;     // ρ/R (Womersley's radial correction)
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    double wallRadius_m = 1.0;
    bool acceleration = true;
    LocalFlow operator()(double t_s) const;
  };
  PulsatileFlowAt pulsatileFlow(const LumenGeometry& g) const;
  LocalFlow physicsFlow(const LumenGeometry& g, double t_s) const; // steady or table
  Eigen::Vector3d exactBloodVelocity(double rho_m,
                                     double vesselRadius_m,
                                     const Eigen::Vector3d& tangent,
                                     double t_s) const;

  void physicsStep(long n);
  void controllerSample(long n);
  void recordTrajectoryPoint(double t_s);
  void finish(TerminationReason reason, const std::string& message);

  Eigen::Vector3d measuredPositionAt(long n);

  const NavigationSimulator& sim_;
  const PathInterpolant& path_;
  const ModelParameters& p_;
  const NavigationOptions& o_;
  const RadialVelocityProfile& profile_;
  SphereDynamics dynamics_;
  PidController controller_;
  DragModel drag_;
  GaussianSource noise_;

  double dt_s_ = 0.0;
  double samplePeriod_s_ = 0.0;
  double length_m_ = 0.0;
  double sphereRadius_m_ = 0.0;
  double margin_m_ = 0.0;
  double flowSign_ = 1.0;
  double moment_A_m2_ = 0.0;
  bool customCorridor_ = false;
  bool steady_ = true;
  bool womersley_ = false;
  double steadyFlow_m3_per_s_ = 0.0;
  long maxSteps_ = 0;

  // State.
  SphereState state_;
  LumenGeometry geometry_;
  CoilRamp coils_;
  Eigen::Vector3d pendingCommand_ = Eigen::Vector3d::Zero();
  bool hasPendingCommand_ = false;
  bool inContact_ = false;
  bool outsideCorridor_ = false;
  bool done_ = false;

  // Frame.
  double frameAbscissa_m_ = 0.0;
  Eigen::Vector3d framePoint_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d frameTangent_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d frameCurvature_per_m_ = Eigen::Vector3d::Zero(); // r''(s)
  Eigen::Vector3d frameThird_per_m2_ = Eigen::Vector3d::Zero();    // r'''(s)
  double frameNodeBelow_m_ = 0.0;                                  // the frame's pchip piece
  double frameNodeAbove_m_ = 0.0;
  double frameRadius_m_ = 1.0;
  double frameRadiusSlope_ = 0.0;
  double frameCorridor_m_ = 0.0;

  // Flow table: nodes t0 + j h, j = 0..N; cubic Hermite in time.
  double tableStart_s_ = 0.0;
  double tableStep_s_ = 0.0;
  int tableIntervals_ = 0;
  int maxTableIntervals_ = 0;
  double tableNominalStep_s_ = 1e-3;
  double tableEnd_s_ = 0.0;
  std::vector<double> tableValue_;       // Q [m³/s], or Womersley Φ at x0 [m³/s]
  std::vector<double> tableDerivative_;  // dQ/dt or ∂Φ/∂t
  std::vector<double> tableRadialSlope_; // Womersley ∂Φ/∂x at x0
  double womersleyX0_ = 0.0;
  double womersleyRadius_m_ = 0.0;
  std::vector<std::complex<double>> womersleyShape_;      // B_n F(Γ_n, x0)
  std::vector<std::complex<double>> womersleyShapeSlope_; // B_n ∂F/∂x(Γ_n, x0)

  // Tracking.
  std::vector<Eigen::Vector3d> history_; // true positions of the last steps, a ring
  std::size_t historyHead_ = 0;          // slot of the latest step
  double latencySteps_ = 0.0;
  Eigen::Vector3d initialPosition_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previousMeasured_m_ = Eigen::Vector3d::Zero();
  double measurementHint_m_ = 0.0;

  // Setpoint.
  double setpointAbscissa_m_ = 0.0;
  SpeedSetpoint setpointSpeed_;
  double waiting_s_ = 0.0;

  // Statistics.
  double sumSquaredDeviation_ = 0.0;
  double maxSquaredDeviation_ = 0.0;
  long saturatedUpdates_ = 0;
  long slewLimitedUpdates_ = 0;
  std::vector<char> recentSaturation_; // ring over the last stallTimeout_s
  long recentSaturated_ = 0;

  NavigationResult result_;
};

NavigationRun::NavigationRun(const NavigationSimulator& simulator, std::uint64_t seed)
  : sim_(simulator), path_(simulator.path_), p_(simulator.parameters_), o_(simulator.options_),
    profile_(simulator.profile_), dynamics_(simulator.parameters_),
    controller_(simulator.controllerConfig_),
    drag_(DragModel::fromParameters(simulator.parameters_)), noise_(seed)
{
  dt_s_ = p_.timing.integrationStep_s;
  samplePeriod_s_ = p_.timing.samplePeriod_s;
  length_m_ = path_.length_m();
  sphereRadius_m_ = p_.sphere.radius_m;
  margin_m_ = o_.safetyMargin_m;
  flowSign_ = o_.flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0;
  moment_A_m2_ = p_.propulsionMoment_A_m2();
  customCorridor_ = static_cast<bool>(o_.corridorRadius_m);
  steady_ = profile_.waveform().isSteady();
  // With steady flow the Womersley profile is Poiseuille's.
  womersley_ = !steady_ && profile_.kind() == RadialProfileKind::Womersley;
  steadyFlow_m3_per_s_ = steady_ ? profile_.waveform().flowRate_m3_per_s(0.0) : 0.0;
  maxSteps_ = static_cast<long>(std::ceil(o_.timeLimit_s / dt_s_ - 1e-9));

  if (!steady_) {
    tableNominalStep_s_ = womersley_ ? o_.womersleyTableStep_s : o_.flowTableStep_s;
    maxTableIntervals_ =
      std::max(1, static_cast<int>(std::ceil(samplePeriod_s_ / tableNominalStep_s_ - 1e-9)));
    tableValue_.assign(maxTableIntervals_ + 1, 0.0);
    tableDerivative_.assign(maxTableIntervals_ + 1, 0.0);
    if (womersley_) {
      tableRadialSlope_.assign(maxTableIntervals_ + 1, 0.0);
      const std::size_t harmonics = profile_.fourierSeries().coefficients_m3_per_s.size();
      womersleyShape_.assign(harmonics, 0.0);
      womersleyShapeSlope_.assign(harmonics, 0.0);
    }
  }

  latencySteps_ = o_.tracking.latency_s / dt_s_;
  history_.assign(static_cast<std::size_t>(std::ceil(latencySteps_)) + 2, Eigen::Vector3d::Zero());

  const long window = std::max<long>(1, std::lround(o_.stallTimeout_s / samplePeriod_s_));
  recentSaturation_.assign(static_cast<std::size_t>(window), 0);

  // Reserve for the time limit or the transit at the start's setpoint speed,
  // whichever is shorter (at most 60 s): a generous time limit should not
  // reserve (and page in) tens of megabytes per run; beyond the reserve the
  // vectors grow amortised.
  double expected_s = std::min(o_.timeLimit_s, 60.0);
  const double startSpeed = simulator.speedSetpointAt(0.0).speed_m_per_s;
  if (startSpeed > 0.0)
    expected_s = std::min(expected_s, 1.5 * length_m_ / startSpeed + 1.0);
  const double expectedSteps = expected_s / dt_s_ + 2.0;
  result_.samples.reserve(
    static_cast<std::size_t>(expectedSteps / simulator.stepsPerSample_ + 2.0));
  if (o_.trajectoryDecimation > 0) {
    result_.trajectory.reserve(
      static_cast<std::size_t>(expectedSteps / o_.trajectoryDecimation + 2.0));
  }
}

void NavigationRun::refreshFrame(const Eigen::Vector3d& position_m, double hintAbscissa_m)
{
  const double hint = std::clamp(hintAbscissa_m, 0.0, length_m_);
  refreshFrameAt(path_.closestPoint(position_m, hint).abscissa_m);
}

void NavigationRun::refreshFrameAt(double abscissa_m)
{
  const CurveDerivatives d = path_.derivatives(abscissa_m);
  frameAbscissa_m_ = abscissa_m;
  framePoint_m_ = d.position;
  frameTangent_ = d.first.normalized();
  frameCurvature_per_m_ = d.second;
  frameThird_per_m2_ = d.third;
  // The frame is good inside its pchip piece only: r'' jumps at the nodes.
  const std::vector<double>& nodes = path_.nodeAbscissas_m();
  const auto above = std::upper_bound(nodes.begin(), nodes.end(), abscissa_m);
  frameNodeAbove_m_ = above == nodes.end() ? length_m_ : *above;
  frameNodeBelow_m_ = above == nodes.begin() ? 0.0 : *(above - 1);
  frameRadius_m_ = path_.radius_m(abscissa_m);
  frameRadiusSlope_ = path_.radiusSlope(abscissa_m);
  if (customCorridor_)
    frameCorridor_m_ = o_.corridorRadius_m(abscissa_m);
}

LumenGeometry NavigationRun::geometryAt(const Eigen::Vector3d& position_m) const
{
  // Closest point of the osculating parabola c + T Δs + ½ r'' Δs²: one Newton
  // step from Δs = 0 gives Δs = T·d / (1 − r''·d), exact to first order in
  // Δs; beyond the path's ends the centre line continues straight.
  const Eigen::Vector3d d = position_m - framePoint_m_;
  const double along = frameTangent_.dot(d);
  const double bend = std::min(0.5, frameCurvature_per_m_.dot(d)); // keep 1 − b ≥ ½
  const double ds = along / (1.0 - bend);
  const double curved = std::clamp(frameAbscissa_m_ + ds, 0.0, length_m_) - frameAbscissa_m_;

  LumenGeometry g;
  g.abscissa_m = frameAbscissa_m_ + ds;
  // Taylor to third order within the pchip piece: with r''' the tangent stays
  // right to ~1e-7 rad over a 50 µm frame (without it, ~1e-4 rad).
  const double c2 = 0.5 * curved * curved;
  g.foot_m = framePoint_m_ + ds * frameTangent_ + c2 * frameCurvature_per_m_ +
             (c2 * curved / 3.0) * frameThird_per_m2_;
  // Unit to second order as it stands: T·r'' = 0 and T·r''' = −|r''|² on a
  // curve parameterised by arc length, so |T + r''Δs + ½r'''Δs²|² = 1 + O(Δs³).
  g.tangent = frameTangent_ + curved * frameCurvature_per_m_ + c2 * frameThird_per_m2_;
  g.offset_m = position_m - g.foot_m;
  g.squaredDeviation_m2 = g.offset_m.squaredNorm();
  g.vesselRadius_m = std::max(frameRadius_m_ + frameRadiusSlope_ * curved, 1e-9);
  return g;
}

void NavigationRun::updateGeometry()
{
  geometry_ = geometryAt(state_.position_m);
  const double target = std::clamp(geometry_.abscissa_m, 0.0, length_m_);
  if (std::abs(target - frameAbscissa_m_) > o_.frameRefreshDistance_m ||
      target < frameNodeBelow_m_ || target > frameNodeAbove_m_) {
    // The frame's own estimate of the closest point is good to ~nm here, so
    // no closest-point search: re-expand at it (samples re-anchor exactly).
    refreshFrameAt(target);
    geometry_ = geometryAt(state_.position_m);
  }
}

void NavigationRun::buildFlowTable(double t0_s, double end_s, const LumenGeometry& g)
{
  if (steady_)
    return;
  const double span = std::max(end_s - t0_s, dt_s_);
  tableIntervals_ = std::clamp(
    static_cast<int>(std::ceil(span / tableNominalStep_s_ - 1e-9)), 1, maxTableIntervals_);
  tableStart_s_ = t0_s;
  tableEnd_s_ = t0_s + span;
  tableStep_s_ = span / tableIntervals_;
  const double offset = o_.flow.timeOffset_s;
  if (!womersley_) {
    const FlowWaveform& waveform = profile_.waveform();
    for (int j = 0; j <= tableIntervals_; ++j) {
      const double t = t0_s + j * tableStep_s_ + offset;
      tableValue_[j] = waveform.flowRate_m3_per_s(t);
      tableDerivative_[j] = waveform.flowRateDerivative_m3_per_s2(t);
    }
    return;
  }

  // Womersley at the sphere's x0 = ρ/R: the Bessel terms once per table,
  // then only phasors per node.
  const FlowFourierSeries& series = profile_.fourierSeries();
  const double radius = g.vesselRadius_m;
  const double x0 = std::min(std::sqrt(g.squaredDeviation_m2) / radius, 1.0 - 2.0 * kWomersleyDx);
  womersleyX0_ = x0;
  womersleyRadius_m_ = radius;
  const double omega = series.angularFrequency_rad_per_s;
  const double nu = p_.blood.viscosity_Pa_s / p_.blood.density_kg_per_m3;
  const double alpha1 = radius * std::sqrt(std::abs(omega) / nu);
  const std::size_t harmonics = series.coefficients_m3_per_s.size();
  const double below = std::abs(x0 - kWomersleyDx); // F is even in x
  for (std::size_t n = 1; n < harmonics; ++n) {
    const double alpha = alpha1 * std::sqrt(double(n));
    const std::complex<double> b = series.coefficients_m3_per_s[n];
    womersleyShape_[n] = b * WomersleyProfile::rayShapeFunction(alpha, x0);
    womersleyShapeSlope_[n] = b *
                              (WomersleyProfile::rayShapeFunction(alpha, x0 + kWomersleyDx) -
                               WomersleyProfile::rayShapeFunction(alpha, below)) /
                              (2.0 * kWomersleyDx);
  }
  const double b0 = series.coefficients_m3_per_s[0].real();
  const int nodes = tableIntervals_ + 1;
  std::fill_n(tableValue_.begin(), nodes, 2.0 * b0 * (1.0 - x0 * x0));
  std::fill_n(tableDerivative_.begin(), nodes, 0.0);
  std::fill_n(tableRadialSlope_.begin(), nodes, -4.0 * b0 * x0);
  // Harmonic by harmonic, the phasor e^{inω t_j} rotated from node to node in
  // real arithmetic; four interleaved rotations (j mod 4, each by e^{4inωh})
  // so that the multiply chains do not serialise the loop. The phasors of
  // harmonic n come from harmonic n − 1 by one more rotation.
  const std::complex<double> start1 = std::polar(1.0, omega * (t0_s + offset));
  const std::complex<double> rotation1 = std::polar(1.0, omega * tableStep_s_);
  std::complex<double> start = 1.0, rotation = 1.0;
  for (std::size_t n = 1; n < harmonics; ++n) {
    start *= start1;
    rotation *= rotation1;
    const double cr = womersleyShape_[n].real(), ci = womersleyShape_[n].imag();
    const double sr = womersleyShapeSlope_[n].real(), si = womersleyShapeSlope_[n].imag();
    const double nw = double(n) * omega;
    double zr[4], zi[4];
    std::complex<double> z = start;
    for (int k = 0; k < 4; ++k) {
      zr[k] = z.real();
      zi[k] = z.imag();
      z *= rotation;
    }
    const std::complex<double> rotation4 = (rotation * rotation) * (rotation * rotation);
    const double rr = rotation4.real(), ri = rotation4.imag();
    for (int j0 = 0; j0 < nodes; j0 += 4) {
      for (int k = 0; k < 4 && j0 + k < nodes; ++k) {
        const int j = j0 + k;
        tableValue_[j] += cr * zr[k] - ci * zi[k];
        tableDerivative_[j] -= nw * (cr * zi[k] + ci * zr[k]); // Re(i n ω B F z)
        tableRadialSlope_[j] += sr * zr[k] - si * zi[k];
        const double r = zr[k] * rr - zi[k] * ri;
        zi[k] = zr[k] * ri + zi[k] * rr;
        zr[k] = r;
      }
    }
  }
}

inline void NavigationRun::tableFlow(double t_s, double x, double& value, double& rate) const
{
  const double u = (t_s - tableStart_s_) / tableStep_s_;
  const int j = std::clamp(static_cast<int>(u), 0, tableIntervals_ - 1);
  const double tau = u - j;
  const double h = tableStep_s_;
  const double a = tableValue_[j], b = tableValue_[j + 1];
  const double da = tableDerivative_[j], db = tableDerivative_[j + 1];
  const double t2 = tau * tau, t3 = t2 * tau;
  value = (2 * t3 - 3 * t2 + 1) * a + (t3 - 2 * t2 + tau) * h * da + (3 * t2 - 2 * t3) * b +
          (t3 - t2) * h * db;
  rate = (6 * t2 - 6 * tau) * (a - b) / h + (3 * t2 - 4 * tau + 1) * da + (3 * t2 - 2 * tau) * db;
  if (womersley_) {
    const double slope = (1.0 - tau) * tableRadialSlope_[j] + tau * tableRadialSlope_[j + 1];
    value += (x - womersleyX0_) * slope;
  }
}

LocalFlow NavigationRun::steadyFlow(const LumenGeometry& g) const
{
  const double radius = g.vesselRadius_m;
  const double mean = steadyFlow_m3_per_s_ / (kPi * radius * radius);
  double speed = mean;
  if (profile_.kind() != RadialProfileKind::Plug) {
    const double x2 = g.squaredDeviation_m2 / (radius * radius);
    speed = x2 < 1.0 ? 2.0 * mean * (1.0 - x2) : 0.0;
  }
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = (flowSign_ * speed) * g.tangent;
  flow.vesselRadius_m = dragRadius(radius);
  return flow;
}

Eigen::Vector3d NavigationRun::exactBloodVelocity(double rho_m,
                                                  double vesselRadius_m,
                                                  const Eigen::Vector3d& tangent,
                                                  double t_s) const
{
  const double speed =
    profile_.axialVelocity_m_per_s(rho_m, vesselRadius_m, t_s + o_.flow.timeOffset_s);
  return (flowSign_ * speed) * tangent;
}

NavigationRun::PulsatileFlowAt NavigationRun::pulsatileFlow(const LumenGeometry& g) const
{
  PulsatileFlowAt f;
  f.run = this;
  const double radius = g.vesselRadius_m;
  const double inverseArea = 1.0 / (kPi * radius * radius);
  const double x2 = g.squaredDeviation_m2 / (radius * radius);
  f.shape = inverseArea; // plug
  if (womersley_) {
    f.x = std::sqrt(x2);
    f.shape = f.x < 1.0 ? inverseArea : 0.0;
  } else if (profile_.kind() == RadialProfileKind::Poiseuille) {
    f.shape = x2 < 1.0 ? 2.0 * inverseArea * (1.0 - x2) : 0.0;
  }
  f.direction = flowSign_ * g.tangent;
  f.wallRadius_m = dragRadius(radius);
  f.acceleration = o_.fluidAcceleration;
  return f;
}

inline LocalFlow NavigationRun::PulsatileFlowAt::operator()(double t_s) const
{
  double value = 0.0, rate = 0.0;
  run->tableFlow(t_s, x, value, rate);
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = (shape * value) * direction;
  if (acceleration)
    flow.bloodAcceleration_m_per_s2 = (shape * rate) * direction;
  flow.vesselRadius_m = wallRadius_m;
  return flow;
}

LocalFlow NavigationRun::physicsFlow(const LumenGeometry& g, double t_s) const
{
  return steady_ ? steadyFlow(g) : pulsatileFlow(g)(t_s);
}

void NavigationRun::physicsStep(long n)
{
  const double t0 = n * dt_s_;
  const Eigen::Vector3d gradient = coils_.meanOver(t0, t0 + dt_s_);
  // The lumen (flow direction and radial position) at the step's predicted
  // midpoint: second order in dt, where the step's start would leave a
  // first-order lag of the flow's direction in bends.
  const LumenGeometry mid = geometryAt(state_.position_m + (0.5 * dt_s_) * state_.velocity_m_per_s);
  if (steady_) {
    state_ = dynamics_.step(state_, gradient, steadyFlow(mid), dt_s_);
  } else {
    // Space frozen at the step's midpoint, time along the RK4 stages.
    if (womersley_ && (std::abs(std::sqrt(mid.squaredDeviation_m2) / mid.vesselRadius_m -
                                womersleyX0_) > kWomersleyMaxDx ||
                       std::abs(mid.vesselRadius_m - womersleyRadius_m_) >
                         kWomersleyMaxRadiusChange * womersleyRadius_m_)) {
      buildFlowTable(t0, tableEnd_s_, mid); // the sphere moved across the profile
    }
    const PulsatileFlowAt flowAt = pulsatileFlow(mid);
    state_ = dynamics_.step(
      state_, gradient, [&](const Eigen::Vector3d&, double t) { return flowAt(t); }, dt_s_);
  }
  state_.time_s = (n + 1) * dt_s_; // counted, not accumulated

  if (!state_.position_m.allFinite() || !state_.velocity_m_per_s.allFinite()) {
    return; // execute() stops the run
  }
  updateGeometry();

  // Wall: the centre stays within R − r_s; inelastic, frictionless contact.
  const double wallLimit = std::max(geometry_.vesselRadius_m - sphereRadius_m_, 0.0);
  const bool contact = geometry_.squaredDeviation_m2 > wallLimit * wallLimit;
  if (contact) {
    const double rho = std::sqrt(geometry_.squaredDeviation_m2);
    const Eigen::Vector3d normal = geometry_.offset_m / rho;
    state_.position_m = geometry_.foot_m + wallLimit * normal;
    const double outward = state_.velocity_m_per_s.dot(normal);
    if (outward > 0.0)
      state_.velocity_m_per_s -= outward * normal;
    geometry_.offset_m = wallLimit * normal;
    geometry_.squaredDeviation_m2 = wallLimit * wallLimit;
    if (!inContact_)
      ++result_.summary.wallContacts;
    result_.summary.wallContactTime_s += dt_s_;
  }
  inContact_ = contact;

  const double corridor = corridorRadiusAt(geometry_);
  const bool outside = !(corridor > 0.0) || geometry_.squaredDeviation_m2 > corridor * corridor;
  NavigationSummary& summary = result_.summary;
  if (outside) {
    if (!outsideCorridor_) {
      ++summary.corridorViolations;
      if (!summary.firstViolationTime_s) {
        summary.firstViolationTime_s = state_.time_s;
        summary.firstViolationAbscissa_m = geometry_.abscissa_m;
      }
    }
    summary.timeOutsideCorridor_s += dt_s_;
  }
  outsideCorridor_ = outside;

  sumSquaredDeviation_ += geometry_.squaredDeviation_m2;
  maxSquaredDeviation_ = std::max(maxSquaredDeviation_, geometry_.squaredDeviation_m2);
  if (latencySteps_ > 0.0) {
    if (++historyHead_ == history_.size())
      historyHead_ = 0;
    history_[historyHead_] = state_.position_m; // step n + 1 ≡ historyHead_ (mod size)
  }
}

Eigen::Vector3d NavigationRun::measuredPositionAt(long n)
{
  Eigen::Vector3d position = state_.position_m;
  if (latencySteps_ > 0.0) {
    const double q = double(n) - latencySteps_;
    if (q <= 0.0) {
      position = initialPosition_m_;
    } else {
      const long i0 = static_cast<long>(std::floor(q));
      const double fraction = q - double(i0);
      const std::size_t size = history_.size();
      const Eigen::Vector3d& a = history_[static_cast<std::size_t>(i0) % size];
      const Eigen::Vector3d& b = history_[static_cast<std::size_t>(i0 + 1) % size];
      position = a + fraction * (b - a);
    }
  }
  if (o_.tracking.noise_m > 0.0) {
    const double sigma = o_.tracking.noise_m;
    const double nx = noise_.next();
    const double ny = noise_.next();
    const double nz = noise_.next();
    position += sigma * Eigen::Vector3d(nx, ny, nz);
  }
  return position;
}

void NavigationRun::controllerSample(long n)
{
  const double t = n * dt_s_;
  NavigationSummary& summary = result_.summary;

  // What the controller knows: the measured position and its projection.
  const Eigen::Vector3d measured = measuredPositionAt(n);
  const Eigen::Vector3d measuredVelocity =
    n == 0 ? state_.velocity_m_per_s
           : Eigen::Vector3d((measured - previousMeasured_m_) / samplePeriod_s_);
  previousMeasured_m_ = measured;
  const ClosestPathPoint seen = path_.closestPoint(measured, measurementHint_m_);
  measurementHint_m_ = seen.abscissa_m;
  const CurveDerivatives atSeen = path_.derivatives(seen.abscissa_m);
  const Eigen::Vector3d seenTangent = atSeen.first.normalized();
  const Eigen::Vector3d seenOffset = measured - atSeen.position;
  const double seenAlong = seenTangent.dot(seenOffset);
  // Beyond the ends the projection continues along the end tangent.
  const bool atEnd = seen.abscissa_m <= 0.0 || seen.abscissa_m >= length_m_;
  const double seenAbscissa = seen.abscissa_m + (atEnd ? seenAlong : 0.0);
  const double seenRadius = path_.radius_m(seen.abscissa_m);
  const double seenRho = std::min((seenOffset - seenAlong * seenTangent).norm(), seenRadius);

  // The true state at this instant, for the record (exact geometry).
  refreshFrame(state_.position_m, geometry_.abscissa_m);
  geometry_ = geometryAt(state_.position_m);
  const double trueRho = std::sqrt(geometry_.squaredDeviation_m2);

  // The command will act over the hold that starts at the next gradient
  // update tick; feed-forward and the velocity setpoint are taken where the
  // sphere is expected in the middle of that hold (measurement age + delay to
  // the tick + half the hold), so that a held force neither lags the turning
  // tangent in a bend nor the changing flow.
  double ahead_s = 0.0;
  double holdStart_s = t;
  double holdDuration_s = 0.0;
  if (o_.feedForwardLookAhead) {
    const long updateSteps = sim_.stepsPerUpdate_;
    const long tick = (n + updateSteps - 1) / updateSteps * updateSteps;
    holdStart_s = tick * dt_s_;
    holdDuration_s = p_.timing.gradientUpdatePeriod_s;
    ahead_s = o_.tracking.latency_s + (holdStart_s - t) + 0.5 * holdDuration_s;
  }
  double aheadAbscissa = seen.abscissa_m;
  Eigen::Vector3d aheadTangent = seenTangent;
  double aheadRadius = seenRadius;
  if (ahead_s > 0.0) {
    aheadAbscissa =
      std::clamp(seenAbscissa + ahead_s * setpointSpeed_.speed_m_per_s, 0.0, length_m_);
    aheadTangent = path_.derivatives(aheadAbscissa).first.normalized();
    aheadRadius = path_.radius_m(aheadAbscissa);
  }

  ControllerInput input;
  input.measuredPosition_m = measured;
  input.measuredVelocity_m_per_s = measuredVelocity;
  input.setpointPosition_m =
    atSeen.position + (setpointAbscissa_m_ - seen.abscissa_m) * seenTangent;
  input.setpointVelocity_m_per_s = setpointSpeed_.speed_m_per_s * aheadTangent;
  const double aheadRho = std::min(seenRho, aheadRadius);
  if (holdDuration_s > 0.0 && !steady_) {
    // Mean blood speed over the hold (Simpson, 4 intervals): in drag-dominated
    // motion the sphere's displacement over a hold is ∫u dt plus the slip the
    // held force keeps, so the mean, not the instantaneous value, is what the
    // held force must answer.
    static constexpr double kWeights[5] = { 1.0, 4.0, 2.0, 4.0, 1.0 };
    double mean = 0.0;
    for (int i = 0; i < 5; ++i) {
      const double ti = holdStart_s + 0.25 * i * holdDuration_s + o_.flow.timeOffset_s;
      mean += kWeights[i] * profile_.axialVelocity_m_per_s(aheadRho, aheadRadius, ti);
    }
    input.bloodVelocity_m_per_s = (flowSign_ * mean / 12.0) * aheadTangent;
  } else {
    input.bloodVelocity_m_per_s = exactBloodVelocity(aheadRho, aheadRadius, aheadTangent, t);
  }
  input.vesselRadius_m = dragRadius(aheadRadius);
  const ControllerOutput out = controller_.update(input);
  pendingCommand_ = out.gradient_T_per_m;
  hasPendingCommand_ = true;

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

  NavigationSample row;
  row.time_s = t;
  row.abscissa_m = geometry_.abscissa_m;
  row.position_m = state_.position_m;
  row.measuredPosition_m = measured;
  row.velocity_m_per_s = state_.velocity_m_per_s;
  row.speed_m_per_s = state_.velocity_m_per_s.dot(geometry_.tangent);
  row.setpointAbscissa_m = setpointAbscissa_m_;
  row.setpointSpeed_m_per_s = setpointSpeed_.speed_m_per_s;
  const Eigen::Vector3d blood = exactBloodVelocity(
    std::min(trueRho, geometry_.vesselRadius_m), geometry_.vesselRadius_m, geometry_.tangent, t);
  row.bloodSpeed_m_per_s = blood.dot(geometry_.tangent);
  row.deviation_m = trueRho;
  row.vesselRadius_m = geometry_.vesselRadius_m;
  row.corridorRadius_m = corridorRadiusAt(geometry_);
  row.curvature_per_m = sim_.curvature_.curvature_per_m(geometry_.abscissa_m);
  row.flowRate_m3_per_s = profile_.flowRate_m3_per_s(t + o_.flow.timeOffset_s);
  row.gradient_T_per_m = out.gradient_T_per_m;
  row.magneticForce_N = moment_A_m2_ * out.gradient_T_per_m;
  const double rowWall_m = dragRadius(geometry_.vesselRadius_m);
  const Eigen::Vector3d slip = state_.velocity_m_per_s - flowLagFactor(drag_, rowWall_m) * blood;
  row.dragForce_N = dragForce_N(drag_, slip, rowWall_m);
  row.reynolds = reynoldsNumber(drag_, slip.norm());
  row.insideCorridor = !outsideCorridor_;
  row.saturated = out.saturated;
  row.wallContact = inContact_;
  result_.samples.push_back(row);

  buildFlowTable(t, t + samplePeriod_s_, geometry_);

  // Termination by the setpoint.
  const double lag = setpointAbscissa_m_ - geometry_.abscissa_m;
  if (lag > o_.fallBehindDistance_m) {
    finish(TerminationReason::FellBehind,
           "fell behind: " + millimetres(lag) + " behind the setpoint at t = " + seconds(t));
    return;
  }
  if (setpointSpeed_.speed_m_per_s <= 0.0 &&
      setpointAbscissa_m_ < length_m_ - o_.targetTolerance_m) {
    finish(TerminationReason::SetpointStalled,
           "the speed setpoint is zero at s = " + millimetres(setpointAbscissa_m_) +
             " (corridor radius " + millimetres(sim_.corridorRadius_m(setpointAbscissa_m_)) +
             "): the corridor closes there");
    return;
  }

  // Advance the setpoint to the next sample (midpoint rule), waiting for the sphere.
  const double h = samplePeriod_s_;
  const double start = setpointAbscissa_m_;
  const double mid = std::min(length_m_, start + 0.5 * h * setpointSpeed_.speed_m_per_s);
  const double advanced = std::min(length_m_, start + h * sim_.speedSetpointAt(mid).speed_m_per_s);
  const double leash = seenAbscissa + o_.maxSetpointLead_m;
  double next = advanced;
  if (advanced > leash) {
    next = std::max(start, leash);
    waiting_s_ += h;
  } else {
    waiting_s_ = 0.0;
  }
  if (next != start) {
    setpointAbscissa_m_ = next;
    setpointSpeed_ = sim_.speedSetpointAt(next);
  }
  if (waiting_s_ >= o_.stallTimeout_s - 1e-9 * h) {
    finish(TerminationReason::FellBehind,
           "fell behind: the setpoint waited " + seconds(waiting_s_) + " for the sphere, " +
             millimetres(lag) + " behind it at s = " + millimetres(geometry_.abscissa_m));
  }
}

void NavigationRun::recordTrajectoryPoint(double t_s)
{
  // The blood as the physics sees it (the flow table, not the exact profile:
  // a Womersley evaluation per point would cost more than the steps between).
  const LumenGeometry& g = geometry_;
  const double rho = std::sqrt(g.squaredDeviation_m2);
  const Eigen::Vector3d blood = physicsFlow(g, t_s).bloodVelocity_m_per_s;
  TrajectoryPoint point;
  point.time_s = t_s;
  point.position_m = state_.position_m;
  point.velocity_m_per_s = state_.velocity_m_per_s;
  point.abscissa_m = g.abscissa_m;
  point.deviation_m = rho;
  point.gradient_T_per_m = coils_.valueAt(t_s);
  point.magneticForce_N = moment_A_m2_ * point.gradient_T_per_m;
  const double wall_m = dragRadius(g.vesselRadius_m);
  const Eigen::Vector3d slip = state_.velocity_m_per_s - flowLagFactor(drag_, wall_m) * blood;
  point.dragForce_N = dragForce_N(drag_, slip, wall_m);
  point.reynolds = reynoldsNumber(drag_, slip.norm());
  point.insideCorridor = !outsideCorridor_;
  result_.trajectory.push_back(point);
}

void NavigationRun::finish(TerminationReason reason, const std::string& message)
{
  done_ = true;
  NavigationSummary& summary = result_.summary;
  summary.termination = reason;
  summary.reachedTarget = reason == TerminationReason::ReachedTarget;
  summary.message = message;
}

NavigationResult NavigationRun::execute()
{
  NavigationSummary& summary = result_.summary;
  summary.pathLength_m = length_m_;

  const CurveDerivatives start = path_.derivatives(0.0);
  initialPosition_m_ = start.position + o_.initialOffset_m;
  state_.position_m = initialPosition_m_;
  state_.velocity_m_per_s = o_.initialSpeed_m_per_s * start.first.normalized();
  state_.time_s = 0.0;
  refreshFrame(state_.position_m, 0.0);
  geometry_ = geometryAt(state_.position_m);
  // A start outside the lumen is put on its wall.
  const double wallLimit = std::max(geometry_.vesselRadius_m - sphereRadius_m_, 0.0);
  if (geometry_.squaredDeviation_m2 > wallLimit * wallLimit) {
    const double rho = std::sqrt(geometry_.squaredDeviation_m2);
    state_.position_m = geometry_.foot_m + wallLimit * geometry_.offset_m / rho;
    initialPosition_m_ = state_.position_m;
    geometry_ = geometryAt(state_.position_m);
  }
  std::fill(history_.begin(), history_.end(), initialPosition_m_);
  measurementHint_m_ = 0.0;
  setpointAbscissa_m_ = 0.0;
  setpointSpeed_ = sim_.speedSetpointAt(0.0);
  controller_.reset();
  coils_ = CoilRamp();

  const long stepsPerSample = sim_.stepsPerSample_;
  const long stepsPerUpdate = sim_.stepsPerUpdate_;
  const int decimation = o_.trajectoryDecimation;
  // Count-downs instead of n % period: an integer division per test would
  // cost more than the rest of the loop's bookkeeping.
  long toSample = 0, toUpdate = 0, toPoint = 0;
  std::string failure;
  long n = 0;
  for (;;) {
    if (n >= maxSteps_) {
      std::string message = "time limit " + seconds(o_.timeLimit_s) +
                            " reached at s = " + millimetres(geometry_.abscissa_m) + " of " +
                            millimetres(length_m_);
      finish(TerminationReason::TimeLimit, message);
      break;
    }
    const double t = n * dt_s_;
    if (toSample == 0) {
      toSample = stepsPerSample;
      controllerSample(n);
      if (done_)
        break;
    }
    if (decimation > 0 && toPoint == 0) {
      toPoint = decimation;
      recordTrajectoryPoint(t);
    }
    if (n == 0 && hasPendingCommand_ && o_.coilsStartAtFirstCommand) {
      coils_.from = coils_.to = pendingCommand_; // energised before the release
      hasPendingCommand_ = false;
    }
    if (toUpdate == 0) {
      toUpdate = stepsPerUpdate;
      if (hasPendingCommand_) {
        coils_.restart(pendingCommand_, t, p_.scanner);
        hasPendingCommand_ = false;
      }
    }
    --toSample;
    --toUpdate;
    --toPoint;
    try {
      physicsStep(n);
    } catch (const std::invalid_argument& error) {
      // The drag law rejects a non-finite slip before the state shows it.
      failure = std::string(": ") + error.what();
      state_.velocity_m_per_s.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    ++n;
    if (!state_.position_m.allFinite() || !state_.velocity_m_per_s.allFinite()) {
      finish(TerminationReason::NonFinite,
             "the sphere's state became non-finite at t = " + seconds(n * dt_s_) + failure);
      break;
    }
    if (geometry_.abscissa_m >= length_m_ - o_.targetTolerance_m) {
      summary.transitTime_s = n * dt_s_;
      finish(TerminationReason::ReachedTarget, "reached the target after " + seconds(n * dt_s_));
      break;
    }
  }
  summary.physicsSteps = static_cast<std::size_t>(n);
  summary.simulatedTime_s = n * dt_s_;
  if (decimation > 0 && summary.termination != TerminationReason::NonFinite &&
      (result_.trajectory.empty() || result_.trajectory.back().time_s < summary.simulatedTime_s))
    recordTrajectoryPoint(summary.simulatedTime_s);

  summary.finalAbscissa_m = geometry_.abscissa_m;
  summary.finalLag_m = setpointAbscissa_m_ - geometry_.abscissa_m;
  if (n > 0) {
    summary.maxDeviation_m = std::sqrt(maxSquaredDeviation_);
    summary.rmsDeviation_m = std::sqrt(sumSquaredDeviation_ / double(n));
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

// ---------------------------------------------------------------------------

NavigationResult NavigationSimulator::run() const
{
  return run(options_.tracking.seed);
}

NavigationResult NavigationSimulator::run(std::uint64_t seed) const
{
  NavigationRun run(*this, seed);
  return run.execute();
}

NavigationResult simulateNavigation(const PathInterpolant& path,
                                    const ModelParameters& parameters,
                                    const NavigationOptions& options)
{
  return NavigationSimulator(path, parameters, options).run();
}

} // namespace mrnav
