"""3D views rendered offscreen (pvbatch) exactly as the GUI shows them."""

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


def show_vessel_context(view, lumen=None, corridor=None, outline=None):
    """What surrounds the path: the image's outline, the translucent lumen
    and the white corridor (each when given)."""
    if outline is not None:
        # The Outline filter takes the image's patient-space bounds; the
        # Outline representation of ParaView 5.11 ignores the direction matrix.
        solid_color(simple.Show(simple.Outline(Input=outline), view), [0.3, 0.3, 0.3])
    if lumen is not None:
        solid_color(simple.Show(lumen, view), VESSEL_COLOR, opacity=0.25)
    if corridor is not None:
        solid_color(simple.Show(corridor, view), CORRIDOR_COLOR, opacity=0.35, ambient=0.4)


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
    view = simple.CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 1
    # Light grey, so the white corridor stands out.
    set_background(view, SCENE_BACKGROUND if corridor is not None else [1.0, 1.0, 1.0])
    show_vessel_context(view, lumen, corridor, outline)
    if tube_radius is None:
        tube_radius = max(0.2, extent_of(centerline) / 120.0)
    tube = simple.Tube(Input=centerline, Radius=tube_radius, NumberofSides=16)
    solid_color(simple.Show(tube, view), PATH_COLOR)

    end = whole_run_time(centerline)
    if end is not None:
        view.ViewTime = end  # the whole path, not the first step of the run
    view.CameraPosition = list(camera_position)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = list(view_up)
    view.ResetCamera()
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path


def render_steps(lumen, simulator, path, corridor=None, steps=9,
                 tile=(600, 450), camera_position=(1.0, -1.2, 0.6), view_up=(0.0, 0.0, 1.0)):
    """The paper's "9 steps" figure: the run played through ParaView's time,
    one tile per step in a 3-column grid, each with the path travelled so
    far, the sphere (yellow) where it is, and the time."""
    import os
    import tempfile

    from paraview import servermanager
    from vtkmodules.vtkFiltersCore import vtkImageAppend
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

    times = list(simulator.TimestepValues)
    picks = [times[round(k * (len(times) - 1) / (steps - 1))] for k in range(steps)]
    view = simple.CreateRenderView()
    view.ViewSize = list(tile)
    view.OrientationAxesVisibility = 0
    set_background(view, SCENE_BACKGROUND)
    # No image outline here: the tiles are small, the vessel fills them.
    show_vessel_context(view, lumen, corridor)
    extent = extent_of(simulator)
    tube = simple.Tube(Input=simulator, Radius=max(0.25, extent / 90.0), NumberofSides=16)
    solid_color(simple.Show(tube, view), PATH_COLOR)
    sphere = simple.Sphere(Radius=max(0.8, extent / 30.0), ThetaResolution=24, PhiResolution=24)
    solid_color(simple.Show(sphere, view), [1.0, 0.85, 0.1])
    label = simple.Text()
    shown = simple.Show(label, view)
    shown.WindowLocation = "Upper Left Corner"
    shown.FontSize = 14
    shown.Color = [0.1, 0.1, 0.1]
    view.ViewTime = picks[-1]
    simulator.UpdatePipeline(time=picks[-1])
    whole = servermanager.Fetch(simulator)
    sphere.Center = list(whole.GetPoint(whole.GetNumberOfPoints() - 1))  # inside the scene's bounds
    view.CameraPosition = list(camera_position)
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = list(view_up)
    simple.Render(view)  # the representations' bounds exist only once rendered
    view.ResetCamera()

    scratch = tempfile.mkdtemp(prefix=".steps-", dir=os.path.dirname(os.path.abspath(path)))
    rows = []
    try:
        row = None
        for n, t in enumerate(picks):
            view.ViewTime = t
            simulator.UpdatePipeline(time=t)
            travelled = servermanager.Fetch(simulator)
            sphere.Center = list(travelled.GetPoint(travelled.GetNumberOfPoints() - 1))
            label.Text = "step %d: t = %.1f s" % (n + 1, t)
            frame = os.path.join(scratch, "step-%d.png" % n)
            simple.SaveScreenshot(frame, view, ImageResolution=list(tile))
            reader = vtkPNGReader()
            reader.SetFileName(frame)
            reader.Update()
            if n % 3 == 0:
                row = vtkImageAppend()
                row.SetAppendAxis(0)
                rows.append(row)
            row.AddInputData(reader.GetOutput())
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
    finally:
        for name in os.listdir(scratch):
            os.remove(os.path.join(scratch, name))
        os.rmdir(scratch)
        simple.Delete(view)
    simulator.UpdatePipeline(time=picks[-1])
    return path
