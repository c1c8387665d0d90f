#pragma once

// Every tunable number of the navigation model, grouped by what it describes,
// each with its unit and default. Two presets (PHYSICS.md) fill the whole set:
//   Paper    – the originating paper's model, to reproduce its figures;
//   Physical – the corrected model (the default).
// The structs are plain data so that filters can expose each field as a
// property; validate() is the single place where bad values are rejected.

#include "NamedValues.h"
#include "PhysicalConstants.h"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace mrnav {

/// The navigated ferromagnetic sphere (permendur), magnetised by B0.
struct SphereParameters
{
  double radius_m = 0.3e-3;                ///< sphere radius r_s [m]; default 0.3 mm
  double magnetisation_A_per_m = 1.9496e6; ///< saturation magnetisation M_s [A/m]
  double density_kg_per_m3 = 8120.0;       ///< ρ_s [kg/m³]; permendur
  /// The scanner's B0 [T], which magnetises the sphere along z. A soft sphere
  /// (demagnetising factor 1/3) is saturated only when B0 ≥ μ0·M_s/3 (0.82 T
  /// for the default); below that its magnetisation is M = 3·B0/μ0.
  double b0_T = 3.0;

  /// V = 4/3 π r_s³ [m³] (1.131e-10 m³ for the default sphere).
  double volume_m3() const;
  /// The magnetisation B0 gives: min(M_s, 3·B0/μ0) [A/m].
  double effectiveMagnetisation_A_per_m() const;
  /// Magnetic moment m = M·V with that magnetisation [A·m²] (2.205e-4 A·m²
  /// for the default sphere at 3 T).
  double moment_A_m2() const;
  /// Mass ρ_s·V [kg] (9.18e-7 kg for the default sphere).
  double mass_kg() const;
};

/// How the plant's blood resists shear.
enum class BloodModel
{
  Newtonian, ///< the viscosity μ throughout
  Carreau    ///< shear-thinning (Carreau–Yasuda, BloodRheology.h) in the plant
};

struct BloodParameters
{
  double density_kg_per_m3 = 1060.0; ///< ρ_b [kg/m³]; the paper preset uses 1025
  /// Dynamic viscosity μ [Pa·s]: the Newtonian blood's, and the controller's
  /// model of shear-thinning blood.
  double viscosity_Pa_s = 3.5e-3;
  /// Carreau: the plant's drag takes the viscosity of the shear rate the
  /// sphere sees at each controller sample; the controller plans with μ.
  BloodModel model = BloodModel::Newtonian;
};

/// Drag coefficient law (see Drag.h).
enum class DragLaw
{
  Paper,          ///< constant C_d (0.47) in the quadratic law, as the paper
  Stokes,         ///< creeping flow, F = 6πμ r_s w
  SchillerNaumann ///< C_d = 24/Re (1 + 0.15 Re^0.687) below Re 1000, 0.44 above
};

struct DragParameters
{
  DragLaw law = DragLaw::SchillerNaumann;
  double paperDragCoefficient = 0.47; ///< C_d of the Paper law [1]
  bool wallEffect = true;             ///< multiply drag by the Haberman–Sayre factor
  /// Sliding contact with the wall (PHYSICS.md, "Terms still missing"): a
  /// sphere on the wall is resisted by Coulomb friction of this coefficient
  /// (0.1–0.3) and by the lubrication drag of the thin film under it.
  /// Unset: frictionless contact.
  std::optional<double> wallFriction;
};

/// IEC 60601-2-33 operating mode for peripheral nerve stimulation.
enum class PnsMode
{
  Normal,    ///< 80 % of the PNS threshold
  FirstLevel ///< 100 % of the PNS threshold
};

/// How the gradient command is held inside G_max.
enum class GradientClampMode
{
  PerAxis, ///< each axis clamped to ±G_max: each coil has its own amplifier
  Norm     ///< the vector is scaled down to |G| ≤ G_max, keeping its direction
};

struct ScannerLimits
{
  double maxGradient_T_per_m = 40e-3;       ///< G_max [T/m]; default 40 mT/m
  double maxSlewRate_T_per_m_per_s = 200.0; ///< hardware slew limit [T/m/s]
  /// Coil heating: the RMS gradient over any window of rmsWindow_s may be at
  /// most maxRmsFraction · G_max (per axis, or of |G| in norm mode). The
  /// default fraction 1 never binds below G_max; set it from the coil's
  /// datasheet.
  double maxRmsFraction = 1.0;
  double rmsWindow_s = 10.0; ///< [s]
  GradientClampMode clampMode = GradientClampMode::PerAxis;
  PnsMode pnsMode = PnsMode::Normal;
  double dbdtEvaluationRadius_m = 0.5; ///< distance from isocentre for dB/dt [m]
  double pnsRheobase_T_per_s = 20.0;   ///< hyperbolic-law rheobase r_b [T/s]
  double pnsChronaxie_s = 0.36e-3;     ///< hyperbolic-law chronaxie c [s]
};

