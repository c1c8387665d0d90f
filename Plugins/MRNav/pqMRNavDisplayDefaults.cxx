#include "pqMRNavDisplayDefaults.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMAnimationScene.h"
#include "vtkSMAnimationSceneProxy.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineController.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMStringVectorProperty.h"

#include <QPointer>
#include <QTimer>

#include <map>
#include <string>
#include <vector>

namespace {

struct SurfaceLook
{
  double color[3];
  double opacity;
  double ambient; ///< keeps a white surface white where the light grazes it
  bool lineTubes; ///< polylines drawn as thick tubes
};

// The colours of pvpython/mrnav/scene.py: the GUI and the offscreen pictures agree.
const SurfaceLook kCorridor = { { 0.92, 0.92, 0.92 }, 0.35, 0.4, false };
const SurfaceLook kPath = { { 0.85, 0.1, 0.1 }, 1.0, 0.0, true };
const SurfaceLook kVessel = { { 0.85, 0.55, 0.5 }, 0.3, 0.0, false };

/// (proxy XML name, output port) → how it looks in a render view.
const std::map<std::pair<std::string, int>, SurfaceLook>& SurfaceLooks()
{
  static const std::map<std::pair<std::string, int>, SurfaceLook> looks = {
    { { "MRNavCorridorTube", 0 }, kCorridor },    { { "MRNavCorridorTube", 1 }, kPath },
    { { "MRNavTrajectorySimulator", 0 }, kPath }, { { "MRNavVesselCenterline", 0 }, kPath },
    { { "MRNavVesselCenterline", 1 }, kVessel },  { { "MRNavVesselPhantom", 1 }, kPath },
    { { "MRNavLumenSurface", 0 }, kVessel },
  };
  return looks;
}

/// A network's look: its branches as tubes coloured by a cell array, with
/// the colour legend shown.
struct ColouredLines
{
  const char* cellArray;
};

const std::map<std::pair<std::string, int>, ColouredLines>& ColouredLooks()
{
  // The network by each branch's flow (its share of the inlet's: where the
  // blood goes), the routes by their rank.
  static const std::map<std::pair<std::string, int>, ColouredLines> looks = {
    { { "MRNavVesselNetwork", 0 }, { "FlowRate" } },
    { { "MRNavVesselRoutes", 0 }, { "RouteRank" } },
  };
  return looks;
}

struct ChartLook
{
  const char* title;
  const char* xArray;
  const char* xTitle;
  const char* yTitle;
  std::vector<const char*> series; ///< x, y, z axis in this order
  std::vector<const char*> labels;
};

const std::map<std::pair<std::string, int>, ChartLook>& ChartLooks()
{
  static const std::map<std::pair<std::string, int>, ChartLook> looks = {
    { { "MRNavTrajectorySimulator", 1 },
      { "Gradient commands",
        "time_s",
        "time (s)",
        "gradient (mT/m)",
        { "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m" },
        { "Gx", "Gy", "Gz" } } },
    { { "MRNavGradientWaveform", 0 },
      { "dB/dt at the evaluation radius per axis",
        "time_s",
        "time (s)",
        "dB/dt (T/s)",
        { "dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s" },
        { "dB/dt x", "dB/dt y", "dB/dt z" } } },
  };
  return looks;
}

const double kAxisColors[3][3] = { { 0.85, 0.1, 0.1 }, { 0.1, 0.6, 0.2 }, { 0.1, 0.3, 0.85 } };

void SetStrings(vtkSMProxy* proxy, const char* name, const std::vector<std::string>& values)
{
  if (auto* property = vtkSMStringVectorProperty::SafeDownCast(proxy->GetProperty(name))) {
    property->SetElements(values);
  }
}

/// True while nobody has chosen a look: the colour and opacity are still
/// the representation's XML defaults (a loaded state has its own).
bool SurfaceUntouched(vtkSMProxy* representation)
{
  for (const char* name : { "DiffuseColor", "Opacity" }) {
    vtkSMProperty* property = representation->GetProperty(name);
    if (!property || !property->IsValueDefault()) {
      return false;
    }
  }
  return true;
}

/// A chart view without a title is one nobody has set up yet.
bool ChartUntouched(vtkSMProxy* view)
{
  const char* title = vtkSMPropertyHelper(view, "ChartTitle").GetAsString();
  return !title || !*title;
}

void ApplySurface(vtkSMProxy* representation, const SurfaceLook& look)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(representation, nullptr, 0);
  vtkSMPropertyHelper(representation, "DiffuseColor").Set(look.color, 3);
  vtkSMPropertyHelper(representation, "AmbientColor").Set(look.color, 3);
  vtkSMPropertyHelper(representation, "Opacity").Set(look.opacity);
  if (look.ambient > 0.0) {
    vtkSMPropertyHelper(representation, "Ambient").Set(look.ambient);
    vtkSMPropertyHelper(representation, "Diffuse").Set(1.0 - look.ambient);
  }
  if (look.lineTubes) {
    vtkSMPropertyHelper(representation, "LineWidth").Set(4.0);
    vtkSMPropertyHelper(representation, "RenderLinesAsTubes").Set(1);
  }
}

