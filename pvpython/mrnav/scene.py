"""3D views rendered offscreen (pvbatch) exactly as the GUI shows them."""

from paraview import simple

VESSEL_COLOR = [0.85, 0.55, 0.5]
PATH_COLOR = [0.85, 0.1, 0.1]
CORRIDOR_COLOR = [0.92, 0.92, 0.92]


def lumen_isovalue(image_source):
    """Half-way between the tissue and the lumen intensity of the phantom, or
    the middle of the scalar range for other images."""
    if hasattr(image_source, "LumenIntensity"):
        return 0.5 * (image_source.LumenIntensity + image_source.TissueIntensity)
    lo, hi = image_source.PointData[0].GetRange()
    return 0.5 * (lo + hi)


def solid_color(display, rgb, opacity=1.0):
    """Colours a representation with one colour instead of an array."""
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = list(rgb)
    display.DiffuseColor = list(rgb)
    display.Opacity = opacity
    return display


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
    view.Background = [0.82, 0.84, 0.88] if corridor is not None else [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    if outline is not None:
        # The Outline filter takes the image's patient-space bounds; the
        # Outline representation of ParaView 5.11 ignores the direction matrix.
        solid_color(simple.Show(simple.Outline(Input=outline), view), [0.3, 0.3, 0.3])
    if lumen is not None:
        solid_color(simple.Show(lumen, view), VESSEL_COLOR, opacity=0.3)
    if corridor is not None:
        solid_color(simple.Show(corridor, view), CORRIDOR_COLOR, opacity=0.45)
    if tube_radius is None:
        bounds = centerline.GetDataInformation().GetBounds()
        extent = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
        tube_radius = max(0.2, extent / 120.0)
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
