#include "vtkMRNavReportWriter.h"

#include "MRNavAtomicFile.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cmath>
#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkMRNavReportWriter);

namespace {

using Json = nlohmann::ordered_json;

const std::string kParameterPrefix = "Parameter.";
const std::string kLimitPrefix = "Limit.";

/// Reads the named field values; a missing one is an error that names it.
class FieldReader
{
public:
  explicit FieldReader(vtkFieldData* field) : field_(field) {}

  vtkAbstractArray* array(const std::string& name) const
  {
    vtkAbstractArray* found = field_->GetAbstractArray(name.c_str());
    if (!found || found->GetNumberOfTuples() < 1) {
      throw std::invalid_argument("the input has no '" + name +
                                  "' field value: connect output 0 of MRNav Gradient Waveform "
                                  "fed by MRNav Trajectory Simulator");
    }
    return found;
  }

  double number(const std::string& name, int component = 0) const
  {
    vtkDataArray* values = vtkDataArray::SafeDownCast(this->array(name));
    if (!values) {
      throw std::invalid_argument("the field value '" + name + "' is not a number");
    }
    return values->GetComponent(0, component);
  }

  Json vector(const std::string& name) const
  {
    return Json::array({ number(name, 0), number(name, 1), number(name, 2) });
  }

  std::string text(const std::string& name, vtkIdType index = 0) const
  {
    vtkAbstractArray* values = this->array(name);
    if (index >= values->GetNumberOfValues()) {
      throw std::invalid_argument("the field value '" + name + "' has too few entries");
    }
    return values->GetVariantValue(index).ToString();
  }

  /// Every array named prefix + key, as key: value (numbers, vectors, text).
  Json withPrefix(const std::string& prefix) const
  {
    Json values = Json::object();
    for (int n = 0; n < field_->GetNumberOfArrays(); ++n) {
      vtkAbstractArray* a = field_->GetAbstractArray(n);
      const std::string name = a && a->GetName() ? a->GetName() : "";
      if (name.compare(0, prefix.size(), prefix) != 0 || a->GetNumberOfTuples() < 1) {
        continue;
      }
      const std::string key = name.substr(prefix.size());
      vtkDataArray* numbers = vtkDataArray::SafeDownCast(a);
      if (!numbers) {
        values[key] = a->GetVariantValue(0).ToString();
      } else if (numbers->GetNumberOfComponents() == 1) {
        values[key] = numbers->GetComponent(0, 0);
      } else {
        Json list = Json::array();
        for (int c = 0; c < numbers->GetNumberOfComponents(); ++c) {
          list.push_back(numbers->GetComponent(0, c));
        }
        values[key] = list;
      }
    }
    return values;
  }

private:
  vtkFieldData* field_;
};

/// NaN (no transit, no violation) is null in JSON.
Json numberOrNull(double value)
{
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

/// The text of a field array that may be absent (fallback then).
std::string textOr(vtkFieldData* field, const char* name, const std::string& fallback)
{
  vtkAbstractArray* array = field->GetAbstractArray(name);
  return array && array->GetNumberOfValues() > 0 ? array->GetVariantValue(0).ToString() : fallback;
}

/// What the simulator suggests changing, one tuple per suggestion in each of
/// the Suggestion* arrays; none when SuggestionParameter is absent.
Json suggestions(vtkFieldData* field)
{
  Json list = Json::array();
  vtkAbstractArray* parameters = field->GetAbstractArray("SuggestionParameter");
  const vtkIdType count = parameters ? parameters->GetNumberOfValues() : 0;
  const auto column = [field, count](const char* name) {
    vtkAbstractArray* array = field->GetAbstractArray(name);
    if (!array || array->GetNumberOfValues() < count) {
      throw std::invalid_argument(std::string("the suggestions lack '") + name +
                                  "' values: SuggestionParameter has " + std::to_string(count));
    }
    return array;
  };
  if (count == 0) {
    return list;
  }
  vtkAbstractArray* values = column("SuggestionValue");
  vtkAbstractArray* units = column("SuggestionUnit");
  vtkAbstractArray* feasible = column("SuggestionFeasible");
  vtkAbstractArray* notes = column("SuggestionNote");
  // The proof of each value: absent in tables of other makers (and of
  // earlier versions), null where no value was found.
  const auto optional = [field, count](const char* name, vtkIdType n) {
    vtkAbstractArray* array = field->GetAbstractArray(name);
    return array && array->GetNumberOfValues() >= count ? array->GetVariantValue(n).ToDouble()
                                                        : std::numeric_limits<double>::quiet_NaN();
  };
  for (vtkIdType n = 0; n < count; ++n) {
    Json item = { { "parameter", parameters->GetVariantValue(n).ToString() },
                  { "value", numberOrNull(values->GetVariantValue(n).ToDouble()) },
                  { "unit", units->GetVariantValue(n).ToString() },
                  { "verdict_then", feasible->GetVariantValue(n).ToInt() ? "safe" : "unsafe" },
                  { "note", notes->GetVariantValue(n).ToString() } };
    const double gradientMargin = optional("SuggestionGradientMargin", n);
    if (std::isfinite(gradientMargin)) {
      item["margin"] = { { "gradient", gradientMargin },
                         { "pns", numberOrNull(optional("SuggestionPnsMargin", n)) },
                         { "corridor_mm", numberOrNull(optional("SuggestionCorridorMargin", n)) } };
      const double members = optional("SuggestionMembers", n);
      item["robust"] =
        std::isfinite(members) && members > 0
          ? Json({ { "members", static_cast<int>(members) },
                   { "succeeded", static_cast<int>(optional("SuggestionSucceeded", n)) },
                   { "success_probability", optional("SuggestionSuccessProbability", n) },
                   { "ci95",
                     Json::array(
                       { optional("SuggestionCI95Low", n), optional("SuggestionCI95High", n) }) } })
          : Json(nullptr);
    }
    list.push_back(item);
  }
  return list;
}

/// The verdict under model error (the Robust* arrays of MRNavRobustFields.h);
/// null when the plan was judged on its nominal run alone.
Json robust(vtkFieldData* field)
{
  vtkAbstractArray* members = field->GetAbstractArray("RobustMembers");
  if (!members || members->GetNumberOfValues() == 0) {
    return Json(nullptr);
  }
  const auto number = [field](const char* name) {
    vtkAbstractArray* array = field->GetAbstractArray(name);
    return array && array->GetNumberOfValues() > 0 ? array->GetVariantValue(0).ToDouble()
                                                   : std::numeric_limits<double>::quiet_NaN();
  };
  Json out = { { "members", static_cast<int>(number("RobustMembers")) },
               { "succeeded", static_cast<int>(number("RobustSucceeded")) },
               { "success_probability", number("RobustSuccessProbability") },
               { "ci95", Json::array({ number("RobustCI95Low"), number("RobustCI95High") }) },
               { "uncertainty", textOr(field, "RobustUncertainty", "") },
               { "mismatch", textOr(field, "RobustMismatch", "none") } };
  const int worst = static_cast<int>(number("RobustWorstMember"));
  out["worst"] = worst < 0 ? Json(nullptr)
                           : Json({ { "member", worst },
                                    { "max_deviation_mm", number("RobustWorstMaxDeviation") },
                                    { "at_mm", number("RobustWorstAbscissa") },
                                    { "reason", textOr(field, "RobustWorstReason", "") },
                                    { "mismatch", textOr(field, "RobustWorstMismatch", "") } });
  return out;
}

Json parseObject(const std::string& text, const char* what)
{
  if (text.empty()) {
    return Json::object();
  }
  Json parsed = Json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object()) {
    throw std::invalid_argument(std::string(what) + " is not a JSON object: " + text);
  }
  return parsed;
}

} // namespace

