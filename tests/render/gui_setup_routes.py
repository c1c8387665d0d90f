"""Run by the ParaView GUI (paraview --script=...) for the routes GUI test
(gui_routes.py): a fork whose small daughter takes 6 % of the flow at 50
degrees and whose large one the rest, both ends within the target radius;
MRNav Vessel Network, MRNav Vessel Routes at a G_max between the two
junctions' demands (the small daughter's cannot be steered), and the plan
chain on its Chosen Route 1. The routes filter is made active, so the MRNav
Plan panel shows its Routes page; the marker (MRNAV_GUI_MARKER) says what
the page should list."""

import json
import math
import os

from paraview import servermanager
from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

marker = os.environ["MRNAV_GUI_MARKER"]
folder = os.path.dirname(marker)

points, radius, lines = vtkPoints(), vtkDoubleArray(), vtkCellArray()
radius.SetName("MaximumInscribedSphereRadius")


def add(a, b, r):
    n = max(1, round(math.dist(a, b)))
    lines.InsertNextCell(n + 1)
    for i in range(n + 1):
        lines.InsertCellPoint(points.InsertNextPoint(*(a[k] + (b[k] - a[k]) * i / n
                                                      for k in range(3))))
        radius.InsertNextValue(r)


angle = math.radians(50.0)
junction = (0.0, 0.0, 40.0)
small_end = (30 * math.sin(angle), 0.0, 40 + 30 * math.cos(angle))
large_end = (-30 * math.sin(angle), 0.0, 40 + 30 * math.cos(angle))
add((0.0, 0.0, 0.0), junction, 3.0)
add(junction, small_end, 1.2)
add(junction, large_end, 3.0)
fork = vtkPolyData()
fork.SetPoints(points)
fork.SetLines(lines)
fork.GetPointData().AddArray(radius)
fork_file = os.path.join(folder, "fork.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(fork_file)
writer.SetInputData(fork)
writer.Write()

reader = simple.XMLPolyDataReader(registrationName="fork.vtp", FileName=[fork_file])
network = simple.MRNavVesselNetwork(registrationName="Network", Input=reader, InletFlowRate=2.0)
network.SourcePoint = [0.0, 0.0, 0.0]
routes = simple.MRNavVesselRoutes(registrationName="Routes", Input=network, NumberOfRoutes=3,
                                  ChosenRoute=1, TargetRadius=25.0, Gravity="off",
                                  MaximumGradient=400.0)
routes.SourcePoint = [0.0, 0.0, 0.0]
routes.TargetPoint = [0.0, 0.0, 40 + 30 * math.cos(angle)]
routes.UpdatePipeline()
# The junctions' demands at 400 mT/m; then G_max between them.
table = json.loads(servermanager.Fetch(routes).GetFieldData()
                   .GetAbstractArray("RouteTable").GetValue(0))
needs = sorted(400.0 - r["worst_junction_margin_mT_per_m"] for r in table)
routes.MaximumGradient = 0.5 * (needs[0] + needs[-1])
routes.UpdatePipeline()
table = json.loads(servermanager.Fetch(routes).GetFieldData()
                   .GetAbstractArray("RouteTable").GetValue(0))

path = simple.MRNavCenterlinePath(registrationName="Path", Input=routes)
corridor = simple.MRNavCorridorTube(registrationName="Corridor", Input=path)
simulator = simple.MRNavTrajectorySimulator(registrationName="Simulator",
                                            Input=simple.OutputPort(corridor, 1),
                                            MaximumGradient=routes.MaximumGradient, FlowRate=2.0)
waveform = simple.MRNavGradientWaveform(registrationName="Waveform",
                                        Input=simple.OutputPort(simulator, 1),
                                        MaximumGradient=routes.MaximumGradient)
view = simple.GetActiveViewOrCreate("RenderView")
simple.Show(network, view)
simple.Show(simulator, view)
view.CameraPosition = [0.0, -150.0, 40.0]
view.CameraFocalPoint = [0.0, 0.0, 40.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
simple.SetActiveSource(routes)
simple.Render(view)

with open(marker + ".partial", "w") as f:
    json.dump({"pid": os.getpid(), "display": os.environ.get("DISPLAY", ""),
               "xauthority": os.environ.get("XAUTHORITY", ""),
               "routes": [{"rank": r["rank"], "steerable": r["steerable"]} for r in table],
               "gmax": routes.MaximumGradient}, f)
os.replace(marker + ".partial", marker)