/// Where the PID gains come from.
enum class GainDesign
{
  Printed, ///< the gains as given (the paper's, or a user's)
  Plant    ///< designed from the linearised plant of the run (GainDesign.h)
};

/// The paper's PID gains. The paper gives no units; this core reads the PID
/// sum as an acceleration command in m/s² that is multiplied by the sphere's
/// mass (see PidController.h), which fixes the units given here.
struct ControllerGains
{
  /// Plant: the simulator replaces kp, ki, kd and K_r by designPlantGains().
  GainDesign design = GainDesign::Plant;
  double kp = 2.0;                   ///< proportional gain [1/s]
  double ki = 1.0;                   ///< integral gain [1/s²]
  double kd = 0.01;                  ///< derivative gain [1]
  double positionWeight_per_s = 0.7; ///< K_r: weight of position error in e [1/s]
  /// The design found the sphere inertia-dominated: the controller feeds
  /// forward m times the setpoint's acceleration too (GainDesign.h).
  bool inertialFeedForward = false;
};

/// Which form of the velocity setpoint V(s) (see VelocitySetpoint.h).
enum class SetpointForm
{
  PaperAdditive, ///< V0/(1 + K/K0) + (R_s − R_GC)/R0 · v_R, as printed
  ProductCapped  ///< V0/(1 + K/K0) · min(1, R_GC/R0), R_GC the room for the centre
};

struct SetpointParameters
{
  SetpointForm form = SetpointForm::ProductCapped;
  double baseSpeed_m_per_s = 10e-3;    ///< V0 [m/s]; default 10 mm/s
  double curvatureScale_per_m = 100.0; ///< K0 [1/m]; default 100 1/m = 0.1 1/mm
  double clearanceScale_m = 1e-3;      ///< R0 [m]; default 1 mm
  /// Additive form only: the speed that one R0 of (R_s − R_GC) is worth [m/s].
  /// Default 1 mm/s, i.e. the paper's ratio read as millimetres per second.
  double additiveRadiusSpeed_m_per_s = 1e-3;
};

struct TimingParameters
{
  double samplePeriod_s = 0.1;         ///< T_p: position measured, PID δ [s]
  double gradientUpdatePeriod_s = 0.1; ///< gradients change this often [s]
  double integrationStep_s = 1e-4;     ///< physics step [s]
};

struct GravityParameters
{
  bool enabled = true; ///< gravity and buoyancy on (the preset decides)
  /// Gravitational acceleration in patient LPS [m/s²]; default +Y (posterior),
  /// i.e. a supine patient.
  Eigen::Vector3d acceleration_m_per_s2 =
    Eigen::Vector3d(0.0, constants::standardGravity_m_per_s2, 0.0);
};

/// How the patient lies in the bore (DICOM's Patient Position): it maps
/// patient LPS to the scanner's gradient axes (PatientFrame.h).
enum class PatientPosition
{
  HFS,  ///< head first supine (the default): scanner x, y, z = L, P, S
  HFP,  ///< head first prone
  FFS,  ///< feet first supine
  FFP,  ///< feet first prone
  HFDL, ///< head first decubitus left (left side down)
  HFDR, ///< head first decubitus right
  FFDL, ///< feet first decubitus left
  FFDR  ///< feet first decubitus right
};

