#include "vtkMRNavTrajectorySimulator.h"
#include "MRNavPieces.h"

#include "MRNavCenterlineFile.h"
#include "MRNavEnsembleOutcomes.h"
#include "MRNavFailure.h"
#include "MRNavFieldData.h"
#include "MRNavRobustFields.h"
#include "MRNavSuggestionFields.h"

#include "Corridor.h"
#include "Ensemble.h"
#include "FlowWaveform.h"
#include "ModelParameters.h"
#include "NavigationSimulator.h"
#include "PathInterpolant.h"
#include "PatientFrame.h"
#include "SimulatedLoop.h"
#include "Tracker.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

vtkStandardNewMacro(vtkMRNavTrajectorySimulator);

// The last run, kept so that playing the run through time (one RequestData
// per time step) does not simulate it again.
struct vtkMRNavTrajectorySimulator::Run
{
  vtkMTimeType madeFrom = 0; ///< the filter's and inputs' MTime it was made for
  std::string error;         ///< why there is no run; empty when there is one
  mrnav::ModelParameters parameters;
  mrnav::NavigationResult result;
  std::unique_ptr<const mrnav::PathInterpolant> path; ///< the model's: it refers to it
  std::unique_ptr<const mrnav::NavigationModel> model;
  double maxPathCurvature_per_mm = 0.0;
  double curvatureWidth_mm = 0.0; ///< of the C² fit curvature comes from
  double minVesselRadius_mm = 0.0;
  double minCorridorRadius_mm = 0.0;
  double safetyMargin_mm = 0.0;                 ///< the corridor's: the tube's when it made it
  double kalmanMeasurementNoise_mm = 0.0;       ///< sigma_m the Kalman filter is given
  std::optional<mrnav::EnsembleVerdict> robust; ///< when EnsembleMembers > 0
  /// The members judged (all of them, or this share's), by member.
  std::vector<mrnav::EnsembleMemberOutcome> judgedMembers;
  mrnav::UncertaintySet uncertainty;
  std::string mismatch = "none"; ///< the plan's --mismatch, as judged
  bool suggestionsSearched = false;
  std::vector<mrnav::Suggestion> suggestions; ///< empty when the plan is safe
};

namespace {

constexpr double kMillimetresPerMetre = 1e3;
constexpr double kMillilitresPerCubicMetre = 1e6;
constexpr double kMilliteslaPerTesla = 1e3;
constexpr double kMicronewtonsPerNewton = 1e6;
constexpr double kMillipascalsPerPascal = 1e3;

vtkSmartPointer<vtkDoubleArray> NamedArray(const char* name, int components = 1)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  return array;
}

// The filter's own enumerations (NamedValues.h): the flow profile, the
// choices that follow the preset unless set, and the clock.
const mrnav::NamedValue<int> kFlowProfileNames[] = {
  { vtkMRNavTrajectorySimulator::CONSTANT, "constant", "constant" },
  { vtkMRNavTrajectorySimulator::NORMAL, "normal", "normal" },
  { vtkMRNavTrajectorySimulator::HIGH, "high", "high" },
  { vtkMRNavTrajectorySimulator::TABLE, "table", "table (input 1)" },
};
const mrnav::NamedValue<int> kFromPreset[] = {
  { vtkMRNavTrajectorySimulator::FROM_PRESET, "preset", "preset" },
};
const mrnav::NamedValue<int> kOffOn[] = {
  { vtkMRNavTrajectorySimulator::FROM_PRESET, "preset", "preset" },
  { 0, "off", "off" },
  { 1, "on", "on" },
};
std::string EnumerationTable()
{
  std::string table;
  mrnav::appendEnumeration(table, "Preset", mrnav::kPresetNames);
  mrnav::appendEnumeration(table, "FlowProfile", kFlowProfileNames);
  mrnav::appendEnumeration(table, "RadialProfile", mrnav::kRadialProfileNames);
  for (const char* property : { "GainDesign", "SetpointForm", "DragLaw" }) {
    mrnav::appendEnumeration(table, property, kFromPreset);
  }
  mrnav::appendEnumeration(table, "GainDesign", mrnav::kGainDesignNames);
  mrnav::appendEnumeration(table, "SetpointForm", mrnav::kSetpointFormNames);
  mrnav::appendEnumeration(table, "DragLaw", mrnav::kDragLawNames);
  mrnav::appendEnumeration(table, "WallEffect", kOffOn);
  mrnav::appendEnumeration(table, "Gravity", kOffOn);
  mrnav::appendEnumeration(table, "PatientPosition", mrnav::kPatientPositionNames);
  mrnav::appendEnumeration(table, "TrackingFilter", mrnav::kTrackingFilterNames);
  mrnav::appendEnumeration(table, "BloodModel", mrnav::kBloodModelNames);
  // A string property: the names are its values.
  return table;
}

} // namespace

