#ifndef pqMRNavPlanResults_h
#define pqMRNavPlanResults_h

#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

struct pqMRNavPlan;
class pqPipelineSource;
class vtkDataObject;

/// A source's output `port` as the client holds it: in a builtin session
/// the client-side object of a source proxy is its VTK algorithm, so the
/// output is read in place; in a remote session it stays on the server
/// (null).
vtkDataObject* pqMRNavClientSideOutput(pqPipelineSource* source, int port);
/// Why the source's last run failed (its LastErrorMessage; empty after
/// success or for a proxy without one).
QString pqMRNavLastError(pqPipelineSource* source);

/// One cue of the waveform check (or the navigation failure), as report.json has it.
struct pqMRNavCue
{
  QString Severity; // info, warning or error
  QString Kind;
  double FromMillimetres = 0.0;
  double ToMillimetres = 0.0;
  QString Message;

  bool operator==(const pqMRNavCue& other) const
  {
    return this->Severity == other.Severity && this->Kind == other.Kind &&
           this->FromMillimetres == other.FromMillimetres &&
           this->ToMillimetres == other.ToMillimetres && this->Message == other.Message;
  }
};

/// One answer of "what would make it navigable" (the Suggestion* field
/// arrays, mrnav::AddSuggestions), in the plan option's unit.
struct pqMRNavSuggestion
{
  QString Parameter;  // gmax, sphere-radius, tp, update-period, flow-rate, duty-cycle,
                      // disturbance-observer
  double Value = 0.0; // NaN when no value of the range is safe
  QString Unit;
  bool Feasible = false; // the plan with Value was simulated and judged safe
  QString Note;
  int Members = 0; // the plant members its re-plan was judged over (0: none)
  int Succeeded = 0;
};

/// The verdict under model error (the Robust* field arrays,
/// Filters/MRNavRobustFields.h): absent when the plan was judged on its
/// nominal run alone.
struct pqMRNavRobust
{
  bool Judged = false;
  int Members = 0;
  int Succeeded = 0;
  double Low = 0.0; // Wilson 95 % interval of the success share
  double High = 1.0;
  QString Verdict; // safe, marginal or unsafe
  int Worst = -1;  // the worst member, -1: none
  double WorstDeviationMillimetres = 0.0;
  double WorstAbscissaMillimetres = 0.0;
  QString WorstReason;
  QString WorstMismatch;
};

/**
 * What the panel shows of a plan, read from the outputs of its filters and
 * formatted with units.
 */
struct pqMRNavPlanResults
{
  enum VerdictType
  {
    Unknown,
    Navigable,
    Marginal, // safe nominally, not in every plant member of the ensemble
    NotNavigable
  };
  using Figures = QList<QPair<QString, QString>>;

  VerdictType Verdict = Unknown;
  QStringList Notes; // under the verdict: how the run ended, what is missing or failed
  Figures Navigation;
  Figures Scanner;
  QList<pqMRNavCue> Cues;
  QList<pqMRNavSuggestion> Suggestions; // only when a search ran
  pqMRNavRobust Robust;
};

pqMRNavPlanResults pqMRNavReadResults(const pqMRNavPlan& plan);

/// Under the verdict of a plan that is not safe: "Would be safe with: G_max
/// 37.5 mT/m; ..." and which parameters no single change helps; empty when
/// there is nothing to say.
QString pqMRNavSuggestionText(const pqMRNavPlanResults& results);
/// Under the verdict of a plan judged over an ensemble: "Judged over 32 plant
/// members: 20 pass (62 %, 95 % interval 45-77 %). Worst: member 9
/// (magnetisation=-3.9%,...): max deviation 2.70 mm at 1.4 mm: ..."; empty
/// without an ensemble.
QString pqMRNavRobustText(const pqMRNavPlanResults& results);
/// Each suggestion's note, one per line (how it was found, or why none).
QString pqMRNavSuggestionDetails(const pqMRNavPlanResults& results);

#endif