void ApplyColouredLines(vtkSMProxy* representation, vtkSMProxy* view, const ColouredLines& look)
{
  vtkSMPVRepresentationProxy::SetScalarColoring(
    representation, look.cellArray, vtkDataObject::CELL);
  vtkSMPVRepresentationProxy::RescaleTransferFunctionToDataRange(representation, false, false);
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(representation, view, true);
  vtkSMPropertyHelper(representation, "LineWidth").Set(5.0);
  vtkSMPropertyHelper(representation, "RenderLinesAsTubes").Set(1);
}

void ApplyChart(vtkSMProxy* representation,
                vtkSMProxy* view,
                const ChartLook& look,
                vtkPVDataInformation* data)
{
  vtkSMPropertyHelper(representation, "UseIndexForXAxis").Set(0);
  vtkSMPropertyHelper(representation, "XArrayName").Set(look.xArray);
  std::vector<std::string> visibility, colors, labels, thickness;
  vtkPVDataSetAttributesInformation* columns = data ? data->GetRowDataInformation() : nullptr;
  for (int n = 0; columns && n < columns->GetNumberOfArrays(); ++n) {
    const std::string name = columns->GetArrayInformation(n)->GetName();
    bool shown = false;
    for (std::size_t axis = 0; axis < look.series.size(); ++axis) {
      if (name == look.series[axis]) {
        shown = true;
        colors.push_back(name);
        for (double c : kAxisColors[axis % 3]) {
          colors.push_back(std::to_string(c));
        }
        labels.push_back(name);
        labels.push_back(look.labels[axis]);
        thickness.push_back(name);
        thickness.push_back("2");
      }
    }
    visibility.push_back(name);
    visibility.push_back(shown ? "1" : "0");
  }
  SetStrings(representation, "SeriesVisibility", visibility);
  SetStrings(representation, "SeriesColor", colors);
  SetStrings(representation, "SeriesLabel", labels);
  SetStrings(representation, "SeriesLineThickness", thickness);
  vtkSMPropertyHelper(view, "ChartTitle").Set(look.title);
  vtkSMPropertyHelper(view, "BottomAxisTitle").Set(look.xTitle);
  vtkSMPropertyHelper(view, "LeftAxisTitle").Set(look.yTitle);
  vtkSMPropertyHelper(view, "ShowLegend").Set(1);
  view->UpdateVTKObjects();
}

} // namespace

pqMRNavDisplayDefaults::pqMRNavDisplayDefaults(QObject* parent) : Superclass(parent) {}

void pqMRNavDisplayDefaults::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  // A representation joins its view after it is registered: only the view
  // knows whether it is a render view or a chart, so listen per view.
  connect(model, &pqServerManagerModel::viewAdded, this, &pqMRNavDisplayDefaults::watch);
  for (pqView* view : model->findItems<pqView*>()) {
    this->watch(view);
  }
}

void pqMRNavDisplayDefaults::watch(pqView* view)
{
  connect(view, &pqView::representationAdded, this, [this, view](pqRepresentation* representation) {
    this->apply(view, representation);
  });
}

void pqMRNavDisplayDefaults::apply(pqView* view, pqRepresentation* representation)
{
  auto* data = qobject_cast<pqDataRepresentation*>(representation);
  if (!data || !data->getInput() || pqApplicationCore::instance()->isLoadingState()) {
    return;
  }
  const std::pair<std::string, int> key(data->getInput()->getProxy()->GetXMLName(),
                                        data->getOutputPortFromInput()->getPortNumber());
  vtkSMProxy* proxy = representation->getProxy();
  const std::string viewType = view->getProxy()->GetXMLName();
  if (viewType == "RenderView") {
    const auto coloured = ColouredLooks().find(key);
    if (coloured != ColouredLooks().end()) {
      if (SurfaceUntouched(proxy)) {
        ApplyColouredLines(proxy, view->getProxy(), coloured->second);
        proxy->UpdateVTKObjects();
      }
      return;
    }
    const auto look = SurfaceLooks().find(key);
    if (look == SurfaceLooks().end() || !SurfaceUntouched(proxy)) {
      return;
    }
    ApplySurface(proxy, look->second);
    if (key.first == "MRNavTrajectorySimulator") {
      // The run is time-aware: ParaView would show its first step, a single
      // point. Show the whole path; the animation toolbar plays it from the
      // start. Deferred until Apply has given the scene the run's steps.
      QPointer<pqServer> server = representation->getServer();
      QTimer::singleShot(0, this, [server]() {
        if (!server) {
          return;
        }
        vtkNew<vtkSMParaViewPipelineController> controller;
        vtkSMProxy* scene = controller->FindAnimationScene(server->session());
        vtkSMAnimationSceneProxy::UpdateAnimationUsingDataTimeSteps(scene); // snap to the steps
        if (auto* animation =
              vtkSMAnimationScene::SafeDownCast(scene ? scene->GetClientSideObject() : nullptr)) {
          animation->GoToLast();
        }
      });
    }
  } else if (viewType == "XYChartView") {
    const auto look = ChartLooks().find(key);
    if (look == ChartLooks().end() || !ChartUntouched(view->getProxy())) {
      return;
    }
    ApplyChart(proxy, view->getProxy(), look->second, data->getInputDataInformation());
  } else {
    return;
  }
  proxy->UpdateVTKObjects();
}
