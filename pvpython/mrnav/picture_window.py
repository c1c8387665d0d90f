"""The window the 3D pictures are drawn in: VTK's own render window,
offscreen, made on first use and kept for the process, set up as ParaView's
render view draws (its light kit, dual depth peeling, the orientation axes
in a corner, the text in a layer above).

Not a ParaView view: in ParaView 5.11 each representation a picture shows
costs 0.2-0.4 s to make, each camera reset updates the whole view (0.25 s)
and each screenshot goes through the view's capture (0.2 s), several times
what drawing the picture costs. Here an actor per kind of thing shown (the
lumen, the corridor, ...) is kept, and a picture sets its data, renders once
at the picture's size and reads the pixels back."""

import atexit

# The OpenGL classes behind vtkRenderWindow's factory, and text rendering.
import vtkmodules.vtkRenderingFreeType  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLightKit, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter)

# Dual depth peeling takes the nearest and the farthest layer left per pass:
# 2 passes take the 4 layers a ray meets in the lumen's and the corridor's
# walls, and the few pixels with more (where the vessel passes behind
# itself) get the rest blended unsorted. Measured against ParaView's 4: at
# most 1 level of 255 on a few pixels, 20 ms less per 600 x 450 tile.
PEELS = 2


class PictureWindow:
    """The render window, its renderers and the actors kept by name."""

    def __init__(self):
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        # The scene (0), the orientation axes (1), the text (2), as in ParaView.
        self.window.SetNumberOfLayers(3)
        self.renderer = vtkRenderer()
        self.renderer.SetUseDepthPeeling(1)
        self.renderer.SetMaximumNumberOfPeels(PEELS)
        self.renderer.SetOcclusionRatio(0.0)
        _anti_aliased(self.renderer)
        self.renderer.AutomaticLightCreationOff()
        lights = vtkLightKit()
        # ParaView's light kit: VTK's but for the headlight, a third of the
        # key light (VTK's is a sixth).
        lights.SetKeyToHeadRatio(3.0)
        lights.AddLightsToRenderer(self.renderer)
        self.window.AddRenderer(self.renderer)
        self.annotation = vtkRenderer()
        self.annotation.SetLayer(2)
        self.annotation.InteractiveOff()
        self.annotation.EraseOff()
        self.annotation.SetActiveCamera(self.renderer.GetActiveCamera())
        self.window.AddRenderer(self.annotation)
        self.axes = None
        self.label = None
        self.actors = {}
        # Overlays in pixels, placed by draw() where their world points show
        # (marks, labels), or in a corner (title, legend, scale bar).
        self.overlays = {}
        self.placed = {}
        self.capture = vtkWindowToImageFilter()
        self.capture.SetInput(self.window)
        self.capture.SetInputBufferTypeToRGB()
        self.capture.ReadFrontBufferOff()
        # Rendered by draw(), once: the filter would render again.
        self.capture.ShouldRerenderOff()

    def clear(self, background):
        """Nothing shown, on `background` (RGB)."""
        for actor in self.actors.values():
            actor.VisibilityOff()
        if self.label is not None:
            self.label.VisibilityOff()
        for overlay in self.overlays.values():
            overlay["actor"].VisibilityOff()
        self.placed = {}
        self.show_axes(False)
        self.renderer.SetBackground(*background)

    def surface(self, name, data, rgb, opacity=1.0, ambient=0.0):
        """The actor kept as `name`, showing the polydata `data` in one
        colour (its scalars, if any, unused); `ambient` light keeps a white
        surface white where the light grazes it."""
        actor = self.actors.get(name)
        if actor is None:
            mapper = vtkPolyDataMapper()
            mapper.ScalarVisibilityOff()
            actor = vtkActor()
            actor.SetMapper(mapper)
            self.renderer.AddActor(actor)
            self.actors[name] = actor
        actor.GetMapper().SetInputData(data)
        prop = actor.GetProperty()
        prop.SetColor(*rgb)
        prop.SetOpacity(opacity)
        prop.SetAmbient(ambient)
        prop.SetDiffuse(1.0 - ambient)
        actor.VisibilityOn()
        return actor

    def show_axes(self, visible):
        """ParaView's orientation axes in the lower left corner."""
        if self.axes is None:
            if not visible:
                return
            from paraview.modules.vtkRemotingViews import vtkPVAxesWidget

            self.axes = vtkPVAxesWidget()
            self.axes.SetParentRenderer(self.renderer)
            _anti_aliased(self.axes.GetRenderer())
            # Patient LPS: +x is the patient's left, +y posterior, +z superior.
            labels = self.axes.GetAxesActor()
            labels.SetXAxisLabelText("L")
            labels.SetYAxisLabelText("P")
            labels.SetZAxisLabelText("S")
            # ParaView's white labels vanish on the pictures' light
            # background: dark ones, as the other annotations.
            for label in (labels.GetXAxisLabelProperty(), labels.GetYAxisLabelProperty(),
                          labels.GetZAxisLabelProperty()):
                label.SetColor(0.1, 0.1, 0.1)
        # Each picture's from ParaView's default, as a new view had it (the
        # widget squares it to the window's aspect as it renders).
        self.axes.SetViewport(0.0, 0.0, 0.25, 0.25)
        self.axes.SetVisibility(visible)

    def text(self, words, font_size=14, rgb=(0.1, 0.1, 0.1)):
        """`words` in the upper left corner, as ParaView's Text source shows them."""
        if self.label is None:
            from vtkmodules.vtkInteractionWidgets import vtkTextRepresentation

            self.label = vtkTextRepresentation()
            self.label.SetRenderer(self.annotation)
            # Text first: a change of the text's look checks its size, which
            # fails on no text at all (std::logic_error, an abort).
            self.label.SetText(words)
            self.label.SetShowBorder(2)  # only while hovered: never here
            self.label.SetPadding(1)  # ParaView's Text representation's
            self.label.SetWindowLocation(vtkTextRepresentation.UpperLeftCorner)
            self.label.GetTextActor().SetTextScaleModeToNone()
            self.annotation.AddViewProp(self.label)
        self.label.SetText(words)
        prop = self.label.GetTextActor().GetTextProperty()
        prop.SetFontSize(font_size)
        prop.SetColor(*rgb)
        prop.SetJustificationToLeft()
        prop.SetVerticalJustificationToCentered()
        self.label.VisibilityOn()

    def _overlay(self, name, make):
        overlay = self.overlays.get(name)
        if overlay is None:
            overlay = {"actor": make()}
            self.annotation.AddViewProp(overlay["actor"])
            self.overlays[name] = overlay
        overlay["actor"].VisibilityOn()
        return overlay

    def hide(self, name):
        """The overlay `name` not shown (until it is set again)."""
        if name in self.overlays:
            self.overlays[name]["actor"].VisibilityOff()
        self.placed.pop(name, None)

    def marks(self, name, points, shape, rgb, size=8.0, width=2.0):
        """`shape` (see glyph) of `size` pixels at each world point of
        `points`, drawn above the scene in `rgb`, whatever is in front."""
        from vtkmodules.vtkRenderingCore import vtkActor2D, vtkPolyDataMapper2D

        def make():
            actor = vtkActor2D()
            actor.SetMapper(vtkPolyDataMapper2D())
            return actor

        overlay = self._overlay(name, make)
        overlay["actor"].GetProperty().SetColor(*rgb)
        overlay["actor"].GetProperty().SetLineWidth(width)
        self.placed[name] = (overlay, [tuple(p) for p in points], shape, size)

    def words(self, name, text, where, font_size=14, rgb=(0.1, 0.1, 0.1), bold=False,
              point=None, offset=(10, 6)):
        """`text` at `where` of the picture ("top", "bottom right"), or beside
        the world point `point` (`offset` pixels from where it shows)."""
        from vtkmodules.vtkRenderingCore import vtkTextActor

        overlay = self._overlay(name, vtkTextActor)
        actor = overlay["actor"]
        actor.SetInput(text)
        prop = actor.GetTextProperty()
        prop.SetFontSize(font_size)
        prop.SetColor(*rgb)
        prop.SetBold(bold)
        prop.SetShadow(0)
        coordinate = actor.GetPositionCoordinate()
        coordinate.SetCoordinateSystemToNormalizedViewport()
        self.placed.pop(name, None)
        if point is not None:
            prop.SetJustificationToLeft()
            prop.SetVerticalJustificationToBottom()
            self.placed[name] = (overlay, [tuple(point)], "text", offset)
            return actor
        horizontal = ("Left" if "left" in where else "Right" if "right" in where else "Centered")
        vertical = "Top" if "top" in where else "Bottom"
        getattr(prop, "SetJustificationTo" + horizontal)()
        getattr(prop, "SetVerticalJustificationTo" + vertical)()
        coordinate.SetValue({"Left": 0.01, "Right": 0.99, "Centered": 0.5}[horizontal],
                            0.985 if vertical == "Top" else 0.015)
        return actor

    def legend(self, entries, where=(0.74, 0.66), extent=(0.25, 0.32)):
        """A box of (symbol polydata, text) entries, `where` its lower left
        corner and `extent` its size (of the picture's); the symbols in
        their own colours (cell scalars), the text dark."""
        from vtkmodules.vtkRenderingAnnotation import vtkLegendBoxActor

        overlay = self._overlay("legend", vtkLegendBoxActor)
        box = overlay["actor"]
        text = box.GetEntryTextProperty()
        text.SetColor(0.1, 0.1, 0.1)
        text.SetFontSize(14)
        text.SetShadow(0)
        box.SetNumberOfEntries(len(entries))
        for n, (symbol, words) in enumerate(entries):
            # The entry's colour is its text's: the symbol has colours of its
            # own (cell scalars), which its mapper shows instead.
            box.SetEntry(n, symbol, words, [0.1, 0.1, 0.1])
        box.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
        box.GetPositionCoordinate().SetValue(*where)
        box.GetPosition2Coordinate().SetCoordinateSystemToNormalizedViewport()
        box.GetPosition2Coordinate().SetValue(*extent)
        box.BorderOn()
        box.BoxOn()
        box.GetBoxProperty().SetColor(0.96, 0.96, 0.96)
        box.GetBoxProperty().SetOpacity(0.9)
        box.SetPadding(4)

    def scale_bar(self, rgb=(0.1, 0.1, 0.1)):
        """A bar of a round length in mm (1, 2 or 5 times a power of ten),
        about a sixth of the picture wide at the depth of the camera's focal
        point, lower right, placed by draw()."""
        from vtkmodules.vtkRenderingCore import vtkActor2D, vtkPolyDataMapper2D

        def make():
            actor = vtkActor2D()
            actor.SetMapper(vtkPolyDataMapper2D())
            return actor

        overlay = self._overlay("scale bar", make)
        overlay["actor"].GetProperty().SetColor(*rgb)
        overlay["actor"].GetProperty().SetLineWidth(3.0)
        words = self.words("scale bar text", "", "bottom right", font_size=14, rgb=rgb)
        self.placed["scale bar"] = (overlay, [], "scale", words)

    def _place(self, size):
        """The overlays of world points where the points show in a picture
        of `size`, and the scale bar's length at this camera."""
        import math

        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

        renderer = self.renderer
        renderer.ResetCameraClippingRange()
        for overlay, points, shape, extra in self.placed.values():
            actor = overlay["actor"]
            shown = []
            for point in points:
                renderer.SetWorldPoint(point[0], point[1], point[2], 1.0)
                renderer.WorldToDisplay()
                x, y, z = renderer.GetDisplayPoint()
                shown.append((x, y))
            if shape == "text":
                coordinate = actor.GetPositionCoordinate()
                coordinate.SetCoordinateSystemToDisplay()
                coordinate.SetValue(shown[0][0] + extra[0], shown[0][1] + extra[1])
                continue
            polydata = vtkPolyData()
            vertices, lines, polys = vtkPoints(), vtkCellArray(), vtkCellArray()
            if shape == "scale":
                camera = renderer.GetActiveCamera()
                height_mm = 2.0 * camera.GetDistance() * math.tan(
                    math.radians(camera.GetViewAngle()) / 2.0)
                per_mm = size[1] / height_mm
                wanted = size[0] / 6.0 / per_mm
                power = 10.0 ** math.floor(math.log10(wanted))
                length = max((f * power for f in (1, 2, 5, 10) if f * power <= wanted),
                             default=power)
                right, bottom = size[0] - 20.0, 34.0
                left = right - length * per_mm
                for px, py in ((left, bottom + 6), (left, bottom), (right, bottom),
                               (right, bottom + 6)):
                    vertices.InsertNextPoint(px, py, 0.0)
                lines.InsertNextCell(4)
                for n in range(4):
                    lines.InsertCellPoint(n)
                extra.SetInput("%g mm" % length)
                extra.GetPositionCoordinate().SetCoordinateSystemToDisplay()
                extra.GetPositionCoordinate().SetValue(right, 10.0)
            else:
                for x, y in shown:
                    glyph(shape, x, y, extra, vertices, lines, polys)
            polydata.SetPoints(vertices)
            polydata.SetLines(lines)
            polydata.SetPolys(polys)
            actor.GetMapper().SetInputData(polydata)

    def look(self, position, view_up, zoom=1.0):
        """The camera looking from `position` towards the origin, moved back
        to take in everything shown (ParaView's ResetCamera), then zoomed by
        `zoom` (below 1: room for a title)."""
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(*position)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetViewUp(*view_up)
        self.renderer.ResetCamera()
        if zoom != 1.0:
            camera.Zoom(zoom)

    def draw(self, size):
        """One render at `size` (pixels); the picture as RGB image data."""
        self.window.SetSize(*size)
        if self.placed:
            self._place(size)
        self.window.Render()
        self.capture.Modified()
        self.capture.Update()
        image = self.capture.GetOutput()
        copy = type(image)()
        copy.DeepCopy(image)
        return copy

    def release(self):
        """The window's OpenGL resources, freed while the X display is there."""
        self.window.Finalize()