vtkMRNavTrajectorySimulator::vtkMRNavTrajectorySimulator()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);

  // The core's defaults (the default preset's model), in millimetres, mT/m,
  // ml/s and mPa·s.
  const mrnav::ModelParameters model = mrnav::ModelParameters();
  const mrnav::NavigationOptions options;
  const mrnav::CorridorParameters corridor;
  this->Preset = model.preset == mrnav::Preset::Paper ? PAPER : PHYSICAL;
  this->SphereRadius = model.sphere.radius_m * kMillimetresPerMetre;
  this->Magnetisation = model.sphere.magnetisation_A_per_m;
  this->SphereDensity = model.sphere.density_kg_per_m3;
  this->B0 = model.sphere.b0_T;
  this->BloodViscosity = model.blood.viscosity_Pa_s * kMillipascalsPerPascal;
  this->SamplePeriod = model.timing.samplePeriod_s;
  this->UpdatePeriod = model.timing.gradientUpdatePeriod_s;
  this->IntegrationStep = model.timing.integrationStep_s;
  this->Kp = model.gains.kp;
  this->Ki = model.gains.ki;
  this->Kd = model.gains.kd;
  this->Kr = model.gains.positionWeight_per_s;
  this->BaseSpeed = model.setpoint.baseSpeed_m_per_s * kMillimetresPerMetre;
  this->CurvatureScale = model.setpoint.curvatureScale_per_m / kMillimetresPerMetre;
  this->ClearanceScale = model.setpoint.clearanceScale_m * kMillimetresPerMetre;
  this->PatientPosition = static_cast<int>(model.operation.patientPosition);
  this->DutyCycle = model.operation.dutyCycle;
  this->InterleavePeriod = model.operation.interleavePeriod_s;
  this->MinimumImagingFraction = model.operation.minImagingFraction;
  this->GradientNonlinearity = model.operation.gradientNonlinearity;
  for (int axis = 0; axis < 3; ++axis) {
    this->Isocentre[axis] = model.operation.isocentre_m[axis] * kMillimetresPerMetre;
  }
  this->MaximumGradient = model.scanner.maxGradient_T_per_m * kMilliteslaPerTesla;
  this->MaximumSlewRate = model.scanner.maxSlewRate_T_per_m_per_s;
  this->MaximumRmsFraction = model.scanner.maxRmsFraction;
  this->RmsWindow = model.scanner.rmsWindow_s;

  this->FlowRate = options.flow.waveform.meanFlowRate_m3_per_s() * kMillilitresPerCubicMetre;
  this->FlowWithTravel = options.flow.direction == mrnav::FlowDirection::WithTravel;
  this->RadialProfile = static_cast<int>(options.flow.profile);
  for (int axis = 0; axis < 3; ++axis) {
    this->StartOffset[axis] = options.initialOffset_m[axis] * kMillimetresPerMetre;
  }
  this->CurvatureWidth = options.curvatureWidth_m * kMillimetresPerMetre;
  this->TrackingNoise = options.tracking.noise_m * kMillimetresPerMetre;
  this->TrackingLatency = options.tracking.latency_s;
  this->Seed = static_cast<int>(options.tracking.seed);
  this->TrackingFilter =
    options.tracking.filter == mrnav::TrackingFilter::Kalman ? TRACKING_KALMAN : TRACKING_NONE;
  this->KalmanProcessNoise = options.tracking.kalmanProcessNoise_m_per_s2 * kMillimetresPerMetre;
  this->KalmanMeasurementNoise = options.tracking.kalmanMeasurementNoise_m * kMillimetresPerMetre;
  this->KalmanForceUncertainty = options.tracking.kalmanForceUncertainty * 100.0;
  this->TimeLimit = options.timeLimit_s;
  this->DisturbanceObserverGain = options.disturbanceObserverGain;
  this->EnsembleMembers = mrnav::EnsembleOptions().members;
  this->EnsembleShare = 0;
  this->EnsembleShares = 1;
  this->EnsembleThreads = 0;
  this->SafetyMargin = corridor.safetyMargin_m * kMillimetresPerMetre;

  this->EnumerationTable = ::EnumerationTable();
}

vtkMRNavTrajectorySimulator::~vtkMRNavTrajectorySimulator() = default;

