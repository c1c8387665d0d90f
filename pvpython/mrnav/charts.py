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
          "gx_mT_per_m": "Gx (L)", "gy_mT_per_m": "Gy (P)", "gz_mT_per_m": "Gz (S)",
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
                    size=(1000, 600), port=0, marks=(), x_range=None, y_range=None):
    """One chart: `series` (column names) against `x_array`, axis titles
    with units; `marks` (Mark) drawn with them, the axes over `x_range`,
    `y_range` ((low, high)) where given. No `table_source`: the marks alone."""
    view = chart_view(size)
    style_chart(view, title, x_title, y_title)
    if table_source is not None:
        _style_series(_chart_display(view, table_source, port), x_array, series)
    with _drawn_marks(view, marks, x_range, y_range):
        return _save(view, path, size)


class Mark:
    """What a chart draws besides its table's series, from values given
    here (limits, shaded stretches, a curve of another data set), as plots
    of the view's own VTK chart: no ParaView representation to make (0.2-0.4
    s each). kind: "line" (y against x; dashed), "points" (markers) or
    "band" (shaded between y and y2, over the stretches where `shown` is
    true). An empty `label` keeps it out of the legend."""

    def __init__(self, kind, x, y, rgb, label="", y2=None, shown=None, dashed=False,
                 width=2.0, opacity=1.0):
        self.kind, self.x, self.y, self.y2, self.shown = kind, list(x), list(y), y2, shown
        self.rgb, self.label, self.dashed, self.width, self.opacity = rgb, label, dashed, width, opacity

    def table(self):
        from vtkmodules.vtkCommonCore import vtkCharArray, vtkDoubleArray
        from vtkmodules.vtkCommonDataModel import vtkTable

        table = vtkTable()
        columns = [("x", self.x), ("y", self.y)]
        if self.y2 is not None:
            columns.append(("y2", self.y2))
        for name, values in columns:
            column = vtkDoubleArray()
            column.SetName(name)
            for value in values:
                column.InsertNextValue(value)
            table.AddColumn(column)
        if self.shown is not None:
            mask = vtkCharArray()
            mask.SetName("shown")
            for value in self.shown:
                mask.InsertNextValue(chr(1) if value else chr(0))
            table.AddColumn(mask)
        return table

    def plot(self, chart):
        """The plot of this mark, added to `chart` (a vtkChartXY)."""
        from vtkmodules.vtkChartsCore import vtkChart, vtkPlotPoints
        from vtkmodules.vtkRenderingContext2D import vtkPen

        kind = {"line": vtkChart.LINE, "points": vtkChart.POINTS, "band": vtkChart.AREA}
        plot = chart.AddPlot(kind[self.kind])
        table = self.table()
        plot.SetInputData(table, "x", "y")
        r, g, b = self.rgb
        if self.kind == "band":
            plot.SetInputArray(2, "y2")
            if self.shown is not None:
                plot.SetValidPointMaskName("shown")
            plot.GetBrush().SetColorF(r, g, b, self.opacity)
            plot.SetColor(r, g, b)
            plot.GetPen().SetLineType(vtkPen.NO_PEN)
        else:
            plot.SetColor(r, g, b)
            plot.SetWidth(self.width)
            if self.dashed:
                plot.GetPen().SetLineType(vtkPen.DASH_LINE)
            if self.kind == "points":
                plot.SetMarkerStyle(vtkPlotPoints.DIAMOND)
                plot.SetMarkerSize(7.0)
        plot.SetLabel(self.label)
        plot.SetLegendVisibility(bool(self.label))
        # The table lives as long as the plot.
        plot.mark_table = table
        return plot


