"""Run by test_mpi_pipeline.py, serially and under mpirun: the plan pipeline
on the helix phantom, and what ParaView gathers of each output (points,
rows) over all ranks, as JSON on the first rank's standard output."""

import json
import sys

import mrnav
from mrnav.pipeline import PlanPipeline
from mrnav.plan import plan_options
from paraview import servermanager

simple = mrnav.load_plugin()
phantom = simple.MRNavVesselPhantom(Shape=1)
lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1, Isovalue=0.5 * (
    phantom.LumenIntensity + phantom.TissueIntensity))
plan = PlanPipeline(simple.OutputPort(phantom, 1)).configure(plan_options("--preset", "paper"))
corridor, simulator, waveform = plan.corridor, plan.simulator, plan.waveform
counts = {}
for name, proxy in (("lumen", lumen), ("corridor", corridor), ("simulator", simulator),
                    ("waveform", waveform)):
    proxy.UpdatePipeline(time=simulator.TimestepValues[-1])
    counts[name] = [[proxy.GetDataInformation(port).GetNumberOfPoints(),
                     proxy.GetDataInformation(port).GetNumberOfRows()]
                    for port in range(proxy.GetNumberOfOutputPorts())]
counts["time_steps"] = len(simulator.TimestepValues)
rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
if rank == 0:
    print("COUNTS " + json.dumps(counts), file=sys.__stdout__, flush=True)
