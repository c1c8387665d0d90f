"""3D views rendered offscreen (pvbatch) exactly as the GUI shows them.

Every picture of a process is drawn in one render view, made on first use
and kept (picture_view), at the picture's size: a view per picture made its
render window, compiled its shaders and built every representation again
(about 0.3 s each in ParaView 5.11), which cost more than the drawing. What
a picture adds is kept with the view and reused by the next picture of the
same data: the image outline, the steps' sphere and label, and per path a
producer of its tube, whose polydata each picture sets. The tubes are made
from the paths' points alone, outside the pipeline, so the simulator runs
once for all the pictures (render_steps). What a picture does not show is
deleted from the view before its camera is set (reset_camera)."""

import atexit
import contextlib

from paraview import simple

VESSEL_COLOR = [0.85, 0.55, 0.5]
PATH_COLOR = [0.85, 0.1, 0.1]
CORRIDOR_COLOR = [0.92, 0.92, 0.92]
SCENE_BACKGROUND = [0.82, 0.84, 0.88]  # light grey: the white corridor stands out


def lumen_isovalue(image_source):
    """Half-way between the tissue and the lumen intensity of the phantom, or
    the middle of the scalar range for other images."""
    if hasattr(image_source, "LumenIntensity"):
        return 0.5 * (image_source.LumenIntensity + image_source.TissueIntensity)
    lo, hi = image_source.PointData[0].GetRange()
    return 0.5 * (lo + hi)


def solid_color(display, rgb, opacity=1.0, ambient=0.0):
    """Colours a representation with one colour instead of an array;
    `ambient` light keeps a white surface white where the light grazes it."""
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = list(rgb)
    display.DiffuseColor = list(rgb)
    display.Opacity = opacity
    if ambient:
        display.Ambient = ambient
        display.Diffuse = 1.0 - ambient
    return display


def set_background(view, rgb):
    """One background colour, not the palette's."""
    view.Background = list(rgb)
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass


def show_vessel_context(view, lumen=None, corridor=None, outline=None, reuse=False):
    """What surrounds the path: the image's outline, the translucent lumen
    and the white corridor (each when given). `reuse`: the outline filter of
    an earlier picture of the same image (picture_view's pictures)."""
    if outline is not None:
        # The Outline filter takes the image's patient-space bounds; the
        # Outline representation of ParaView 5.11 ignores the direction matrix.
        box = (picture_filter("outline", outline, lambda: simple.Outline(Input=outline))
               if reuse else simple.Outline(Input=outline))
        solid_color(simple.Show(box, view), [0.3, 0.3, 0.3])
    if lumen is not None:
        solid_color(simple.Show(lumen, view), VESSEL_COLOR, opacity=0.25)
    if corridor is not None:
        solid_color(simple.Show(corridor, view), CORRIDOR_COLOR, opacity=0.35, ambient=0.4)


# The picture view and the filters kept with it, for the session they belong to.
_PICTURES = {"view": None, "filters": {}}


def registered(proxy, group):
    """Whether `proxy` is still registered in `group` of the active session
    (ResetSession or Delete unregister it)."""
    from paraview import servermanager

    if servermanager.ActiveConnection is None:
        return False
    manager = servermanager.ProxyManager()
    return manager is not None and bool(manager.GetProxyName(group, proxy.SMProxy))


def _data_key(source):
    """(proxy id, output port) of a source proxy or an OutputPort."""
    return source.GetGlobalIDAsString(), getattr(source, "Port", 0)


@contextlib.contextmanager
def keeping_active_objects():
    """Leaves the active view and source as they were: a picture is no
    change to the session a script works in."""
    view, source = simple.GetActiveView(), simple.GetActiveSource()
    try:
        yield
    finally:
        simple.SetActiveView(view)
        simple.SetActiveSource(source)


def picture_view(size):
    """The render view of this process's pictures, at `size` (pixels), with
    everything an earlier picture showed hidden. Created on first use."""
    view = _PICTURES["view"]
    if view is None or not registered(view, "views"):
        view = simple.CreateRenderView()
        _PICTURES["view"], _PICTURES["filters"] = view, {}
    else:
        for representation in view.Representations:
            representation.Visibility = 0
    view.ViewSize = list(size)
    return view


def release_view(view):
    """Deletes a kept view while its session and X display are still there.
    A render window left to the interpreter's end (a script that calls
    sys.exit) is torn down after the display: X error GLXBadContext."""
    try:
        if view is not None and registered(view, "views"):
            simple.Delete(view)
    except Exception:  # the session is already gone: nothing left to release
        pass


