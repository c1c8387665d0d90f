"""`mrnav plan` on the lab's published heavy-sphere scenario, as a user runs
it: a semicircle of radius 50 mm (a centerline file with a 4 mm lumen), a
steel sphere of radius 3 mm (8000 kg/m3, 1.27 MA/m), G_max 10 T/m, no
gravity, no wall factor, blood at 1 mm/s, positions every 10 ms with 1 mm
tracking noise and the Kalman filter:

- at 100 ms gradient updates the RMS deviation is at most 0.3 mm with no
  corridor exit, at 10 ms under the lab's own 0.215 mm (one seed each here;
  tests/core/test_gain_design.cpp asserts the means over 8 seeds);
- report.json says how long the sphere was held to be localised
  (`localisation_time_s`, above zero with this noise);
- without the filter the sphere rides the wall."""

import json
import math
import os
import sys

import mrnav
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

mrnav.load_plugin()
tmp = scratch("heavy-sphere-cli")
failures = Failures()
check = failures.check

# The semicircle in the x-z plane, LPS mm, a point every degree.
points = [[50.0 * math.sin(math.pi * k / 180), 0.0, 50.0 * (1.0 - math.cos(math.pi * k / 180))]
          for k in range(181)]
data = centerline_polydata(points, [list(range(181))],
                           {"MaximumInscribedSphereRadius": (vtkDoubleArray, [4.0] * 181)})
centerline = os.path.join(tmp, "semicircle.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(centerline)
writer.SetInputData(data)
writer.Write()

LAB = ["--sphere-radius", "3", "--sphere-density", "8000", "--magnetisation", "1270000",
       "--gmax", "10000", "--no-gravity", "--wall-effect", "off", "--flow-rate", "0.0503",
       "--tp", "0.01", "--tracking-noise", "1", "--seed", "1", "--no-suggestions"]


def plan(name, *options):
    out = os.path.join(tmp, name)
    run = run_mrnav("plan", "--centerline", centerline, "--out", out, *LAB, *options)
    if not check(run.returncode in (0, 1), "plan %s failed (%d): %s"
                 % (name, run.returncode, run.stderr[-600:])):
        return None
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)["outcome"]


for update, limit in (("0.1", 0.3), ("0.01", 0.215)):
    outcome = plan("kalman-" + update, "--tracking-filter", "kalman", "--update-period", update)
    if outcome is None:
        continue
    print("update %s s, kalman: RMS %.3f mm, max %.3f mm, exits %d, localised in %.2f s"
          % (update, outcome["rms_deviation_mm"], outcome["max_deviation_mm"],
             outcome["corridor_violations"], outcome["localisation_time_s"]), file=sys.__stdout__)
    check(outcome["reached_target"], "update %s: the target was not reached" % update)
    check(outcome["corridor_violations"] == 0,
          "update %s: %d corridor exits" % (update, outcome["corridor_violations"]))
    check(outcome["rms_deviation_mm"] <= limit, "update %s: RMS deviation %.3f mm above %.3f"
          % (update, outcome["rms_deviation_mm"], limit))
    check(0.0 < outcome["localisation_time_s"] < 2.0,
          "update %s: localisation_time_s %r" % (update, outcome["localisation_time_s"]))

outcome = plan("none-0.1", "--tracking-filter", "none", "--update-period", "0.1")
if outcome is not None:
    print("update 0.1 s, none: RMS %.3f mm" % outcome["rms_deviation_mm"], file=sys.__stdout__)
    check(outcome["rms_deviation_mm"] > 0.6,
          "without the filter RMS %.3f mm: the wall-riding case has changed"
          % outcome["rms_deviation_mm"])
    check(outcome["localisation_time_s"] == 0.0, "the finite difference does not localise")

failures.finish()