/// How the scanner is operated for propulsion.
struct ScannerOperation
{
  PatientPosition patientPosition = PatientPosition::HFS;
  /// Fraction D of each interleave period in which the propulsion gradients
  /// are on; the rest, with no propulsion gradient, images the sphere. The
  /// plant sees the force switched (InterleaveGate.h); the controller plans
  /// with the mean force, D times the command's, so it divides its command
  /// by D (within G_max). D = 1: continuous propulsion, the positions from a
  /// tracker outside the gradients (no imaging windows).
  double dutyCycle = 1.0;
  /// The interleave period S [s]: a propulsion window D·S, then an imaging
  /// window (1 − D)·S. The gradient update period is a whole number of them.
  double interleavePeriod_s = 0.05;
  /// The least share of each period kept for imaging when D < 1 [1].
  double minImagingFraction = 0.1;
  /// The coils' gradient off isocentre, a simple radial model: the gradient
  /// played at x is G (1 + K |x − isocentre|² / (20 cm)²), so K is the
  /// relative error at 20 cm (PHYSICS.md: more than 10 % there). The plant
  /// has it; the controller plans with ideal coils. 0: linear coils.
  double gradientNonlinearity = 0.0;
  /// Where the coils' gradient is exact, patient LPS [m]. DICOM's patient
  /// coordinates have their origin at the isocentre on most scanners.
  Eigen::Vector3d isocentre_m = Eigen::Vector3d::Zero();

  /// Whether the propulsion is interleaved with imaging (D < 1).
  bool interleaved() const { return dutyCycle < 1.0; }
};

enum class Preset
{
  Paper,
  Physical
};

/// The complete parameter set of one run.
struct ModelParameters
{
  Preset preset = Preset::Physical; ///< recorded with every run
  SphereParameters sphere;
  BloodParameters blood;
  DragParameters drag;
  ScannerLimits scanner;
  ControllerGains gains;
  SetpointParameters setpoint;
  TimingParameters timing;
  GravityParameters gravity;
  ScannerOperation operation;
  /// Add the added (virtual) mass ½ρ_b V to the sphere's inertia. Off in both
  /// presets because PHYSICS.md does not define it; it changes the inertia by
  /// ½ρ_b/ρ_s ≈ 6.5 % and no steady force.
  bool addedMass = false;
  /// The blood's convective acceleration in bends, u²κ n towards the centre
  /// of curvature (κ n from the C² fit of the path), in the fluid term
  /// ρ_b V (1 + C_a) Du/Dt of the plant and in the controller's feed-forward
  /// (PHYSICS.md, "Terms still missing"). On in the physical preset; the
  /// paper neglects it.
  bool convectiveAcceleration = true;

  /// D·M·V: the moment that turns a gradient command into the mean force
  /// over a duty cycle [A·m²].
  double propulsionMoment_A_m2() const;

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
};

/// The full parameter set of a preset, exactly as PHYSICS.md defines it.
ModelParameters makeModelParameters(Preset preset);

// Names as used on the command line, in properties and in reports, and the
// labels of the ParaView panels (NamedValues.h).
inline constexpr NamedValue<Preset> kPresetNames[] = {
  { Preset::Paper, "paper", "paper" },
  { Preset::Physical, "physical", "physical" },
};
inline constexpr NamedValue<BloodModel> kBloodModelNames[] = {
  { BloodModel::Newtonian, "newtonian", "Newtonian" },
  { BloodModel::Carreau, "carreau", "Carreau-Yasuda" },
};
inline constexpr NamedValue<DragLaw> kDragLawNames[] = {
  { DragLaw::Paper, "paper", "paper" },
  { DragLaw::Stokes, "stokes", "Stokes" },
  { DragLaw::SchillerNaumann, "schiller-naumann", "Schiller-Naumann" },
};
inline constexpr NamedValue<SetpointForm> kSetpointFormNames[] = {
  { SetpointForm::PaperAdditive, "paper-additive", "paper additive" },
  { SetpointForm::ProductCapped, "product-capped", "product, capped" },
};
inline constexpr NamedValue<PnsMode> kPnsModeNames[] = {
  { PnsMode::Normal, "normal", "normal (80 %)" },
  { PnsMode::FirstLevel, "first-level", "first level (100 %)" },
};
inline constexpr NamedValue<GainDesign> kGainDesignNames[] = {
  { GainDesign::Printed, "printed", "printed" },
  { GainDesign::Plant, "plant", "designed for the plant" },
};

Preset parsePreset(const std::string& name); ///< "paper" | "physical"
std::string presetName(Preset preset);
DragLaw parseDragLaw(const std::string& name); ///< "paper" | "stokes" | "schiller-naumann"
std::string dragLawName(DragLaw law);
SetpointForm parseSetpointForm(const std::string& name); ///< "paper-additive" | "product-capped"
std::string setpointFormName(SetpointForm form);
PnsMode parsePnsMode(const std::string& name); ///< "normal" | "first-level"
std::string pnsModeName(PnsMode mode);
GainDesign parseGainDesign(const std::string& name); ///< "printed" | "plant"
std::string gainDesignName(GainDesign design);

} // namespace mrnav
