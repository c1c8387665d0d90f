#ifndef pqMRNavRoutesPage_h
#define pqMRNavRoutesPage_h

#include "pqPipelineSource.h"

#include <QPointer>
#include <QWidget>

class QLabel;
class QTreeWidget;

/**
 * The routes of an MRNav Vessel Routes filter, as its RouteTable lists them
 * (every route found, whatever the chosen one): rank, whether each junction
 * can be steered, length, clearance, the worst junction's margin against
 * G_max, and the plan's verdict once a simulator downstream has run the
 * chosen route. Choosing a row sets the filter's Chosen Route (the first
 * row, every route) and updates the pipeline, so that the corridor,
 * simulator and waveform fed by it plan that route; a saved state keeps the
 * choice.
 */
class pqMRNavRoutesPage : public QWidget
{
  Q_OBJECT
  using Superclass = QWidget;

public:
  explicit pqMRNavRoutesPage(QWidget* parent = nullptr);

  /// Shows `routes`'s table (an MRNav Vessel Routes source).
  void display(pqPipelineSource* routes);
  pqPipelineSource* source() const { return this->Routes; }

  /// Whether `source` is an MRNav Vessel Routes filter.
  static bool isRoutes(pqPipelineSource* source);

private Q_SLOTS:
  void chooseRoute();

private:
  QPointer<pqPipelineSource> Routes;
  QLabel* Summary = nullptr;
  QTreeWidget* List = nullptr;
  QLabel* Chosen = nullptr;
};

#endif
