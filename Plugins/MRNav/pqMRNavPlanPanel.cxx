#include "pqMRNavPlanPanel.h"

#include "pqMRNavCueHighlighter.h"
#include "pqMRNavPlanLocator.h"
#include "pqMRNavPlanResults.h"
#include "pqMRNavRoutesPage.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"

#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QStyle>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace {
const QColor kNavigableColor(30, 130, 50);
const QColor kNotNavigableColor(200, 30, 30);
const QColor kMarginalColor(215, 125, 10); // not the warning cues' colour
const QColor kWarningColor(190, 110, 0);

QLabel* wrappedLabel(const QString& text = QString())
{
  auto* label = new QLabel(text);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

void addFigures(QTreeWidget* tree, const QString& title, const pqMRNavPlanResults::Figures& rows)
{
  if (rows.isEmpty()) {
    return;
  }
  auto* group = new QTreeWidgetItem(tree, { title });
  group->setFirstColumnSpanned(true);
  for (const auto& row : rows) {
    new QTreeWidgetItem(group, { row.first, row.second });
  }
  group->setExpanded(true);
}

QTreeWidgetItem* cueItem(const pqMRNavCue& cue, const QStyle* style)
{
  auto* item = new QTreeWidgetItem({ cue.Severity,
                                     cue.Kind,
                                     QStringLiteral("%1 – %2")
                                       .arg(cue.FromMillimetres, 0, 'f', 1)
                                       .arg(cue.ToMillimetres, 0, 'f', 1),
                                     cue.Message });
  QStyle::StandardPixmap icon = QStyle::SP_MessageBoxInformation;
  if (cue.Severity == QLatin1String("error")) {
    icon = QStyle::SP_MessageBoxCritical;
    item->setForeground(0, kNotNavigableColor);
  } else if (cue.Severity == QLatin1String("warning")) {
    icon = QStyle::SP_MessageBoxWarning;
    item->setForeground(0, kWarningColor);
  }
  item->setIcon(0, style->standardIcon(icon));
  item->setToolTip(3, cue.Message);
  return item;
}
// The selection is drawn on the trajectory itself, not on what is made of it
// (a tube, say).
bool shownInAView(pqOutputPort* port)
{
  for (pqDataRepresentation* representation : port->getRepresentations(nullptr)) {
    if (representation->isVisible()) {
      return true;
    }
  }
  return false;
}
} // namespace

class pqMRNavPlanPanel::pqInternals
{
public:
  QStackedWidget* Pages = nullptr;
  QLabel* Verdict = nullptr;
  QLabel* Robust = nullptr;
  QLabel* Suggestions = nullptr;
  QLabel* Notes = nullptr;
  QTreeWidget* Figures = nullptr;
  QTreeWidget* Cues = nullptr;
  QLabel* CueMessage = nullptr;
  pqMRNavRoutesPage* RoutesPage = nullptr;
  // The routes filter shown and the simulator it feeds, whose updates
  // refresh the routes page.
  QList<QPointer<pqPipelineSource>> RoutesWatched;

  // Coalesces the bursts of signals of one Apply (active source, new
  // connections, each filter's data) into one update.
  QTimer UpdateTimer;
  bool Reread = false;
  pqMRNavPlan Plan;
  QList<pqMRNavCue> ShownCues;
  pqMRNavCueHighlighter Highlighter;
};

