"""Run by the ParaView GUI (paraview --script=...) for the GUI state test:
loads the state named by MRNAV_GUI_STATE (its data under MRNAV_GUI_DATA,
when given, as the Load State dialog's "Search files under specified
directory" does), makes the gradient waveform the active source so the
MRNav Plan panel fills, renders every view, and writes the marker file
named by MRNAV_GUI_MARKER (as gui_setup_phantom.py does)."""

import json
import os

from paraview import servermanager
from paraview import simple

data = os.environ.get("MRNAV_GUI_DATA")
if data:
    simple.LoadState(os.environ["MRNAV_GUI_STATE"], data_directory=data)
else:
    simple.LoadState(os.environ["MRNAV_GUI_STATE"])
simulator = simple.FindSource("Simulator")
waveform = simple.FindSource("Gradient waveform")
simple.SetActiveSource(waveform)
for view in simple.GetViews():
    simple.Render(view)

end = simulator.TimestepValues[-1]
simulator.UpdatePipeline(time=end)
reached = servermanager.Fetch(simulator).GetFieldData().GetArray("ReachedTarget").GetValue(0)
feasible = servermanager.Fetch(waveform).GetFieldData().GetArray("Feasible").GetValue(0)
marker = os.environ.get("MRNAV_GUI_MARKER")
if marker:
    with open(marker + ".partial", "w") as f:
        json.dump({"pid": os.getpid(), "display": os.environ.get("DISPLAY", ""),
                   "xauthority": os.environ.get("XAUTHORITY", ""),
                   "navigable": bool(reached and feasible)}, f)
    os.replace(marker + ".partial", marker)
