#include "vtkMRNavGradientWaveform.h"
#include "MRNavPieces.h"

#include "MRNavFailure.h"
#include "MRNavFieldData.h"
#include "MRNavSafetyFields.h"

#include "PatientFrame.h"
#include "WaveformCues.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <optional>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavGradientWaveform);

namespace {

constexpr double kMilli = 1e3;

vtkSmartPointer<vtkDoubleArray> Column(const char* name, vtkIdType rows, int components = 1)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(rows);
  return array;
}

/// The patient position the time series was simulated in; head first supine
/// for tables that do not say (they predate the frame, or come from elsewhere).
mrnav::PatientPosition PatientPositionOf(vtkFieldData* field)
{
  auto* given = vtkStringArray::SafeDownCast(field->GetAbstractArray("PatientPosition"));
  if (!given || given->GetNumberOfValues() < 1) {
    return mrnav::PatientPosition::HFS;
  }
  try {
    return mrnav::parsePatientPosition(given->GetValue(0));
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("the input's PatientPosition: ") + error.what());
  }
}

/// The interleave the simulator played the commands with (its "Interleave"
/// field: duty cycle, period [s]); none in a table without it.
mrnav::ScannerOperation OperationOf(vtkFieldData* field)
{
  mrnav::ScannerOperation operation;
  vtkDataArray* given = field ? field->GetArray("Interleave") : nullptr;
  if (given && given->GetNumberOfTuples() > 0 && given->GetNumberOfComponents() == 2) {
    operation.dutyCycle = given->GetComponent(0, 0);
    operation.interleavePeriod_s = given->GetComponent(0, 1);
    operation.minImagingFraction = 0.0; // the run was checked against its own
    if (!(operation.dutyCycle > 0.0 && operation.dutyCycle <= 1.0) ||
        !(operation.interleavePeriod_s > 0.0)) {
      throw std::invalid_argument("the input's Interleave field is not a duty cycle in (0, 1] "
                                  "and a positive period");
    }
  }
  return operation;
}

/// "scanner x, y, z (HFS: L, P, S)": which patient direction each scanner
/// axis points to.
std::string GradientFrameName(mrnav::PatientPosition position)
{
  const Eigen::Matrix3d m = mrnav::scannerFromPatient(position);
  const char* positive[] = { "L", "P", "S" };
  const char* negative[] = { "R", "A", "I" };
  std::string text = "scanner x, y, z (" + mrnav::patientPositionName(position) + ":";
  for (int row = 0; row < 3; ++row) {
    Eigen::Index column = 0;
    m.row(row).cwiseAbs().maxCoeff(&column);
    text += std::string(row == 0 ? " " : ", ") +
            (m(row, column) > 0.0 ? positive[column] : negative[column]);
  }
  return text + ")";
}

/// Why a run stops, in the user's terms: thrown by the steps of
/// RequestData, reported once by it (MRNavFailure.h).
class RunFailure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The simulated commands, turned into the scanner's gradient axes, with
/// what the run recorded about itself.
struct ScannerCommands
{
  std::vector<mrnav::CommandSample> samples;
  std::optional<mrnav::RunOutcome> run;
  mrnav::PatientPosition position = mrnav::PatientPosition::HFS;
  mrnav::ScannerOperation operation; ///< the interleave played
};

