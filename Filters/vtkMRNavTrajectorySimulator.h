/**
 * @class vtkMRNavTrajectorySimulator
 * @brief Closed-loop navigation of the sphere along a centerline: PID with
 * feed-forward drag compensation, sphere dynamics, blood flow, vessel wall.
 *
 * Input 0: a centerline (patient mm) with the lumen radius point array
 * (MaximumInscribedSphereRadius); the first point is the injection site.
 * Optional input 1: a flow waveform table (columns Time in s and Flow in
 * ml/s, as vtkMRNavFlowWaveformReader gives) used when FlowProfile is TABLE.
 *
 * Output 0: the simulated path (the dense physics trajectory, decimated) as a
 * polyline with point data Time (s), Velocity (mm/s), Deviation (mm),
 * Gradient (mT/m), MagneticForce and DragForce (µN), Reynolds and
 * InsideCorridor; field data with the summary (ReachedTarget, TransitTime,
 * MaxDeviation, RmsDeviation, CorridorViolations, FirstViolationTime and
 * -Abscissa, WallContacts, MaxAbsGradient per axis, MaxGradientNorm,
 * SaturationFraction, Termination). Output 1: the time series, one row per
 * controller sample, with the columns of timeseries.csv (CLI.md). Both
 * carry, besides the summary, MaxPathCurvature (1/mm), MinVesselRadius and
 * MinCorridorRadius (mm) and what the run was made with as
 * "Parameter.<key>" values (report.json's inputs).
 *
 * The output is time-aware: its time steps are the controller samples, and
 * at a time t output 0 is the path travelled until t (the whole path when no
 * time is asked for), so ParaView's animation plays the run; the time series
 * is always the whole run.
 *
 * The physics is the core's NavigationSimulator (SI); this filter converts
 * mm, mT/m, ml/s and µN at its boundary. Choices that the presets make
 * (drag law, wall effect, gravity, setpoint form) follow the preset unless
 * overridden.
 */
#ifndef vtkMRNavTrajectorySimulator_h
#define vtkMRNavTrajectorySimulator_h

#include "MRNavFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>

class vtkFieldData;
class vtkTable;
namespace mrnav {
struct EnsembleOptions;
class FlowWaveform;
struct ModelParameters;
struct NavigationOptions;
class PathInterpolant;
class NavigationModel;
}

