"""Line charts of tables with ParaView's XY chart view, styled once for the
GUI layouts and the offscreen pictures alike: axis titles with units, one
colour per gradient axis (x red, y green, z blue), short legend labels."""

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


def show_series(view, source, port, x_array, series):
    """`series` (column names) of output `port` against `x_array`."""
    display = simple.Show(simple.OutputPort(source, port), view)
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


def save_line_chart(table_source, path, x_array, series, title, x_title, y_title,
                    size=(1000, 600), port=0):
    """One chart: `series` (column names) against `x_array`, axis titles with units."""
    view = simple.CreateView("XYChartView")
    view.ViewSize = list(size)
    style_chart(view, title, x_title, y_title)
    show_series(view, table_source, port, x_array, series)
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path


def save_comparison_chart(curves, path, title, x_title, y_title, size=(1000, 600)):
    """Several curves in one chart; each is (source, port, x_array, y_array,
    rgb, label), e.g. the same gradient axis for Tp = 100 ms and 200 ms."""
    view = simple.CreateView("XYChartView")
    view.ViewSize = list(size)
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
        display = simple.Show(simple.OutputPort(entry["source"], entry["port"]), view)
        display.UseIndexForXAxis = 0
        display.XArrayName = entry["x"]
        display.SeriesVisibility = [y for y, _, _ in entry["curves"]]
        display.SeriesColor = [v for y, rgb, _ in entry["curves"]
                               for v in [y] + [str(c) for c in rgb]]
        display.SeriesLabel = [v for y, _, label in entry["curves"] for v in (y, label)]
        display.SeriesLineThickness = [v for y, _, _ in entry["curves"] for v in (y, "2")]
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path
