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

# MRNAV_GUI_ENSEMBLE=N: the straight phantom at G_max 37 mT/m, which holds
# its nominal sphere against gravity (35.5 mT/m) but not every one of N
# plant members (the disturbance observer on): a marginal plan, with the
# suggestions judged over the same members.
members = int(os.environ.get("MRNAV_GUI_ENSEMBLE", "0"))
phantom = simple.MRNavVesselPhantom(Shape=0 if members else 2)
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1), SphereRadius=0.3)
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), SphereRadius=0.3,
                                            GravityDirection=[0.0, 1.0, 0.0])
waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1))
if members:
    simulator.MaximumGradient = waveform.MaximumGradient = 37.0
    simulator.EnsembleMembers = members
    simulator.DisturbanceObserverGain = 0.8
    simulator.SuggestChanges = 1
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
field = servermanager.Fetch(waveform).GetFieldData()
feasible = field.GetArray("Feasible").GetValue(0)
robust = field.GetAbstractArray("RobustVerdict")
verdict = "navigable" if reached and feasible else "not navigable"
if robust is not None and robust.GetNumberOfValues() and robust.GetValue(0) == "marginal":
    verdict = "marginal"
marker = os.environ.get("MRNAV_GUI_MARKER")
if marker:
    with open(marker + ".partial", "w") as f:
        json.dump({"pid": os.getpid(), "display": os.environ.get("DISPLAY", ""),
                   "xauthority": os.environ.get("XAUTHORITY", ""),
                   "navigable": bool(reached and feasible),
                   "verdict": verdict,
                   "missing_defaults": [name for name, ok in defaults.items() if not ok]}, f)
    os.replace(marker + ".partial", marker)