/// Limits, nerve-response weights and the exported sequence are the
/// scanner's: the LPS commands are turned into its axes before anything
/// else.
ScannerCommands ReadCommands(vtkTable* input)
{
  if (!input || input->GetNumberOfRows() == 0) {
    throw RunFailure("the input table has no rows: a simulated time series is needed");
  }
  const char* required[] = { "time_s", "abscissa_mm", "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m" };
  std::vector<vtkDataArray*> columns;
  for (const char* name : required) {
    columns.push_back(vtkDataArray::SafeDownCast(input->GetColumnByName(name)));
    if (!columns.back()) {
      throw RunFailure(std::string("the input table has no '") + name +
                       "' column: connect the time series of MRNav Trajectory Simulator");
    }
  }
  vtkDataArray* saturated = vtkDataArray::SafeDownCast(input->GetColumnByName("saturated"));
  vtkDataArray* inside = vtkDataArray::SafeDownCast(input->GetColumnByName("inside_corridor"));
  ScannerCommands commands;
  commands.run = mrnav::RunOutcomeOf(input->GetFieldData());
  try {
    commands.position = PatientPositionOf(input->GetFieldData());
    commands.operation = OperationOf(input->GetFieldData());
  } catch (const std::exception& error) {
    throw RunFailure(error.what());
  }
  const Eigen::Matrix3d scannerFromPatient = mrnav::scannerFromPatient(commands.position);
  for (vtkIdType n = 0; n < input->GetNumberOfRows(); ++n) {
    mrnav::CommandSample s;
    s.time_s = columns[0]->GetTuple1(n);
    s.abscissa_m = columns[1]->GetTuple1(n) / kMilli;
    s.gradient_T_per_m = scannerFromPatient *
                         Eigen::Vector3d(columns[2]->GetTuple1(n),
                                         columns[3]->GetTuple1(n),
                                         columns[4]->GetTuple1(n)) /
                         kMilli;
    s.saturated = saturated && saturated->GetTuple1(n) > 0.5;
    s.insideCorridor = !inside || inside->GetTuple1(n) > 0.5;
    commands.samples.push_back(s);
  }
  return commands;
}

/// The filter's limits as the core's, in its units; refuses the ones no
/// scanner has.
mrnav::ScannerLimits CoreLimits(vtkMRNavGradientWaveform* filter)
{
  mrnav::ScannerLimits limits;
  limits.maxGradient_T_per_m = filter->GetMaximumGradient() / kMilli;
  limits.maxSlewRate_T_per_m_per_s = filter->GetMaximumSlewRate();
  limits.pnsMode = filter->GetPnsMode() == 0 ? mrnav::PnsMode::Normal : mrnav::PnsMode::FirstLevel;
  limits.dbdtEvaluationRadius_m = filter->GetEvaluationRadius();
  limits.maxRmsFraction = filter->GetMaximumRmsFraction();
  limits.rmsWindow_s = filter->GetRmsWindow();
  return limits;
}

void CheckLimits(vtkMRNavGradientWaveform* filter)
{
  if (!(filter->GetMaximumGradient() > 0.0) || !(filter->GetMaximumSlewRate() > 0.0) ||
      !(filter->GetEvaluationRadius() > 0.0)) {
    throw std::invalid_argument("G_max, the slew limit and the evaluation radius must be positive");
  }
  if (!(filter->GetMaximumRmsFraction() > 0.0) || !(filter->GetRmsWindow() > 0.0)) {
    throw std::invalid_argument("the RMS limit's fraction of G_max and its window must be "
                                "positive");
  }
}

