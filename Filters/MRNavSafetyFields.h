// The safety verdict's inputs as they travel in field data: the scanner's
// limits that MRNav Gradient Waveform judged with (Limit.*, the RMS limit's
// fraction and window included) and the simulated run's outcome that MRNav
// Trajectory Simulator recorded. The waveform filter writes the limits and
// the Pulseq writer's interlock reads them back, so that both judge with the
// same limits (mrnav::judgeSafety).
#ifndef MRNavSafetyFields_h
#define MRNavSafetyFields_h

#include "SafetyVerdict.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace mrnav {

struct WaveformLimits
{
  ScannerLimits limits;
  double raster_s = 1e-5; ///< the gradient raster the waveform is on
};

namespace detail {

inline void AddLimit(vtkFieldData* field, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  field->AddArray(array);
}

inline double Limit(vtkFieldData* field, const char* name)
{
  vtkDataArray* array = field ? field->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() < 1) {
    throw std::invalid_argument(std::string("the input carries no scanner limit '") + name +
                                "': connect output 0 of MRNav Gradient Waveform, whose limits "
                                "the interlock applies");
  }
  return array->GetTuple1(0);
}

/// A limit that older tables lack: the default that they were judged with.
inline double LimitOr(vtkFieldData* field, const char* name, double fallback)
{
  vtkDataArray* array = field ? field->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : fallback;
}

} // namespace detail

constexpr double kMilliPerUnit = 1e3;

/// Records the limits as "Limit.<key>" (report.json's "limits").
inline void AddWaveformLimits(vtkFieldData* field, const WaveformLimits& given)
{
  const ScannerLimits& l = given.limits;
  detail::AddLimit(field, "Limit.gmax_mT_per_m", l.maxGradient_T_per_m * kMilliPerUnit);
  detail::AddLimit(field, "Limit.slew_T_per_m_per_s", l.maxSlewRate_T_per_m_per_s);
  detail::AddLimit(field, "Limit.rms_fraction", l.maxRmsFraction);
  detail::AddLimit(field, "Limit.rms_window_s", l.rmsWindow_s);
  vtkNew<vtkStringArray> mode;
  mode->SetName("Limit.pns_mode");
  mode->InsertNextValue(l.pnsMode == PnsMode::Normal ? "normal" : "first-level");
  field->AddArray(mode);
  detail::AddLimit(field, "Limit.dbdt_radius_m", l.dbdtEvaluationRadius_m);
  detail::AddLimit(field, "Limit.pns_rheobase_T_per_s", l.pnsRheobase_T_per_s);
  detail::AddLimit(field, "Limit.pns_chronaxie_s", l.pnsChronaxie_s);
  detail::AddLimit(field, "Limit.raster_s", given.raster_s);
}

/// The limits AddWaveformLimits recorded; throws std::invalid_argument
/// naming a missing one. A table without Limit.rms_fraction and
/// Limit.rms_window_s gets ScannerLimits' defaults for them (fraction 1,
/// which G_max already bounds): no RMS limit beyond G_max.
inline WaveformLimits WaveformLimitsOf(vtkFieldData* field)
{
  WaveformLimits given;
  ScannerLimits& l = given.limits;
  l.maxGradient_T_per_m = detail::Limit(field, "Limit.gmax_mT_per_m") / kMilliPerUnit;
  l.maxSlewRate_T_per_m_per_s = detail::Limit(field, "Limit.slew_T_per_m_per_s");
  l.maxRmsFraction = detail::LimitOr(field, "Limit.rms_fraction", l.maxRmsFraction);
  l.rmsWindow_s = detail::LimitOr(field, "Limit.rms_window_s", l.rmsWindow_s);
  auto* mode = vtkStringArray::SafeDownCast(field->GetAbstractArray("Limit.pns_mode"));
  if (!mode || mode->GetNumberOfValues() < 1) {
    throw std::invalid_argument("the input carries no scanner limit 'Limit.pns_mode': connect "
                                "output 0 of MRNav Gradient Waveform");
  }
  l.pnsMode = mode->GetValue(0) == "first-level" ? PnsMode::FirstLevel : PnsMode::Normal;
  l.dbdtEvaluationRadius_m = detail::Limit(field, "Limit.dbdt_radius_m");
  l.pnsRheobase_T_per_s = detail::Limit(field, "Limit.pns_rheobase_T_per_s");
  l.pnsChronaxie_s = detail::Limit(field, "Limit.pns_chronaxie_s");
  given.raster_s = detail::Limit(field, "Limit.raster_s");
  return given;
}

/// The simulated run's outcome (ReachedTarget, CorridorViolations,
/// SaturatedCommands, Termination); none without ReachedTarget.
inline std::optional<RunOutcome> RunOutcomeOf(vtkFieldData* field)
{
  vtkDataArray* reached = field ? field->GetArray("ReachedTarget") : nullptr;
  if (!reached || reached->GetNumberOfTuples() < 1) {
    return std::nullopt;
  }
  auto count = [field](const char* name) {
    vtkDataArray* array = field->GetArray(name);
    return array && array->GetNumberOfTuples() > 0 ? static_cast<int>(array->GetTuple1(0)) : 0;
  };
  RunOutcome run;
  run.reachedTarget = reached->GetTuple1(0) > 0.5;
  run.corridorViolations = count("CorridorViolations");
  run.saturatedCommands = count("SaturatedCommands");
  auto* termination = vtkStringArray::SafeDownCast(field->GetAbstractArray("Termination"));
  if (termination && termination->GetNumberOfValues() > 1) {
    run.termination = termination->GetValue(1);
  }
  return run;
}

} // namespace mrnav

#endif