int vtkMRNavTrajectorySimulator::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1) {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMRNavTrajectorySimulator::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

// One polyline of the input in metres, with the radii sampled at its points;
// points closer than 1 nm to the previous one are dropped with their radii.
struct vtkMRNavTrajectorySimulator::PathSamples
{
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> radius_m;
  std::vector<double> corridor_m;   ///< filled when the input has the corridor
  std::vector<double> flowRadius_m; ///< filled when the input has the flow radius
  std::vector<double> flowShare;    ///< filled when the input is a route (FlowShare)
  bool hasCorridor = false;
  bool hasFlowRadius = false;
};

namespace {

/// Why a run stops, in the user's terms: thrown by the steps of Simulate,
/// kept as the run's error and reported once by RequestData.
class RunFailure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The corridor radius given at the path's points, linear between them over
/// the chord parameter the path is interpolated on [m].
std::function<double(double)> CorridorRadiusAlong(const mrnav::PathInterpolant& path,
                                                  const std::vector<Eigen::Vector3d>& points_m,
                                                  const std::vector<double>& corridor_m)
{
  std::vector<double> chord(corridor_m.size(), 0.0);
  for (std::size_t k = 1; k < chord.size(); ++k) {
    chord[k] = chord[k - 1] + (points_m[k] - points_m[k - 1]).norm();
  }
  return [path, chord, corridor_m](double abscissa_m) {
    const double c = std::clamp(path.chordParameter(abscissa_m), chord.front(), chord.back());
    const std::size_t k = std::min<std::size_t>(
      std::upper_bound(chord.begin(), chord.end(), c) - chord.begin(), chord.size() - 1);
    const double w = (c - chord[k - 1]) / (chord[k] - chord[k - 1]);
    return (1.0 - w) * corridor_m[k - 1] + w * corridor_m[k];
  };
}

/// The flow of input 1's Time (s) and Flow (ml/s) columns.
mrnav::FlowWaveform TableFlow(vtkTable* flowTable, double period_s)
{
  vtkDataArray* time =
    flowTable ? vtkDataArray::SafeDownCast(flowTable->GetColumnByName("Time")) : nullptr;
  vtkDataArray* flow =
    flowTable ? vtkDataArray::SafeDownCast(flowTable->GetColumnByName("Flow")) : nullptr;
  if (!time || !flow || time->GetNumberOfTuples() < 2) {
    throw std::invalid_argument("the flow profile is a table, but input 1 has no 'Time' "
                                "and 'Flow' columns with at least two rows");
  }
  std::vector<double> t, q;
  for (vtkIdType n = 0; n < time->GetNumberOfTuples(); ++n) {
    t.push_back(time->GetTuple1(n));
    q.push_back(flow->GetTuple1(n) / kMillilitresPerCubicMetre);
  }
  return mrnav::FlowWaveform::fromSamples(t, q, period_s);
}

std::unique_ptr<const mrnav::PathInterpolant> MakeInterpolant(
  const std::vector<Eigen::Vector3d>& points_m,
  const std::vector<double>& radius_m,
  const std::vector<double>* flowRadius_m,
  const std::vector<double>* flowShare)
{
  auto interpolant = std::make_unique<mrnav::PathInterpolant>(points_m, radius_m);
  if (flowRadius_m) {
    interpolant->setFlowRadii(*flowRadius_m);
  }
  if (flowShare) {
    interpolant->setFlowShares(*flowShare);
  }
  return interpolant;
}

/// The simulator would start the sphere where it cannot be: in a corridor
/// closed at the injection site, or offset sideways out of the lumen.
void CheckStart(const mrnav::NavigationSimulator& simulator,
                const mrnav::PathInterpolant& path,
                const mrnav::ModelParameters& parameters,
                const mrnav::NavigationOptions& options,
                double firstRadius_m,
                double sphereRadius_mm,
                double safetyMargin_mm)
{
  if (!(simulator.model().corridorRadius_m(0.0) >= mrnav::kClosedCorridor_m)) {
    std::ostringstream text;
    text << "the corridor is closed at the injection site: the lumen radius there ("
         << firstRadius_m * kMillimetresPerMetre << " mm) leaves no room for the sphere ("
         << sphereRadius_mm << " mm) and the safety margin (" << safetyMargin_mm << " mm)";
    throw RunFailure(text.str());
  }
  const Eigen::Vector3d tangent = path.derivatives(0.0).first.normalized();
  const Eigen::Vector3d sideways =
    options.initialOffset_m - options.initialOffset_m.dot(tangent) * tangent;
  const double room_m = path.radius_m(0.0) - parameters.sphere.radius_m;
  if (sideways.norm() > room_m) {
    std::ostringstream text;
    text << "the start offset puts the sphere outside the lumen: " << sideways.norm() * 1e3
         << " mm sideways at the injection site, where its centre has "
         << std::max(0.0, room_m) * 1e3 << " mm of room (lumen radius minus sphere radius)";
    throw RunFailure(text.str());
  }
}

/// The path's figures for the report.
struct PathFigures
{
  double maxCurvature_per_mm = 0.0;
  double curvatureWidth_mm = 0.0;
  double minVesselRadius_mm = std::numeric_limits<double>::infinity();
  double minCorridorRadius_mm = std::numeric_limits<double>::infinity();
};

/// Curvature from the C² fit the run used (pchip's would be noise), radii
/// on a 0.1 mm grid.
PathFigures MeasurePath(const mrnav::PathInterpolant& path,
                        const mrnav::NavigationSimulator& simulator)
{
  PathFigures figures;
  figures.maxCurvature_per_mm =
    simulator.model().curvature().maxCurvature_per_m() / kMillimetresPerMetre;
  figures.curvatureWidth_mm = simulator.model().curvature().width_m() * kMillimetresPerMetre;
  const double length = path.length_m();
  const int steps = std::max(2, static_cast<int>(length * 1e4));
  for (int n = 0; n <= steps; ++n) {
    const double s = length * n / steps;
    figures.minVesselRadius_mm =
      std::min(figures.minVesselRadius_mm, path.radius_m(s) * kMillimetresPerMetre);
    figures.minCorridorRadius_mm = std::min(
      figures.minCorridorRadius_mm, simulator.model().corridorRadius_m(s) * kMillimetresPerMetre);
  }
  return figures;
}

} // namespace

vtkMRNavTrajectorySimulator::PathSamples vtkMRNavTrajectorySimulator::ReadPath(
  vtkPolyData* input,
  double& safetyMargin_mm) const
{
  if (!input || input->GetNumberOfLines() <= this->PathIndex || this->PathIndex < 0) {
    throw RunFailure("the input has no polyline number " + std::to_string(this->PathIndex) +
                     ": a centerline is needed");
  }
  vtkDataArray* radius = input->GetPointData()->GetArray(this->RadiusArrayName.c_str());
  if (!radius) {
    throw RunFailure("the centerline has no '" + this->RadiusArrayName +
                     "' point array (the lumen radius in mm)");
  }
  // The corridor is MRNav Corridor Tube's when the input comes from it: the
  // corridor drawn is the corridor simulated, made for this sphere.
  vtkDataArray* corridor = input->GetPointData()->GetArray(this->CorridorRadiusArrayName.c_str());
  safetyMargin_mm = this->SafetyMargin;
  if (corridor) {
    if (vtkDataArray* margin = input->GetFieldData()->GetArray("CorridorSafetyMargin")) {
      safetyMargin_mm = margin->GetNumberOfTuples() > 0 ? margin->GetTuple1(0) : 0.0;
    }
    vtkDataArray* madeFor = input->GetFieldData()->GetArray("CorridorSphereRadius");
    if (madeFor && madeFor->GetNumberOfTuples() > 0 &&
        std::abs(madeFor->GetTuple1(0) - this->SphereRadius) > 1e-9 * this->SphereRadius) {
      std::ostringstream text;
      text << "the corridor was made for a sphere of radius " << madeFor->GetTuple1(0)
           << " mm, the simulated sphere has " << this->SphereRadius
           << " mm: give MRNav Corridor Tube and the simulator the same sphere radius";
      throw RunFailure(text.str());
    }
  }
  // The lumen's area-equivalent radius, for the flow, where the centerline
  // has it (MRNav Vessel Centerline's EquivalentRadius): the radius above is
  // the clearance to the nearest wall, smaller where the lumen is not round.
  vtkDataArray* flowRadius = this->FlowRadiusArrayName.empty()
                               ? nullptr
                               : input->GetPointData()->GetArray(this->FlowRadiusArrayName.c_str());
  // A route through a vessel network: each branch's share of the flow.
  vtkDataArray* flowShare = input->GetPointData()->GetArray(mrnav::kFlowShareArrayName);
  vtkNew<vtkIdList> ids;
  input->GetLines()->InitTraversal();
  for (int n = 0; n <= this->PathIndex; ++n) {
    input->GetLines()->GetNextCell(ids);
  }
  PathSamples samples;
  samples.hasCorridor = corridor != nullptr;
  samples.hasFlowRadius = flowRadius != nullptr;
  for (vtkIdType n = 0; n < ids->GetNumberOfIds(); ++n) {
    double point[3];
    input->GetPoint(ids->GetId(n), point);
    const Eigen::Vector3d p = Eigen::Vector3d(point) / kMillimetresPerMetre;
    if (!samples.points_m.empty() && (p - samples.points_m.back()).norm() < 1e-9) {
      continue;
    }
    samples.points_m.push_back(p);
    samples.radius_m.push_back(radius->GetTuple1(ids->GetId(n)) / kMillimetresPerMetre);
    if (flowRadius) {
      // Never narrower than the clearance: the lumen holds the inscribed sphere.
      samples.flowRadius_m.push_back(
        std::max(flowRadius->GetTuple1(ids->GetId(n)), radius->GetTuple1(ids->GetId(n))) /
        kMillimetresPerMetre);
    }
    if (corridor) {
      samples.corridor_m.push_back(corridor->GetTuple1(ids->GetId(n)) / kMillimetresPerMetre);
    }
    if (flowShare) {
      samples.flowShare.push_back(flowShare->GetTuple1(ids->GetId(n)));
    }
  }
  return samples;
}

mrnav::ModelParameters vtkMRNavTrajectorySimulator::CoreParameters() const
{
  mrnav::ModelParameters parameters = mrnav::makeModelParameters(
    this->Preset == PAPER ? mrnav::Preset::Paper : mrnav::Preset::Physical);
  parameters.sphere.radius_m = this->SphereRadius / kMillimetresPerMetre;
  parameters.sphere.magnetisation_A_per_m = this->Magnetisation;
  parameters.sphere.density_kg_per_m3 = this->SphereDensity;
  if (this->BloodDensity != 0.0) {
    parameters.blood.density_kg_per_m3 = this->BloodDensity;
  }
  parameters.blood.viscosity_Pa_s = this->BloodViscosity * 1e-3;
  parameters.blood.model =
    this->BloodModel == 1 ? mrnav::BloodModel::Carreau : mrnav::BloodModel::Newtonian;
  parameters.timing.samplePeriod_s = this->SamplePeriod;
  parameters.timing.gradientUpdatePeriod_s = this->UpdatePeriod;
  parameters.timing.integrationStep_s = this->IntegrationStep;
  if (this->GainDesign != FROM_PRESET) {
    parameters.gains.design =
      this->GainDesign == 1 ? mrnav::GainDesign::Plant : mrnav::GainDesign::Printed;
  }
  parameters.gains.kp = this->Kp;
  parameters.gains.ki = this->Ki;
  parameters.gains.kd = this->Kd;
  parameters.gains.positionWeight_per_s = this->Kr;
  parameters.sphere.b0_T = this->B0;
  parameters.operation.dutyCycle = this->DutyCycle;
  parameters.operation.interleavePeriod_s = this->InterleavePeriod;
  parameters.operation.minImagingFraction = this->MinimumImagingFraction;
  parameters.operation.gradientNonlinearity = this->GradientNonlinearity;
  parameters.operation.isocentre_m = Eigen::Vector3d(this->Isocentre) / kMillimetresPerMetre;
  parameters.operation.patientPosition = static_cast<mrnav::PatientPosition>(this->PatientPosition);
  parameters.setpoint.baseSpeed_m_per_s = this->BaseSpeed / kMillimetresPerMetre;
  parameters.setpoint.curvatureScale_per_m = this->CurvatureScale * kMillimetresPerMetre;
  parameters.setpoint.clearanceScale_m = this->ClearanceScale / kMillimetresPerMetre;
  if (this->SetpointForm != FROM_PRESET) {
    parameters.setpoint.form = this->SetpointForm == 0 ? mrnav::SetpointForm::PaperAdditive
                                                       : mrnav::SetpointForm::ProductCapped;
  }
  if (this->DragLaw != FROM_PRESET) {
    const mrnav::DragLaw laws[] = { mrnav::DragLaw::Paper,
                                    mrnav::DragLaw::Stokes,
                                    mrnav::DragLaw::SchillerNaumann };
    parameters.drag.law = laws[this->DragLaw];
  }
  if (this->WallFriction > 0.0)
    parameters.drag.wallFriction = this->WallFriction;
  if (this->WallEffect != FROM_PRESET) {
    parameters.drag.wallEffect = this->WallEffect == 1;
  }
  if (this->Gravity != FROM_PRESET) {
    parameters.gravity.enabled = this->Gravity == 1;
  }
  parameters.scanner.maxGradient_T_per_m = this->MaximumGradient / kMilliteslaPerTesla;
  parameters.scanner.maxSlewRate_T_per_m_per_s = this->MaximumSlewRate;
  parameters.scanner.maxRmsFraction = this->MaximumRmsFraction;
  parameters.scanner.rmsWindow_s = this->RmsWindow;
  parameters.validate();
  return parameters;
}

mrnav::FlowWaveform vtkMRNavTrajectorySimulator::CoreFlow(vtkTable* flowTable) const
{
  const double flow_m3_per_s = this->FlowRate / kMillilitresPerCubicMetre;
  switch (this->FlowProfile) {
    case NORMAL:
      return this->HeartRate > 0.0 ? mrnav::FlowWaveform::normal(flow_m3_per_s, this->HeartRate)
                                   : mrnav::FlowWaveform::normal(flow_m3_per_s);
    case HIGH:
      return this->HeartRate > 0.0 ? mrnav::FlowWaveform::high(flow_m3_per_s, this->HeartRate)
                                   : mrnav::FlowWaveform::high(flow_m3_per_s);
    case TABLE:
      return TableFlow(flowTable, this->FlowPeriod);
    case CONSTANT:
    default:
      return mrnav::FlowWaveform::constant(flow_m3_per_s);
  }
}

mrnav::NavigationOptions vtkMRNavTrajectorySimulator::CoreOptions(
  vtkTable* flowTable,
  const mrnav::PathInterpolant& path,
  const PathSamples& samples,
  const mrnav::ModelParameters& parameters) const
{
  mrnav::NavigationOptions options;
  options.flow.waveform = this->CoreFlow(flowTable);
  const mrnav::RadialProfileKind profiles[] = { mrnav::RadialProfileKind::Plug,
                                                mrnav::RadialProfileKind::Poiseuille,
                                                mrnav::RadialProfileKind::Womersley };
  options.flow.profile = profiles[this->RadialProfile];
  options.flow.direction =
    this->FlowWithTravel ? mrnav::FlowDirection::WithTravel : mrnav::FlowDirection::AgainstTravel;
  options.safetyMargin_m = this->SafetyMargin / kMillimetresPerMetre;
  if (samples.hasCorridor) {
    options.corridorRadius_m = CorridorRadiusAlong(path, samples.points_m, samples.corridor_m);
  }
  options.gravityDirection = Eigen::Vector3d(this->GravityDirection);
  if (options.gravityDirection.isZero()) {
    options.gravityDirection =
      mrnav::gravityDirectionInPatient(parameters.operation.patientPosition);
  }
  options.initialOffset_m = Eigen::Vector3d(this->StartOffset) / kMillimetresPerMetre;
  options.curvatureWidth_m = this->CurvatureWidth / kMillimetresPerMetre;
  options.tracking.noise_m = this->TrackingNoise / kMillimetresPerMetre;
  options.tracking.latency_s = this->TrackingLatency;
  options.tracking.seed = static_cast<std::uint64_t>(this->Seed);
  options.tracking.filter = this->TrackingFilter == TRACKING_KALMAN
                              ? mrnav::TrackingFilter::Kalman
                              : mrnav::TrackingFilter::FiniteDifference;
  options.tracking.kalmanProcessNoise_m_per_s2 = this->KalmanProcessNoise / kMillimetresPerMetre;
  options.tracking.kalmanMeasurementNoise_m = this->KalmanMeasurementNoise / kMillimetresPerMetre;
  options.tracking.kalmanForceUncertainty = this->KalmanForceUncertainty / 100.0;
  options.timeLimit_s = this->TimeLimit;
  options.disturbanceObserverGain = this->DisturbanceObserverGain;
  options.plantMismatch = mrnav::parsePlantMismatch(this->Mismatch);
  return options;
}

std::shared_ptr<const vtkMRNavTrajectorySimulator::Run> vtkMRNavTrajectorySimulator::Simulate(
  vtkPolyData* input,
  vtkTable* flowTable)
{
  vtkMTimeType madeFrom = this->GetMTime();
  for (vtkDataObject* data :
       { static_cast<vtkDataObject*>(input), static_cast<vtkDataObject*>(flowTable) }) {
    if (data) {
      madeFrom = std::max(madeFrom, data->GetMTime());
    }
  }
  if (this->LastRun && this->LastRun->madeFrom == madeFrom) {
    return this->LastRun;
  }
  auto run = std::make_shared<Run>();
  run->madeFrom = madeFrom;
  this->LastRun = run;

  try {
    const PathSamples samples = this->ReadPath(input, run->safetyMargin_mm);
    run->path = MakeInterpolant(samples.points_m,
                                samples.radius_m,
                                samples.hasFlowRadius ? &samples.flowRadius_m : nullptr,
                                samples.flowShare.empty() ? nullptr : &samples.flowShare);
    const mrnav::PathInterpolant& path = *run->path;
    mrnav::ModelParameters& parameters = run->parameters;
    parameters = this->CoreParameters();
    const mrnav::NavigationOptions options =
      this->CoreOptions(flowTable, path, samples, parameters);

    const mrnav::NavigationSimulator simulator(path, parameters, options);
    CheckStart(simulator,
               path,
               parameters,
               options,
               samples.radius_m.front(),
               this->SphereRadius,
               this->SafetyMargin);
    // What the run used: the gravity direction and, for a plant design, the gains.
    parameters = simulator.model().parameters();
    run->kalmanMeasurementNoise_mm =
      mrnav::trackerConfig(simulator.model()).measurementNoise_m * kMillimetresPerMetre;
    run->result = simulator.run();
    run->model = std::make_unique<const mrnav::NavigationModel>(simulator.model());
    if (this->SuggestChanges) {
      this->SearchSuggestions(*run, path, options);
    }
    run->mismatch = options.plantMismatch.text();
    if (this->EnsembleMembers > 0) {
      this->JudgeEnsemble(*run, path, options);
    }

    const PathFigures figures = MeasurePath(path, simulator);
    run->maxPathCurvature_per_mm = figures.maxCurvature_per_mm;
    run->curvatureWidth_mm = figures.curvatureWidth_mm;
    run->minVesselRadius_mm = figures.minVesselRadius_mm;
    run->minCorridorRadius_mm = figures.minCorridorRadius_mm;
  } catch (const std::exception& error) {
    run->error = error.what();
  }
  return run;
}

std::shared_ptr<const mrnav::NavigationModel> vtkMRNavTrajectorySimulator::GetNavigationModel()
  const
{
  if (!this->LastRun || !this->LastRun->error.empty() || !this->LastRun->model) {
    return nullptr;
  }
  return std::shared_ptr<const mrnav::NavigationModel>(this->LastRun, this->LastRun->model.get());
}

int vtkMRNavTrajectorySimulator::RequestInformation(vtkInformation*,
                                                    vtkInformationVector** inputVector,
                                                    vtkInformationVector* outputVector)
{
  // The run's time steps are known only once it is made, and input data is
  // not produced before RequestData: so the inputs are brought up to date
  // here and the run is made (and kept) now, for the animation to play it.
  // The whole inputs (piece 0 of 1) on every rank of a parallel pipeline:
  // all ranks must announce the same time steps.
  for (int port = 0; port < 2; ++port) {
    if (this->GetNumberOfInputConnections(port) > 0) {
      vtkAlgorithm* source = this->GetInputAlgorithm(port, 0);
      const int sourcePort = this->GetInputConnection(port, 0)->GetIndex();
      vtkNew<vtkInformationVector> requests;
      requests->SetNumberOfInformationObjects(source->GetNumberOfOutputPorts());
      vtkInformation* whole = requests->GetInformationObject(sourcePort);
      whole->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      whole->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      whole->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
      source->Update(sourcePort, requests);
    }
  }
  const std::shared_ptr<const Run> run =
    this->Simulate(vtkPolyData::GetData(inputVector[0], 0), vtkTable::GetData(inputVector[1], 0));

  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  const std::vector<mrnav::NavigationSample>& samples = run->result.samples;
  if (run->error.empty() && !samples.empty()) {
    std::vector<double> times;
    times.reserve(samples.size());
    for (const mrnav::NavigationSample& sample : samples) {
      times.push_back(sample.time_s);
    }
    outInfo->Set(
      vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    const double range[2] = { times.front(), times.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

namespace {

/// Played through time, output 0 is the path travelled until the time asked
/// for; without one, the whole path.
double TravelledUntil(vtkInformationVector* outputVector, vtkPolyData* output)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double until = std::numeric_limits<double>::infinity();
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())) {
    until = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), until);
  }
  return until;
}

/// Output 0's polyline and point data: the dense trajectory until `until`.
void WriteTrajectory(vtkPolyData* output, const mrnav::NavigationResult& result, double until)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto time = NamedArray("Time");
  auto velocity = NamedArray("Velocity", 3);
  auto deviation = NamedArray("Deviation");
  auto abscissa = NamedArray("Abscissas");
  auto gradient = NamedArray("Gradient", 3);
  auto magnetic = NamedArray("MagneticForce", 3);
  auto drag = NamedArray("DragForce", 3);
  auto reynolds = NamedArray("Reynolds");
  vtkNew<vtkUnsignedCharArray> inside;
  inside->SetName("InsideCorridor");
  // A navigation refused or stopped before its first update has no
  // trajectory: the outputs stay empty, the summary and report say why.
  const auto travelled = static_cast<vtkIdType>(std::max<std::ptrdiff_t>(
    result.trajectory.empty() ? 0 : 1,
    std::upper_bound(result.trajectory.begin(),
                     result.trajectory.end(),
                     until + 1e-9,
                     [](double t, const mrnav::TrajectoryPoint& p) { return t < p.time_s; }) -
      result.trajectory.begin()));
  if (travelled > 0)
    lines->InsertNextCell(travelled);
  for (vtkIdType n = 0; n < travelled; ++n) {
    const mrnav::TrajectoryPoint& p = result.trajectory[n];
    const Eigen::Vector3d x = p.position_m * kMillimetresPerMetre;
    lines->InsertCellPoint(points->InsertNextPoint(x.data()));
    time->InsertNextValue(p.time_s);
    velocity->InsertNextTuple(Eigen::Vector3d(p.velocity_m_per_s * kMillimetresPerMetre).data());
    deviation->InsertNextValue(p.deviation_m * kMillimetresPerMetre);
    abscissa->InsertNextValue(p.abscissa_m * kMillimetresPerMetre);
    gradient->InsertNextTuple(Eigen::Vector3d(p.gradient_T_per_m * kMilliteslaPerTesla).data());
    magnetic->InsertNextTuple(Eigen::Vector3d(p.magneticForce_N * kMicronewtonsPerNewton).data());
    drag->InsertNextTuple(Eigen::Vector3d(p.dragForce_N * kMicronewtonsPerNewton).data());
    reynolds->InsertNextValue(p.reynolds);
    inside->InsertNextValue(p.insideCorridor ? 1 : 0);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkDataArray* array : { static_cast<vtkDataArray*>(time),
                               static_cast<vtkDataArray*>(velocity),
                               static_cast<vtkDataArray*>(deviation),
                               static_cast<vtkDataArray*>(abscissa),
                               static_cast<vtkDataArray*>(gradient),
                               static_cast<vtkDataArray*>(magnetic),
                               static_cast<vtkDataArray*>(drag),
                               static_cast<vtkDataArray*>(reynolds),
                               static_cast<vtkDataArray*>(inside) }) {
    output->GetPointData()->AddArray(array);
  }
  output->GetPointData()->SetActiveScalars("Deviation");
}

