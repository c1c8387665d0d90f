"""The plan laid out as the paper's figures: the 3D view (vessel, white
corridor, red path) beside the charts of curvature, flow, the gradients and
dB/dt per axis. The same layout is saved in the states/ files, shown by the
GUI and rendered offscreen by pvbatch."""

from paraview import simple

from .charts import show_series, style_chart
from .scene import (PATH_COLOR, SCENE_BACKGROUND, set_background, show_vessel_context, solid_color,
                    whole_run_time)

FONT_SIZE = 11


def _chart(layout, cell, source, port, x_array, series, title, x_title, y_title):
    view = simple.CreateView("XYChartView")
    layout.AssignView(cell, view)
    style_chart(view, title, x_title, y_title, font_size=FONT_SIZE)
    show_series(view, source, port, x_array, series)
    return view


def build_plan_layout(name, lumen, corridor, simulator, waveform, outline=None,
                      camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0)):
    """A layout named `name`: the 3D view on the left half, four charts on
    the right. Returns (layout, render view)."""
    layout = simple.CreateLayout(name)
    view = simple.CreateView("RenderView")
    layout.AssignView(0, view)
    view.OrientationAxesVisibility = 1
    set_background(view, SCENE_BACKGROUND)
    show_vessel_context(view, lumen, simple.OutputPort(corridor, 0), outline)
    # The path itself, drawn as a thick tube, so that the GUI's selections
    # (the MRNav Plan panel's cue highlight) show on it.
    path = solid_color(simple.Show(simulator, view), PATH_COLOR)
    path.LineWidth = 5.0
    path.RenderLinesAsTubes = 1
    view.CameraPosition = list(camera_position)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = list(view_up)
    view.ResetCamera()

    # Cell 0 is split into the 3D view (1) and the charts (2); the charts
    # into two rows of two.
    layout.SplitHorizontal(0, 0.5)
    layout.SplitVertical(2, 0.5)
    layout.SplitHorizontal(5, 0.5)
    layout.SplitHorizontal(6, 0.5)
    _chart(layout, 11, simulator, 1, "abscissa_mm", ["curvature_per_mm"],
           "Curvature", "path distance (mm)", "curvature (1/mm)")
    _chart(layout, 12, simulator, 1, "time_s", ["flow_ml_per_s"],
           "Blood flow", "time (s)", "flow (ml/s)")
    _chart(layout, 13, simulator, 1, "time_s", ["gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m"],
           "Gradients", "time (s)", "gradient (mT/m)")
    _chart(layout, 14, waveform, 0, "time_s",
           ["dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s"],
           "dB/dt at 0.5 m", "time (s)", "dB/dt (T/s)")

    end = whole_run_time(simulator)
    if end is not None:
        scene = simple.GetAnimationScene()
        scene.UpdateAnimationUsingDataTimeSteps()
        scene.AnimationTime = end
    simple.SetActiveView(view)
    simple.SetActiveSource(waveform)
    return layout, view