def glyph(shape, x, y, size, points, lines, polys):
    """A mark of `size` pixels centred on (x, y), into `points` and its
    `lines` or `polys`: "circle" (a ring), "cross" (x), "plus", "triangle"
    (filled), "diamond" (filled), "square" (a frame)."""
    import math

    def add(vertices, closed=False, filled=False):
        first = points.GetNumberOfPoints()
        for vx, vy in vertices:
            points.InsertNextPoint(x + vx, y + vy, 0.0)
        count = len(vertices)
        cells = polys if filled else lines
        cells.InsertNextCell(count + (1 if closed and not filled else 0))
        for n in range(count):
            cells.InsertCellPoint(first + n)
        if closed and not filled:
            cells.InsertCellPoint(first)

    r = size
    if shape == "circle":
        add([(r * math.cos(2 * math.pi * k / 32), r * math.sin(2 * math.pi * k / 32))
             for k in range(32)], closed=True)
    elif shape == "cross":
        add([(-r, -r), (r, r)])
        add([(-r, r), (r, -r)])
    elif shape == "plus":
        add([(-r, 0), (r, 0)])
        add([(0, -r), (0, r)])
    elif shape == "triangle":
        add([(-r, -0.8 * r), (r, -0.8 * r), (0, r)], filled=True)
    elif shape == "diamond":
        add([(0, -r), (r, 0), (0, r), (-r, 0)], filled=True)
    else:
        add([(-r, -r), (r, -r), (r, r), (-r, r)], closed=True)


def _anti_aliased(renderer):
    """ParaView's anti-aliasing (FXAA), with its settings' edge threshold."""
    renderer.SetUseFXAA(1)
    renderer.GetFXAAOptions().SetHardContrastThreshold(0.045)


_WINDOW = {"window": None}


def picture_window():
    """The window of this process's 3D pictures, made on first use."""
    if _WINDOW["window"] is None:
        _WINDOW["window"] = PictureWindow()
    return _WINDOW["window"]


@atexit.register
def release_picture_window():
    """At exit, while the X display is still there (see charts.release_view)."""
    window, _WINDOW["window"] = _WINDOW["window"], None
    if window is not None:
        window.release()
