#include "pqMRNavRoutesPage.h"

#include "pqMRNavPlanLocator.h"
#include "pqMRNavPlanResults.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkStringArray.h"

#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cstring>

namespace {
const QColor kSteerableColor(30, 130, 50);
const QColor kNotSteerableColor(200, 30, 30);
const QColor kMarginalColor(215, 125, 10);

enum Column
{
  RankColumn,
  JunctionsColumn,
  PlanColumn,
  LengthColumn,
  ClearanceColumn,
  MarginColumn,
  BranchesColumn
};

QJsonArray routeTable(pqPipelineSource* routes)
{
  vtkDataObject* data = pqMRNavClientSideOutput(routes, 0);
  auto* text =
    data ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("RouteTable"))
         : nullptr;
  if (!text || text->GetNumberOfValues() < 1) {
    return QJsonArray();
  }
  return QJsonDocument::fromJson(QByteArray::fromStdString(text->GetValue(0))).array();
}

QString millimetres(double value, int decimals)
{
  return QString::number(value, 'f', decimals);
}

// The verdict of the plan fed by the chosen route, when a simulator
// downstream has run since the routes last changed: older results belong
// to another route.
QPair<QString, QColor> planVerdict(pqPipelineSource* routes)
{
  const pqMRNavPlan plan = pqMRNavFindPlan(routes);
  if (!plan.Simulator) {
    return { QObject::tr("no simulator"), QColor() };
  }
  vtkDataObject* route = pqMRNavClientSideOutput(routes, 0);
  for (pqPipelineSource* stage : { plan.Simulator, plan.Waveform }) {
    vtkDataObject* run = stage ? pqMRNavClientSideOutput(stage, 0) : nullptr;
    if (stage && (!route || !run || run->GetMTime() < route->GetMTime())) {
      return { QObject::tr("not run yet"), QColor() };
    }
  }
  switch (pqMRNavReadResults(plan).Verdict) {
    case pqMRNavPlanResults::Navigable:
      return { QObject::tr("navigable"), kSteerableColor };
    case pqMRNavPlanResults::Marginal:
      return { QObject::tr("marginal"), kMarginalColor };
    case pqMRNavPlanResults::NotNavigable:
      return { QObject::tr("not navigable"), kNotSteerableColor };
    default:
      return { plan.Waveform ? QObject::tr("no verdict") : QObject::tr("no waveform"), QColor() };
  }
}
} // namespace

pqMRNavRoutesPage::pqMRNavRoutesPage(QWidget* parent) : Superclass(parent)
{
  // Named for ParaView's GUI tests (--test-script), which find widgets by path.
  this->setObjectName(QStringLiteral("Routes"));
  this->Summary = new QLabel;
  this->Summary->setObjectName(QStringLiteral("RouteSummary"));
  this->Summary->setWordWrap(true);
  this->Summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

  this->List = new QTreeWidget;
  this->List->setObjectName(QStringLiteral("RouteList"));
  this->List->setHeaderLabels({ tr("Route"),
                                tr("Junctions"),
                                tr("Plan"),
                                tr("Length (mm)"),
                                tr("Clearance (mm)"),
                                tr("Worst junction margin (mT/m)"),
                                tr("Branches") });
  this->List->setRootIsDecorated(false);
  this->List->setSelectionMode(QAbstractItemView::SingleSelection);
  this->List->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  this->List->header()->setStretchLastSection(true);

  this->Chosen = new QLabel;
  this->Chosen->setObjectName(QStringLiteral("ChosenRoute"));
  this->Chosen->setWordWrap(true);
  QFont bold = this->Chosen->font();
  bold.setBold(true);
  this->Chosen->setFont(bold);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(this->Summary);
  layout->addWidget(this->List, 1);
  layout->addWidget(this->Chosen);

  QObject::connect(
    this->List, &QTreeWidget::itemSelectionChanged, this, &pqMRNavRoutesPage::chooseRoute);
}

bool pqMRNavRoutesPage::isRoutes(pqPipelineSource* source)
{
  const char* name = source ? source->getProxy()->GetXMLName() : nullptr;
  return name && std::strcmp(name, "MRNavVesselRoutes") == 0;
}