pqMRNavPlanPanel::pqMRNavPlanPanel(QWidget* parent)
  : Superclass(tr("MRNav Plan"), parent), Internals(new pqInternals)
{
  pqInternals& internals = *this->Internals;

  auto* hint = wrappedLabel(
    tr("Select an MRNav Trajectory Simulator, Gradient Waveform or Vessel Routes in the "
       "Pipeline Browser"));
  hint->setAlignment(Qt::AlignCenter);
  hint->setEnabled(false);

  internals.Verdict = new QLabel;
  internals.Verdict->setObjectName(QStringLiteral("Verdict"));
  QFont large = internals.Verdict->font();
  large.setPointSizeF(large.pointSizeF() * 1.8);
  large.setBold(true);
  internals.Verdict->setFont(large);
  internals.Robust = wrappedLabel();
  internals.Robust->setObjectName(QStringLiteral("Robust"));
  internals.Suggestions = wrappedLabel();
  internals.Suggestions->setObjectName(QStringLiteral("Suggestions"));
  internals.Notes = wrappedLabel();

  internals.Figures = new QTreeWidget;
  internals.Figures->setHeaderLabels({ tr("Key figure"), tr("Value") });
  internals.Figures->setRootIsDecorated(false);
  internals.Figures->setSelectionMode(QAbstractItemView::NoSelection);
  internals.Figures->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);

  internals.Cues = new QTreeWidget;
  internals.Cues->setObjectName(QStringLiteral("Cues"));
  internals.Cues->setHeaderLabels(
    { tr("Severity"), tr("Kind"), tr("Abscissa (mm)"), tr("Message") });
  internals.Cues->setRootIsDecorated(false);
  internals.Cues->setSelectionMode(QAbstractItemView::SingleSelection);
  internals.Cues->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  internals.Cues->header()->setStretchLastSection(true);
  internals.CueMessage = wrappedLabel();

  // Named for ParaView's GUI tests (--test-script), which find widgets by path.
  auto* plan = new QWidget;
  plan->setObjectName(QStringLiteral("Plan"));
  // Wide enough for a figure and its value side by side.
  plan->setMinimumWidth(56 * plan->fontMetrics().averageCharWidth());
  auto* layout = new QVBoxLayout(plan);
  layout->addWidget(internals.Verdict);
  layout->addWidget(internals.Robust);
  layout->addWidget(internals.Suggestions);
  layout->addWidget(internals.Notes);
  layout->addWidget(internals.Figures, 3);
  layout->addWidget(
    wrappedLabel(tr("Cues: choose one to highlight its stretch of the path in the views.")));
  layout->addWidget(internals.Cues, 2);
  layout->addWidget(internals.CueMessage);

  internals.Pages = new QStackedWidget;
  internals.Pages->setObjectName(QStringLiteral("Pages"));
  internals.Pages->addWidget(hint);
  internals.Pages->addWidget(plan);
  internals.RoutesPage = new pqMRNavRoutesPage;
  internals.Pages->addWidget(internals.RoutesPage);
  this->setWidget(internals.Pages);

  internals.UpdateTimer.setSingleShot(true);
  internals.UpdateTimer.setInterval(0);
  QObject::connect(&internals.UpdateTimer, &QTimer::timeout, this, &pqMRNavPlanPanel::updatePanel);

  QObject::connect(&pqActiveObjects::instance(),
                   &pqActiveObjects::sourceChanged,
                   this,
                   &pqMRNavPlanPanel::scheduleUpdate);
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  using PipelineLink = void (pqServerManagerModel::*)(pqPipelineSource*, pqPipelineSource*, int);
  QObject::connect(model,
                   static_cast<PipelineLink>(&pqServerManagerModel::connectionAdded),
                   this,
                   &pqMRNavPlanPanel::scheduleUpdate);
  QObject::connect(model,
                   static_cast<PipelineLink>(&pqServerManagerModel::connectionRemoved),
                   this,
                   &pqMRNavPlanPanel::scheduleUpdate);
  QObject::connect(
    model, &pqServerManagerModel::preSourceRemoved, this, &pqMRNavPlanPanel::forgetSource);
  QObject::connect(model,
                   &pqServerManagerModel::aboutToRemoveServer,
                   &internals.Highlighter,
                   &pqMRNavCueHighlighter::release);
  QObject::connect(
    &internals.Highlighter, &pqMRNavCueHighlighter::lost, this, &pqMRNavPlanPanel::dropChoice);
  QObject::connect(internals.Cues,
                   &QTreeWidget::itemSelectionChanged,
                   this,
                   &pqMRNavPlanPanel::highlightChosenCue);

  this->scheduleUpdate();
}

pqMRNavPlanPanel::~pqMRNavPlanPanel() = default;

void pqMRNavPlanPanel::scheduleUpdate()
{
  this->Internals->UpdateTimer.start();
}

void pqMRNavPlanPanel::scheduleReread()
{
  this->Internals->Reread = true;
  this->Internals->UpdateTimer.start();
}

void pqMRNavPlanPanel::forgetSource(pqPipelineSource* source)
{
  const pqMRNavPlan& plan = this->Internals->Plan;
  if (source == this->Internals->RoutesPage->source()) {
    this->Internals->RoutesPage->display(nullptr);
    this->scheduleReread();
  }
  if (source == plan.Simulator || source == plan.Waveform) {
    this->Internals->Highlighter.clear();
    this->scheduleReread();
  }
}

void pqMRNavPlanPanel::updatePanel()
{
  pqInternals& internals = *this->Internals;
  pqPipelineSource* active = pqActiveObjects::instance().activeSource();
  if (this->showRoutes(active)) {
    return;
  }
  const pqMRNavPlan plan = pqMRNavFindPlan(active, internals.Plan.Waveform);
  if (plan == internals.Plan && !internals.Reread) {
    return;
  }
  internals.Reread = false;
  if (plan != internals.Plan) {
    for (pqPipelineSource* source : { internals.Plan.Simulator, internals.Plan.Waveform }) {
      if (source) {
        QObject::disconnect(source, nullptr, this, nullptr);
      }
    }
    for (pqPipelineSource* source : { plan.Simulator, plan.Waveform }) {
      if (source) {
        QObject::connect(source,
                         QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated),
                         this,
                         &pqMRNavPlanPanel::scheduleReread);
      }
    }
    internals.Plan = plan;
  }
  if (plan.isEmpty()) {
    internals.Highlighter.clear();
    internals.ShownCues.clear();
    internals.Pages->setCurrentIndex(0);
    return;
  }
  this->display(pqMRNavReadResults(plan));
}

