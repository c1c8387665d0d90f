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
    through time (the simulator) goes without its normals, flat shaded: the
    baseline pictures are of that shading, which a representation made
    while the tube is still empty (the run's first instant) gets."""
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


class PlanMarks:
    """What the 3D pictures of a plan say about it, from MRNav Gradient
    Waveform's field data (`field`): the verdict and its reasons (the
    title), the sphere's radius (drawn to scale), and the planned path
    (`planned`: the corridor's centerline output, the path the simulator
    follows), whose ends are the source and the target."""

    def __init__(self, field, planned):
        def value(name, default=None):
            array = field.GetAbstractArray(name)
            if array is None or array.GetNumberOfValues() == 0:
                return default
            return array.GetTuple1(0) if array.IsA("vtkDataArray") else array.GetValue(0)

        self.safe = bool(value("Feasible", 0.0) > 0.5)
        reasons = field.GetAbstractArray("VerdictReasons")
        self.reasons = [] if reasons is None else [
            reasons.GetValue(n).split(":")[0] for n in range(reasons.GetNumberOfValues())]
        self.sphere_radius = value("Parameter.sphere_radius_mm")
        self.planned = planned

    def title(self, short=False):
        if self.safe:
            return "Plan safe: the sphere stays in the corridor to the target"
        reasons = self.reasons[:1] if short else self.reasons
        return "Plan NOT safe" + (": " + "; ".join(reasons) if reasons else "")


def _vessel_from_radius(planned):
    """The vessel as the tube of the planned path's lumen radius
    (MaximumInscribedSphereRadius): the wall the plan assumes, where no lumen
    surface was given (a centerline file)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkTubeFilter

    radius = planned.GetPointData().GetArray("MaximumInscribedSphereRadius")
    if radius is None:
        return None
    line = vtkPolyData()
    line.SetPoints(planned.GetPoints())
    line.SetLines(planned.GetLines())
    line.GetPointData().SetScalars(radius)
    tube = vtkTubeFilter()
    tube.SetInputData(line)
    tube.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tube.SetNumberOfSides(32)
    tube.CappingOn()
    tube.Update()
    return tube.GetOutput()


def _line_ends(data):
    """(first point of the first line, [last point of each line])."""
    from vtkmodules.vtkCommonCore import vtkIdList

    cells, ids, ends, first = data.GetLines(), vtkIdList(), [], None
    for c in range(cells.GetNumberOfCells()):
        cells.GetCellAtId(c, ids)
        if ids.GetNumberOfIds() == 0:
            continue
        if first is None:
            first = data.GetPoint(ids.GetId(0))
        ends.append(data.GetPoint(ids.GetId(ids.GetNumberOfIds() - 1)))
    return first, ends


def corridor_exits(run):
    """(time, point) where the sphere's centre left the corridor in a
    simulated run (the simulator's output 0: InsideCorridor turns 0); []
    when the run does not record it."""
    inside, times = (run.GetPointData().GetArray(n) for n in ("InsideCorridor", "Time"))
    if inside is None:
        return []
    exits, was = [], True
    for n in range(run.GetNumberOfPoints()):
        now = inside.GetTuple1(n) > 0.5
        if was and not now:
            exits.append((times.GetTuple1(n) if times is not None else 0.0, run.GetPoint(n)))
        was = now
    return exits


def _symbol(shape, rgb):
    """A legend symbol in `rgb`, framed in dark grey where it is pale: a
    patch ("surface"), a line ("line"), the sphere ("sphere": a disc in its
    ring) or a mark (picture_window.glyph's shapes). Its colours are its
    cells' own: the legend's entry colour would colour the text as well."""
    from vtkmodules.vtkCommonCore import vtkPoints, vtkUnsignedCharArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    from .picture_window import glyph

    points, lines, polys = vtkPoints(), vtkCellArray(), vtkCellArray()
    frame = (0.3, 0.3, 0.3)
    line_colors, poly_colors = [], []
    if shape == "surface":
        glyph("square", 0.0, 0.0, 0.6, points, lines, polys)
        line_colors.append(frame)
        first = points.GetNumberOfPoints()
        for x, y in ((-0.6, -0.6), (0.6, -0.6), (0.6, 0.6), (-0.6, 0.6)):
            points.InsertNextPoint(x, y, 0.0)
        polys.InsertNextCell(4)
        for n in range(4):
            polys.InsertCellPoint(first + n)
        poly_colors.append(rgb)
    elif shape == "line":
        points.InsertNextPoint(-1, 0, 0)
        points.InsertNextPoint(1, 0, 0)
        lines.InsertNextCell(2)
        lines.InsertCellPoint(0)
        lines.InsertCellPoint(1)
        line_colors.append(rgb)
    elif shape == "sphere":
        glyph("circle", 0.0, 0.0, 0.9, points, lines, polys)
        line_colors.append((0.1, 0.1, 0.1))
        first = points.GetNumberOfPoints()
        glyph("diamond", 0.0, 0.0, 0.45, points, lines, polys)
        poly_colors.append(rgb)
    else:
        glyph(shape, 0.0, 0.0, 0.8, points, lines, polys)
        line_colors += [rgb] * lines.GetNumberOfCells()
        poly_colors += [rgb] * polys.GetNumberOfCells()
    symbol = vtkPolyData()
    symbol.SetPoints(points)
    symbol.SetLines(lines)
    symbol.SetPolys(polys)
    colors = vtkUnsignedCharArray()
    colors.SetNumberOfComponents(3)
    # Cell data in VTK's order: the lines' cells come before the polygons'.
    for color in line_colors + poly_colors:
        colors.InsertNextTuple3(*(round(255 * c) for c in color))
    symbol.GetCellData().SetScalars(colors)
    return symbol


def _entry(shape, rgb, text):
    """A legend entry: its symbol (_symbol) and text."""
    return _symbol(shape, rgb), text


SOURCE_COLOR = [0.0, 0.55, 0.2]
TARGET_COLOR = [0.05, 0.05, 0.45]
EXIT_COLOR = [0.8, 0.0, 0.8]
PLANNED_COLOR = [0.1, 0.3, 0.85]


def _annotate(window, entries, source=None, targets=(), exits=(), sphere=None, title=None,
              safe=True, legend=True, text_size=16, legend_width=0.31, row=0.035):
    """The marks over a picture: source (green triangle) and target (dark
    blue square), corridor exits (magenta crosses), a ring round the sphere
    (drawn to scale, it may be a few pixels), the title, the legend of
    `entries` (symbol, text, rgb) and the scale bar."""
    if source is not None:
        window.marks("source", [source], "triangle", SOURCE_COLOR, size=9)
        window.words("source text", "source", None, font_size=text_size - 2, rgb=SOURCE_COLOR,
                     point=source, bold=True)
        entries.append(_entry("triangle", SOURCE_COLOR, "source (injection)"))
    if targets:
        window.marks("target", targets, "square", TARGET_COLOR, size=9, width=3.0)
        window.words("target text", "target", None, font_size=text_size - 2, rgb=TARGET_COLOR,
                     point=targets[-1], bold=True)
        entries.append(_entry("square", TARGET_COLOR, "target"))
    if exits:
        window.marks("exits", exits, "cross", EXIT_COLOR, size=7, width=3.0)
    if sphere is not None:
        window.marks("sphere ring", [sphere], "circle", [0.1, 0.1, 0.1], size=13, width=2.0)
    if exits or sphere is not None:
        if exits:
            entries.append(_entry("cross", EXIT_COLOR, "left the corridor (%d)" % len(exits)))
    if title:
        window.words("title", title, "top", font_size=text_size + 2, bold=True,
                     rgb=(0.1, 0.45, 0.15) if safe else (0.7, 0.05, 0.05))
    if legend and entries:
        rows = len(entries)
        window.legend(entries, where=(0.99 - legend_width, 0.93 - row * rows),
                      extent=(legend_width, row * rows))
    else:
        window.hide("legend")
    window.scale_bar()


def _context(window, lumen, corridor, outline, planned):
    """_draw_vessel_context's surfaces; where no lumen surface is given, the
    vessel of the planned path's radius (`planned`, when given) instead.
    Returns their legend entries."""
    entries = []
    _draw_vessel_context(window, lumen, corridor, outline)
    if lumen is not None:
        entries.append(_entry("surface", VESSEL_COLOR, "lumen (surface, translucent)"))
    elif planned is not None:
        vessel = _vessel_from_radius(planned)
        if vessel is not None:
            window.surface("lumen", vessel, VESSEL_COLOR, opacity=VESSEL_OPACITY)
            entries.append(_entry("surface", VESSEL_COLOR, "vessel of the centerline's radius"))
    if corridor is not None:
        entries.append(_entry("surface", CORRIDOR_COLOR, "corridor (virtual fixture)"))
    return entries


def render_scene(lumen, centerline, path, outline=None, size=(1200, 900), tube_radius=None,
                 camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0), corridor=None,
                 plan=None):
    """Lumen surface (translucent, when given), the path as a red tube, and,
    optionally, the corridor (white) and the outline of the image, on white.
    With `plan` (PlanMarks; the path is the simulated run): the planned path
    (blue), the vessel from its radius where no lumen is given, the sphere
    to scale where the run ends, the corridor exits, the title with the
    verdict; always source and target marks, a legend, a scale bar and the
    L, P, S axes."""
    window = picture_window()
    # Light grey, so the white corridor stands out.
    window.clear(SCENE_BACKGROUND if corridor is not None else [1.0, 1.0, 1.0])
    planned = _whole_output(plan.planned) if plan is not None else None
    entries = _context(window, lumen, corridor, outline, planned)
    if tube_radius is None:
        tube_radius = max(0.2, extent_of(centerline) / 120.0)
    sphere_radius = plan.sphere_radius if plan is not None else None
    if sphere_radius:
        # Thinner than the sphere, so that the sphere drawn to scale shows.
        tube_radius = min(tube_radius, 0.5 * sphere_radius)
    run = whole_path(centerline)
    lines = lines_of(run)
    tube = tube_of(thinned(lines, tube_radius), tube_radius)
    window.surface("path", _path_tube(tube, centerline), PATH_COLOR)
    if planned is not None:
        thin = 0.6 * tube_radius
        window.surface("planned", tube_of(thinned(lines_of(planned), thin), thin), PLANNED_COLOR)
        entries.append(_entry("line", PLANNED_COLOR, "planned path (centerline)"))
        entries.append(_entry("line", PATH_COLOR, "simulated path"))
    else:
        entries.append(_entry("line", PATH_COLOR, "centerline"))
    source, targets = _line_ends(planned if planned is not None else run)
    sphere = None
    if sphere_radius:
        sphere = last_point(lines)
        window.surface("sphere", _sphere(sphere, sphere_radius), SPHERE_COLOR)
        entries.append(_entry("sphere", SPHERE_COLOR,
                              "sphere, r %g mm, to scale (ringed)" % sphere_radius))
    _annotate(window, entries, source, targets,
              [p for _, p in corridor_exits(run)] if plan else (), sphere,
              plan.title() if plan else None, plan.safe if plan else True)
    window.show_axes(True)
    # Room above for the title.
    window.look(camera_position, view_up, zoom=0.9 if plan is not None else 1.0)
    write_png(window.draw(size), path)
    return path


def _sphere(center, radius):
    """ParaView's Sphere source (24 x 24) of `radius` mm at `center`."""
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    sphere = vtkSphereSource()
    sphere.SetThetaResolution(24)
    sphere.SetPhiResolution(24)
    sphere.SetRadius(radius)
    sphere.SetCenter(center)
    sphere.Update()
    return sphere.GetOutput()


def render_steps(lumen, simulator, path, corridor=None, steps=9,
                 tile=(600, 450), camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0),
                 plan=None):
    """The paper's "9 steps" figure: the run played through ParaView's time,
    one tile per step in a 3-column grid, each with the path travelled so
    far, the sphere (yellow, to scale with `plan`, ringed) where it is, the
    corridor exits so far, the time, source and target, a scale bar and the
    L, P, S axes; the first tile also the verdict and the legend.

    The simulator runs once: each step's path is the part of its whole run
    the simulator's output holds at that time (its points up to then), drawn
    as the tube of those points, the same tube as of that output (thinned
    after the run is cut at each step's end: path_tube.thinned_steps)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkImageAppend

    times = list(simulator.TimestepValues)
    picks = [times[round(k * (len(times) - 1) / (steps - 1))] for k in range(steps)]
    window = picture_window()
    window.clear(SCENE_BACKGROUND)
    planned = _whole_output(plan.planned) if plan is not None else None
    # No image outline here: the tiles are small, the vessel fills them.
    entries = _context(window, lumen, corridor, None, planned)
    extent = extent_of(simulator)
    radius = max(0.25, extent / 90.0)
    sphere_radius = plan.sphere_radius if plan is not None else None
    if sphere_radius:
        radius = min(radius, 0.5 * sphere_radius)
    whole = whole_path(simulator)  # at picks[-1], the run's last time
    run = whole
    travelled = travelled_counts(whole, picks)
    whole = lines_of(whole)
    lines = None if travelled is None else thinned_steps(whole, travelled, radius)
    # The camera takes in the whole run, the sphere at its end.
    window.surface("path", _path_tube(tube_of(thinned(whole, radius), radius), simulator),
                   PATH_COLOR)
    if planned is not None:
        thin = 0.6 * radius
        window.surface("planned", tube_of(thinned(lines_of(planned), thin), thin), PLANNED_COLOR)
        entries.append(_entry("line", PLANNED_COLOR, "planned path"))
    entries.append(_entry("line", PATH_COLOR, "simulated path"))
    # ParaView's Sphere source, 24 x 24; to scale with the plan's radius.
    shown_radius = sphere_radius or max(0.8, extent / 30.0)
    entries.append(_entry("sphere", SPHERE_COLOR, "sphere (r %g mm, ringed)" % shown_radius
                          if sphere_radius else "sphere (not to scale)"))
    window.surface("sphere", _sphere(last_point(whole), shown_radius), SPHERE_COLOR)
    window.show_axes(True)
    window.look(camera_position, view_up)
    source, targets = _line_ends(planned if planned is not None else whole)
    exits = corridor_exits(run) if plan is not None else []

    ids = whole.GetLines().GetConnectivityArray()
    rows = []
    row = None
    for n, t in enumerate(picks):
        if lines is None:  # another time-aware source: run it to t
            step_run = lines_of(_path_at(simulator, t))
            end = last_point(step_run)
            line = thinned(step_run, radius) if line_length(step_run) > 1 else None
        else:
            line = lines[n]
            end = whole.GetPoint(ids.GetValue(travelled[n] - 1))
        # A tube needs two points (the first step's path has one).
        part = tube_of(line, radius) if line is not None else vtkPolyData()
        window.surface("path", _path_tube(part, simulator), PATH_COLOR)
        window.surface("sphere", _sphere(end, shown_radius), SPHERE_COLOR)
        first = n == 0
        _annotate(window, list(entries) if first else [], source, targets,
                  [p for when, p in exits if when <= t + 1e-9], end if sphere_radius else None,
                  legend=first, text_size=13, legend_width=0.4, row=0.05)
        label = "step %d: t = %.1f s" % (n + 1, t)
        if first and plan is not None:
            label += "\n" + plan.title(short=True)
        window.text(label, rgb=(0.1, 0.1, 0.1) if plan is None or plan.safe or not first
                    else (0.7, 0.05, 0.05))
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
