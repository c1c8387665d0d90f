"""`plan --flow-direction with|against`: the blood flows with the travel
(from the source towards the target) or against it, as timeseries.csv's
signed blood_speed_m_per_s says (a component along the direction of travel:
negative when the blood flows against the sphere), on a straight 30 mm
centerline of radius 2 mm as a 3D Slicer export would give it. Against the
flow the sphere needs more gradient to make the same progress."""

import csv
import json
import os
import sys

import mrnav
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

mrnav.load_plugin()
tmp = scratch("flow-direction")
failures = Failures()
check = failures.check

points = [[0.0, 0.0, float(z)] for z in range(31)]
writer = vtkXMLPolyDataWriter()
path = os.path.join(tmp, "straight.vtp")
writer.SetFileName(path)
writer.SetInputData(centerline_polydata(points, [list(range(31))], {
    "MaximumInscribedSphereRadius": (vtkDoubleArray, [2.0] * 31)}))
writer.Write()

runs = {}
for direction in ("with", "against"):
    out = os.path.join(tmp, direction)
    run = run_mrnav("plan", "--centerline", path, "--preset", "paper", "--flow-rate", "1",
                    "--flow-direction", direction, "--no-suggestions", "--out", out)
    if not check(run.returncode == 0, "--flow-direction %s: exit %d: %s"
                 % (direction, run.returncode, run.stderr[-600:])):
        continue
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    blood = [float(r["blood_speed_m_per_s"]) for r in rows]
    flow = [float(r["flow_ml_per_s"]) for r in rows]
    runs[direction] = (blood, report)
    check(report["inputs"]["plan_options"].get("flow_direction") == direction,
          "report.json does not record --flow-direction %s" % direction)
    check(all(abs(q - 1.0) < 1e-6 for q in flow),
          "--flow-direction %s: flow_ml_per_s is not the 1 ml/s asked for: %s..."
          % (direction, flow[:3]))
    if direction == "with":
        check(min(blood) > 0.0, "with the flow, blood_speed_m_per_s reaches %g (<= 0)"
              % min(blood))
    else:
        check(max(blood) < 0.0, "against the flow, blood_speed_m_per_s reaches %g (>= 0)"
              % max(blood))
    print("--flow-direction %s: blood speed %.4f..%.4f m/s, max |G| %.2f mT/m, %s" % (
        direction, min(blood), max(blood), report["gradients"]["max_norm_mT_per_m"],
        report["outcome"]["reached_target"]), file=sys.__stdout__)

if len(runs) == 2:
    (with_blood, with_report), (against_blood, against_report) = runs["with"], runs["against"]
    # The same flow, mirrored: the blood's speed on the centre line is the same.
    check(abs(max(with_blood) + min(against_blood)) < 0.05 * max(with_blood),
          "the flow against the travel is not the flow with it mirrored: %g vs %g"
          % (max(with_blood), min(against_blood)))
    check(against_report["gradients"]["max_norm_mT_per_m"]
          > with_report["gradients"]["max_norm_mT_per_m"],
          "against the flow needs no more gradient than with it (%.2f vs %.2f mT/m)"
          % (against_report["gradients"]["max_norm_mT_per_m"],
             with_report["gradients"]["max_norm_mT_per_m"]))

# Anything else is refused by the option's choices.
run = run_mrnav("plan", "--centerline", path, "--flow-direction", "up", "--out",
                os.path.join(tmp, "bad"))
check(run.returncode == 2 and "--flow-direction" in run.stderr and "'with', 'against'" in
      run.stderr, "--flow-direction up: %d %s" % (run.returncode, run.stderr[-300:]))
failures.finish()
