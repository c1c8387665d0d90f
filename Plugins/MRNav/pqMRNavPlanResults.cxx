#include "pqMRNavPlanResults.h"

#include "pqMRNavPlanLocator.h"
#include "pqServer.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <QCoreApplication>

#include <cmath>
#include <limits>

namespace {
QString tr(const char* text)
{
  return QCoreApplication::translate("pqMRNavPlanResults", text);
}

/// Single-tuple field arrays of a summary, missing ones as NaN.
class Summary
{
public:
  explicit Summary(vtkDataObject* data) : Field(data ? data->GetFieldData() : nullptr) {}

  bool has(const char* name) const { return this->Field && this->Field->GetArray(name); }

  double value(const char* name, int component = 0) const
  {
    vtkDataArray* array = this->Field ? this->Field->GetArray(name) : nullptr;
    return array && array->GetNumberOfTuples() > 0 && component < array->GetNumberOfComponents()
             ? array->GetComponent(0, component)
             : std::numeric_limits<double>::quiet_NaN();
  }

  QString text(const char* name, vtkIdType index = 0) const
  {
    auto* array =
      this->Field ? vtkStringArray::SafeDownCast(this->Field->GetAbstractArray(name)) : nullptr;
    return array && index < array->GetNumberOfValues()
             ? QString::fromStdString(array->GetValue(index))
             : QString();
  }

  QString number(const char* name, int decimals, const QString& unit) const
  {
    const double v = this->value(name);
    return std::isnan(v) ? QStringLiteral("–")
                         : QStringLiteral("%1 %2").arg(v, 0, 'f', decimals).arg(unit).trimmed();
  }

  QString percent(const char* name, int decimals) const
  {
    const double v = this->value(name);
    return std::isnan(v) ? QStringLiteral("–")
                         : QStringLiteral("%1 %").arg(100.0 * v, 0, 'f', decimals);
  }

  QString axes(const char* name, int decimals, const QString& unit) const
  {
    QStringList parts;
    for (int c = 0; c < 3; ++c) {
      parts << QString::number(this->value(name, c), 'f', decimals);
    }
    return QStringLiteral("%1 %2").arg(parts.join(QStringLiteral(" / ")), unit);
  }