@contextlib.contextmanager
def _drawn_marks(view, marks, x_range, y_range):
    """`marks` on the chart of `view` and its axes over the ranges given,
    while the chart is saved; the chart as it was afterwards."""
    chart = view.GetClientSideObject().GetChart()
    plots = [mark.plot(chart) for mark in marks]
    # Shading under the curves: the bands first in the chart's order.
    for plot, mark in zip(plots, marks):
        if mark.kind == "band":
            while chart.LowerPlot(plot) > 0:
                pass
    for axis, limits in (("Bottom", x_range), ("Left", y_range)):
        if limits is not None:
            setattr(view, axis + "AxisUseCustomRange", 1)
            setattr(view, axis + "AxisRangeMinimum", limits[0])
            setattr(view, axis + "AxisRangeMaximum", limits[1])
    try:
        yield
    finally:
        for plot in plots:
            chart.RemovePlotInstance(plot)
        for axis in ("Bottom", "Left"):
            setattr(view, axis + "AxisUseCustomRange", 0)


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


# The marks of the plan's charts (plan.py), from what the run recorded: the
# waveform's field data (its limits, the verdict, the gradient frame), the
# simulator's time series (the clamped commands) and the waveform's table.
LIMIT_RGB = (0.15, 0.15, 0.15)
MARGIN_RGB = (0.55, 0.55, 0.55)
CLAMPED_RGB = (1.0, 0.6, 0.1)
PATH_RGB = (0.1, 0.3, 0.85)


def field_value(field, name, default=None, component=0):
    """A number (or text) of `field` (vtkFieldData), `default` when absent."""
    array = field.GetAbstractArray(name)
    if array is None or array.GetNumberOfValues() <= component:
        return default
    if array.IsA("vtkDataArray"):
        return array.GetComponent(0, component) if array.GetNumberOfComponents() > 1 \
            else array.GetTuple1(component)
    return array.GetValue(component)


def field_texts(field, name):
    array = field.GetAbstractArray(name)
    return [] if array is None else [array.GetValue(n) for n in range(array.GetNumberOfValues())]


def column_values(table, name):
    """The values of column `name` of a vtkTable, or of a {name: array} dict."""
    column = table.get(name) if isinstance(table, dict) else table.GetColumnByName(name)
    return [] if column is None else [column.GetValue(n) for n in range(column.GetNumberOfTuples())]


def rounded(value):
    """`value` with at most one decimal, none when whole: 40, 0.5, 3.6."""
    return ("%.1f" % value).rstrip("0").rstrip(".")


def symmetric_range(field, series, names=("gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m")):
    """The gradient chart's y range: +-G_max and the commands, with room."""
    top = max([abs(v) for name in names for v in column_values(series, name)] +
              [field_value(field, "Limit.gmax_mT_per_m", 0.0), 1e-3])
    return (-1.12 * top, 1.12 * top)


def gradient_marks(field, times, saturated, end):
    """±G_max (per axis, dashed), ±G_max less the control margin (dotted
    grey) and the commands clamped at G_max (shaded, each over the sample
    period it was held) of gradients.png, over 0..`end` s."""
    gmax = field_value(field, "Limit.gmax_mT_per_m")
    if gmax is None:
        return []
    margin = field_value(field, "Limit.control_margin", 0.0)
    marks = [Mark("line", [0.0, end], [gmax, gmax], LIMIT_RGB, dashed=True,
                  label="±G_max %s mT/m (per axis)" % rounded(gmax)),
             Mark("line", [0.0, end], [-gmax, -gmax], LIMIT_RGB, dashed=True)]
    if margin > 0:
        inner = gmax * (1.0 - margin)
        marks += [Mark("line", [0.0, end], [inner, inner], MARGIN_RGB, width=1.0, dashed=True,
                       label="±%s mT/m: G_max less the %s %% control margin"
                             % (rounded(inner), rounded(100 * margin))),
                  Mark("line", [0.0, end], [-inner, -inner], MARGIN_RGB, width=1.0, dashed=True)]
    x, shown = [], []
    for n, (t, clamped) in enumerate(zip(times, saturated)):
        if clamped > 0.5:
            later = times[n + 1] if n + 1 < len(times) else end
            x += [t, later, later]
            shown += [True, True, False]
    if x:
        band = 1.08 * gmax
        marks.insert(0, Mark("band", x, [-band] * len(x), CLAMPED_RGB, y2=[band] * len(x),
                             shown=shown, opacity=0.35,
                             label="command clamped at G_max (%d of %d)"
                                   % (sum(1 for s in saturated if s > 0.5), len(saturated))))
    return marks


