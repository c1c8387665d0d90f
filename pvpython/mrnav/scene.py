"""3D views rendered offscreen (pvbatch) as the GUI shows them.

Every 3D picture of a process is drawn in one VTK render window, made on
first use and kept (picture_window, which says why it is not a ParaView
view), at the picture's size, set up as ParaView's render view draws: the
same light kit, translucency, anti-aliasing and camera reset, so that the
pictures are those ParaView drew to within a few pixels (picture_window's
PEELS, path_tube's thinned). Its actors show the proxies' outputs; the
tubes of the paths are made from the paths' points alone (path_tube), so
the simulator runs once for all the pictures (render_steps). On MPI ranks a
proxy's client-side object holds only this rank's piece: the whole data
are fetched instead."""

from paraview import simple

from .path_tube import (last_point, line_length, lines_of, thinned, thinned_steps,
                        travelled_counts, tube_of, without_normals)
from .picture_window import picture_window

VESSEL_COLOR = [0.85, 0.55, 0.5]
PATH_COLOR = [0.85, 0.1, 0.1]
CORRIDOR_COLOR = [0.92, 0.92, 0.92]
OUTLINE_COLOR = [0.3, 0.3, 0.3]
SPHERE_COLOR = [1.0, 0.85, 0.1]
SCENE_BACKGROUND = [0.82, 0.84, 0.88]  # light grey: the white corridor stands out
VESSEL_OPACITY = 0.25
CORRIDOR_OPACITY = 0.35
CORRIDOR_AMBIENT = 0.4


def write_png(image, path):
    """`image` (RGB image data) as the PNG `path`. Compression level 3 of 9:
    a third faster than VTK's default 5 (libpng tries every row filter on
    every row whatever the level), the files about a third larger."""
    from vtkmodules.vtkIOImage import vtkPNGWriter

    writer = vtkPNGWriter()
    writer.SetCompressionLevel(3)
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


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


def show_vessel_context(view, lumen=None, corridor=None, outline=None):
    """What surrounds the path in a ParaView view (the GUI's layout): the
    image's outline, the translucent lumen and the white corridor (each when
    given)."""
    if outline is not None:
        # The Outline filter takes the image's patient-space bounds; the
        # Outline representation of ParaView 5.11 ignores the direction matrix.
        solid_color(simple.Show(simple.Outline(Input=outline), view), OUTLINE_COLOR)
    if lumen is not None:
        solid_color(simple.Show(lumen, view), VESSEL_COLOR, opacity=VESSEL_OPACITY)
    if corridor is not None:
        solid_color(simple.Show(corridor, view), CORRIDOR_COLOR, opacity=CORRIDOR_OPACITY,
                    ambient=CORRIDOR_AMBIENT)


def _draw_vessel_context(window, lumen=None, corridor=None, outline=None):
    """show_vessel_context's outline, lumen and corridor in the picture window."""
    if outline is not None:
        from vtkmodules.vtkFiltersSources import vtkOutlineSource

        box = vtkOutlineSource()
        box.SetBounds(_bounds_of(outline))
        box.Update()
        window.surface("outline", box.GetOutput(), OUTLINE_COLOR)
    if lumen is not None:
        window.surface("lumen", _surface_of(_whole_output(lumen)), VESSEL_COLOR,
                       opacity=VESSEL_OPACITY)
    if corridor is not None:
        window.surface("corridor", _surface_of(_whole_output(corridor)), CORRIDOR_COLOR,
                       opacity=CORRIDOR_OPACITY, ambient=CORRIDOR_AMBIENT)


def _proxy_and_port(source):
    """A source proxy or an OutputPort (a proxy with its Port) as (proxy, port)."""
    return getattr(source, "Proxy", source), getattr(source, "Port", 0)


def _local_algorithm(proxy):
    """The VTK algorithm of `proxy` when this process holds its whole output
    (one rank), else None."""
    from paraview import servermanager

    connection = servermanager.ActiveConnection
    if connection is not None and connection.GetNumberOfDataPartitions() > 1:
        return None
    return proxy.GetClientSideObject()


def _fetched(proxy, port, t=None):
    """The whole output `port` of `proxy` (at time `t`), gathered from every rank."""
    from paraview import servermanager

    if t is None:
        proxy.UpdatePipeline()
    else:
        proxy.UpdatePipeline(t)
    return servermanager.Fetch(proxy, idx=port) if port else servermanager.Fetch(proxy)


def _whole_output(source):
    """The output of `source` (a proxy or an OutputPort), executed in the VTK
    pipeline, as a representation would execute it, not through the proxy:
    the proxy's data information, which extent_of reads and the pictures'
    sizes come from, stays as it was. On several ranks: fetched."""
    proxy, port = _proxy_and_port(source)
    algorithm = _local_algorithm(proxy)
    if algorithm is None:
        return _fetched(proxy, port)
    algorithm.Update(port)
    return algorithm.GetOutputDataObject(port)


