#ifndef pqMRNavCueHighlighter_h
#define pqMRNavCueHighlighter_h

#include "vtkSmartPointer.h"

#include <QObject>
#include <QPointer>

class pqOutputPort;
class vtkSMSourceProxy;

/**
 * Highlights a stretch of the simulated path, given as an abscissa range, with
 * ParaView's own selection: every view that shows the trajectory draws it, and
 * the selection tools (Clear Selection, Find Data, Extract Selection) apply.
 * One threshold selection source is made per session and reused.
 */
class pqMRNavCueHighlighter : public QObject
{
  Q_OBJECT

public:
  explicit pqMRNavCueHighlighter(QObject* parent = nullptr);
  ~pqMRNavCueHighlighter() override;

  /// `trajectory` needs the point array Abscissas (mm).
  void highlight(pqOutputPort* trajectory, double fromMillimetres, double toMillimetres);
  /// Removes the highlight if it is still ours (the user may have selected since).
  void clear();
  /// Whether the trajectory still shows our selection.
  bool isShown() const;

public Q_SLOTS:
  /// Lets go of the selection proxies, e.g. before their session closes.
  void release();

Q_SIGNALS:
  /// The user selected something else, or cleared the selection.
  void lost();

private Q_SLOTS:
  void checkStillShown();

private:
  bool Changing = false;
  vtkSmartPointer<vtkSMSourceProxy> Threshold;
  vtkSmartPointer<vtkSMSourceProxy> Selection;
  QPointer<pqOutputPort> Port;
};

#endif
