#pragma once

// The plant of the navigation loop: the sphere in the vessel, moved by the
// coils' gradient, the blood and the wall (NavigationSimulator.h has the
// model: geometry, flow tables, wall contact). It knows nothing of the
// controller: the offline simulator steps it in-process on a simulated clock;
// the scanner simulator steps it behind its OpenIGTLink server on the wall
// clock. Either way one physics step is step(n, mean gradient over the step).

#include "Drag.h"
#include "PlantMismatch.h"
#include "SphereDynamics.h"

#include <Eigen/Core>

#include <complex>
#include <limits>
#include <vector>

namespace mrnav {

class NavigationModel;
class PathInterpolant;
class RadialVelocityProfile;
struct ModelParameters;
struct NavigationOptions;

/// The lumen around the sphere, from a local frame at the last closest point.
struct LumenGeometry
{
  double abscissa_m = 0.0;
  Eigen::Vector3d foot_m = Eigen::Vector3d::Zero();   ///< centre-line point
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX(); ///< unit (to second order)
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero(); ///< centre − foot
  double squaredDeviation_m2 = 0.0;
  /// The clearance to the nearest wall (contact, corridor, the drag's wall).
  double vesselRadius_m = 1.0;
  /// The lumen's area-equivalent radius: the mean flow and its profile.
  double flowRadius_m = 1.0;
  /// The share of the run's flow through this lumen, signed along the path
  /// (PathInterpolant::flowShare): 1 on a path of one vessel.
  double flowShare = 1.0;
};

/// The distance from isocentre the gradient non-linearity K is quoted at [m].
constexpr double kNonlinearityRadius_m = 0.2;

/// The film under a sphere sliding on the wall, as a share of its radius
/// (the roughness of the endothelium and the sphere, about 1 % of 0.3 mm).
constexpr double kContactGapShare = 0.01;

/// Goldman, Cox & Brenner (1967): a sphere translating parallel to a wall
/// at a gap δ ≪ a is resisted by 6πμa v (−(8/15) ln(δ/a) + 0.9588): 3.41
/// times Stokes at δ = a/100.
double lubricationFactor(double gapShare);

class Plant
{
public:
  /// The model must outlive the plant. Its sphere, drag and flow are the
  /// model's changed by `mismatch` (PlantMismatch.h); the corridor is the
  /// model's.
  explicit Plant(const NavigationModel& model);
  Plant(const NavigationModel& model, const PlantMismatch& mismatch);

  /// Puts the sphere at position_m with velocity_m_per_s at t = 0; a start
  /// outside the lumen is put on its wall. Returns where the sphere starts.
  Eigen::Vector3d reset(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_per_s);

  /// Physics step n → n + 1 under the coils' mean gradient over the step.
  /// The state may turn non-finite (the caller stops); the drag law throws
  /// std::invalid_argument on a non-finite slip.
  void step(long n, const Eigen::Vector3d& meanGradient_T_per_m);

  /// At a controller sample: the exact closest point of the true position
  /// (for the record), then the flow table for the coming sample period.
  void anchorExact();
  void prepareFlow(double t_s);

  const SphereState& state() const { return state_; }
  const LumenGeometry& geometry() const { return geometry_; }
  bool inContact() const { return inContact_; }
  int wallContacts() const { return wallContacts_; }
  double wallContactTime_s() const { return wallContactTime_s_; }

  /// R_GC where the sphere is (the corridor of the model, sampled at the frame).
  double corridorRadius_m() const;
  /// The wall radius the drag's wall factor sees (capped near plugging).
  double dragRadius(double vesselRadius_m) const;
  /// The blood as the physics steps see it now (steady, or the flow table).
  LocalFlow physicsFlow(double t_s) const { return physicsFlow(geometry_, t_s); }
  /// The drag the plant steps with (its viscosity follows the shear rate at
  /// each sample for shear-thinning blood).
  const DragModel& drag() const { return drag_; }
  /// The blood's exact velocity as this plant has it (the model's radial
  /// profile with the mismatch's amplitude and phase), for the records.
  Eigen::Vector3d exactBloodVelocity(double rho_m,
                                     double flowRadius_m,
                                     const Eigen::Vector3d& tangent,
                                     double t_s) const;

private:
  void refreshFrame(const Eigen::Vector3d& position_m, double hintAbscissa_m);
  void refreshFrameAt(double abscissa_m);
  LumenGeometry geometryAt(const Eigen::Vector3d& position_m) const;
  void updateGeometry(); // geometry_ of state_, refreshing the frame when needed
  double corridorRadiusAt(const LumenGeometry& g) const;
  Eigen::Vector3d bendAt(const LumenGeometry& g) const; // κ n at g's abscissa

