"""Line charts of tables rendered offscreen with ParaView's XY chart view."""

from paraview import simple


def save_line_chart(table_source, path, x_array, series, title, x_title, y_title,
                    size=(1000, 600), port=0):
    """One chart: `series` (column names) against `x_array`, axis titles with units."""
    view = simple.CreateView("XYChartView")
    view.ViewSize = list(size)
    view.ChartTitle = title
    view.BottomAxisTitle = x_title
    view.LeftAxisTitle = y_title
    view.ShowLegend = 1
    display = simple.Show(simple.OutputPort(table_source, port), view)
    display.UseIndexForXAxis = 0
    display.XArrayName = x_array
    display.SeriesVisibility = list(series)
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path


def save_comparison_chart(curves, path, title, x_title, y_title, size=(1000, 600)):
    """Several curves in one chart; each is (source, port, x_array, y_array,
    rgb, label), e.g. the same gradient axis for Tp = 100 ms and 200 ms."""
    view = simple.CreateView("XYChartView")
    view.ViewSize = list(size)
    view.ChartTitle = title
    view.BottomAxisTitle = x_title
    view.LeftAxisTitle = y_title
    view.ShowLegend = 1
    for source, port, x_array, y_array, rgb, label in curves:
        display = simple.Show(simple.OutputPort(source, port), view)
        display.UseIndexForXAxis = 0
        display.XArrayName = x_array
        display.SeriesVisibility = [y_array]
        display.SeriesColor = [y_array] + [str(c) for c in rgb]
        display.SeriesLabel = [y_array, label]
        display.SeriesLineThickness = [y_array, "2"]
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path
