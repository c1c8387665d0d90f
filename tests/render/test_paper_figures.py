"""`mrnav paper-figures` draws the paper's figure set with the paper preset,
on the helix phantom and on a straight phantom's centerline file: every chart
has the curves it names, in their colours, drawn across the plot (not only
in the legend), the 3D views are not blank and show the red path, and the
summary gives what the model gives: on the straight vessel in constant flow,
the analytic steady gradient; on the helix, the simulator's own maxima."""

import json
import math
import os
import shutil
import sys

import mrnav
from mrnav.cli import main
from mrnav.files import write_polydata
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

simple = mrnav.load_plugin()
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
out = os.path.join(tmp, "paper-figures")
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []

# Named after the test, not the plan test's file: both may run at once.
straight = os.path.join(out, "straight.vtp")
write_polydata(simple.OutputPort(simple.MRNavVesselPhantom(Shape=0), 1), straight)
status = main(["paper-figures", "--out", out, "--centerline", straight])
if status != 0:
    failures.append("paper-figures failed with status %s" % status)

FLOWS = ("constant", "normal", "high")


def pixels(path):
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    width, height, _ = png.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return rgb.reshape(height, width, 3)


# Colour classes, not exact shades: anti-aliased line pixels vary.
def blue(r, g, b):
    return (b > 150) & (b > r + 100) & (b > g + 80)


def red(r, g, b):
    return (r > 150) & (r > g + 100) & (r > b + 100)


def green(r, g, b):
    return (g > 100) & (g > r + 60) & (g > b + 60)


def check_chart(path, colours):
    """Each colour draws a line: pixels spread over most of the plot's width
    (a legend swatch alone has about 20 over 2 % of it)."""
    rgb = pixels(path)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    for name, test in colours:
        mask = test(r, g, b)
        columns = mask.any(axis=0).nonzero()[0]
        span = (columns.max() - columns.min()) / rgb.shape[1] if len(columns) else 0.0
        if mask.sum() < 100 or span < 0.5:
            failures.append("%s: no %s curve (%d pixels over %.0f %% of the width)"
                            % (os.path.basename(path), name, mask.sum(), 100 * span))


def check_view(path):
    rgb = pixels(path)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    colours = len({tuple(p) for p in rgb.reshape(-1, 3)[::7]})
    # The path is seen through the translucent lumen: reddish, not pure red.
    reddish = ((r > g + 60) & (r > b + 60)).sum()
    if colours < 50 or reddish < 200:
        failures.append("%s: blank or without the red path (%d colours, %d reddish pixels)"
                        % (os.path.basename(path), colours, reddish))


TP = (("Tp 100 ms", blue), ("Tp 200 ms", red))
for name in ("phantom", "straight"):
    prefix = os.path.join(out, name + "-")
    expected = ["curvature.png", "flow.png", "scene.png", "steps.png", "summary.json"]
    expected += ["g%s-%s.png" % (a, f) for a in "xyz" for f in FLOWS]
    expected += ["dbdt-%s.png" % f for f in FLOWS]
    missing = [e for e in expected if not os.path.isfile(prefix + e)]
    if missing:
        failures.append("%s: missing %s" % (name, missing))
        continue
    check_chart(prefix + "curvature.png", [("curvature (blue)", blue)])
    check_chart(prefix + "flow.png", [("constant (green)", green), ("normal (blue)", blue),
                                      ("high (red)", red)])
    for flow in FLOWS:
        for axis in "xyz":
            # On the straight vessel (along z) Gx and Gy are 0 for both Tp:
            # the Tp 200 ms line covers the other.
            flat = name == "straight" and axis != "z"
            check_chart(prefix + "g%s-%s.png" % (axis, flow), TP[1:] if flat else TP)
        if name == "phantom":
            # dB/dt per axis: x red, y green, z blue (on the straight vessel
            # x and y are 0 and hidden under z).
            check_chart(prefix + "dbdt-%s.png" % flow, [("x (red)", red), ("y (green)", green),
                                                         ("z (blue)", blue)])
    check_view(prefix + "scene.png")
    check_view(prefix + "steps.png")

    summary = json.load(open(prefix + "summary.json"))
    runs = ["%s, Tp %g s" % (f, tp) for f in FLOWS for tp in (0.1, 0.2)]
    if sorted(summary) != sorted(runs):
        failures.append("%s: the summary has runs %s, expected %s" % (name, sorted(summary), runs))
        continue
    for run in runs:
        if not summary[run]["reached_target"]:
            failures.append("%s, %s: the paper preset did not reach the target" % (name, run))

