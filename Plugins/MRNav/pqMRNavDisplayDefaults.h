/**
 * @class pqMRNavDisplayDefaults
 * @brief GUI auto-start behaviour: MRNav outputs are shown the way the
 * paper draws them as soon as they are applied — the corridor white and
 * translucent, paths red, the vessel translucent, the time series and the
 * waveform as per-axis line charts with units on the axes.
 *
 * It acts once, when a representation of an MRNav output is added to a
 * view, and only on a look nobody has chosen: not while the GUI loads a
 * state, not on a representation whose colour or opacity is already set,
 * not on a chart view that already has a title (a state loaded from Python
 * brings all of these). Whatever the user or a script changes afterwards
 * stays.
 */
#ifndef pqMRNavDisplayDefaults_h
#define pqMRNavDisplayDefaults_h

#include <QObject>

class pqRepresentation;
class pqView;

class pqMRNavDisplayDefaults : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqMRNavDisplayDefaults(QObject* parent = nullptr);
  ~pqMRNavDisplayDefaults() override = default;

  void startup();
  void shutdown() {}

private:
  Q_DISABLE_COPY(pqMRNavDisplayDefaults)

  void watch(pqView* view);
  void apply(pqView* view, pqRepresentation* representation);
};

#endif