@atexit.register
def release_pictures():
    """The picture view, deleted (at exit, or by a script that wants it gone)."""
    view = _PICTURES["view"]
    _PICTURES["view"], _PICTURES["filters"] = None, {}
    release_view(view)


def picture_filter(kind, source, make, *detail):
    """The filter `make()` of kind `kind` on `source`, made once for the
    picture view and kept while it lives: its output and representation are
    then reused."""
    key = (kind, _data_key(source)) + detail
    made = _PICTURES["filters"].get(key)
    if made is None or not registered(made, "sources"):
        made = make()
        _PICTURES["filters"][key] = made
    return made


def _proxy_and_port(source):
    """A source proxy or an OutputPort (a proxy with its Port) as (proxy, port)."""
    return source, getattr(source, "Port", 0)


def whole_path(path):
    """The path's polydata; a time-aware source's (the simulator's) for its
    whole run. Executed in the VTK pipeline, as a representation would
    execute it, not through the proxy: the proxy's data information, which
    extent_of reads and the pictures' sizes come from, stays as it was."""
    end = whole_run_time(path)
    if end is not None:
        return _path_at(path, end)
    proxy, port = _proxy_and_port(path)
    algorithm = proxy.GetClientSideObject()
    if algorithm is None:  # not in this process
        from paraview import servermanager

        proxy.UpdatePipeline()
        return servermanager.Fetch(proxy, idx=port) if port else servermanager.Fetch(proxy)
    algorithm.Update(port)
    return algorithm.GetOutputDataObject(port)


def _lines_of(data, ids=None):
    """The points, the point normals (the tube follows them when there are
    some) and the lines of `data`; with `ids`, one line through those points.
    None of its arrays: a tube copies each onto every one of its points,
    which was most of its work (4 times the bare tube) for a solid colour
    that uses none of them."""
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    bare = vtkPolyData()
    bare.SetPoints(data.GetPoints())
    normals = data.GetPointData().GetNormals()
    if normals is not None:
        bare.GetPointData().SetNormals(normals)
    if ids is None:
        bare.SetLines(data.GetLines())
    else:
        from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
        import numpy

        cells = vtkCellArray()
        cells.SetData(numpy_to_vtkIdTypeArray(numpy.array([0, len(ids)], dtype=numpy.int64),
                                              deep=1),
                      numpy_to_vtkIdTypeArray(numpy.asarray(ids, dtype=numpy.int64), deep=1))
        bare.SetLines(cells)
    return bare


def tube_of(lines, radius):
    """ParaView's Tube of `lines` (capped), 16 sides."""
    from vtkmodules.vtkFiltersCore import vtkTubeFilter

    tube = vtkTubeFilter()
    tube.SetInputData(lines)
    tube.SetRadius(radius)
    tube.SetNumberOfSides(16)
    tube.SetCapping(1)
    tube.Update()
    return tube.GetOutput()


def show_path_tube(view, tube, path):
    """`tube` (polydata) of `path` in red, in the representation the picture
    view keeps for that path (one per path: a representation's bounds keep
    those of the data it had before, which would set the camera's clipping
    range of another path's picture). The tube of a run played through time
    (the simulator) is drawn without its normals, flat shaded, as these
    pictures always were: its representation used to be made while the tube
    was still empty (the run's first instant), which leaves them unset."""
    producer = picture_filter("path", path, simple.PVTrivialProducer)
    set_path_tube(producer, tube)
    display = solid_color(simple.Show(producer, view), PATH_COLOR)
    display.SelectNormalArray = "None" if whole_run_time(path) is not None else "TubeNormals"
    return producer


def set_path_tube(producer, tube):
    """The path representation's polydata: `tube` (the next render draws it)."""
    producer.GetClientSideObject().SetOutput(tube)
    producer.SMProxy.MarkModified(producer.SMProxy)