def pns_limit_marks(field, wave):
    """The PNS limit of each ramp of the coil waveform, per axis, as the
    gradient waveform filter judges it (ScannerSafety's hyperbolic law, IEC
    60601-2-33): a ramp is a run of segments whose slew keeps one sign on an
    axis, its effective duration tau = its gradient change / its largest
    slew, its limit the mode's share of r_b (1 + c / tau); drawn at the
    ramp's middle. `wave` is MRNav Gradient Waveform's table."""
    rheobase = field_value(field, "Limit.pns_rheobase_T_per_s")
    chronaxie = field_value(field, "Limit.pns_chronaxie_s")
    if rheobase is None or chronaxie is None:
        return []
    share = 1.0 if field_value(field, "Limit.pns_mode", "normal") == "first-level" else 0.8
    times = column_values(wave, "time_s")
    x, y = [], []
    slews = {a: column_values(wave, "slew_%s_T_per_m_per_s" % a) for a in "xyz"}
    noise = 1e-12 * max((abs(s) for a in "xyz" for s in slews[a][:-1]), default=0.0)
    for axis in "xyz":
        slew, gradient = slews[axis][:-1], column_values(wave, "g%s_mT_per_m" % axis)
        k = 0
        while k < len(slew):
            sign = (slew[k] > noise) - (slew[k] < -noise)
            if sign == 0:
                k += 1
                continue
            end, peak = k, 0.0
            while end < len(slew) and (slew[end] > noise) - (slew[end] < -noise) == sign:
                peak = max(peak, abs(slew[end]))
                end += 1
            tau = abs(gradient[end] - gradient[k]) * 1e-3 / peak
            if tau > 0:
                x.append(0.5 * (times[k] + times[end]))
                y.append(share * rheobase * (1.0 + chronaxie / tau))
            k = end
    if not x:
        return []
    label = "PNS limit of each ramp: %d %% of r_b (1 + c/\u03c4), r_b %s T/s, c %s ms" % (
        round(100 * share), rounded(rheobase), ("%.2f" % (chronaxie * 1e3)).rstrip("0"))
    return [Mark("points", x, y, LIMIT_RGB, label=label, width=1.0)]


def dbdt_marks(wave):
    """dB/dt per axis of MRNav Gradient Waveform's table as it is: constant
    on each segment of the coil waveform (the value of a row is its
    segment's), drawn as steps, so that a ramp of 30 us is the spike it is
    and not a line rising over the 0.1 s hold before it."""
    times = column_values(wave, "time_s")
    marks = []
    for axis in "xyz":
        values = column_values(wave, "dbdt_%s_T_per_s" % axis)
        x, y = [], []
        for n in range(len(times) - 1):
            x += [times[n], times[n + 1]]
            y += [values[n], values[n]]
        marks.append(Mark("line", x, y, AXIS_COLORS[axis], label="dB/dt %s" % axis))
    return marks


def curvature_marks(centerline):
    """The curvature of `centerline` (polydata with Abscissas and
    Curvature, in path order) against its abscissa, as a curve."""
    data = centerline.GetPointData()
    s, k = data.GetArray("Abscissas"), data.GetArray("Curvature")
    if s is None or k is None:
        return []
    count = s.GetNumberOfTuples()
    return [Mark("line", [s.GetTuple1(n) for n in range(count)],
                 [k.GetTuple1(n) for n in range(count)], PATH_RGB, label="K(s)")]
