#include "pqMRNavCueHighlighter.h"

#include "pqApplicationCore.h"
#include "pqOutputPort.h"
#include "pqSelectionManager.h"
#include "pqServer.h"
#include "pqUndoStack.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMSelectionHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSelectionNode.h"

#include <QScopedValueRollback>

#include <algorithm>

namespace {
// Only a custom application may lack it; the selection then works without the
// toolbar's Clear Selection knowing about it.
pqSelectionManager* selectionManager()
{
  return qobject_cast<pqSelectionManager*>(
    pqApplicationCore::instance()->manager(QStringLiteral("SelectionManager")));
}

// A threshold narrower than the spacing of the path's samples would select
// no point at all: a cue at one abscissa gets a short stretch around it.
constexpr double kMinimumWidthMillimetres = 1.0;
} // namespace

pqMRNavCueHighlighter::pqMRNavCueHighlighter(QObject* parent) : QObject(parent)
{
  if (pqSelectionManager* manager = selectionManager()) {
    QObject::connect(manager,
                     &pqSelectionManager::selectionChanged,
                     this,
                     &pqMRNavCueHighlighter::checkStillShown);
  }
}

pqMRNavCueHighlighter::~pqMRNavCueHighlighter() = default;

void pqMRNavCueHighlighter::highlight(pqOutputPort* trajectory,
                                      double fromMillimetres,
                                      double toMillimetres)
{
  // A highlight is a view of the results, not an edit of the pipeline.
  SCOPED_UNDO_EXCLUDE();
  vtkSMSourceProxy* source = trajectory->getSourceProxy();
  if (!this->Threshold || this->Threshold->GetSession() != source->GetSession()) {
    vtkSMSessionProxyManager* pxm = trajectory->getServer()->proxyManager();
    this->Threshold.TakeReference(
      vtkSMSourceProxy::SafeDownCast(pxm->NewProxy("sources", "ThresholdSelectionSource")));
    vtkSMPropertyHelper(this->Threshold, "FieldType").Set(vtkSelectionNode::POINT);
    vtkSMPropertyHelper(this->Threshold, "ArrayName").Set("Abscissas");
    // ParaView's selection tools expect the selection input to be an
    // AppendSelections proxy, as the views make it.
    this->Selection.TakeReference(vtkSMSourceProxy::SafeDownCast(
      vtkSMSelectionHelper::NewAppendSelectionsFromSelectionSource(this->Threshold)));
  }

  const double middle = 0.5 * (fromMillimetres + toMillimetres);
  const double half = 0.5 * std::max(toMillimetres - fromMillimetres, kMinimumWidthMillimetres);
  const double range[2] = { middle - half, middle + half };
  vtkSMPropertyHelper(this->Threshold, "Thresholds").Set(range, 2);
  this->Threshold->UpdateVTKObjects();
  this->Selection->UpdateVTKObjects();

  if (this->Port != trajectory) {
    this->clear();
  }
  const QScopedValueRollback<bool> changing(this->Changing, true);
  this->Port = trajectory;
  trajectory->setSelectionInput(this->Selection, 0);
  if (pqSelectionManager* manager = selectionManager()) {
    manager->select(trajectory);
  } else {
    trajectory->renderAllViews();
  }
}

bool pqMRNavCueHighlighter::isShown() const
{
  return this->Port && this->Selection && this->Port->getSelectionInput() == this->Selection;
}

void pqMRNavCueHighlighter::clear()
{
  SCOPED_UNDO_EXCLUDE();
  const QScopedValueRollback<bool> changing(this->Changing, true);
  if (this->isShown()) {
    if (pqSelectionManager* manager = selectionManager()) {
      manager->clearSelection(this->Port);
    } else {
      this->Port->setSelectionInput(nullptr, 0);
      this->Port->renderAllViews();
    }
  }
  this->Port = nullptr;
}

void pqMRNavCueHighlighter::checkStillShown()
{
  if (!this->Changing && this->Port && !this->isShown()) {
    this->Port = nullptr;
    Q_EMIT this->lost();
  }
}

void pqMRNavCueHighlighter::release()
{
  this->clear();
  this->Selection = nullptr;
  this->Threshold = nullptr;
}