def reset_camera(view):
    """ResetCamera on what the view shows now, as in a new view: the
    representations an earlier picture left hidden deleted, and the bounds
    those of the visible ones, updated (the view's own are those of
    everything it updated since its last render)."""
    from vtkmodules.vtkCommonDataModel import vtkBoundingBox

    # What an earlier picture showed and this one does not goes: the view
    # would keep its bounds (in ParaView 5.11 a hidden representation's
    # still count in its camera's clipping range).
    for representation in list(view.Representations):
        if not representation.Visibility and representation.GetProperty("Input") is not None:
            simple.Delete(representation)
    view.SMProxy.Update()
    render_view = view.GetClientSideObject()
    box = vtkBoundingBox()
    for representation in view.Representations:
        if representation.Visibility:
            bounds = render_view.ComputeVisibleBounds(representation.GetClientSideObject())
            if all(bounds[2 * k] <= bounds[2 * k + 1] for k in range(3)):
                box.AddBounds(bounds)
    if not box.IsValid():  # nothing with bounds: the view's own reset
        simple.Render(view)
        view.ResetCamera()
        return
    bounds = [0.0] * 6
    box.GetBounds(bounds)
    view.SMProxy.ResetCamera(bounds)


def _view_time(view, source):
    """The whole run of a time-aware source (else the time keeper's time, a
    new view's): set before anything is shown, so that nothing executes for
    another time first."""
    end = whole_run_time(source)
    view.ViewTime = end if end is not None else simple.GetTimeKeeper().Time
    return end


def extent_of(source):
    """The largest side of the source's bounding box (mm)."""
    bounds = source.GetDataInformation().GetBounds()
    return max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])


def render_vessel_scene(phantom, path, size=(1200, 900)):
    """The phantom: lumen surface, exact centerline and image outline."""
    # ParaView's Contour ignores the direction matrix; MRNavLumenSurface
    # (flying edges) honours it, so the wall lines up with the centerline.
    lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1,
                                     Isovalue=lumen_isovalue(phantom))
    return render_scene(lumen, simple.OutputPort(phantom, 1), path, outline=phantom, size=size)


def render_centerline_scene(centerline_filter, path, image=None, size=(1200, 900),
                            camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0)):
    """An MRNavVesselCenterline result: its lumen surface and its paths."""
    return render_scene(simple.OutputPort(centerline_filter, 1),
                        simple.OutputPort(centerline_filter, 0), path, outline=image, size=size,
                        camera_position=camera_position, view_up=view_up)


def whole_run_time(source):
    """The last time step of a time-aware source (the simulator), or None."""
    proxy = getattr(source, "Proxy", source)
    times = getattr(proxy, "TimestepValues", None)
    if times is None:
        return None
    times = list(times) if hasattr(times, "__len__") else [times]
    return times[-1] if times else None


def render_scene(lumen, centerline, path, outline=None, size=(1200, 900), tube_radius=None,
                 camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0), corridor=None):
    """Lumen surface (translucent, when given), the path as a red tube, and,
    optionally, the corridor (white) and the outline of the image, on white."""
    with keeping_active_objects():
        view = picture_view(size)
        view.OrientationAxesVisibility = 1
        # Light grey, so the white corridor stands out.
        set_background(view, SCENE_BACKGROUND if corridor is not None else [1.0, 1.0, 1.0])
        _view_time(view, centerline)  # the whole path, not the first step of the run
        show_vessel_context(view, lumen, corridor, outline, reuse=True)
        if tube_radius is None:
            tube_radius = max(0.2, extent_of(centerline) / 120.0)
        show_path_tube(view, tube_of(_lines_of(whole_path(centerline)), tube_radius), centerline)

        view.CameraPosition = list(camera_position)
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = list(view_up)
        reset_camera(view)
        # SaveScreenshot renders: one render, at the picture's size.
        simple.SaveScreenshot(path, view, ImageResolution=list(size))
    return path


def _screenshot_options(view, size):
    """SaveScreenshot's options for `view` at `size`, made once for a series
    of captures (vtkSMSaveScreenshotProxy.CaptureImage) instead of per file."""
    from paraview import servermanager

    controller = servermanager.ParaViewPipelineController()
    options = servermanager.misc.SaveScreenshot()
    controller.PreInitializeProxy(options)
    options.Layout = None
    options.View = view
    options.SaveAllViews = False
    options.UpdateDefaultsAndVisibilities("tile.png")
    controller.PostInitializeProxy(options)
    options.ImageResolution = list(size)
    return options


