"""Run by test_mpi_pipeline.py, serially and under mpirun: the plan pipeline
on the helix phantom, and what ParaView gathers of each output (points,
rows) over all ranks, as JSON on the first rank's standard output."""

import json
import sys

import mrnav
from paraview import servermanager

simple = mrnav.load_plugin()
phantom = simple.MRNavVesselPhantom(Shape=1)
lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1, Isovalue=0.5 * (
    phantom.LumenIntensity + phantom.TissueIntensity))
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1))
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), Preset=0)
waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1))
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