/// The run's summary, its preset and the patient position, as field data.
void WriteSummary(vtkFieldData* field,
                  const mrnav::NavigationSummary& summary,
                  const mrnav::ModelParameters& parameters)
{
  mrnav::AddFieldValue(field, "ReachedTarget", summary.reachedTarget ? 1.0 : 0.0);
  mrnav::AddFieldValue(
    field, "TransitTime", summary.transitTime_s ? *summary.transitTime_s : std::nan(""));
  mrnav::AddFieldValue(field, "MaxDeviation", summary.maxDeviation_m * kMillimetresPerMetre);
  mrnav::AddFieldValue(field, "RmsDeviation", summary.rmsDeviation_m * kMillimetresPerMetre);
  mrnav::AddFieldValue(field, "CorridorViolations", summary.corridorViolations);
  mrnav::AddFieldValue(field,
                       "FirstViolationTime",
                       summary.firstViolationTime_s ? *summary.firstViolationTime_s : std::nan(""));
  mrnav::AddFieldValue(field,
                       "FirstViolationAbscissa",
                       summary.firstViolationAbscissa_m
                         ? *summary.firstViolationAbscissa_m * kMillimetresPerMetre
                         : std::nan(""));
  mrnav::AddFieldValue(field, "WallContacts", summary.wallContacts);
  mrnav::AddFieldValue(field, "RejectedPositions", summary.rejectedPositions);
  mrnav::AddFieldValue(field, "MeanInnovationSquared", summary.meanInnovationSquared);
  mrnav::AddFieldValue(field, "LocalisationTime", summary.localisationTime_s);
  mrnav::AddFieldValue(
    field, "MaxGradientNorm", summary.maxGradientNorm_T_per_m * kMilliteslaPerTesla);
  mrnav::AddFieldValue(field, "SaturationFraction", summary.saturationFraction);
  mrnav::AddFieldValue(field, "SimulatedTime", summary.simulatedTime_s);
  mrnav::AddFieldValue(field, "PathLength", summary.pathLength_m * kMillimetresPerMetre);
  auto maxGradient = NamedArray("MaxAbsGradient", 3);
  maxGradient->InsertNextTuple(
    Eigen::Vector3d(summary.maxAbsGradient_T_per_m * kMilliteslaPerTesla).data());
  field->AddArray(maxGradient);
  vtkNew<vtkStringArray> termination;
  termination->SetName("Termination");
  termination->InsertNextValue(mrnav::terminationReasonName(summary.termination));
  termination->InsertNextValue(summary.message);
  field->AddArray(termination);
  vtkNew<vtkStringArray> preset;
  preset->SetName("Preset");
  preset->InsertNextValue(mrnav::presetName(parameters.preset));
  field->AddArray(preset);
  // The frame of the commands is patient LPS; MRNav Gradient Waveform turns
  // them into the scanner's axes with this.
  mrnav::AddFieldString(
    field, "PatientPosition", mrnav::patientPositionName(parameters.operation.patientPosition));
  // The interleave the commands were played with (duty cycle, period [s]):
  // MRNav Gradient Waveform plays them so.
  auto interleave = NamedArray("Interleave", 2);
  const double played[2] = { parameters.operation.dutyCycle,
                             parameters.operation.interleavePeriod_s };
  interleave->InsertNextTuple(played);
  field->AddArray(interleave);
}

