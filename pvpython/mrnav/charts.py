"""Line charts of tables with ParaView's XY chart view, styled once for the
GUI layouts and the offscreen pictures alike: axis titles with units, one
colour per gradient axis (x red, y green, z blue), short legend labels.

The offscreen charts of a process share one chart view (chart_view), made on
first use: the representations of a table are made once and reused by every
chart of it, their series settings put back to a new representation's
before each chart sets its own."""

import atexit
import contextlib

from paraview import simple

AXIS_COLORS = {"x": (0.85, 0.1, 0.1), "y": (0.1, 0.6, 0.2), "z": (0.1, 0.3, 0.85)}
LABELS = {"curvature_per_mm": "curvature", "flow_ml_per_s": "flow",
          "gx_mT_per_m": "Gx", "gy_mT_per_m": "Gy", "gz_mT_per_m": "Gz",
          "dbdt_x_T_per_s": "dB/dt x", "dbdt_y_T_per_s": "dB/dt y", "dbdt_z_T_per_s": "dB/dt z"}


def _axis_of(series_name):
    if series_name in ("gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m"):
        return series_name[1]
    if series_name.startswith("dbdt_"):
        return series_name[5]
    return None


def style_chart(view, title, x_title, y_title, font_size=None):
    view.ChartTitle = title
    view.BottomAxisTitle = x_title
    view.LeftAxisTitle = y_title
    view.ShowLegend = 1
    if font_size:
        for prefix in ("ChartTitle", "LeftAxisTitle", "BottomAxisTitle", "LeftAxisLabel",
                       "BottomAxisLabel", "Legend"):
            setattr(view, prefix + "FontSize", font_size + (3 if prefix == "ChartTitle" else 0))


def _style_series(display, x_array, series):
    display.UseIndexForXAxis = 0
    display.XArrayName = x_array
    display.SeriesVisibility = list(series)
    colors, labels, thickness = [], [], []
    for name in series:
        axis = _axis_of(name)
        if axis:
            colors += [name] + [str(c) for c in AXIS_COLORS[axis]]
        labels += [name, LABELS.get(name, name)]
        thickness += [name, "2"]
    if colors:
        display.SeriesColor = colors
    display.SeriesLabel = labels
    display.SeriesLineThickness = thickness
    return display


def show_series(view, source, port, x_array, series):
    """`series` (column names) of output `port` against `x_array`."""
    return _style_series(simple.Show(simple.OutputPort(source, port), view), x_array, series)


def registered(proxy, group):
    """Whether `proxy` is still registered in `group` of the active session
    (ResetSession or Delete unregister it)."""
    from paraview import servermanager

    if servermanager.ActiveConnection is None:
        return False
    manager = servermanager.ProxyManager()
    return manager is not None and bool(manager.GetProxyName(group, proxy.SMProxy))


@contextlib.contextmanager
def keeping_active_objects():
    """Leaves the active view and source as they were: a chart is no change
    to the session a script works in."""
    view, source = simple.GetActiveView(), simple.GetActiveSource()
    try:
        yield
    finally:
        simple.SetActiveView(view)
        simple.SetActiveSource(source)


def release_view(view):
    """Deletes a kept view while its session and X display are still there.
    A render window left to the interpreter's end (a script that calls
    sys.exit) is torn down after the display: X error GLXBadContext."""
    try:
        if view is not None and registered(view, "views"):
            simple.Delete(view)
    except Exception:  # the session is already gone: nothing left to release
        pass


# The chart view of the offscreen charts, and the series settings each of its
# representations had when made.
_CHARTS = {"view": None, "defaults": {}}
# What a chart sets on a representation (and is put back before the next).
_SERIES_PROPERTIES = ("UseIndexForXAxis", "XArrayName", "SeriesVisibility", "SeriesColor",
                      "SeriesLabel", "SeriesLineThickness")


@atexit.register
def release_chart_view():
    """The chart view, deleted (at exit, while the X display is still there;
    see release_view)."""
    view = _CHARTS["view"]
    _CHARTS["view"], _CHARTS["defaults"] = None, {}
    release_view(view)


def chart_view(size):
    """The chart view of this process's offscreen charts, at `size` (pixels),
    with every earlier chart's curves hidden. Made on first use; the active
    view stays as it was."""
    view = _CHARTS["view"]
    if view is None or not registered(view, "views"):
        with keeping_active_objects():
            view = simple.CreateView("XYChartView")
        _CHARTS["view"], _CHARTS["defaults"] = view, {}
    else:
        for representation in view.Representations:
            representation.Visibility = 0
    view.ViewSize = list(size)
    return view


def _chart_display(view, source, port):
    """The representation of output `port` of `source` in the chart view,
    shown, with the series settings of a new one."""
    display = simple.Show(simple.OutputPort(source, port), view)
    key = display.GetGlobalIDAsString()
    defaults = _CHARTS["defaults"].get(key)
    if defaults is None:
        _CHARTS["defaults"][key] = {name: _value(display.GetPropertyValue(name))
                                    for name in _SERIES_PROPERTIES}
    else:
        for name, value in defaults.items():
            setattr(display, name, value)
    return display


def _value(value):
    return list(value) if hasattr(value, "__len__") and not isinstance(value, str) else value


def _save(view, path, size):
    # A chart lays itself out as it paints: rendered once before the
    # screenshot's render, as a new view was, the labels settle where they
    # would (one paint after an earlier chart would keep some of its layout).
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    return path


def save_line_chart(table_source, path, x_array, series, title, x_title, y_title,
                    size=(1000, 600), port=0):
    """One chart: `series` (column names) against `x_array`, axis titles with units."""
    view = chart_view(size)
    style_chart(view, title, x_title, y_title)
    _style_series(_chart_display(view, table_source, port), x_array, series)
    return _save(view, path, size)


def save_comparison_chart(curves, path, title, x_title, y_title, size=(1000, 600)):
    """Several curves in one chart; each is (source, port, x_array, y_array,
    rgb, label), e.g. the same gradient axis for Tp = 100 ms and 200 ms."""
    view = chart_view(size)
    style_chart(view, title, x_title, y_title)
    # One representation per output port in a view: the curves of one port
    # (the three axes of one run) are its series, set together, or each
    # would replace the one before.
    series = {}
    for source, port, x_array, y_array, rgb, label in curves:
        entry = series.setdefault((id(source), port), {"source": source, "port": port,
                                                       "x": x_array, "curves": []})
        entry["curves"].append((y_array, rgb, label))
    for entry in series.values():
        display = _chart_display(view, entry["source"], entry["port"])
        display.UseIndexForXAxis = 0
        display.XArrayName = entry["x"]
        display.SeriesVisibility = [y for y, _, _ in entry["curves"]]
        display.SeriesColor = [v for y, rgb, _ in entry["curves"]
                               for v in [y] + [str(c) for c in rgb]]
        display.SeriesLabel = [v for y, _, label in entry["curves"] for v in (y, label)]
        display.SeriesLineThickness = [v for y, _, _ in entry["curves"] for v in (y, "2")]
    return _save(view, path, size)