  QString yesNo(const char* name) const { return this->value(name) == 1.0 ? tr("yes") : tr("no"); }

private:
  vtkFieldData* Field;
};

QString unavailable(pqPipelineSource* source)
{
  const QString error = pqMRNavLastError(source);
  return error.isEmpty() ? tr("%1 has no results yet: press Apply.").arg(source->getSMName())
                         : tr("%1 failed: %2").arg(source->getSMName(), error);
}

/// Whether a check could be made, and whether it passed.
struct Outcome
{
  bool Known = false;
  bool Passed = false;
};

Outcome readNavigation(pqPipelineSource* simulator, pqMRNavPlanResults& results)
{
  const Summary s(pqMRNavClientSideOutput(simulator, 0));
  if (!s.has("ReachedTarget")) {
    results.Notes << unavailable(simulator);
    return {};
  }
  const bool reached = s.value("ReachedTarget") == 1.0;
  const QString why = s.text("Termination", 1);
  if (!why.isEmpty()) {
    results.Notes << why.left(1).toUpper() + why.mid(1) + QLatin1Char('.');
  }
  results.Navigation = {
    { tr("Reached target"), s.yesNo("ReachedTarget") },
    { tr("Transit time"), s.number("TransitTime", 2, QStringLiteral("s")) },
    { tr("Path length"), s.number("PathLength", 1, QStringLiteral("mm")) },
    { tr("Max deviation"), s.number("MaxDeviation", 2, QStringLiteral("mm")) },
    { tr("RMS deviation"), s.number("RmsDeviation", 2, QStringLiteral("mm")) },
    { tr("Corridor violations"), s.number("CorridorViolations", 0, QString()) },
    { tr("Wall contacts"), s.number("WallContacts", 0, QString()) },
    { tr("Max |G|"), s.number("MaxGradientNorm", 1, QStringLiteral("mT/m")) },
    { tr("Max |G| per axis"), s.axes("MaxAbsGradient", 1, QStringLiteral("mT/m")) },
    { tr("Time at G_max"), s.percent("SaturationFraction", 1) },
    { tr("Termination"), s.text("Termination", 0) },
    { tr("Preset"), s.text("Preset") },
  };
  return { true, reached };
}

Outcome readScanner(pqPipelineSource* waveform, pqMRNavPlanResults& results)
{
  const Summary s(pqMRNavClientSideOutput(waveform, 0));
  if (!s.has("Feasible")) {
    results.Notes << unavailable(waveform);
    return {};
  }
  const Outcome outcome{ true, s.value("Feasible") == 1.0 };
  vtkDataObject* data = pqMRNavClientSideOutput(waveform, 0);
  if (auto* reasons = vtkStringArray::SafeDownCast(
        data ? data->GetFieldData()->GetAbstractArray("VerdictReasons") : nullptr)) {
    for (vtkIdType n = 0; n < reasons->GetNumberOfValues(); ++n) {
      const QString reason = QString::fromStdString(reasons->GetValue(n));
      results.Notes << tr("Not safe: %1.").arg(reason);
    }
  }
  results.Scanner = {
    { tr("Feasible"), s.yesNo("Feasible") },
    { tr("Max |G| per axis"), s.axes("MaxAbsGradient", 1, QStringLiteral("mT/m")) },
    { tr("Max slew rate per axis"), s.axes("MaxSlewRate", 1, QStringLiteral("T/m/s")) },
    { tr("Max dB/dt per axis"), s.axes("MaxDbdt", 1, QStringLiteral("T/s")) },
    { tr("PNS per axis"), s.axes("PnsPercent", 0, QStringLiteral("%")) },
    { tr("PNS (IEC hyperbolic)"), s.number("PnsPercentTotal", 0, QStringLiteral("%")) },
    { tr("PNS (nerve response)"), s.number("NerveResponsePnsPercent", 0, QStringLiteral("%")) },
  };

  vtkTable* cues = vtkTable::SafeDownCast(pqMRNavClientSideOutput(waveform, 1));
  const char* columns[] = { "severity", "kind", "from_mm", "to_mm", "message" };
  for (const char* column : columns) {
    if (!cues || !cues->GetColumnByName(column)) {
      return outcome;
    }
  }
  for (vtkIdType row = 0; row < cues->GetNumberOfRows(); ++row) {
    pqMRNavCue cue;
    cue.Severity = QString::fromStdString(cues->GetValueByName(row, "severity").ToString());
    cue.Kind = QString::fromStdString(cues->GetValueByName(row, "kind").ToString());
    cue.FromMillimetres = cues->GetValueByName(row, "from_mm").ToDouble();
    cue.ToMillimetres = cues->GetValueByName(row, "to_mm").ToDouble();
    cue.Message = QString::fromStdString(cues->GetValueByName(row, "message").ToString());
    results.Cues << cue;
  }
  return outcome;
}
// The names mrnav::AddSuggestions (Filters/MRNavSuggestionFields.h) writes;
// the plugin reads them without the core's headers.
const char* const kSuggestionArrays[] = { "SuggestionParameter",
                                          "SuggestionValue",
                                          "SuggestionUnit",
                                          "SuggestionFeasible",
                                          "SuggestionNote" };

/// The suggestions in `data`'s field data; false when it carries none.
bool readSuggestions(vtkDataObject* data, QList<pqMRNavSuggestion>& suggestions)
{
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  if (!field) {
    return false;
  }
  vtkAbstractArray* arrays[5];
  for (int n = 0; n < 5; ++n) {
    arrays[n] = field->GetAbstractArray(kSuggestionArrays[n]);
  }
  auto* parameter = vtkStringArray::SafeDownCast(arrays[0]);
  auto* value = vtkDataArray::SafeDownCast(arrays[1]);
  auto* unit = vtkStringArray::SafeDownCast(arrays[2]);
  auto* feasible = vtkDataArray::SafeDownCast(arrays[3]);
  auto* note = vtkStringArray::SafeDownCast(arrays[4]);
  if (!parameter || !value || !unit || !feasible || !note) {
    return false;
  }
  const vtkIdType count = parameter->GetNumberOfValues();
  if (value->GetNumberOfTuples() != count || unit->GetNumberOfValues() != count ||
      feasible->GetNumberOfTuples() != count || note->GetNumberOfValues() != count) {
    return false;
  }
  // The proof's members (absent in files of earlier versions).
  auto* members = vtkDataArray::SafeDownCast(field->GetAbstractArray("SuggestionMembers"));
  auto* succeeded = vtkDataArray::SafeDownCast(field->GetAbstractArray("SuggestionSucceeded"));
  const bool proved = members && succeeded && members->GetNumberOfTuples() == count &&
                      succeeded->GetNumberOfTuples() == count;
  for (vtkIdType n = 0; n < count; ++n) {
    pqMRNavSuggestion s;
    s.Parameter = QString::fromStdString(parameter->GetValue(n));
    s.Value = value->GetTuple1(n);
    s.Unit = QString::fromStdString(unit->GetValue(n));
    s.Feasible = feasible->GetTuple1(n) > 0.5 && !std::isnan(s.Value);
    s.Note = QString::fromStdString(note->GetValue(n));
    if (proved) {
      s.Members = static_cast<int>(members->GetTuple1(n));
      s.Succeeded = static_cast<int>(succeeded->GetTuple1(n));
    }
    suggestions << s;
  }
  return true;
}

/// The Robust* arrays of `data`'s field data; Judged false without them.
pqMRNavRobust readRobust(vtkDataObject* data)
{
  pqMRNavRobust robust;
  const Summary summary(data);
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  if (!field || !summary.has("RobustMembers") || summary.value("RobustMembers") <= 0.0) {
    return robust;
  }
  const auto text = [field](const char* name) {
    auto* array = vtkStringArray::SafeDownCast(field->GetAbstractArray(name));
    return array && array->GetNumberOfValues() > 0 ? QString::fromStdString(array->GetValue(0))
                                                   : QString();
  };
  robust.Judged = true;
  robust.Members = static_cast<int>(summary.value("RobustMembers"));
  robust.Succeeded = static_cast<int>(summary.value("RobustSucceeded"));
  robust.Low = summary.value("RobustCI95Low");
  robust.High = summary.value("RobustCI95High");
  robust.Verdict = text("RobustVerdict");
  robust.Worst =
    summary.has("RobustWorstMember") ? static_cast<int>(summary.value("RobustWorstMember")) : -1;
  if (robust.Worst >= 0) {
    robust.WorstDeviationMillimetres = summary.value("RobustWorstMaxDeviation");
    robust.WorstAbscissaMillimetres = summary.value("RobustWorstAbscissa");
    robust.WorstReason = text("RobustWorstReason");
    robust.WorstMismatch = text("RobustWorstMismatch");
  }
  return robust;
}

QString parameterLabel(const QString& parameter)
{
  if (parameter == QLatin1String("gmax")) {
    return tr("G_max");
  }
  if (parameter == QLatin1String("sphere-radius")) {
    return tr("sphere radius");
  }
  if (parameter == QLatin1String("tp")) {
    return tr("Tp");
  }
  if (parameter == QLatin1String("update-period")) {
    return tr("gradient update period");
  }
  if (parameter == QLatin1String("flow-rate")) {
    return tr("flow rate");
  }
  if (parameter == QLatin1String("duty-cycle")) {
    return tr("duty cycle");
  }
  if (parameter == QLatin1String("disturbance-observer")) {
    return tr("disturbance observer");
  }
  return parameter;
}
} // namespace