/// Output 1: one row per controller sample (timeseries.csv columns), the
/// sphere's true position; in its field data MeasuredPosition, the position
/// the controller was given per sample, LPS mm (tracking noise and latency,
/// or the image of the last imaging window when interleaved).
void WriteTimeSeries(vtkTable* series,
                     const std::vector<mrnav::NavigationSample>& samples,
                     mrnav::PatientPosition patientPosition)
{
  const char* columns[] = { "time_s",
                            "abscissa_mm",
                            "x_mm",
                            "y_mm",
                            "z_mm",
                            "speed_m_per_s",
                            "setpoint_speed_m_per_s",
                            "blood_speed_m_per_s",
                            "deviation_mm",
                            "curvature_per_mm",
                            "flow_ml_per_s",
                            "gx_mT_per_m",
                            "gy_mT_per_m",
                            "gz_mT_per_m",
                            "gx_scanner_mT_per_m",
                            "gy_scanner_mT_per_m",
                            "gz_scanner_mT_per_m",
                            "vessel_radius_mm",
                            "corridor_radius_mm",
                            "reynolds",
                            "inside_corridor",
                            "saturated" };
  std::vector<vtkSmartPointer<vtkDoubleArray>> table;
  for (const char* name : columns) {
    table.push_back(NamedArray(name));
    table.back()->SetNumberOfValues(static_cast<vtkIdType>(samples.size()));
  }
  const Eigen::Matrix3d scannerFromPatient = mrnav::scannerFromPatient(patientPosition);
  for (std::size_t n = 0; n < samples.size(); ++n) {
    const mrnav::NavigationSample& s = samples[n];
    const Eigen::Vector3d scanner = scannerFromPatient * s.gradient_T_per_m * kMilliteslaPerTesla;
    const double row[] = { s.time_s,
                           s.abscissa_m * kMillimetresPerMetre,
                           s.position_m.x() * kMillimetresPerMetre,
                           s.position_m.y() * kMillimetresPerMetre,
                           s.position_m.z() * kMillimetresPerMetre,
                           s.speed_m_per_s,
                           s.setpointSpeed_m_per_s,
                           s.bloodSpeed_m_per_s,
                           s.deviation_m * kMillimetresPerMetre,
                           s.curvature_per_m / kMillimetresPerMetre,
                           s.flowRate_m3_per_s * kMillilitresPerCubicMetre,
                           s.gradient_T_per_m.x() * kMilliteslaPerTesla,
                           s.gradient_T_per_m.y() * kMilliteslaPerTesla,
                           s.gradient_T_per_m.z() * kMilliteslaPerTesla,
                           scanner.x(),
                           scanner.y(),
                           scanner.z(),
                           s.vesselRadius_m * kMillimetresPerMetre,
                           s.corridorRadius_m * kMillimetresPerMetre,
                           s.reynolds,
                           s.insideCorridor ? 1.0 : 0.0,
                           s.saturated ? 1.0 : 0.0 };
    for (std::size_t c = 0; c < table.size(); ++c) {
      table[c]->SetValue(static_cast<vtkIdType>(n), row[c]);
    }
  }
  for (auto& column : table) {
    series->AddColumn(column);
  }
  // Field data, not a column: charts plot every column of the table.
  auto measured = NamedArray("MeasuredPosition", 3);
  measured->SetNumberOfTuples(static_cast<vtkIdType>(samples.size()));
  for (std::size_t n = 0; n < samples.size(); ++n) {
    const Eigen::Vector3d mm = samples[n].measuredPosition_m * kMillimetresPerMetre;
    measured->SetTuple(static_cast<vtkIdType>(n), mm.data());
  }
  series->GetFieldData()->AddArray(measured);
}

} // namespace

