"""A GUI state of states/ (the argument) loads in pvbatch and renders its layout: the 3D
view shows the red path inside the white corridor, the four charts have
their curves, and the whole picture matches its baseline. plan-aorta.pvsm
finds aorta.mha through LoadState's data_directory (skipped without the
shared data), as the GUI's Load State dialog does."""

import os
import sys

import mrnav
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "baselines"))
from compare import compare_to_baseline  # noqa: E402

simple = mrnav.load_plugin()
states = os.path.join(here, "..", "..", "states")
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
data = os.environ.get("MRNAV_SHARED_DATA_DIR", os.path.join(here, "..", "..", "..", "shared", "data"))
failures = []
SIZE = [1600, 900]


def pixels(path):
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    width, height, _ = png.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return rgb.reshape(height, width, 3)


def check_state(name, data_directory=None):
    path = os.path.join(states, name + ".pvsm")
    if data_directory:
        simple.LoadState(path, data_directory=data_directory)
    else:
        simple.LoadState(path)
    layouts = list(simple.GetLayouts().values())
    if len(layouts) != 1:
        failures.append("%s: %d layouts, expected 1" % (name, len(layouts)))
        return
    simulator = simple.FindSource("Simulator")
    if simulator is None:
        failures.append("%s: no Simulator in the pipeline" % name)
        return
    simulator.UpdatePipeline(time=simulator.TimestepValues[-1])
    field = servermanager.Fetch(simulator).GetFieldData()
    reached = field.GetArray("ReachedTarget").GetValue(0)
    picture = os.path.join(tmp, name + ".png")
    simple.SaveScreenshot(picture, layouts[0], ImageResolution=SIZE)
    rgb = pixels(picture)
    left, right = rgb[:, : SIZE[0] // 2], rgb[:, SIZE[0] // 2:]
    # The path is seen through the translucent corridor and lumen: reddish
    # rather than pure red.
    red_path = ((left[..., 0] > left[..., 1] + 60) & (left[..., 0] > left[..., 2] + 60)).mean()
    view = simple.GetActiveViewOrCreate("RenderView")
    shown = simple.GetDisplayProperties(simple.FindSource("Corridor"), view)
    corridor = (shown.Visibility == 1 and min(shown.DiffuseColor) > 0.9 and
                0.0 < shown.Opacity < 1.0 and shown.ColorArrayName[1] == "")
    curves = ((abs(right[..., 0] - right[..., 1]) > 60) | (abs(right[..., 1] - right[..., 2]) > 60)).mean()
    print("%s: reached %d, red path %.2f %% of the 3D view, chart curves %.2f %% of the charts"
          % (name, reached, 100 * red_path, 100 * curves), file=sys.__stdout__)
    if not reached:
        failures.append("%s: the run in the state does not reach its target" % name)
    if red_path < 0.002:
        failures.append("%s: the red path is missing from the 3D view" % name)
    if not corridor:
        failures.append("%s: the corridor is not shown white and translucent" % name)
    if curves < 0.002:
        failures.append("%s: the charts show no curves" % name)
    problem = compare_to_baseline(picture, "state-%s.png" % name)
    if problem:
        failures.append(problem)


name = sys.argv[1] if len(sys.argv) > 1 else "plan-phantom"
if name == "plan-aorta":
    aorta_dir = os.path.join(data, "vmtk")
    if not os.path.isfile(os.path.join(aorta_dir, "aorta.mha")):
        print("skipping: %s/aorta.mha is not available" % aorta_dir, file=sys.__stdout__)
        sys.exit(77)
    check_state(name, data_directory=aorta_dir)
else:
    check_state(name)

for failure in failures:
    print("FAIL:", failure, file=sys.__stderr__)
# Views go before their layout and the session: tearing a layout's render
# windows down at interpreter exit fails with GLXBadContext under Xvfb.
for view in simple.GetViews():
    simple.Delete(view)
for layout in list(simple.GetLayouts().values()):
    simple.RemoveLayout(layout)
# On success the script just ends: under mpirun a sys.exit would skip
# MPI_Finalize and leave the other ranks waiting.
if failures:
    sys.exit(1)