# The straight vessel (radius 3 mm, along z) in constant flow, 1 ml/s: in
# steady state the feed-forward balances the drag of the blood passing the
# sphere. Paper preset (PHYSICS.md): quadratic drag, C_d 0.47, rho 1025
# kg/m3, no gravity; sphere r_s 0.3 mm, M 1.9496e6 A/m. The blood at the
# centreline moves at 2 Q / (pi R^2) = 70.74 mm/s (Poiseuille), the sphere at
# the paper's setpoint V0/(1 + K/K0) + (R_s - R_GC)/R0 v_R with K = 0 and
# R_s - R_GC = 0.3 - 2.6 mm (the corridor): 10 - 2.3 = 7.7 mm/s, with the flow.
# G = 1/2 rho C_d pi r_s^2 (u - v)^2 / (M 4/3 pi r_s^3) = 1.2274 mT/m.
r_s, M = 0.3e-3, 1.9496e6
u = 2 * 1e-6 / (math.pi * 3e-3 ** 2)
v = 10e-3 + (0.3e-3 - 2.6e-3) / 1e-3 * 1e-3
steady = (0.5 * 1025 * 0.47 * math.pi * r_s ** 2 * (u - v) ** 2
          / (M * 4.0 / 3.0 * math.pi * r_s ** 3) * 1e3)
summary_path = os.path.join(out, "straight-summary.json")
if os.path.isfile(summary_path):
    summary = json.load(open(summary_path))
    for tp in (0.1, 0.2):
        gx, gy, gz = summary.get("constant, Tp %g s" % tp, {}).get("max_abs_mT_per_m", [0, 0, 0])
        # The start from the bumpless command and the PID settle within 0.5 %
        # (measured: 1.2242 and 1.2272 mT/m); 1 % is the stated tolerance.
        if abs(gz - steady) > 0.01 * steady or max(gx, gy) > 1e-6:
            failures.append("straight vessel, constant flow, Tp %g s: max |G| %s mT/m, the steady "
                            "gradient is (0, 0, %.4f) mT/m +- 1 %%" % (tp, [gx, gy, gz], steady))

# On the helix the sphere rides off the centreline and its gradient is not
# analytic: the summary must give what the simulator and waveform filter give.
phantom = simple.MRNavVesselPhantom(Shape=1)
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1))
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), Preset=0,
                                            FlowProfile=0, FlowRate=1.0, SamplePeriod=0.1,
                                            TimeLimit=120.0)
simulator.UpdatePipeline()
series = servermanager.Fetch(simulator, idx=1)
model = [float(abs(vtk_to_numpy(series.GetColumnByName("g%s_mT_per_m" % a))).max()) for a in "xyz"]
summary_path = os.path.join(out, "phantom-summary.json")
if os.path.isfile(summary_path):
    drawn = json.load(open(summary_path)).get("constant, Tp 0.1 s", {}).get("max_abs_mT_per_m")
    if not drawn or any(abs(d - m) > 1e-6 * max(model) for d, m in zip(drawn, model)):
        failures.append("helix, constant flow, Tp 0.1 s: the summary says max |G| %s mT/m, the "
                        "simulator %s" % (drawn, model))

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