def _travelled(whole, picks):
    """Per time of `picks`, the ids of the points the simulator's output 0
    holds at that time (the path travelled so far: the points of its one
    line up to the last with Time at most t, at least one), from its whole
    run; None when `whole` is not such a path."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    times = whole.GetPointData().GetArray("Time")
    if times is None or whole.GetNumberOfLines() != 1:
        return None
    ids = vtk_to_numpy(whole.GetLines().GetConnectivityArray())
    times = vtk_to_numpy(times)[ids]
    if len(ids) == 0 or numpy.any(numpy.diff(times) < 0):
        return None
    return [ids[:max(1, int(numpy.searchsorted(times, t + 1e-9, side="right")))] for t in picks]


def render_steps(lumen, simulator, path, corridor=None, steps=9,
                 tile=(600, 450), camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0)):
    """The paper's "9 steps" figure: the run played through ParaView's time,
    one tile per step in a 3-column grid, each with the path travelled so
    far, the sphere (yellow) where it is, and the time.

    The simulator runs once: each step's path is the part of its whole run
    the simulator's output holds at that time (its points up to then), drawn
    as the tube of those points, the same tube as of that output."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkIOImage import vtkPNGWriter

    times = list(simulator.TimestepValues)
    picks = [times[round(k * (len(times) - 1) / (steps - 1))] for k in range(steps)]
    with keeping_active_objects():
        view = picture_view(tile)
        view.OrientationAxesVisibility = 0
        set_background(view, SCENE_BACKGROUND)
        view.ViewTime = picks[-1]
        # No image outline here: the tiles are small, the vessel fills them.
        show_vessel_context(view, lumen, corridor)
        extent = extent_of(simulator)
        radius = max(0.25, extent / 90.0)
        whole = whole_path(simulator)  # at picks[-1], the run's last time
        travelled = _travelled(whole, picks)
        whole = _lines_of(whole)
        producer = show_path_tube(view, tube_of(whole, radius), simulator)
        sphere = picture_filter("sphere", view, lambda: simple.Sphere(
            ThetaResolution=24, PhiResolution=24))
        sphere.Radius = max(0.8, extent / 30.0)
        solid_color(simple.Show(sphere, view), [1.0, 0.85, 0.1])
        label = picture_filter("label", view, simple.Text)
        shown = simple.Show(label, view)
        shown.WindowLocation = "Upper Left Corner"
        shown.FontSize = 14
        shown.Color = [0.1, 0.1, 0.1]
        # At the run's end: inside the scene's bounds.
        sphere.Center = list(whole.GetPoint(whole.GetNumberOfPoints() - 1))
        view.CameraPosition = list(camera_position)
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = list(view_up)
        reset_camera(view)

        options = _screenshot_options(view, tile)
        rows = []
        row = None
        for n, t in enumerate(picks):
            if travelled is None:  # another time-aware source: run it to t
                lines = _lines_of(_path_at(simulator, t))
            else:
                lines = _lines_of(whole, travelled[n])
            # A tube needs two points (the first step's path has one).
            set_path_tube(producer, tube_of(lines, radius) if _line_length(lines) > 1
                          else vtkPolyData())
            sphere.Center = list(_last_point(lines))
            label.Text = "step %d: t = %.1f s" % (n + 1, t)
            frame = options.SMProxy.CaptureImage()
            if n % 3 == 0:
                row = vtkImageAppend()
                row.SetAppendAxis(0)
                rows.append(row)
            row.AddInputData(frame)
        grid = vtkImageAppend()
        grid.SetAppendAxis(1)
        for row in reversed(rows):  # images grow upwards
            row.Update()
            grid.AddInputData(row.GetOutput())
        grid.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputData(grid.GetOutput())
        writer.Write()
    # As the steps leave it: the proxy at the run's last time.
    simulator.UpdatePipeline(time=picks[-1])
    return path


def _path_at(path, t):
    """The output of a time-aware source at time `t`."""
    proxy, port = _proxy_and_port(path)
    algorithm = proxy.GetClientSideObject()
    if algorithm is None or port != 0:
        from paraview import servermanager

        proxy.UpdatePipeline(t)
        return servermanager.Fetch(proxy, idx=port) if port else servermanager.Fetch(proxy)
    algorithm.UpdateTimeStep(t)
    return algorithm.GetOutputDataObject(port)


def _line_length(lines):
    """Points of the longest line of `lines`."""
    cells = lines.GetLines()
    return max((cells.GetCellSize(c) for c in range(cells.GetNumberOfCells())), default=0)


def _last_point(lines):
    """The last point of the last line (the simulator's: where the sphere is)."""
    cells = lines.GetLines()
    last = cells.GetNumberOfCells() - 1
    from vtkmodules.vtkCommonCore import vtkIdList

    ids = vtkIdList()
    cells.GetCellAtId(last, ids)
    return lines.GetPoint(ids.GetId(ids.GetNumberOfIds() - 1))