vtkMRNavReportWriter::vtkMRNavReportWriter() = default;

int vtkMRNavReportWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

void vtkMRNavReportWriter::Fail(const std::string& message)
{
  this->LastErrorMessage = message;
  this->SetErrorCode(vtkErrorCode::UnknownError);
  vtkErrorMacro(<< message);
}

void vtkMRNavReportWriter::WriteData()
{
  this->LastErrorMessage.clear();
  if (this->FileName.empty()) {
    this->Fail("no file name is set");
    return;
  }
  vtkTable* table = vtkTable::SafeDownCast(this->GetInput());
  if (!table) {
    this->Fail("the input is not a table: connect output 0 of MRNav Gradient Waveform");
    return;
  }
  std::string text;
  try {
    const FieldReader field(table->GetFieldData());
    Json inputs = field.withPrefix(kParameterPrefix);
    inputs.update(parseObject(this->InputsJson, "InputsJson"));
    const Json timing = parseObject(this->TimingJson, "TimingJson");

    const bool reached = field.number("ReachedTarget") > 0.5;
    const double length = field.number("PathLength");
    Json cues = Json::array();
    vtkAbstractArray* severities = table->GetFieldData()->GetAbstractArray("Cue.severity");
    const vtkIdType cueCount = severities ? severities->GetNumberOfValues() : 0;
    vtkDataArray* from = vtkDataArray::SafeDownCast(field.array("Cue.from_mm"));
    vtkDataArray* to = vtkDataArray::SafeDownCast(field.array("Cue.to_mm"));
    for (vtkIdType n = 0; n < cueCount; ++n) {
      cues.push_back({ { "severity", field.text("Cue.severity", n) },
                       { "kind", field.text("Cue.kind", n) },
                       { "from_mm", from->GetTuple1(n) },
                       { "to_mm", to->GetTuple1(n) },
                       { "message", field.text("Cue.message", n) } });
    }

    Json report;
    report["version"] = MRNAV_VERSION;
    report["preset"] = field.text("Preset");
    report["inputs"] = inputs;
    report["path"] = { { "length_mm", length },
                       { "max_curvature_per_mm", field.number("MaxPathCurvature") },
                       { "min_vessel_radius_mm", field.number("MinVesselRadius") },
                       { "min_corridor_radius_mm", field.number("MinCorridorRadius") } };
    report["outcome"] = {
      { "reached_target", reached },
      { "transit_time_s", numberOrNull(field.number("TransitTime")) },
      { "max_deviation_mm", field.number("MaxDeviation") },
      { "rms_deviation_mm", field.number("RmsDeviation") },
      { "corridor_violations", static_cast<int>(field.number("CorridorViolations")) },
      { "first_violation_time_s", numberOrNull(field.number("FirstViolationTime")) },
      { "first_violation_abscissa_mm", numberOrNull(field.number("FirstViolationAbscissa")) },
      { "wall_contacts", static_cast<int>(field.number("WallContacts")) },
      // The Kalman filter's outliers; absent in tables of other makers: none.
      { "rejected_positions",
        table->GetFieldData()->GetAbstractArray("RejectedPositions")
          ? static_cast<int>(field.number("RejectedPositions"))
          : 0 },
      // Its mean normalised innovation squared (3 when its noise model is
      // right); null without one.
      { "mean_innovation_squared",
        table->GetFieldData()->GetAbstractArray("MeanInnovationSquared") &&
            field.number("MeanInnovationSquared") > 0.0
          ? Json(field.number("MeanInnovationSquared"))
          : Json() },
      // How long the sphere was held to be localised before it was steered;
      // absent in tables of other makers: none.
      { "localisation_time_s",
        table->GetFieldData()->GetAbstractArray("LocalisationTime")
          ? field.number("LocalisationTime")
          : 0.0 },
      { "saturation_fraction", field.number("SaturationFraction") },
      { "termination", field.text("Termination", 0) }
    };
    report["gradients"] = {
      // MRNav Gradient Waveform's per-axis figures are the scanner's axes,
      // which the patient position relates to the patient's.
      { "frame", "scanner" },
      { "patient_position", textOr(table->GetFieldData(), "PatientPosition", "HFS") },
      { "max_abs_mT_per_m", field.vector("MaxAbsGradient") },
      { "max_norm_mT_per_m", field.number("MaxGradientNorm") },
      { "max_slew_T_per_m_per_s", field.vector("MaxSlewRate") },
      { "max_dbdt_T_per_s", field.vector("MaxDbdt") },
      { "pns_max_percent", field.number("PnsPercentTotal") },
      { "pns_percent_per_axis", field.vector("PnsPercent") },
      { "pns_nerve_response_percent", field.number("NerveResponsePnsPercent") },
      { "max_rms_mT_per_m", field.vector("MaxRmsGradient") },
      { "max_rms_norm_mT_per_m", field.number("MaxRmsGradientNorm") },
      { "rms_window_s", field.number("RmsWindow") },
      { "rms_over_whole_run", field.number("RmsWholeRun") > 0.5 }
    };
    report["limits"] = field.withPrefix(kLimitPrefix);
    // The waveform filter's verdict (mrnav::judgeSafety), not a new one.
    report["feasible"] = field.number("Feasible") > 0.5;
    Json reasons = Json::array();
    if (vtkAbstractArray* given = table->GetFieldData()->GetAbstractArray("VerdictReasons")) {
      for (vtkIdType n = 0; n < given->GetNumberOfValues(); ++n) {
        reasons.push_back(given->GetVariantValue(n).ToString());
      }
    }
    report["unsafe_reasons"] = reasons;
    report["cues"] = cues;
    report["suggestions"] = suggestions(table->GetFieldData());
    // safe | marginal | unsafe (CLI.md): the ensemble's when there is one,
    // otherwise the nominal verdict's.
    report["robust"] = robust(table->GetFieldData());
    report["verdict"] = textOr(
      table->GetFieldData(), "RobustVerdict", report["feasible"].get<bool>() ? "safe" : "unsafe");
    report["timing_ms"] = timing;
    text = report.dump(2) + "\n";
  } catch (const std::exception& error) {
    this->Fail(error.what());
    return;
  }
  if (!mrnav::WriteTextAtomically(this->FileName, text)) {
    this->Fail("cannot write '" + this->FileName + "'");
  }
}

void vtkMRNavReportWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
