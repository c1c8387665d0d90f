"""Run by the ParaView GUI (paraview --script=...) for the GUI test: builds the
plan pipeline of `mrnav plan` on the S-curve phantom, shows the corridor
and the simulated path — with the looks the plugin gives them (translucent
white, red: pqMRNavDisplayDefaults), which the marker reports —, makes the
gradient waveform
the active source so the MRNav Plan panel fills, renders, and then writes the
marker file named by MRNAV_GUI_MARKER (JSON: this process, its display and
the verdict the panel should show) for the driver to take the picture."""

import json
import os

from paraview import servermanager
from paraview import simple

phantom = simple.MRNavVesselPhantom(Shape=2)
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1), SphereRadius=0.3)
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), SphereRadius=0.3,
                                            GravityDirection=[0.0, 1.0, 0.0])
waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1))
waveform.UpdatePipeline()

view = simple.GetActiveViewOrCreate("RenderView")
shown_corridor = simple.Show(corridor, view)
shown_path = simple.Show(simulator, view)
defaults = {
    "corridor white and translucent": (min(shown_corridor.DiffuseColor) > 0.9 and
                                       0.0 < shown_corridor.Opacity < 1.0 and
                                       shown_corridor.ColorArrayName[1] == ""),
    "path red": (shown_path.DiffuseColor[0] > 0.8 and max(shown_path.DiffuseColor[1:]) < 0.2 and
                 shown_path.ColorArrayName[1] == ""),
}
# The simulator plays the run through time; the plugin goes to its last
# step (the whole path) once shown, which the picture's red path checks.
view.CameraPosition = [1.0, -1.2, 0.6]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
simple.SetActiveSource(waveform)
simple.Render(view)

reached = servermanager.Fetch(simulator).GetFieldData().GetArray("ReachedTarget").GetValue(0)
feasible = servermanager.Fetch(waveform).GetFieldData().GetArray("Feasible").GetValue(0)
marker = os.environ.get("MRNAV_GUI_MARKER")
if marker:
    with open(marker + ".partial", "w") as f:
        json.dump({"pid": os.getpid(), "display": os.environ.get("DISPLAY", ""),
                   "xauthority": os.environ.get("XAUTHORITY", ""),
                   "navigable": bool(reached and feasible),
                   "missing_defaults": [name for name, ok in defaults.items() if not ok]}, f)
    os.replace(marker + ".partial", marker)