  // Flow table over [t0_s, end_s] (a sample period, or the rest of it when
  // the sphere has moved across the Womersley profile).
  void buildFlowTable(double t0_s, double end_s, const LumenGeometry& g);
  // The table's quantity (Q, or Womersley's Φ corrected to the sphere's x =
  // ρ/R) and its time derivative at t_s, by cubic Hermite interpolation.
  void tableFlow(double t_s, double x, double& speed, double& acceleration) const;
  LocalFlow steadyFlow(const LumenGeometry& g) const;
  LocalFlow steadyFlow(const LumenGeometry& g, double dragRadius_m) const;
  // Pulsatile blood at one radial position and vessel radius, at any time of
  // the current table: what the RK4 stages of one step sample.
  struct PulsatileFlowAt
  {
    const Plant* plant = nullptr;
    double shape = 0.0; // radial shape factor [1/m²]: u = shape · table value
    double x = 0.0;     // ρ/R (Womersley's radial correction)
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    double wallRadius_m = 1.0;
    bool acceleration = true;
    bool convective = false;
    Eigen::Vector3d bend = Eigen::Vector3d::Zero(); // κ n of the frame [1/m]
    LocalFlow operator()(double t_s) const;
  };
  PulsatileFlowAt pulsatileFlow(const LumenGeometry& g) const;
  PulsatileFlowAt pulsatileFlow(const LumenGeometry& g, double dragRadius_m) const;
  LocalFlow physicsFlow(const LumenGeometry& g, double t_s) const; // steady or table
  // The RK4 step of state_ in the flow at the step's midpoint lumen.
  void advanceSteady(const LumenGeometry& mid,
                     double dragRadius_m,
                     const Eigen::Vector3d& gradient);
  // A sphere on the wall: lubrication drag and Coulomb friction over the
  // step, the wall's normal impulse of the step per unit mass `pressed`.
  void slideOnWall(const Eigen::Vector3d& normal, double pressed_m_per_s);
  // Shear-thinning blood: the drag's viscosity for the shear rate the
  // sphere sees now (BloodRheology.h), held until the next sample.
  void followShearRate(double t_s);
  void advancePulsatile(const LumenGeometry& mid,
                        double dragRadius_m,
                        const Eigen::Vector3d& gradient);

  const NavigationModel& model_;
  const PathInterpolant& path_;
  const ModelParameters& p_;
  const NavigationOptions& o_;
  const RadialVelocityProfile& profile_;
  ModelParameters plantParameters_; // the model's with the mismatch
  SphereDynamics dynamics_;
  DragModel drag_;
  double viscosityScale_ = 1.0; // the mismatch's drag on the blood's viscosity

  double dt_s_ = 0.0;
  double samplePeriod_s_ = 0.0;
  double length_m_ = 0.0;
  double sphereRadius_m_ = 0.0;
  double margin_m_ = 0.0;
  double flowSign_ = 1.0;
  bool customCorridor_ = false;
  bool steady_ = true;
  bool womersley_ = false;
  double steadyFlow_m3_per_s_ = 0.0;
  double gradientScale_ = 1.0;          // the coils' gradient over the commanded one
  double flowScale_ = 1.0;              // the plant's blood velocity over the model's
  double flowPhase_s_ = 0.0;            // the plant's cardiac phase ahead of the model's
  double corridorSphereRadius_m_ = 0.0; // the plan's sphere: the corridor's

  // What the dynamics carry from step to step (the drag's wall terms and
  // expansion), and the drag radius of the last lumen radius (constant along
  // a vessel of constant radius: computed once there).
  SphereDynamics::Carry carry_;
  double lastVesselRadius_m_ = std::numeric_limits<double>::quiet_NaN();
  double lastDragRadius_m_ = 0.0;

  // State.
  SphereState state_;
  LumenGeometry geometry_;
  bool inContact_ = false;
  int wallContacts_ = 0;
  double wallContactTime_s_ = 0.0;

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
  double frameFlowRadius_m_ = 1.0;
  double frameFlowRadiusSlope_ = 0.0;
  double frameFlowShare_ = 1.0;
  double frameFlowShareSlope_ = 0.0;
  double frameCorridor_m_ = 0.0;
  double nonlinearity_ = 0.0;          // the coils' K (ScannerOperation::gradientNonlinearity)
  std::optional<double> wallFriction_; // sliding contact (DragParameters::wallFriction)
  double lubrication_ = 1.0;           // lubricationFactor(kContactGapShare)
  Eigen::Vector3d isocentre_m_ = Eigen::Vector3d::Zero();
  bool convective_ = false;                                   // the blood's u²κ n
  Eigen::Vector3d frameBend_per_m_ = Eigen::Vector3d::Zero(); // κ n from the C² fit
  Eigen::Vector3d frameBendSlope_per_m2_ = Eigen::Vector3d::Zero();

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
};

} // namespace mrnav
