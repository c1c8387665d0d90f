"""The operator view: the ParaView GUI watching a running navigation.

    ./mrnav gui --script=Navigator/Live/operator_view.py
    ./mrnav navigate --demo --monitor-port 18945      # in another terminal

Builds one layout: on the left the 3D view (the planned path's corridor as a
translucent white tube, the planned centre line in grey, the sphere's tracked
path so far in red with its latest position as a ball, and a status line),
on the right the line chart of the gradient commands Gx, Gy, Gz (mT/m)
against time. The MRNav Navigator Monitor live source behind it reconnects
by itself, so the GUI may be opened before or after the navigator starts (the
navigator replays its run to a late monitor); the camera frames the path
when the first path arrives (and again when a new run brings another path).

MRNAV_MONITOR_HOST and MRNAV_MONITOR_PORT choose another address (default
127.0.0.1:18945). Runs in the GUI only (paraview --script=...): ParaView's
live sources are refreshed by the GUI's timer; pvbatch has none."""

import os

from paraview import simple

# The project's colours (as pvpython/mrnav/scene.py and charts.py).
PATH_COLOR = [0.85, 0.1, 0.1]
CORRIDOR_COLOR = [0.92, 0.92, 0.92]
CENTERLINE_COLOR = [0.35, 0.35, 0.4]
SCENE_BACKGROUND = [0.82, 0.84, 0.88]
TEXT_COLOR = [0.1, 0.1, 0.15]
AXIS_COLORS = {"Gx": (0.85, 0.1, 0.1), "Gy": (0.1, 0.6, 0.2), "Gz": (0.1, 0.3, 0.85)}

# The status line: the connection, the navigator's STATUS, the latest sample.
STATUS_EXPRESSION = (
    "'\\n'.join([NavigatorConnection.GetValue(0),"
    " NavigatorStatus.GetValue(0) or 'waiting for the navigator',"
    " ('t = %.1f s   deviation from the plan %.2f mm' %"
    " (input.PointData['Time'][-1], input.PointData['Deviation'][-1]))"
    " if input.GetNumberOfPoints() else ''])")


def _load_plugin():
    if hasattr(simple, "MRNavNavigatorMonitor"):
        return  # PV_PLUGIN_PATH (./mrnav gui) loaded it
    try:
        from mrnav.plugin import load_plugin
        load_plugin()
    except ImportError:
        simple.LoadPlugin(os.environ["MRNAV_PLUGIN"], remote=False, ns=vars(simple))


def _solid(display, rgb, opacity=1.0):
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = list(rgb)
    display.DiffuseColor = list(rgb)
    display.Opacity = opacity
    return display


def build_operator_view(host="127.0.0.1", port=18945, name="Operator view"):
    """The monitor, its displays and the layout. Returns (monitor, layout,
    render view, chart view)."""
    _load_plugin()
    monitor = simple.MRNavNavigatorMonitor(registrationName="Navigator", Host=host,
                                           MonitorPort=port)
    sphere = simple.OutputPort(monitor, 0)
    planned = simple.OutputPort(monitor, 1)
    gradients = simple.OutputPort(monitor, 2)
    corridor = simple.Tube(registrationName="Corridor", Input=planned)
    corridor.Scalars = ["POINTS", "CorridorRadius"]
    corridor.VaryRadius = "By Absolute Scalar"
    corridor.Radius = 1.0  # ignored by "By Absolute Scalar": the radius is CorridorRadius
    corridor.NumberofSides = 24
    status = simple.PythonAnnotation(registrationName="Status", Input=sphere,
                                     ArrayAssociation="Field Data",
                                     Expression=STATUS_EXPRESSION)

    layout = simple.CreateLayout(name)
    view = simple.CreateView("RenderView")
    layout.AssignView(0, view)
    layout.SplitHorizontal(0, 0.58)
    view.Background = SCENE_BACKGROUND
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 1

    tube = _solid(simple.Show(corridor, view), CORRIDOR_COLOR, opacity=0.35)
    tube.Ambient = 0.4
    tube.Diffuse = 0.6
    line = _solid(simple.Show(planned, view), CENTERLINE_COLOR)
    line.LineWidth = 1.5
    path = _solid(simple.Show(sphere, view), PATH_COLOR)
    path.LineWidth = 4.0
    path.RenderLinesAsTubes = 1
    path.PointSize = 14.0
    path.RenderPointsAsSpheres = 1
    text = simple.Show(status, view)
    text.WindowLocation = "Upper Left Corner"
    text.FontSize = 14
    text.Justification = "Left"
    text.Color = TEXT_COLOR

    chart = simple.CreateView("XYChartView")
    layout.AssignView(2, chart)
    chart.ChartTitle = "Gradient commands"
    chart.BottomAxisTitle = "time (s)"
    chart.LeftAxisTitle = "gradient (mT/m)"
    chart.ShowLegend = 1
    traces = simple.Show(gradients, chart)
    traces.AttributeType = "Row Data"
    traces.UseIndexForXAxis = 0
    traces.XArrayName = "Time"
    traces.SeriesVisibility = list(AXIS_COLORS)
    traces.SeriesColor = [v for name, rgb in AXIS_COLORS.items()
                          for v in [name] + [str(c) for c in rgb]]
    traces.SeriesLineThickness = [v for name in AXIS_COLORS for v in (name, "2")]

    # Frame the path once it comes. The live timer updates the monitor and
    # renders; UpdateDataEvent follows every update of its data.
    framed = {"bounds": None}

    def frame(caller=None, event=None):
        info = monitor.GetDataInformation(1)
        if info.GetNumberOfPoints() == 0:
            return
        bounds = tuple(round(b, 3) for b in info.GetBounds())
        if bounds != framed["bounds"]:
            framed["bounds"] = bounds
            view.CameraPosition = [1.0, -1.2, 0.6]
            view.CameraFocalPoint = [0.0, 0.0, 0.0]
            view.CameraViewUp = [0.0, 0.0, 1.0]
            view.ResetCamera()

    monitor.SMProxy.AddObserver("UpdateDataEvent", frame)
    view.CameraPosition = [1.0, -1.2, 0.6]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    simple.SetActiveView(view)
    simple.SetActiveSource(monitor)
    simple.Render(view)
    simple.Render(chart)
    frame()
    return monitor, layout, view, chart


if __name__ != "operator_view":  # run as the GUI's --script, not imported
    build_operator_view(os.environ.get("MRNAV_MONITOR_HOST", "127.0.0.1"),
                        int(os.environ.get("MRNAV_MONITOR_PORT", "18945")))