void vtkMRNavTrajectorySimulator::WriteRunRecords(vtkFieldData* field, const Run& run) const
{
  mrnav::AddFieldValue(field, "MaxPathCurvature", run.maxPathCurvature_per_mm);
  mrnav::AddFieldValue(field, "MinVesselRadius", run.minVesselRadius_mm);
  mrnav::AddFieldValue(field, "MinCorridorRadius", run.minCorridorRadius_mm);
  this->AddParameterRecords(field, run.parameters);
  if (run.robust) {
    mrnav::AddRobustVerdict(field, *run.robust, run.uncertainty);
    mrnav::AddFieldString(field, "RobustMismatch", run.mismatch);
  }
  if (!run.judgedMembers.empty()) {
    mrnav::AddEnsembleMembers(field, run.judgedMembers);
  }
  if (run.suggestionsSearched) {
    mrnav::AddSuggestions(field, run.suggestions);
  }
  mrnav::AddFieldValue(field, mrnav::ParameterName("safety_margin_mm"), run.safetyMargin_mm);
  mrnav::AddFieldValue(field, mrnav::ParameterName("curvature_width_mm"), run.curvatureWidth_mm);
  mrnav::AddFieldValue(
    field, mrnav::ParameterName("kalman_measurement_noise_mm"), run.kalmanMeasurementNoise_mm);
}