class MRNAVFILTERS_EXPORT vtkMRNavTrajectorySimulator : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavTrajectorySimulator* New();
  vtkTypeMacro(vtkMRNavTrajectorySimulator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PresetType
  {
    PAPER = 0,
    PHYSICAL = 1
  };
  enum FlowProfileType
  {
    CONSTANT = 0,
    NORMAL = 1,
    HIGH = 2,
    TABLE = 3
  };
  enum RadialProfileType
  {
    PLUG = 0,
    POISEUILLE = 1,
    WOMERSLEY = 2
  };
  /// How position and velocity are estimated from the tracked positions
  /// (mrnav::TrackingFilter).
  enum TrackingFilterType
  {
    TRACKING_NONE = 0,  ///< finite difference: the measurement, its difference over Tp
    TRACKING_KALMAN = 1 ///< constant-velocity Kalman filter
  };
  /// For choices the preset makes: -1 follows the preset.
  enum
  {
    FROM_PRESET = -1
  };

  vtkSetClampMacro(Preset, int, PAPER, PHYSICAL);
  vtkGetMacro(Preset, int);

  /// Sphere radius (mm), magnetisation (A/m) and density (kg/m³).
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  vtkSetMacro(Magnetisation, double);
  vtkGetMacro(Magnetisation, double);
  vtkSetMacro(SphereDensity, double);
  vtkGetMacro(SphereDensity, double);
  /// Blood density (kg/m³; 0: the preset's) and viscosity (mPa·s).
  vtkSetMacro(BloodDensity, double);
  vtkGetMacro(BloodDensity, double);
  vtkSetMacro(BloodViscosity, double);
  vtkGetMacro(BloodViscosity, double);
  /// The simulated blood: 0 Newtonian, 1 shear-thinning (Carreau–Yasuda,
  /// the drag's viscosity following the shear rate at the sphere; the
  /// controller plans with BloodViscosity).
  vtkSetClampMacro(BloodModel, int, 0, 1);
  vtkGetMacro(BloodModel, int);

  vtkSetClampMacro(FlowProfile, int, CONSTANT, TABLE);
  vtkGetMacro(FlowProfile, int);
  /// Constant flow, or the mean of a pulsatile one, ml/s.
  vtkSetMacro(FlowRate, double);
  vtkGetMacro(FlowRate, double);
  /// Heart rate (bpm) of the pulsatile profiles; 0: 70 (normal) or 120 (high).
  vtkSetMacro(HeartRate, double);
  vtkGetMacro(HeartRate, double);
  /// Period of a table flow, s. 0 when the samples close it (the last one
  /// repeats the first); else longer than their span, for files that list
  /// one period without repeating its first sample (e.g. SimVascular's).
  vtkSetMacro(FlowPeriod, double);
  vtkGetMacro(FlowPeriod, double);
  /// 1: blood flows from the injection site towards the target; 0: against.
  vtkSetMacro(FlowWithTravel, bool);
  vtkGetMacro(FlowWithTravel, bool);
  vtkSetClampMacro(RadialProfile, int, PLUG, WOMERSLEY);
  vtkGetMacro(RadialProfile, int);

  /// Position sample period Tp, gradient update period and physics step, s.
  vtkSetMacro(SamplePeriod, double);
  vtkGetMacro(SamplePeriod, double);
  vtkSetMacro(UpdatePeriod, double);
  vtkGetMacro(UpdatePeriod, double);
  vtkSetMacro(IntegrationStep, double);
  vtkGetMacro(IntegrationStep, double);

  /// Where the gains come from: -1 the preset (paper: printed, physical:
  /// designed for the plant, GainDesign.h), 0 the printed Kp, Ki, Kd, Kr
  /// below, 1 designed for the plant (Kp, Ki, Kd, Kr are then ignored).
  vtkSetClampMacro(GainDesign, int, FROM_PRESET, 1);
  vtkGetMacro(GainDesign, int);
  /// The paper's gains (units of PidController.h: 1/s, 1/s², 1, 1/s).
  vtkSetMacro(Kp, double);
  vtkGetMacro(Kp, double);
  vtkSetMacro(Ki, double);
  vtkGetMacro(Ki, double);
  vtkSetMacro(Kd, double);
  vtkGetMacro(Kd, double);
  vtkSetMacro(Kr, double);
  vtkGetMacro(Kr, double);

  /// Setpoint V(s): V0 (mm/s), K0 (1/mm), R0 (mm); form -1 preset, 0 the
  /// paper's additive form, 1 the capped product form.
  vtkSetMacro(BaseSpeed, double);
  vtkGetMacro(BaseSpeed, double);
  vtkSetMacro(CurvatureScale, double);
  vtkGetMacro(CurvatureScale, double);
  vtkSetMacro(ClearanceScale, double);
  vtkGetMacro(ClearanceScale, double);
  vtkSetClampMacro(SetpointForm, int, FROM_PRESET, 1);
  vtkGetMacro(SetpointForm, int);

  /// Drag law -1 preset, 0 paper (Cd 0.47), 1 Stokes, 2 Schiller–Naumann;
  /// wall effect and gravity -1 preset, 0 off, 1 on.
  vtkSetClampMacro(DragLaw, int, FROM_PRESET, 2);
  vtkGetMacro(DragLaw, int);
  vtkSetClampMacro(WallEffect, int, FROM_PRESET, 1);
  vtkGetMacro(WallEffect, int);
  /// Coulomb friction coefficient of a sphere sliding on the wall, with the
  /// lubrication drag of the film under it; 0: frictionless contact.
  vtkSetClampMacro(WallFriction, double, 0.0, 2.0);
  vtkGetMacro(WallFriction, double);
  vtkSetClampMacro(Gravity, int, FROM_PRESET, 1);
  vtkGetMacro(Gravity, int);
  /// Direction of gravity in patient LPS; (0, 0, 0), the default, takes it
  /// from the patient position (scanner +y, down: +P for a supine patient).
  vtkSetVector3Macro(GravityDirection, double);
  vtkGetVector3Macro(GravityDirection, double);
  /// How the patient lies: 0 HFS, 1 HFP, 2 FFS, 3 FFP, 4 HFDL, 5 HFDR,
  /// 6 FFDL, 7 FFDR (mrnav::PatientPosition). Recorded as the field data
  /// string PatientPosition, with which MRNav Gradient Waveform turns the
  /// commands (patient LPS here) into the scanner's axes.
  vtkSetClampMacro(PatientPosition, int, 0, 7);
  vtkGetMacro(PatientPosition, int);
  /// B0 (T): the sphere is saturated only above μ0·Ms/3 (0.82 T for the
  /// default); below, its magnetisation is 3·B0/μ0.
  vtkSetMacro(B0, double);
  vtkGetMacro(B0, double);
  /// Fraction of each interleave period in which the propulsion gradients
  /// are on (the rest images the sphere), in (0, 1]: the plant is pushed in
  /// those windows only, the command is divided by it. 1: continuous
  /// propulsion, tracked from outside the gradients.
  vtkSetMacro(DutyCycle, double);
  vtkGetMacro(DutyCycle, double);
  /// The coils' relative gradient error at 20 cm from the isocentre (a
  /// radial model, G (1 + K r²/(20 cm)²)); the controller assumes linear
  /// coils. 0: linear.
  vtkSetMacro(GradientNonlinearity, double);
  vtkGetMacro(GradientNonlinearity, double);
  /// Where the coils' gradient is exact (mm, LPS; DICOM's origin on most
  /// scanners).
  vtkSetVector3Macro(Isocentre, double);
  vtkGetVector3Macro(Isocentre, double);
  /// The interleave period (s): a propulsion window, then an imaging window.
  vtkSetMacro(InterleavePeriod, double);
  vtkGetMacro(InterleavePeriod, double);
  /// The least share of each interleave period kept for imaging when the
  /// duty cycle is below 1.
  vtkSetMacro(MinimumImagingFraction, double);
  vtkGetMacro(MinimumImagingFraction, double);
  /// The sphere starts this far (mm, LPS) from the path's first point.
  vtkSetVector3Macro(StartOffset, double);
  vtkGetVector3Macro(StartOffset, double);
  /// Width (mm) of the C² fit that curvature is taken from (the setpoint's
  /// slow-down, the time series, the report); 0: automatic (CurvatureFit.h).
  vtkSetMacro(CurvatureWidth, double);
  vtkGetMacro(CurvatureWidth, double);
  /// When the plan is not safe, search for the smallest single change that
  /// makes it safe (G_max, sphere radius, Tp, flow rate, duty cycle, observer gain) by
  /// re-running the simulation, and record it as Suggestion* field data.
  vtkSetMacro(SuggestChanges, bool);
  vtkGetMacro(SuggestChanges, bool);
  vtkBooleanMacro(SuggestChanges, bool);

  /// The disturbance observer's gain per sample in [0, 1] (0: off): the
  /// velocity the controller's prediction does not explain, low-passed, is
  /// answered by the force that cancels it (NavigationOptions).
  vtkSetClampMacro(DisturbanceObserverGain, double, 0.0, 1.0);
  vtkGetMacro(DisturbanceObserverGain, double);

  /// What the plant knows and the controller does not (mrnav::PlantMismatch):
  /// "magnetisation=-3%,flow-phase=0.05"; "" or "none": the nominal plant.
  vtkSetStdStringFromCharMacro(Mismatch);
  vtkGetCharFromStdStringMacro(Mismatch);
  /// Plant members the plan is judged over besides its nominal run
  /// (mrnav::judgeEnsemble); 0: the nominal run alone.
  vtkSetClampMacro(EnsembleMembers, int, 0, 100000);
  vtkGetMacro(EnsembleMembers, int);
  /// The members' uncertainty set, "NAME=SPREAD,..." over PHYSICS.md's set;
  /// "": that set.
  vtkSetStdStringFromCharMacro(Uncertainty);
  vtkGetCharFromStdStringMacro(Uncertainty);
  /// One share of the members, those k with k mod EnsembleShares =
  /// EnsembleShare (an MPI rank's: `mrnav plan --np N`): they are judged and
  /// listed in the field data (EnsembleMember...), with no verdict; 1: all.
  vtkSetClampMacro(EnsembleShare, int, 0, 100000);
  vtkGetMacro(EnsembleShare, int);
  vtkSetClampMacro(EnsembleShares, int, 1, 100000);
  vtkGetMacro(EnsembleShares, int);
  /// Threads the members run on; 0: every core (several MPI ranks on one
  /// machine share its cores).
  vtkSetClampMacro(EnsembleThreads, int, 0, 1024);
  vtkGetMacro(EnsembleThreads, int);
  /// Every member's judgement made elsewhere (the ranks' shares merged), as
  /// JSON [{"member", "succeeded", "max_deviation_mm", "at_mm", "reason",
  /// "mismatch" (optional: checked against this ensemble's plant)}]:
  /// summarised into the verdict instead of running the members here.
  /// "": the members run here.
  vtkSetStdStringFromCharMacro(EnsembleOutcomes);
  vtkGetCharFromStdStringMacro(EnsembleOutcomes);

  /// Scanner: G_max (mT/m) and slew limit (T/m/s).
  vtkSetMacro(MaximumGradient, double);
  vtkGetMacro(MaximumGradient, double);
  vtkSetMacro(MaximumSlewRate, double);
  vtkGetMacro(MaximumSlewRate, double);

  /// Coil heating: RMS of the gradient over any RmsWindow (s) at most
  /// MaximumRmsFraction of G_max. Only the search for suggestions judges with
  /// them here; give MRNav Gradient Waveform the same values.
  vtkSetMacro(MaximumRmsFraction, double);
  vtkGetMacro(MaximumRmsFraction, double);
  vtkSetMacro(RmsWindow, double);
  vtkGetMacro(RmsWindow, double);

  /// Corridor: safety margin (mm) kept from the wall beyond the sphere.
  vtkSetMacro(SafetyMargin, double);
  vtkGetMacro(SafetyMargin, double);

  /// Tracking: noise sigma per axis (mm), latency (s), random seed.
  vtkSetMacro(TrackingNoise, double);
  vtkGetMacro(TrackingNoise, double);
  vtkSetMacro(TrackingLatency, double);
  vtkGetMacro(TrackingLatency, double);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  /// Tracker: TRACKING_NONE (finite difference, the default) or
  /// TRACKING_KALMAN; the Kalman filter's process noise sigma_a (mm/s²,
  /// default 20 = 0.02 m/s²) and measurement noise sigma_m (mm; 0, the
  /// default: TrackingNoise, but at least 0.05 mm).
  vtkSetClampMacro(TrackingFilter, int, TRACKING_NONE, TRACKING_KALMAN);
  vtkGetMacro(TrackingFilter, int);
  vtkSetMacro(KalmanProcessNoise, double);
  vtkGetMacro(KalmanProcessNoise, double);
  vtkSetMacro(KalmanMeasurementNoise, double);
  vtkGetMacro(KalmanMeasurementNoise, double);
  /// Kalman filter: the magnetic force's relative error it allows for, one
  /// sigma, % (0: the force model is trusted).
  vtkSetMacro(KalmanForceUncertainty, double);
  vtkGetMacro(KalmanForceUncertainty, double);
  /// Simulated time at most, s.
  vtkSetMacro(TimeLimit, double);
  vtkGetMacro(TimeLimit, double);
  /// Which polyline of the input to follow.
  vtkSetMacro(PathIndex, int);
  vtkGetMacro(PathIndex, int);

  vtkSetStdStringFromCharMacro(RadiusArrayName);
  vtkGetCharFromStdStringMacro(RadiusArrayName);
  /// Point array with the corridor radius (mm), as MRNav Corridor Tube makes
  /// it. When the input has it, it is the corridor simulated (and the tube's
  /// sphere radius must be this one); without it the corridor is
  /// R − SphereRadius − SafetyMargin.
  vtkSetStdStringFromCharMacro(CorridorRadiusArrayName);
  vtkGetCharFromStdStringMacro(CorridorRadiusArrayName);
  /// Point array of the lumen's area-equivalent radius (mm) the flow's mean
  /// and profile use; absent or "": the flow uses the radius array.
  vtkSetStdStringFromCharMacro(FlowRadiusArrayName);
  vtkGetCharFromStdStringMacro(FlowRadiusArrayName);

  const char* GetLastErrorMessage() const { return this->LastErrorMessage.c_str(); }
  /// The enumerations' values, names and labels, a line
  /// "Property<TAB>value<TAB>name<TAB>label" per entry (NamedValues.h).
  const char* GetEnumerationTable() const { return this->EnumerationTable.c_str(); }

#ifndef __VTK_WRAP__
  /// The model of the last update's run (the path with its corridor, the
  /// parameters with the gravity direction and designed gains applied, the
  /// options), for the navigator to fly (vtkMRNavNavigation); null before an
  /// update or when the run failed (the output's field data says why). The
  /// pointer keeps the model and its path alive.
  std::shared_ptr<const mrnav::NavigationModel> GetNavigationModel() const;
#endif

protected:
  vtkMRNavTrajectorySimulator();
  ~vtkMRNavTrajectorySimulator() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMRNavTrajectorySimulator(const vtkMRNavTrajectorySimulator&) = delete;
  void operator=(const vtkMRNavTrajectorySimulator&) = delete;

  struct Run;
  struct PathSamples;
  /// The run for these inputs and settings: the last one if none changed.
  std::shared_ptr<const Run> Simulate(vtkPolyData* input, vtkTable* flowTable);
  /// The polyline PathIndex with its radii; the corridor's safety margin
  /// (the tube's when the input comes from MRNav Corridor Tube) into
  /// safetyMargin_mm.
  PathSamples ReadPath(vtkPolyData* input, double& safetyMargin_mm) const;
  /// The settings as the core's model parameters, in SI, validated.
  mrnav::ModelParameters CoreParameters() const;
  /// The blood flow of FlowProfile; input 1's table for TABLE.
  mrnav::FlowWaveform CoreFlow(vtkTable* flowTable) const;
  mrnav::NavigationOptions CoreOptions(vtkTable* flowTable,
                                       const mrnav::PathInterpolant& path,
                                       const PathSamples& samples,
                                       const mrnav::ModelParameters& parameters) const;
  /// The path's figures, the parameters, the suggestions and what the
  /// corridor and tracker were given, as field data.
  void WriteRunRecords(vtkFieldData* field, const Run& run) const;
  void AddParameterRecords(vtkFieldData* field, const mrnav::ModelParameters& parameters) const;
  /// When the run's verdict is unsafe, the smallest single changes that make
  /// it safe (mrnav::suggestChanges), into run.suggestions.
  void SearchSuggestions(Run& run,
                         const mrnav::PathInterpolant& path,
                         const mrnav::NavigationOptions& options);
  /// The ensemble of EnsembleMembers, Seed and Uncertainty.
  mrnav::EnsembleOptions EnsembleOptionsOf() const;
  /// The plan judged over EnsembleMembers plants (mrnav::judgeEnsemble),
  /// into run.robust.
  void JudgeEnsemble(Run& run,
                     const mrnav::PathInterpolant& path,
                     const mrnav::NavigationOptions& options);
  std::shared_ptr<const Run> LastRun;

  // Settings the core owns: set by the constructor from its parameter
  // structs (ModelParameters, NavigationOptions, CorridorParameters, the
  // link's and the scanner simulator's options), in this filter's units.
  int Preset;
  double SphereRadius;
  double Magnetisation;
  double SphereDensity;
  double BloodViscosity;
  int BloodModel = 0;
  double FlowRate;
  bool FlowWithTravel;
  int RadialProfile;
  double SamplePeriod;
  double UpdatePeriod;
  double IntegrationStep;
  double Kp;
  double Ki;
  double Kd;
  double Kr;
  double BaseSpeed;
  double CurvatureScale;
  double ClearanceScale;
  int PatientPosition;
  double B0;
  double DutyCycle;
  double InterleavePeriod;
  double GradientNonlinearity;
  double Isocentre[3];
  double MinimumImagingFraction;
  double StartOffset[3];
  double CurvatureWidth;
  double MaximumGradient;
  double MaximumSlewRate;
  double MaximumRmsFraction;
  double RmsWindow;
  double SafetyMargin;
  double TrackingNoise;
  double TrackingLatency;
  int Seed;
  int TrackingFilter;
  double KalmanProcessNoise;
  double KalmanMeasurementNoise;
  double KalmanForceUncertainty;
  double TimeLimit;

  // Settings of this filter alone.
  double BloodDensity = 0.0; ///< 0: the preset's
  int FlowProfile = CONSTANT;
  double HeartRate = 0.0;  ///< 0: the profile's
  double FlowPeriod = 0.0; ///< 0: the table closes its period
  int GainDesign = FROM_PRESET;
  int SetpointForm = FROM_PRESET;
  int DragLaw = FROM_PRESET;
  int WallEffect = FROM_PRESET;
  double WallFriction = 0.0;
  int Gravity = FROM_PRESET;
  double GravityDirection[3] = { 0.0, 0.0, 0.0 }; ///< zero: from the patient position
  bool SuggestChanges = false;
  std::string Mismatch;
  double DisturbanceObserverGain;
  int EnsembleMembers;
  std::string Uncertainty;
  int EnsembleShare;
  int EnsembleShares;
  int EnsembleThreads;
  std::string EnsembleOutcomes;
  int PathIndex = 0;
  std::string RadiusArrayName = "MaximumInscribedSphereRadius";
  std::string CorridorRadiusArrayName = "CorridorRadius";
  std::string FlowRadiusArrayName = "EquivalentRadius";
  std::string EnumerationTable;
  std::string LastErrorMessage;
};

#endif