QString pqMRNavRobustText(const pqMRNavPlanResults& results)
{
  const pqMRNavRobust& r = results.Robust;
  if (!r.Judged) {
    return QString();
  }
  QString text =
    tr("Judged over %1 plant members the controller does not know: %2 pass (%3 %, 95 % "
       "interval %4-%5 %).")
      .arg(r.Members)
      .arg(r.Succeeded)
      .arg(QString::number(100.0 * r.Succeeded / r.Members, 'f', 0))
      .arg(QString::number(100.0 * r.Low, 'f', 0))
      .arg(QString::number(100.0 * r.High, 'f', 0));
  if (r.Worst >= 0) {
    text += QLatin1Char(' ') + tr("Worst: member %1 (%2), max deviation %3 mm at %4 mm")
                                 .arg(r.Worst)
                                 .arg(r.WorstMismatch)
                                 .arg(QString::number(r.WorstDeviationMillimetres, 'f', 2))
                                 .arg(QString::number(r.WorstAbscissaMillimetres, 'f', 1));
    text += r.WorstReason.isEmpty() ? QStringLiteral(".") : QStringLiteral(": ") + r.WorstReason;
  }
  return text;
}

QString pqMRNavSuggestionText(const pqMRNavPlanResults& results)
{
  if (results.Verdict == pqMRNavPlanResults::Navigable || results.Suggestions.isEmpty()) {
    return QString();
  }
  QStringList safe, none;
  for (const pqMRNavSuggestion& s : results.Suggestions) {
    if (s.Feasible) {
      const bool ratio = s.Unit.isEmpty() || s.Unit == QLatin1String("1");
      const QString members =
        s.Members > 0 ? tr(" (in %1 of %2 members)").arg(s.Succeeded).arg(s.Members) : QString();
      // The loop runs at the slower of the two periods: Tp goes down with it.
      const QString tp =
        s.Parameter == QLatin1String("update-period") ? tr(", Tp at most that") : QString();
      safe << QStringLiteral("%1 %2%3%4%5")
                .arg(parameterLabel(s.Parameter))
                .arg(QString::number(s.Value, 'g', 6))
                .arg(ratio ? QString() : QStringLiteral(" ") + s.Unit)
                .arg(tp)
                .arg(members);
    } else {
      none << parameterLabel(s.Parameter);
    }
  }
  QStringList lines;
  if (!safe.isEmpty()) {
    lines
      << tr("Would be safe with: %1 (one change at a time).").arg(safe.join(QStringLiteral("; ")));
  }
  if (!none.isEmpty()) {
    lines << tr("No single change of %1 makes it safe.").arg(none.join(QStringLiteral(", ")));
  }
  return lines.join(QLatin1Char('\n'));
}

