"""Regenerates the GUI states of this folder:

    ./mrnav exec --render states/make_states.py [DATA_DIR]

plan-phantom.pvsm: the helix phantom (built in, no files), paper preset;
plan-aorta.pvsm: vmtk/aorta.mha of the shared data set (DATA_DIR defaults to
../shared/data), supra-renal aorta into the left iliac, physical preset.
Both hold the whole pipeline and the paper's layout (3D view, curvature,
flow, gradients and dB/dt per axis). The image path is stored as a bare file
name: the GUI's Load State dialog ("Search files under specified directory")
or pvbatch's LoadState(..., data_directory=...) chooses the folder."""

import os
import sys

import mrnav
from mrnav.centerline import extract_centerline
from mrnav.layout import build_plan_layout
from mrnav.pipeline import PlanPipeline
from mrnav.plan import plan_options

simple = mrnav.load_plugin()
here = os.path.dirname(os.path.abspath(__file__))
data = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "shared", "data"))


def plan(corridor_input, preset):
    options = plan_options("--preset", preset)
    pipeline = PlanPipeline(corridor_input, registration={
        "corridor": "Corridor", "simulator": "Simulator", "waveform": "Gradient waveform"})
    pipeline.configure(options).run(options)
    return pipeline.corridor, pipeline.simulator, pipeline.waveform


def save(path, replace_prefix=None):
    simple.SaveState(path)
    if replace_prefix:
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace(replace_prefix, ""))
    print("wrote %s" % path, file=sys.__stdout__)


# The phantom: everything is generated, nothing is read.
phantom = simple.MRNavVesselPhantom(registrationName="Helix phantom", Shape=1)
lumen = simple.MRNavLumenSurface(registrationName="Lumen surface", Input=phantom, UseIsovalue=1,
                                 Isovalue=0.5 * (phantom.LumenIntensity + phantom.TissueIntensity))
corridor, simulator, waveform = plan(simple.OutputPort(phantom, 1), "paper")
build_plan_layout("MRNav plan: helix phantom", lumen, corridor, simulator, waveform, outline=phantom)
save(os.path.join(here, "plan-phantom.pvsm"))

aorta = os.path.join(data, "vmtk", "aorta.mha")
if not os.path.isfile(aorta):
    print("plan-aorta.pvsm not regenerated: %s is missing" % aorta, file=sys.__stderr__)
    sys.exit(0)
simple.ResetSession()
simple = mrnav.load_plugin()
from paraview import servermanager  # noqa: E402

reader = simple.MRNavImageReader(registrationName="aorta.mha", FileName=aorta)
reader.UpdatePipeline()
image = servermanager.Fetch(reader)


def patient(i, j, k):
    point = [0.0, 0.0, 0.0]
    image.TransformContinuousIndexToPhysicalPoint(i, j, k, point)
    return point


centerline = extract_centerline(reader, patient(70, 290, 16), [patient(127, 25, 28)])
simple.RenameSource("Centerline", centerline)
corridor, simulator, waveform = plan(centerline, "physical")
build_plan_layout("MRNav plan: aorta", simple.OutputPort(centerline, 1), corridor, simulator,
                  waveform, outline=reader, camera_position=(0.0, 0.0, 1.0), view_up=(0.0, -1.0, 0.0))
save(os.path.join(here, "plan-aorta.pvsm"), replace_prefix=os.path.join(data, "vmtk") + os.sep)