void pqMRNavPlanPanel::display(const pqMRNavPlanResults& results)
{
  pqInternals& internals = *this->Internals;
  internals.Pages->setCurrentIndex(1);

  QPalette palette = internals.Verdict->palette();
  switch (results.Verdict) {
    case pqMRNavPlanResults::Navigable:
      internals.Verdict->setText(tr("Navigable"));
      palette.setColor(QPalette::WindowText, kNavigableColor);
      break;
    case pqMRNavPlanResults::Marginal:
      internals.Verdict->setText(tr("Marginal: not safe in every plant member"));
      palette.setColor(QPalette::WindowText, kMarginalColor);
      break;
    case pqMRNavPlanResults::NotNavigable:
      internals.Verdict->setText(tr("Not safely navigable"));
      palette.setColor(QPalette::WindowText, kNotNavigableColor);
      break;
    default:
      internals.Verdict->setText(tr("No verdict yet"));
      palette.setColor(QPalette::WindowText,
                       this->palette().color(QPalette::Disabled, QPalette::WindowText));
  }
  internals.Verdict->setPalette(palette);
  const QString robust = pqMRNavRobustText(results);
  internals.Robust->setText(robust);
  internals.Robust->setVisible(!robust.isEmpty());
  const QString suggestions = pqMRNavSuggestionText(results);
  internals.Suggestions->setText(suggestions);
  internals.Suggestions->setToolTip(pqMRNavSuggestionDetails(results));
  internals.Suggestions->setVisible(!suggestions.isEmpty());
  internals.Notes->setText(results.Notes.join(QLatin1Char('\n')));
  internals.Notes->setVisible(!results.Notes.isEmpty());

  internals.Figures->clear();
  addFigures(internals.Figures, tr("Navigation (Trajectory Simulator)"), results.Navigation);
  addFigures(internals.Figures, tr("Scanner (Gradient Waveform)"), results.Scanner);

  // Data updates that leave the cues as they were (a re-render, a selection)
  // keep the chosen cue and its highlight.
  if (results.Cues == internals.ShownCues) {
    return;
  }
  internals.Highlighter.clear();
  internals.ShownCues = results.Cues;
  const QSignalBlocker blocker(internals.Cues);
  internals.Cues->clear();
  for (const pqMRNavCue& cue : results.Cues) {
    internals.Cues->addTopLevelItem(cueItem(cue, this->style()));
  }
  internals.CueMessage->clear();
}

void pqMRNavPlanPanel::highlightChosenCue()
{
  pqInternals& internals = *this->Internals;
  const QList<QTreeWidgetItem*> chosen = internals.Cues->selectedItems();
  const int row = chosen.isEmpty() ? -1 : internals.Cues->indexOfTopLevelItem(chosen.first());
  if (row < 0 || row >= internals.ShownCues.size() || !internals.Plan.Simulator) {
    internals.Highlighter.clear();
    internals.CueMessage->clear();
    return;
  }
  const pqMRNavCue& cue = internals.ShownCues[row];
  pqOutputPort* trajectory = internals.Plan.Simulator->getOutputPort(0);
  QString message = cue.Message;
  if (!shownInAView(trajectory)) {
    message += QLatin1Char('\n') +
               tr("Show the simulator's Trajectory output to see this stretch highlighted.");
  }
  internals.CueMessage->setText(message);
  internals.Highlighter.highlight(trajectory, cue.FromMillimetres, cue.ToMillimetres);
}

void pqMRNavPlanPanel::dropChoice()
{
  pqInternals& internals = *this->Internals;
  const QSignalBlocker blocker(internals.Cues);
  internals.Cues->clearSelection();
  internals.CueMessage->clear();
}

bool pqMRNavPlanPanel::showRoutes(pqPipelineSource* active)
{
  pqInternals& internals = *this->Internals;
  const bool routes = pqMRNavRoutesPage::isRoutes(active);
  const QList<QPointer<pqPipelineSource>> watched =
    routes ? QList<QPointer<pqPipelineSource>>{ active, pqMRNavFindPlan(active).Simulator }
           : QList<QPointer<pqPipelineSource>>{};
  if (watched != internals.RoutesWatched) {
    for (pqPipelineSource* source : internals.RoutesWatched) {
      if (source) {
        QObject::disconnect(source, nullptr, this, nullptr);
      }
    }
    for (pqPipelineSource* source : watched) {
      if (source) {
        QObject::connect(source,
                         QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated),
                         this,
                         &pqMRNavPlanPanel::scheduleReread);
      }
    }
    // Leaving the routes page shows the plan page again whatever it held.
    if (!routes) {
      internals.Reread = true;
      internals.Plan = pqMRNavPlan();
    }
    internals.RoutesWatched = watched;
  }
  if (!routes) {
    return false;
  }
  // The plan page's connections are dropped with it.
  for (pqPipelineSource* source : { internals.Plan.Simulator, internals.Plan.Waveform }) {
    if (source && !watched.contains(source)) {
      QObject::disconnect(source, nullptr, this, nullptr);
    }
  }
  internals.Plan = pqMRNavPlan();
  internals.Highlighter.clear();
  internals.ShownCues.clear();
  internals.Reread = false;
  internals.Pages->setCurrentIndex(2);
  internals.RoutesPage->display(active);
  return true;
}