int vtkMRNavTrajectorySimulator::RequestData(vtkInformation*,
                                             vtkInformationVector** inputVector,
                                             vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  this->LastErrorMessage.clear();
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* series = vtkTable::GetData(outputVector, 1);
  const std::shared_ptr<const Run> run =
    this->Simulate(vtkPolyData::GetData(inputVector[0], 0), vtkTable::GetData(inputVector[1], 0));
  if (!run->error.empty()) {
    output->Initialize();
    series->Initialize();
    return mrnav::ReportFailure(this, this->LastErrorMessage, run->error);
  }
  const double until = TravelledUntil(outputVector, output);
  WriteTrajectory(output, run->result, until);
  vtkFieldData* field = output->GetFieldData();
  WriteSummary(field, run->result.summary, run->parameters);
  this->WriteRunRecords(field, *run);
  WriteTimeSeries(series, run->result.samples, run->parameters.operation.patientPosition);
  series->GetFieldData()->PassData(field);
  return 1;
}

void vtkMRNavTrajectorySimulator::SearchSuggestions(Run& run,
                                                    const mrnav::PathInterpolant& path,
                                                    const mrnav::NavigationOptions& options)
{
  // The verdict of the waveform filter at its defaults (raster 10 us, 10 %
  // of G_max kept for control) with this filter's limits, which the plan
  // gives both filters alike.
  mrnav::PlanScenario scenario;
  scenario.path = &path;
  scenario.parameters = run.parameters;
  scenario.options = options;
  run.suggestionsSearched = true;
  // With an ensemble the search judges every candidate over its members too,
  // and runs for a plan that is safe nominally but not in every member.
  mrnav::SuggestionSearch search;
  search.ensemble = this->EnsembleOptionsOf();
  if (search.ensemble.members == 0 && mrnav::assessRun(run.result, scenario).verdict.safe) {
    return;
  }
  this->SetProgressText("Searching what would make the plan safe");
  this->UpdateProgress(0.0);
  int found = 0;
  run.suggestions = mrnav::suggestChanges(scenario, search, [&](const std::string& line) {
    ++found;
    this->SetProgressText(line.c_str());
    this->UpdateProgress(found / 6.0);
  });
  this->SetProgressText(nullptr);
}

mrnav::EnsembleOptions vtkMRNavTrajectorySimulator::EnsembleOptionsOf() const
{
  mrnav::EnsembleOptions ensemble;
  ensemble.members = this->EnsembleMembers;
  ensemble.threads = this->EnsembleThreads > 0
                       ? this->EnsembleThreads
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ensemble.seed = static_cast<std::uint64_t>(this->Seed);
  ensemble.uncertainty = mrnav::parseUncertaintySet(this->Uncertainty);
  return ensemble;
}

void vtkMRNavTrajectorySimulator::JudgeEnsemble(Run& run,
                                                const mrnav::PathInterpolant& path,
                                                const mrnav::NavigationOptions& options)
{
  // The same scenario as the suggestion search's (the waveform filter's
  // verdict at its defaults, with this filter's limits).
  mrnav::PlanScenario scenario;
  scenario.path = &path;
  scenario.parameters = run.parameters;
  scenario.options = options;
  const bool nominalSafe =
    run.result.samples.size() >= 2 && mrnav::assessRun(run.result, scenario).verdict.safe;
  const mrnav::EnsembleOptions ensemble = this->EnsembleOptionsOf();
  run.uncertainty = ensemble.uncertainty;
  if (!this->EnsembleOutcomes.empty()) {
    run.robust =
      mrnav::summariseEnsemble(mrnav::ParseEnsembleOutcomes(
                                 this->EnsembleOutcomes, mrnav::ensemblePlants(scenario, ensemble)),
                               nominalSafe);
    run.judgedMembers = run.robust->outcomes;
    return;
  }
  if (this->EnsembleShare >= this->EnsembleShares) {
    throw std::invalid_argument("ensemble share " + std::to_string(this->EnsembleShare) + " of " +
                                std::to_string(this->EnsembleShares) + ": shares count from 0");
  }
  const std::string text =
    "Judging the plan over " + std::to_string(ensemble.members) + " plant members";
  this->SetProgressText(text.c_str());
  this->UpdateProgress(0.0);
  std::vector<mrnav::EnsembleMemberOutcome> outcomes =
    mrnav::judgeEnsembleMembers(scenario, ensemble, this->EnsembleShare, this->EnsembleShares);
  this->SetProgressText(nullptr);
  if (this->EnsembleShares == 1) {
    run.robust = mrnav::summariseEnsemble(std::move(outcomes), nominalSafe);
    run.judgedMembers = run.robust->outcomes;
    return;
  }
  // A share has no verdict of its own: the process that merges the shares
  // gives it (EnsembleOutcomes).
  for (mrnav::EnsembleMemberOutcome& outcome : outcomes) {
    if (outcome.member % this->EnsembleShares == this->EnsembleShare)
      run.judgedMembers.push_back(std::move(outcome));
  }
}

