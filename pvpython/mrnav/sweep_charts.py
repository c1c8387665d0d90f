"""The pictures of a sweep: per grid point, the share of feasible members
(sweep-feasible.png) and the largest deviation from the centerline over its
members (sweep-deviation.png). The first --param is on the x axis; each
combination of the others is one line."""

import math
import os
from collections import OrderedDict

from paraview import simple

from .charts import style_chart

SIZE = (1000, 600)
MARKER_CIRCLE = "4"
UNITS = {"sphere-radius": "mm", "flow-rate": "ml/s", "heart-rate": "bpm", "flow-period": "s", "tp": "s", "update-period": "s",
         "gmax": "mT/m", "slew": "T/m/s", "tracking-noise": "mm", "tracking-latency": "s"}


def _as_number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _grid_summary(names, members, rows):
    """{grid values: (feasible %, largest deviation mm or nan)} in grid order."""
    summary = OrderedDict()
    for index, (values, _) in enumerate(members):
        summary.setdefault(tuple(values), []).append(rows[index])
    result = OrderedDict()
    for values, group in summary.items():
        feasible = 100.0 * sum(row["feasible"] for row in group) / len(group)
        deviations = [row["max_deviation_mm"] for row in group
                      if row["max_deviation_mm"] is not None]
        result[values] = (feasible, max(deviations) if deviations else float("nan"))
    return result


def _table(names, summary, which):
    """A vtkTable: column x (the first parameter, or its position when it is
    not a number), one column per combination of the other parameters."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkTable

    xs = list(OrderedDict.fromkeys(values[0] for values in summary))
    numeric = all(_as_number(x) is not None for x in xs)
    series = list(OrderedDict.fromkeys(values[1:] for values in summary))
    labels = [", ".join("%s=%s" % pair for pair in zip(names[1:], rest)) or names[0]
              for rest in series]
    table = vtkTable()
    x_column = vtkDoubleArray()
    x_column.SetName("x")
    for n, x in enumerate(xs):
        x_column.InsertNextValue(_as_number(x) if numeric else float(n))
    table.AddColumn(x_column)
    for rest, label in zip(series, labels):
        column = vtkDoubleArray()
        column.SetName(label)
        for x in xs:
            column.InsertNextValue(summary.get((x,) + rest, (math.nan, math.nan))[which])
        table.AddColumn(column)
    return table, labels, None if numeric else xs


def _save(table, labels, categories, path, title, x_title, y_title, y_range=None):
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(table)
    view = simple.CreateView("XYChartView")
    view.ViewSize = list(SIZE)
    style_chart(view, title, x_title, y_title)
    if categories:
        view.BottomAxisUseCustomLabels = 1
        view.BottomAxisLabels = [v for n, name in enumerate(categories) for v in (str(n), name)]
        view.BottomAxisUseCustomRange = 1
        view.BottomAxisRangeMinimum = -0.5
        view.BottomAxisRangeMaximum = len(categories) - 0.5
    if y_range:
        view.LeftAxisUseCustomRange = 1
        view.LeftAxisRangeMinimum, view.LeftAxisRangeMaximum = y_range
    display = simple.Show(producer, view)
    display.UseIndexForXAxis = 0
    display.XArrayName = "x"
    display.SeriesVisibility = labels
    display.SeriesLineThickness = [v for label in labels for v in (label, "2")]
    display.SeriesMarkerStyle = [v for label in labels for v in (label, MARKER_CIRCLE)]
    display.SeriesMarkerSize = [v for label in labels for v in (label, "8")]
    simple.Render(view)
    partial = os.path.join(os.path.dirname(path), ".partial-" + os.path.basename(path))
    simple.SaveScreenshot(partial, view, ImageResolution=list(SIZE))
    simple.Delete(view)
    simple.Delete(producer)
    os.replace(partial, path)
    return path


def draw_sweep(directory, names, members, rows):
    """Writes sweep-feasible.png and sweep-deviation.png into `directory`;
    returns their paths."""
    summary = _grid_summary(names, members, rows)
    members_each = len(members) // len(summary)
    paths = []
    for which, file_name, title, y_title, y_range in (
            (0, "sweep-feasible.png", "Feasible members (%d per grid point)" % members_each,
             "feasible (%)", (-2.0, 102.0)),
            (1, "sweep-deviation.png", "Largest deviation from the centerline",
             "max deviation (mm)", None)):
        table, labels, categories = _table(names, summary, which)
        x_title = "%s (%s)" % (names[0], UNITS[names[0]]) if names[0] in UNITS else names[0]
        paths.append(_save(table, labels, categories, os.path.join(directory, file_name),
                           title, x_title, y_title, y_range))
    return paths