void pqMRNavRoutesPage::display(pqPipelineSource* routes)
{
  this->Routes = routes;
  const QSignalBlocker blocker(this->List);
  this->List->clear();
  this->Chosen->clear();
  if (!routes) {
    return;
  }
  vtkSMProxy* proxy = routes->getProxy();
  const QString error = pqMRNavLastError(routes);
  const QJsonArray table = routeTable(routes);
  if (!error.isEmpty() || table.isEmpty()) {
    this->Summary->setText(error.isEmpty() ? tr("Apply MRNav Vessel Routes to search its routes.")
                                           : tr("No routes: %1").arg(error));
    return;
  }
  const double gmax = vtkSMPropertyHelper(proxy, "MaximumGradient").GetAsDouble();
  const int chosen = vtkSMPropertyHelper(proxy, "ChosenRoute").GetAsInt();
  this->Summary->setText(
    (table.size() == 1
       ? tr("One route from the injection site")
       : tr("%1 routes from the injection site, cheapest first,").arg(table.size())) +
    tr(" judged at G_max %1 mT/m. Choose one to feed it to the corridor, simulator and waveform "
       "downstream.")
      .arg(gmax, 0, 'f', 1));

  // The chosen route's plan, read once for its row and the line under the list.
  const QPair<QString, QColor> verdict =
    chosen > 0 ? planVerdict(routes) : QPair<QString, QColor>();
  auto* all = new QTreeWidgetItem(this->List, { tr("all") });
  all->setToolTip(RankColumn, tr("Every route found (Chosen Route 0)"));
  QTreeWidgetItem* current = chosen == 0 ? all : nullptr;
  for (const QJsonValue& value : table) {
    const QJsonObject route = value.toObject();
    const int rank = route.value(QStringLiteral("rank")).toInt();
    const bool steerable = route.value(QStringLiteral("steerable")).toBool();
    const int junctions = route.value(QStringLiteral("junctions")).toInt();
    QString junctionText = junctions == 0 ? tr("none")
                           : steerable    ? tr("steerable (%1)").arg(junctions)
                                          : tr("not steerable");
    auto* item = new QTreeWidgetItem(this->List);
    item->setText(RankColumn, QString::number(rank));
    item->setText(JunctionsColumn, junctionText);
    item->setForeground(JunctionsColumn, steerable ? kSteerableColor : kNotSteerableColor);
    item->setText(LengthColumn,
                  millimetres(route.value(QStringLiteral("length_mm")).toDouble(), 1));
    item->setText(ClearanceColumn,
                  millimetres(route.value(QStringLiteral("min_clearance_mm")).toDouble(), 2));
    item->setText(
      MarginColumn,
      junctions == 0
        ? QStringLiteral("–")
        : millimetres(route.value(QStringLiteral("worst_junction_margin_mT_per_m")).toDouble(), 1));
    item->setText(BranchesColumn, route.value(QStringLiteral("branches")).toString());
    const QJsonArray at = route.value(QStringLiteral("worst_junction_mm")).toArray();
    if (at.size() == 3) {
      item->setToolTip(MarginColumn,
                       tr("Worst junction at %1, %2, %3 mm (LPS)")
                         .arg(at[0].toDouble(), 0, 'f', 1)
                         .arg(at[1].toDouble(), 0, 'f', 1)
                         .arg(at[2].toDouble(), 0, 'f', 1));
    }
    if (rank == chosen) {
      current = item;
      item->setText(PlanColumn, verdict.first);
      if (verdict.second.isValid()) {
        item->setForeground(PlanColumn, verdict.second);
      }
    }
  }
  if (current) {
    current->setSelected(true);
    this->List->setCurrentItem(current);
  }
  // The chosen route's verdict under the list too, in its colour: the
  // chosen row is drawn in the selection's.
  QPalette palette = this->Chosen->palette();
  palette.setColor(QPalette::WindowText, this->palette().color(QPalette::WindowText));
  if (chosen > 0) {
    this->Chosen->setText(tr("Route %1 feeds the filters downstream. Its plan: %2. Select the "
                             "trajectory simulator or the gradient waveform to see it whole.")
                            .arg(chosen)
                            .arg(verdict.first));
    if (verdict.second.isValid()) {
      palette.setColor(QPalette::WindowText, verdict.second);
    }
  }
  this->Chosen->setPalette(palette);
}

void pqMRNavRoutesPage::chooseRoute()
{
  const QList<QTreeWidgetItem*> chosen = this->List->selectedItems();
  if (!this->Routes || chosen.isEmpty()) {
    return;
  }
  // Row 0 is every route; row N is route N.
  const int route = this->List->indexOfTopLevelItem(chosen.first());
  vtkSMProxy* proxy = this->Routes->getProxy();
  if (vtkSMPropertyHelper(proxy, "ChosenRoute").GetAsInt() == route) {
    return;
  }
  vtkSMPropertyHelper(proxy, "ChosenRoute").Set(route);
  proxy->UpdateVTKObjects();
  // As Apply would, and the plan downstream too (the waveform updates the
  // simulator), so that the list shows the chosen route's verdict.
  this->Routes->updatePipeline();
  const pqMRNavPlan plan = pqMRNavFindPlan(this->Routes);
  if (route > 0 && (plan.Waveform || plan.Simulator)) {
    (plan.Waveform ? plan.Waveform : plan.Simulator)->updatePipeline();
  }
  pqApplicationCore::instance()->render();
}
