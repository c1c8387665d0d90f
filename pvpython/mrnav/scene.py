"""3D views rendered offscreen (pvbatch) exactly as the GUI shows them."""

from paraview import simple

VESSEL_COLOR = [0.85, 0.55, 0.5]
PATH_COLOR = [0.85, 0.1, 0.1]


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
    """Lumen surface (translucent), centerline tube (red) and image outline."""
    view = simple.CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 1
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    solid_color(simple.Show(phantom, view, Representation="Outline"), [0.3, 0.3, 0.3])

    # ParaView's Contour ignores the direction matrix; MRNavLumenSurface
    # (flying edges) honours it, so the wall lines up with the centerline.
    lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1,
                                     Isovalue=lumen_isovalue(phantom))
    solid_color(simple.Show(lumen, view), VESSEL_COLOR, opacity=0.35)

    tube = simple.Tube(Input=simple.OutputPort(phantom, 1), Radius=0.4, NumberofSides=16)
    solid_color(simple.Show(tube, view), PATH_COLOR)

    view.CameraPosition = [1.0, -1.2, 0.6]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=list(size))
    simple.Delete(view)
    return path
