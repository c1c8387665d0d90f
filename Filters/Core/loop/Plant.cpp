#include "Plant.h"

#include "BloodRheology.h"
#include "NavigationModel.h"
#include "PhysicalConstants.h"

#include <algorithm>
#include <cmath>

#if defined(__GNUC__) || defined(__clang__)
#define MRNAV_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define MRNAV_NOINLINE __declspec(noinline)
#else
#define MRNAV_NOINLINE
#endif

namespace mrnav {

namespace {

constexpr double kPi = constants::pi;

// Womersley's radial derivative by central difference in x = ρ/R.
constexpr double kWomersleyDx = 1e-4;
// The cached Womersley velocity is re-tabulated when the sphere's x or the
// vessel radius moved this far from where it was tabulated.
constexpr double kWomersleyMaxDx = 0.02;
constexpr double kWomersleyMaxRadiusChange = 0.01; // relative

// The sphere and the blood as the plant has them: the model's with the
// mismatch's magnetisation, radius and (for the drag) viscosity.
ModelParameters plantParameters(ModelParameters parameters, const PlantMismatch& mismatch)
{
  mismatch.validate();
  parameters.sphere.magnetisation_A_per_m *= 1.0 + mismatch.magnetisation;
  parameters.sphere.radius_m *= 1.0 + mismatch.sphereRadius;
  parameters.blood.viscosity_Pa_s *= 1.0 + mismatch.drag;
  return parameters;
}

} // namespace

double lubricationFactor(double gapShare)
{
  return std::max(1.0, -(8.0 / 15.0) * std::log(gapShare) + 0.9588);
}

void Plant::slideOnWall(const Eigen::Vector3d& normal, double pressed_m_per_s)
{
  Eigen::Vector3d& v = state_.velocity_m_per_s;
  // Coulomb: the wall's normal impulse of the step bounds the tangential one.
  const Eigen::Vector3d sliding = v - v.dot(normal) * normal;
  const double speed = sliding.norm();
  if (speed > 0.0)
    v -= (std::min(speed, *wallFriction_ * pressed_m_per_s) / speed) * sliding;
  // Lubrication: the film adds (f − 1) times the drag to the slip along the
  // wall, taken implicitly over the step (stable for any step; after the
  // friction, so that a steady slide is F − μN = f k v exactly).
  const double wall_m = dragRadius(geometry_.vesselRadius_m);
  const LocalFlow flow = physicsFlow(geometry_, state_.time_s);
  const Eigen::Vector3d slip = v - flowLagFactor(drag_, wall_m) * flow.bloodVelocity_m_per_s;
  const Eigen::Vector3d slipAlong = slip - slip.dot(normal) * normal;
  const double k = dragPerUnitSlip_N_s_per_m(drag_, slipAlong.norm(), wall_m);
  const double film = (lubrication_ - 1.0) * k * dt_s_ / dynamics_.inertialMass_kg();
  v -= (film / (1.0 + film)) * slipAlong;
}

Plant::Plant(const NavigationModel& model) : Plant(model, model.options().plantMismatch) {}

Plant::Plant(const NavigationModel& model, const PlantMismatch& mismatch)
  : model_(model), path_(model.path()), p_(model.parameters()), o_(model.options()),
    profile_(model.profile()), plantParameters_(plantParameters(model.parameters(), mismatch)),
    dynamics_(plantParameters_), drag_(DragModel::fromParameters(plantParameters_))
{
  viscosityScale_ = 1.0 + mismatch.drag;
  gradientScale_ = 1.0 + mismatch.gradient;
  flowScale_ = 1.0 + mismatch.flowAmplitude;
  flowPhase_s_ = mismatch.flowPhase_s;
  corridorSphereRadius_m_ = p_.sphere.radius_m;
  dt_s_ = p_.timing.integrationStep_s;
  samplePeriod_s_ = p_.timing.samplePeriod_s;
  length_m_ = path_.length_m();
  sphereRadius_m_ = p_.sphere.radius_m * (1.0 + mismatch.sphereRadius);
  margin_m_ = o_.safetyMargin_m;
  flowSign_ = o_.flow.direction == FlowDirection::WithTravel ? 1.0 : -1.0;
  customCorridor_ = static_cast<bool>(o_.corridorRadius_m);
  convective_ = p_.convectiveAcceleration;
  nonlinearity_ = p_.operation.gradientNonlinearity;
  wallFriction_ = p_.drag.wallFriction;
  lubrication_ = lubricationFactor(kContactGapShare);
  isocentre_m_ = p_.operation.isocentre_m;
  steady_ = profile_.waveform().isSteady();
  // With steady flow the Womersley profile is Poiseuille's.
  womersley_ = !steady_ && profile_.kind() == RadialProfileKind::Womersley;
  steadyFlow_m3_per_s_ = steady_ ? flowScale_ * profile_.waveform().flowRate_m3_per_s(0.0) : 0.0;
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
}

Eigen::Vector3d Plant::reset(const Eigen::Vector3d& position_m,
                             const Eigen::Vector3d& velocity_m_per_s)
{
  state_.position_m = position_m;
  state_.velocity_m_per_s = velocity_m_per_s;
  state_.time_s = 0.0;
  inContact_ = false;
  wallContacts_ = 0;
  wallContactTime_s_ = 0.0;
  carry_ = SphereDynamics::Carry{}; // a run does not depend on the one before
  refreshFrame(state_.position_m, 0.0);
  geometry_ = geometryAt(state_.position_m);
  // A start outside the lumen is put on its wall.
  const double wallLimit = std::max(geometry_.vesselRadius_m - sphereRadius_m_, 0.0);
  if (geometry_.squaredDeviation_m2 > wallLimit * wallLimit) {
    const double rho = std::sqrt(geometry_.squaredDeviation_m2);
    state_.position_m = geometry_.foot_m + wallLimit * geometry_.offset_m / rho;
    geometry_ = geometryAt(state_.position_m);
  }
  return state_.position_m;
}

void Plant::anchorExact()
{
  refreshFrame(state_.position_m, geometry_.abscissa_m);
  geometry_ = geometryAt(state_.position_m);
}

void Plant::prepareFlow(double t_s)
{
  buildFlowTable(t_s, t_s + samplePeriod_s_, geometry_);
  if (p_.blood.model == BloodModel::Carreau)
    followShearRate(t_s);
}

void Plant::followShearRate(double t_s)
{
  const LumenGeometry& g = geometry_;
  const double rho = std::sqrt(g.squaredDeviation_m2);
  const double radius = g.flowRadius_m;
  const double flow =
    flowScale_ * profile_.flowRate_m3_per_s(t_s + o_.flow.timeOffset_s + flowPhase_s_);
  const double mean = std::abs(g.flowShare) * flow / (kPi * radius * radius);
  const Eigen::Vector3d blood =
    g.flowShare * exactBloodVelocity(std::min(rho, radius), radius, g.tangent, t_s);
  const double wall_m = dragRadius(g.vesselRadius_m);
  const double slip = (state_.velocity_m_per_s - flowLagFactor(drag_, wall_m) * blood).norm();
  const double shear = sphereShearRate_per_s(mean, rho, radius, sphereRadius_m_, slip);
  plantParameters_.blood.viscosity_Pa_s = viscosityScale_ * carreauYasudaViscosity_Pa_s(shear);
  dynamics_ = SphereDynamics(plantParameters_);
  drag_ = DragModel::fromParameters(plantParameters_);
  lastVesselRadius_m_ = std::numeric_limits<double>::quiet_NaN(); // the drag radius anew
}

double Plant::corridorRadius_m() const
{
  return corridorRadiusAt(geometry_);
}

double Plant::corridorRadiusAt(const LumenGeometry& g) const
{
  return customCorridor_ ? frameCorridor_m_
                         : g.vesselRadius_m - corridorSphereRadius_m_ - margin_m_;
}

Eigen::Vector3d Plant::exactBloodVelocity(double rho_m,
                                          double flowRadius_m,
                                          const Eigen::Vector3d& tangent,
                                          double t_s) const
{
  return flowScale_ * mrnav::exactBloodVelocity(
                        profile_, o_.flow, rho_m, flowRadius_m, tangent, t_s + flowPhase_s_);
}

double Plant::dragRadius(double vesselRadius_m) const
{
  return model_.dragRadius_m(vesselRadius_m);
}

void Plant::refreshFrame(const Eigen::Vector3d& position_m, double hintAbscissa_m)
{
  const double hint = std::clamp(hintAbscissa_m, 0.0, length_m_);
  refreshFrameAt(path_.closestPoint(position_m, hint).abscissa_m);
}

void Plant::refreshFrameAt(double abscissa_m)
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
  frameFlowRadius_m_ = path_.flowRadius_m(abscissa_m);
  frameFlowRadiusSlope_ = path_.flowRadiusSlope(abscissa_m);
  frameFlowShare_ = path_.flowShare(abscissa_m);
  frameFlowShareSlope_ = path_.flowShareSlope(abscissa_m);
  if (customCorridor_)
    frameCorridor_m_ = o_.corridorRadius_m(abscissa_m);
  if (convective_) {
    // Not pchip's r'': it jumps at the nodes (the path is C¹ only). Linear
    // across the frame's reach, so that the force does not step with it.
    const auto bendAt = [this](double s) -> Eigen::Vector3d {
      const double k = model_.curvature().curvature_per_m(s);
      return k > 0.0 ? Eigen::Vector3d(k * model_.curvature().frame(s).normal)
                     : Eigen::Vector3d::Zero();
    };
    const double reach = o_.frameRefreshDistance_m;
    const double ahead = std::min(abscissa_m + reach, length_m_);
    frameBend_per_m_ = bendAt(abscissa_m);
    frameBendSlope_per_m2_ =
      ahead > abscissa_m
        ? Eigen::Vector3d((bendAt(ahead) - frameBend_per_m_) / (ahead - abscissa_m))
        : Eigen::Vector3d::Zero();
  }
}