QString pqMRNavSuggestionDetails(const pqMRNavPlanResults& results)
{
  QStringList lines;
  for (const pqMRNavSuggestion& s : results.Suggestions) {
    lines << QStringLiteral("%1: %2").arg(parameterLabel(s.Parameter), s.Note);
  }
  return lines.join(QLatin1Char('\n'));
}

pqMRNavPlanResults pqMRNavReadResults(const pqMRNavPlan& plan)
{
  pqMRNavPlanResults results;
  pqPipelineSource* any = plan.Simulator ? plan.Simulator : plan.Waveform;
  if (!any) {
    return results;
  }
  if (any->getServer() && any->getServer()->isRemote()) {
    results.Notes << tr("Connected to a remote server: the results stay there, and this panel "
                        "reads them in a builtin session only. Use the Information panel and a "
                        "spreadsheet view of the Cues output instead.");
    return results;
  }

  Outcome navigation, scanner;
  if (plan.Simulator) {
    navigation = readNavigation(plan.Simulator, results);
  } else {
    results.Notes << tr("No MRNav Trajectory Simulator upstream of the waveform.");
  }
  if (plan.Waveform) {
    scanner = readScanner(plan.Waveform, results);
  } else {
    results.Notes << tr("The MRNav Gradient Waveform filter is missing: apply it to the "
                        "simulator's TimeSeries output to check the scanner's limits.");
  }
  // What would make it navigable: with the waveform's verdict where both
  // carry them (it passes the simulator's field data on).
  if (!(plan.Waveform &&
        readSuggestions(pqMRNavClientSideOutput(plan.Waveform, 0), results.Suggestions)) &&
      plan.Simulator) {
    readSuggestions(pqMRNavClientSideOutput(plan.Simulator, 0), results.Suggestions);
  }
  // The verdict is the waveform filter's (mrnav::judgeSafety, which also
  // judges the run); a run that stops short of the target can only be
  // unsafe, so it is shown as such before the waveform is applied.
  if (scanner.Known) {
    results.Verdict =
      scanner.Passed ? pqMRNavPlanResults::Navigable : pqMRNavPlanResults::NotNavigable;
  } else if (navigation.Known && !navigation.Passed) {
    results.Verdict = pqMRNavPlanResults::NotNavigable;
  }
  // Judged over an ensemble (the waveform passes the simulator's records on):
  // a plan safe nominally is navigable only when every member is.
  results.Robust = readRobust(plan.Waveform ? pqMRNavClientSideOutput(plan.Waveform, 0) : nullptr);
  if (!results.Robust.Judged && plan.Simulator) {
    results.Robust = readRobust(pqMRNavClientSideOutput(plan.Simulator, 0));
  }
  if (results.Verdict == pqMRNavPlanResults::Navigable &&
      results.Robust.Verdict == QLatin1String("marginal")) {
    results.Verdict = pqMRNavPlanResults::Marginal;
  }
  return results;
}

vtkDataObject* pqMRNavClientSideOutput(pqPipelineSource* source, int port)
{
  auto* algorithm = vtkAlgorithm::SafeDownCast(source->getProxy()->GetClientSideObject());
  return algorithm ? algorithm->GetOutputDataObject(port) : nullptr;
}

QString pqMRNavLastError(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source->getProxy();
  vtkSMProperty* property = proxy->GetProperty("LastErrorMessage");
  if (!property) {
    return QString();
  }
  proxy->UpdatePropertyInformation(property);
  return QString::fromUtf8(vtkSMPropertyHelper(property).GetAsString());
}