/// Output 0's columns: the breakpoints of G(t) per scanner axis (mT/m),
/// and the slew (T/m/s) and dB/dt at the evaluation radius (T/s) of the
/// segment that starts at each.
void WriteWaveform(vtkTable* out, const mrnav::GradientWaveform& w, double evaluationRadius)
{
  const vtkIdType rows = static_cast<vtkIdType>(w.time_s.size());
  const std::vector<Eigen::Vector3d> slew = mrnav::slewRates_T_per_m_per_s(w);
  auto time = Column("time_s", rows);
  const char* gradientNames[] = { "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m" };
  const char* slewNames[] = { "slew_x_T_per_m_per_s",
                              "slew_y_T_per_m_per_s",
                              "slew_z_T_per_m_per_s" };
  const char* dbdtNames[] = { "dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s" };
  std::vector<vtkSmartPointer<vtkDoubleArray>> gradient, slewColumns, dbdt;
  for (int axis = 0; axis < 3; ++axis) {
    gradient.push_back(Column(gradientNames[axis], rows));
    slewColumns.push_back(Column(slewNames[axis], rows));
    dbdt.push_back(Column(dbdtNames[axis], rows));
  }
  for (vtkIdType n = 0; n < rows; ++n) {
    time->SetValue(n, w.time_s[n]);
    for (int axis = 0; axis < 3; ++axis) {
      gradient[axis]->SetValue(n, w.gradient_T_per_m[n][axis] * kMilli);
      // The slew of the segment that starts at this breakpoint (0 after the last).
      const double rate = n < static_cast<vtkIdType>(slew.size()) ? slew[n][axis] : 0.0;
      slewColumns[axis]->SetValue(n, rate);
      dbdt[axis]->SetValue(n, mrnav::dbdt_T_per_s(rate, evaluationRadius));
    }
  }
  out->AddColumn(time);
  for (int axis = 0; axis < 3; ++axis) {
    out->AddColumn(gradient[axis]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    out->AddColumn(slewColumns[axis]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    out->AddColumn(dbdt[axis]);
  }
}

/// Output 0's field data: the run's summary and parameters passed on, so
/// that it holds all a report needs (vtkMRNavReportWriter); the one verdict
/// (judgeSafety) and why, which the report, the panel, the sweep and the
/// writer's interlock show; the peaks, RMS and PNS figures; the frame; and
/// the limits judged with, for the writer's interlock and the report.
void WriteAssessment(vtkFieldData* field,
                     vtkFieldData* inputField,
                     const mrnav::WaveformAssessment& assessment,
                     mrnav::PatientPosition position,
                     const mrnav::WaveformLimits& limits,
                     double controlMargin)
{
  field->PassData(inputField);
  auto addVector = [field](const char* name, const Eigen::Vector3d& v) {
    mrnav::AddFieldVector(field, name, v.data());
  };
  auto addScalar = [field](const char* name, double value) {
    mrnav::AddFieldValue(field, name, value);
  };
  const mrnav::SafetyVerdict& verdict = assessment.verdict;
  addScalar("Feasible", verdict.safe ? 1.0 : 0.0);
  vtkNew<vtkStringArray> reasons;
  reasons->SetName("VerdictReasons");
  for (const mrnav::SafetyReason& reason : verdict.reasons) {
    reasons->InsertNextValue(reason.message);
  }
  field->AddArray(reasons);
  if (assessment.run) {
    addScalar("SaturatedCommands", assessment.run->saturatedCommands);
  }
  addVector("MaxAbsGradient", assessment.limits.maxAbsGradient_T_per_m * kMilli);
  addVector("MaxSlewRate", assessment.limits.maxAbsSlewRate_T_per_m_per_s);
  addVector("MaxDbdt", assessment.hyperbolicPns.peakDbdt_T_per_s);
  addVector("PnsPercent", assessment.hyperbolicPns.percentOfLimitPerAxis);
  addScalar("PnsPercentTotal", assessment.hyperbolicPns.percentOfLimitTotal);
  addScalar("NerveResponsePnsPercent", assessment.nerveResponsePns.percentOfLimitTotal);
  const mrnav::RmsReport& rms = assessment.limits.rms;
  addVector("MaxRmsGradient", rms.maxPerAxis_T_per_m * kMilli);
  addScalar("MaxRmsGradientNorm", rms.maxNorm_T_per_m * kMilli);
  addScalar("RmsWindow", rms.window_s);
  addScalar("RmsWholeRun", rms.wholeRun ? 1.0 : 0.0);
  // The columns are the scanner's axes, whatever the input's were.
  mrnav::AddFieldString(field, "PatientPosition", mrnav::patientPositionName(position));
  mrnav::AddFieldString(field, "GradientFrame", GradientFrameName(position));
  mrnav::AddWaveformLimits(field, limits);
  addScalar("Limit.control_margin", controlMargin);
}

/// Output 1: the cues, one row each; they also travel as field data of
/// output 0 (Cue.<column>, one tuple per cue), for writers and panels that
/// see only that output.
void WriteCues(vtkTable* cuesOut, vtkFieldData* waveformField, const std::vector<mrnav::Cue>& cues)
{
  vtkNew<vtkStringArray> severity, kind, message;
  severity->SetName("severity");
  kind->SetName("kind");
  message->SetName("message");
  auto from = Column("from_mm", 0);
  auto to = Column("to_mm", 0);
  for (const mrnav::Cue& cue : cues) {
    severity->InsertNextValue(mrnav::cueSeverityName(cue.severity));
    kind->InsertNextValue(cue.kind);
    from->InsertNextValue(cue.from_m * kMilli);
    to->InsertNextValue(cue.to_m * kMilli);
    message->InsertNextValue(cue.message);
  }
  for (vtkAbstractArray* column : { static_cast<vtkAbstractArray*>(severity),
                                    static_cast<vtkAbstractArray*>(kind),
                                    static_cast<vtkAbstractArray*>(from),
                                    static_cast<vtkAbstractArray*>(to),
                                    static_cast<vtkAbstractArray*>(message) }) {
    vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(column->NewInstance());
    copy->DeepCopy(column);
    copy->SetName((std::string("Cue.") + column->GetName()).c_str());
    waveformField->AddArray(copy);
  }
  cuesOut->AddColumn(severity);
  cuesOut->AddColumn(kind);
  cuesOut->AddColumn(from);
  cuesOut->AddColumn(to);
  cuesOut->AddColumn(message);
}

} // namespace

vtkMRNavGradientWaveform::vtkMRNavGradientWaveform()
{
  this->SetNumberOfOutputPorts(2);
  const mrnav::ScannerLimits limits;
  this->MaximumGradient = limits.maxGradient_T_per_m * kMilli;
  this->MaximumSlewRate = limits.maxSlewRate_T_per_m_per_s;
  this->PnsMode = static_cast<int>(limits.pnsMode);
  this->EvaluationRadius = limits.dbdtEvaluationRadius_m;
  this->MaximumRmsFraction = limits.maxRmsFraction;
  this->RmsWindow = limits.rmsWindow_s;
  this->RasterTime = mrnav::kDefaultGradientRaster_s;
  this->ControlMargin = mrnav::kDefaultControlMargin;
  mrnav::appendEnumeration(this->EnumerationTable, "PnsMode", mrnav::kPnsModeNames);
}

int vtkMRNavGradientWaveform::RequestData(vtkInformation*,
                                          vtkInformationVector** inputVector,
                                          vtkInformationVector* outputVector)
{
  if (mrnav::IsLaterPiece(outputVector)) {
    return 1; // rank 0 holds the whole result (MRNavPieces.h)
  }
  this->LastErrorMessage.clear();
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkTable* waveformOut = vtkTable::GetData(outputVector, 0);
  vtkTable* cuesOut = vtkTable::GetData(outputVector, 1);
  ScannerCommands commands;
  try {
    commands = ReadCommands(input);
  } catch (const RunFailure& failure) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, failure.what());
  }

  const mrnav::ScannerLimits limits = CoreLimits(this);
  mrnav::WaveformAssessment assessment;
  try {
    CheckLimits(this);
    assessment = mrnav::assessCommands(commands.samples,
                                       limits,
                                       this->RasterTime,
                                       this->ControlMargin,
                                       commands.run,
                                       mrnav::InterleaveGate(commands.operation, limits));
  } catch (const std::exception& error) {
    return mrnav::ReportFailure(this, this->LastErrorMessage, error.what());
  }

  WriteWaveform(waveformOut, assessment.waveform, this->EvaluationRadius);
  WriteAssessment(waveformOut->GetFieldData(),
                  input->GetFieldData(),
                  assessment,
                  commands.position,
                  { limits, this->RasterTime },
                  this->ControlMargin);
  WriteCues(cuesOut, waveformOut->GetFieldData(), assessment.cues);
  return 1;
}

void vtkMRNavGradientWaveform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumGradient (mT/m): " << this->MaximumGradient << "\n";
  os << indent << "MaximumSlewRate (T/m/s): " << this->MaximumSlewRate << "\n";
  os << indent << "PnsMode: " << (this->PnsMode == 0 ? "normal" : "first-level") << "\n";
  os << indent << "MaximumRmsFraction: " << this->MaximumRmsFraction << "\n";
  os << indent << "RmsWindow (s): " << this->RmsWindow << "\n";
}
