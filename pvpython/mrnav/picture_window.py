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
        prop.SetJustificationToCentered()
        prop.SetVerticalJustificationToCentered()
        self.label.VisibilityOn()

    def look(self, position, view_up):
        """The camera looking from `position` towards the origin, moved back
        to take in everything shown (ParaView's ResetCamera)."""
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(*position)
        camera.SetFocalPoint(0.0, 0.0, 0.0)
        camera.SetViewUp(*view_up)
        self.renderer.ResetCamera()

    def draw(self, size):
        """One render at `size` (pixels); the picture as RGB image data."""
        self.window.SetSize(*size)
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
