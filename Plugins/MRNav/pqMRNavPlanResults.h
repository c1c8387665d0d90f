#ifndef pqMRNavPlanResults_h
#define pqMRNavPlanResults_h

#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>

struct pqMRNavPlan;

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
    NotNavigable
  };
  using Figures = QList<QPair<QString, QString>>;

  VerdictType Verdict = Unknown;
  QStringList Notes; // under the verdict: how the run ended, what is missing or failed
  Figures Navigation;
  Figures Scanner;
  QList<pqMRNavCue> Cues;
};

pqMRNavPlanResults pqMRNavReadResults(const pqMRNavPlan& plan);

#endif