void vtkMRNavTrajectorySimulator::AddParameterRecords(
  vtkFieldData* field,
  const mrnav::ModelParameters& parameters) const
{
  using mrnav::ParameterName;
  double heartRate = this->HeartRate;
  if (heartRate <= 0.0 && this->FlowProfile == NORMAL) {
    heartRate = mrnav::FlowWaveform::kNormalHeartRate_bpm;
  } else if (heartRate <= 0.0 && this->FlowProfile == HIGH) {
    heartRate = mrnav::FlowWaveform::kHighHeartRate_bpm;
  }
  mrnav::AddFieldString(field, ParameterName("flow"), kFlowProfileNames[this->FlowProfile].name);
  mrnav::AddFieldValue(field, ParameterName("flow_rate_ml_per_s"), this->FlowRate);
  mrnav::AddFieldValue(field, ParameterName("heart_rate_bpm"), heartRate);
  if (this->FlowProfile == TABLE) {
    mrnav::AddFieldValue(field, ParameterName("flow_period_s"), this->FlowPeriod);
  }
  mrnav::AddFieldString(field,
                        ParameterName("flow_direction"),
                        this->FlowWithTravel ? "with travel" : "against travel");
  mrnav::AddFieldString(
    field, ParameterName("radial_profile"), mrnav::kRadialProfileNames[this->RadialProfile].name);
  mrnav::AddFieldValue(field, ParameterName("tp_s"), parameters.timing.samplePeriod_s);
  mrnav::AddFieldValue(
    field, ParameterName("update_period_s"), parameters.timing.gradientUpdatePeriod_s);
  mrnav::AddFieldValue(
    field, ParameterName("integration_step_s"), parameters.timing.integrationStep_s);
  mrnav::AddFieldValue(field, ParameterName("sphere_radius_mm"), this->SphereRadius);
  mrnav::AddFieldValue(
    field, ParameterName("magnetisation_A_per_m"), parameters.sphere.magnetisation_A_per_m);
  mrnav::AddFieldValue(
    field, ParameterName("sphere_density_kg_per_m3"), parameters.sphere.density_kg_per_m3);
  mrnav::AddFieldValue(
    field, ParameterName("blood_density_kg_per_m3"), parameters.blood.density_kg_per_m3);
  mrnav::AddFieldValue(
    field, ParameterName("blood_viscosity_mPa_s"), parameters.blood.viscosity_Pa_s * 1e3);
  mrnav::AddFieldString(field, ParameterName("drag"), mrnav::dragLawName(parameters.drag.law));
  mrnav::AddFieldValue(field, ParameterName("wall_effect"), parameters.drag.wallEffect ? 1 : 0);
  mrnav::AddFieldValue(field, ParameterName("gravity"), parameters.gravity.enabled ? 1 : 0);
  const Eigen::Vector3d gravity = parameters.gravity.acceleration_m_per_s2.normalized();
  mrnav::AddFieldVector(field, ParameterName("gravity_direction"), gravity.data());
  mrnav::AddFieldString(field,
                        ParameterName("patient_position"),
                        mrnav::patientPositionName(parameters.operation.patientPosition));
  mrnav::AddFieldValue(field, ParameterName("b0_T"), parameters.sphere.b0_T);
  mrnav::AddFieldValue(field,
                       ParameterName("effective_magnetisation_A_per_m"),
                       parameters.sphere.effectiveMagnetisation_A_per_m());
  mrnav::AddFieldValue(field, ParameterName("duty_cycle"), parameters.operation.dutyCycle);
  mrnav::AddFieldValue(
    field, ParameterName("interleave_period_s"), parameters.operation.interleavePeriod_s);
  mrnav::AddFieldValue(
    field, ParameterName("min_imaging_fraction"), parameters.operation.minImagingFraction);
  mrnav::AddFieldValue(
    field, ParameterName("gradient_nonlinearity"), parameters.operation.gradientNonlinearity);
  mrnav::AddFieldVector(field, ParameterName("isocentre_mm"), this->Isocentre);
  mrnav::AddFieldValue(field, ParameterName("wall_friction"), this->WallFriction);
  mrnav::AddFieldString(
    field,
    ParameterName("blood_model"),
    mrnav::namedEntry(mrnav::kBloodModelNames, parameters.blood.model, "blood model").name);
  mrnav::AddFieldVector(field, ParameterName("start_offset_mm"), this->StartOffset);
  mrnav::AddFieldString(
    field, ParameterName("setpoint_form"), mrnav::setpointFormName(parameters.setpoint.form));
  mrnav::AddFieldString(
    field, ParameterName("gain_design"), mrnav::gainDesignName(parameters.gains.design));
  mrnav::AddFieldValue(field, ParameterName("kp"), parameters.gains.kp);
  mrnav::AddFieldValue(field, ParameterName("ki"), parameters.gains.ki);
  mrnav::AddFieldValue(field, ParameterName("kd"), parameters.gains.kd);
  mrnav::AddFieldValue(field, ParameterName("kr"), parameters.gains.positionWeight_per_s);
  mrnav::AddFieldValue(field, ParameterName("v0_mm_per_s"), this->BaseSpeed);
  mrnav::AddFieldValue(field, ParameterName("k0_per_mm"), this->CurvatureScale);
  mrnav::AddFieldValue(field, ParameterName("r0_mm"), this->ClearanceScale);
  mrnav::AddFieldValue(field, ParameterName("gmax_mT_per_m"), this->MaximumGradient);
  mrnav::AddFieldValue(field, ParameterName("slew_T_per_m_per_s"), this->MaximumSlewRate);
  mrnav::AddFieldValue(field, ParameterName("tracking_noise_mm"), this->TrackingNoise);
  mrnav::AddFieldValue(field, ParameterName("tracking_latency_s"), this->TrackingLatency);
  mrnav::AddFieldString(field,
                        ParameterName("tracking_filter"),
                        mrnav::trackingFilterName(this->TrackingFilter == TRACKING_KALMAN
                                                    ? mrnav::TrackingFilter::Kalman
                                                    : mrnav::TrackingFilter::FiniteDifference));
  mrnav::AddFieldValue(
    field, ParameterName("kalman_process_noise_mm_per_s2"), this->KalmanProcessNoise);
  mrnav::AddFieldValue(
    field, ParameterName("kalman_force_uncertainty_percent"), this->KalmanForceUncertainty);
  mrnav::AddFieldValue(field, ParameterName("seed"), this->Seed);
  mrnav::AddFieldValue(field, ParameterName("time_limit_s"), this->TimeLimit);
}

void vtkMRNavTrajectorySimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << (this->Preset == PAPER ? "paper" : "physical") << "\n";
  os << indent << "FlowProfile: " << this->FlowProfile << ", FlowRate (ml/s): " << this->FlowRate
     << "\n";
  os << indent << "SamplePeriod (s): " << this->SamplePeriod << "\n";
}