def _bounds_of(source):
    """The bounds of the output of `source` over all ranks (an image's in
    patient space: its direction matrix applied), without fetching it."""
    proxy, port = _proxy_and_port(source)
    algorithm = _local_algorithm(proxy)
    if algorithm is None:
        proxy.UpdatePipeline()
        return proxy.GetDataInformation(port).GetBounds()
    algorithm.Update(port)
    return algorithm.GetOutputDataObject(port).GetBounds()


def _surface_of(data):
    """`data` as the polydata a mapper draws: its outer surface when it is
    not polydata (a representation extracts it the same way)."""
    if data.IsA("vtkPolyData"):
        return data
    if data.IsA("vtkCompositeDataSet"):
        from vtkmodules.vtkFiltersGeometry import vtkCompositeDataGeometryFilter as surface
    else:
        from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter as surface
    extract = surface()
    extract.SetInputData(data)
    extract.Update()
    return extract.GetOutput()


def whole_path(path):
    """The path's polydata; a time-aware source's (the simulator's) for its
    whole run."""
    end = whole_run_time(path)
    if end is not None:
        return _path_at(path, end)
    return _whole_output(path)


def _path_tube(tube, path):
    """`tube` as the picture of `path` draws it. The tube of a run played
    through time (the simulator) goes without its normals, flat shaded, as
    these pictures always were: its ParaView representation used to be made
    while the tube was still empty (the run's first instant), which left
    them unset."""
    return tube if whole_run_time(path) is None else without_normals(tube)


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
    window = picture_window()
    # Light grey, so the white corridor stands out.
    window.clear(SCENE_BACKGROUND if corridor is not None else [1.0, 1.0, 1.0])
    _draw_vessel_context(window, lumen, corridor, outline)
    if tube_radius is None:
        tube_radius = max(0.2, extent_of(centerline) / 120.0)
    tube = tube_of(thinned(lines_of(whole_path(centerline)), tube_radius), tube_radius)
    window.surface("path", _path_tube(tube, centerline), PATH_COLOR)
    window.show_axes(True)
    window.look(camera_position, view_up)
    write_png(window.draw(size), path)
    return path


def render_steps(lumen, simulator, path, corridor=None, steps=9,
                 tile=(600, 450), camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0)):
    """The paper's "9 steps" figure: the run played through ParaView's time,
    one tile per step in a 3-column grid, each with the path travelled so
    far, the sphere (yellow) where it is, and the time.

    The simulator runs once: each step's path is the part of its whole run
    the simulator's output holds at that time (its points up to then), drawn
    as the tube of those points, the same tube as of that output (thinned
    after the run is cut at each step's end: path_tube.thinned_steps)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    times = list(simulator.TimestepValues)
    picks = [times[round(k * (len(times) - 1) / (steps - 1))] for k in range(steps)]
    window = picture_window()
    window.clear(SCENE_BACKGROUND)
    # No image outline here: the tiles are small, the vessel fills them.
    _draw_vessel_context(window, lumen, corridor)
    extent = extent_of(simulator)
    radius = max(0.25, extent / 90.0)
    whole = whole_path(simulator)  # at picks[-1], the run's last time
    travelled = travelled_counts(whole, picks)
    whole = lines_of(whole)
    lines = None if travelled is None else thinned_steps(whole, travelled, radius)
    # The camera takes in the whole run, the sphere at its end.
    window.surface("path", _path_tube(tube_of(thinned(whole, radius), radius), simulator),
                   PATH_COLOR)
    sphere = vtkSphereSource()  # ParaView's Sphere source, 24 x 24
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(24)
    sphere.SetRadius(max(0.8, extent / 30.0))
    sphere.SetCenter(last_point(whole))
    sphere.Update()
    window.surface("sphere", sphere.GetOutput(), SPHERE_COLOR)
    window.look(camera_position, view_up)

    ids = whole.GetLines().GetConnectivityArray()
    rows = []
    row = None
    for n, t in enumerate(picks):
        if lines is None:  # another time-aware source: run it to t
            run = lines_of(_path_at(simulator, t))
            end = last_point(run)
            line = thinned(run, radius) if line_length(run) > 1 else None
        else:
            line = lines[n]
            end = whole.GetPoint(ids.GetValue(travelled[n] - 1))
        # A tube needs two points (the first step's path has one).
        part = tube_of(line, radius) if line is not None else vtkPolyData()
        window.surface("path", _path_tube(part, simulator), PATH_COLOR)
        sphere.SetCenter(end)
        sphere.Update()
        window.text("step %d: t = %.1f s" % (n + 1, t))
        frame = window.draw(tile)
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
    write_png(grid.GetOutput(), path)
    # As the steps leave it: the proxy at the run's last time.
    simulator.UpdatePipeline(time=picks[-1])
    return path


def _path_at(path, t):
    """The output of a time-aware source at time `t`."""
    proxy, port = _proxy_and_port(path)
    algorithm = _local_algorithm(proxy)
    if algorithm is None or port != 0:
        return _fetched(proxy, port, t)
    algorithm.UpdateTimeStep(t)
    return algorithm.GetOutputDataObject(port)