Eigen::Vector3d Plant::bendAt(const LumenGeometry& g) const
{
  return frameBend_per_m_ + (g.abscissa_m - frameAbscissa_m_) * frameBendSlope_per_m2_;
}

LumenGeometry Plant::geometryAt(const Eigen::Vector3d& position_m) const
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
  g.flowRadius_m = path_.hasFlowRadius()
                     ? std::max(frameFlowRadius_m_ + frameFlowRadiusSlope_ * curved, 1e-9)
                     : g.vesselRadius_m;
  if (path_.hasFlowShare())
    g.flowShare = frameFlowShare_ + frameFlowShareSlope_ * curved;
  return g;
}

void Plant::updateGeometry()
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

void Plant::buildFlowTable(double t0_s, double end_s, const LumenGeometry& g)
{
  if (steady_)
    return;
  const double span = std::max(end_s - t0_s, dt_s_);
  tableIntervals_ = std::clamp(
    static_cast<int>(std::ceil(span / tableNominalStep_s_ - 1e-9)), 1, maxTableIntervals_);
  tableStart_s_ = t0_s;
  tableEnd_s_ = t0_s + span;
  tableStep_s_ = span / tableIntervals_;
  const double offset = o_.flow.timeOffset_s + flowPhase_s_;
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
  const double radius = g.flowRadius_m;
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

inline void Plant::tableFlow(double t_s, double x, double& value, double& rate) const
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

LocalFlow Plant::steadyFlow(const LumenGeometry& g) const
{
  return steadyFlow(g, dragRadius(g.vesselRadius_m));
}

LocalFlow Plant::steadyFlow(const LumenGeometry& g, double dragRadius_m) const
{
  const double radius = g.flowRadius_m;
  const double mean = steadyFlow_m3_per_s_ / (kPi * radius * radius);
  double speed = mean;
  if (profile_.kind() != RadialProfileKind::Plug) {
    const double x2 = g.squaredDeviation_m2 / (radius * radius);
    speed = x2 < 1.0 ? 2.0 * mean * (1.0 - x2) : 0.0;
  }
  speed *= g.flowShare; // exact for share 1: runs on one vessel are unchanged
  LocalFlow flow;
  flow.bloodVelocity_m_per_s = (flowSign_ * speed) * g.tangent;
  if (convective_)
    flow.bloodAcceleration_m_per_s2 = (speed * speed) * bendAt(g);
  flow.vesselRadius_m = dragRadius_m;
  return flow;
}

Plant::PulsatileFlowAt Plant::pulsatileFlow(const LumenGeometry& g) const
{
  return pulsatileFlow(g, dragRadius(g.vesselRadius_m));
}

Plant::PulsatileFlowAt Plant::pulsatileFlow(const LumenGeometry& g, double dragRadius_m) const
{
  PulsatileFlowAt f;
  f.plant = this;
  const double radius = g.flowRadius_m;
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
  f.shape *= flowScale_;
  f.shape *= g.flowShare;
  f.wallRadius_m = dragRadius_m;
  f.acceleration = o_.fluidAcceleration;
  f.convective = convective_;
  f.bend = convective_ ? bendAt(g) : Eigen::Vector3d::Zero();
  return f;
}

inline LocalFlow Plant::PulsatileFlowAt::operator()(double t_s) const
{
  double value = 0.0, rate = 0.0;
  plant->tableFlow(t_s, x, value, rate);
  LocalFlow flow;
  const double speed = shape * value;
  flow.bloodVelocity_m_per_s = speed * direction;
  if (acceleration)
    flow.bloodAcceleration_m_per_s2 = (shape * rate) * direction;
  if (convective)
    flow.bloodAcceleration_m_per_s2 += (speed * speed) * bend;
  flow.vesselRadius_m = wallRadius_m;
  return flow;
}

LocalFlow Plant::physicsFlow(const LumenGeometry& g, double t_s) const
{
  return steady_ ? steadyFlow(g) : pulsatileFlow(g)(t_s);
}

// The RK4 step in functions of their own: small enough for the compiler to
// inline all of SphereDynamics::step (the four stages and the drag law) into
// them, which it does not inside the much larger Plant::step.
MRNAV_NOINLINE void Plant::advanceSteady(const LumenGeometry& mid,
                                         double dragRadius_m,
                                         const Eigen::Vector3d& gradient)
{
  state_ = dynamics_.step(state_, gradient, steadyFlow(mid, dragRadius_m), dt_s_, carry_);
}

MRNAV_NOINLINE void Plant::advancePulsatile(const LumenGeometry& mid,
                                            double dragRadius_m,
                                            const Eigen::Vector3d& gradient)
{
  // Space frozen at the step's midpoint; the stages sample three instants:
  // the step's start, middle and end.
  const PulsatileFlowAt flowAt = pulsatileFlow(mid, dragRadius_m);
  const double t0 = state_.time_s;
  state_ = dynamics_.step(
    state_, gradient, flowAt(t0), flowAt(t0 + 0.5 * dt_s_), flowAt(t0 + dt_s_), dt_s_, carry_);
}

void Plant::step(long n, const Eigen::Vector3d& command)
{
  // What the coils make of the command: the mismatch's gradient error, and
  // off isocentre the coils' non-linearity.
  Eigen::Vector3d gradient = gradientScale_ * command;
  if (nonlinearity_ != 0.0) {
    const double r2 = (state_.position_m - isocentre_m_).squaredNorm();
    gradient *= 1.0 + nonlinearity_ * r2 / (kNonlinearityRadius_m * kNonlinearityRadius_m);
  }
  const double t0 = n * dt_s_;
  // The lumen (flow direction and radial position) at the step's predicted
  // midpoint: second order in dt, where the step's start would leave a
  // first-order lag of the flow's direction in bends.
  const LumenGeometry mid = geometryAt(state_.position_m + (0.5 * dt_s_) * state_.velocity_m_per_s);
  // Along a vessel of constant radius the drag radius stays the same from
  // step to step (and so do the drag's wall terms in carry_).
  if (!(mid.vesselRadius_m == lastVesselRadius_m_)) {
    lastVesselRadius_m_ = mid.vesselRadius_m;
    lastDragRadius_m_ = dragRadius(mid.vesselRadius_m);
  }
  const double wallRadius = lastDragRadius_m_;
  if (steady_) {
    advanceSteady(mid, wallRadius, gradient);
  } else {
    if (womersley_ && (std::abs(std::sqrt(mid.squaredDeviation_m2) / mid.flowRadius_m -
                                womersleyX0_) > kWomersleyMaxDx ||
                       std::abs(mid.flowRadius_m - womersleyRadius_m_) >
                         kWomersleyMaxRadiusChange * womersleyRadius_m_)) {
      buildFlowTable(t0, tableEnd_s_, mid); // the sphere moved across the profile
    }
    advancePulsatile(mid, wallRadius, gradient);
  }
  state_.time_s = (n + 1) * dt_s_; // counted, not accumulated

  if (!state_.position_m.allFinite() || !state_.velocity_m_per_s.allFinite()) {
    return; // the loop stops the run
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
    if (wallFriction_)
      slideOnWall(normal, std::max(outward, 0.0));
    if (!inContact_)
      ++wallContacts_;
    wallContactTime_s_ += dt_s_;
  }
  inContact_ = contact;
}

} // namespace mrnav
