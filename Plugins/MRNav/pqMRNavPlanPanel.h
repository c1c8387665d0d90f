#ifndef pqMRNavPlanPanel_h
#define pqMRNavPlanPanel_h

#include <QDockWidget>
#include <QScopedPointer>

class pqPipelineSource;

/**
 * Dock panel of the plan around the active source: the verdict, the key
 * figures of the simulated run and of its scanner waveform, and the cues.
 * Choosing a cue highlights its stretch of the path in the views. With an
 * MRNav Vessel Routes filter active, its routes instead (pqMRNavRoutesPage).
 */
class pqMRNavPlanPanel : public QDockWidget
{
  Q_OBJECT
  using Superclass = QDockWidget;

public:
  explicit pqMRNavPlanPanel(QWidget* parent = nullptr);
  ~pqMRNavPlanPanel() override;

private Q_SLOTS:
  void scheduleUpdate();
  void scheduleReread();
  void forgetSource(pqPipelineSource* source);
  void updatePanel();
  void highlightChosenCue();
  void dropChoice();

private:
  void display(const struct pqMRNavPlanResults& results);
  /// The routes page when `active` is an MRNav Vessel Routes filter (true),
  /// else nothing (false).
  bool showRoutes(pqPipelineSource* active);

  class pqInternals;
  QScopedPointer<pqInternals> Internals;
};

#endif
