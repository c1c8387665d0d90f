"""The demo renders offscreen: the picture shows the red centerline inside the
translucent lumen, not a blank or error window (the pixels next to the red
tube are the lumen's tint, not the background; and in 3D every point of
the written centerline lies where the written image is above the lumen
surface's isovalue). The demo's plan (the
S-curve, as `make demo` runs it) writes every file of CLI.md, the Pulseq
file and the nine-step picture among them, and finds that the sphere leaves
the corridor in the second bend. It says which single change would make the
plan safe, and the plan run again with that change is safe."""

import json

import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

from mrnav.demo import run_demo

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import picture_checks  # noqa: E402

out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "demo-render")
written = run_demo(out, "bifurcation", plan=False)
expected = {"phantom.mha", "phantom.nii.gz", "phantom-centerline.vtp", "phantom.png"}
names = {os.path.basename(p) for p in written}
failures = []
if names != expected:
    failures.append("demo wrote %s, expected %s" % (sorted(names), sorted(expected)))

reader = vtkPNGReader()
reader.SetFileName(os.path.join(out, "phantom.png"))
reader.Update()
pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).astype(int)
rgb = pixels[:, :3]
total = len(rgb)
red = ((rgb[:, 0] > 120) & (rgb[:, 1] < 70) & (rgb[:, 2] < 70)).sum()
background = ((rgb[:, 0] > 245) & (rgb[:, 1] > 245) & (rgb[:, 2] > 245)).sum()
vessel = ((rgb[:, 0] > rgb[:, 2] + 15) & (rgb[:, 1] > 100) & (rgb[:, 0] < 250)).sum()
print("pixels: %d, red path %.2f %%, white background %.1f %%, vessel %.1f %%"
      % (total, 100.0 * red / total, 100.0 * background / total, 100.0 * vessel / total))
# The source and target marks cover the path's ends.
if red < 0.0025 * total:
    failures.append("the red centerline is missing from the picture")
if background < 0.5 * total:
    failures.append("the background is not the white of the scene")
if vessel < 0.01 * total:
    failures.append("the translucent lumen surface is missing from the picture")
failures += picture_checks.check_path_in_lumen(os.path.join(out, "phantom.png"), "phantom.png")
# The files the picture was drawn from, read back: the centerline lies in
# the lumen of the image (both in patient space, the phantom oblique).
import mrnav  # noqa: E402
from mrnav.centerline import open_image  # noqa: E402
from mrnav.scene import lumen_isovalue  # noqa: E402
from paraview import servermanager  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

simple = mrnav.load_plugin()
line_reader = vtkXMLPolyDataReader()
line_reader.SetFileName(os.path.join(out, "phantom-centerline.vtp"))
line_reader.Update()
failures += picture_checks.check_points_in_lumen(
    servermanager.Fetch(open_image(os.path.join(out, "phantom.mha"))), line_reader.GetOutput(),
    lumen_isovalue(simple.MRNavVesselPhantom()), "phantom.mha")

plan_out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "demo-plan")
run_demo(plan_out)
for name in ("report.json", "centerline.vtp", "corridor.vtp", "trajectory.vtp", "timeseries.csv",
             "waveform.csv", "scene.png", "steps.png", "curvature.png",
             "flow.png", "gradients.png", "dbdt.png"):
    if not os.path.isfile(os.path.join(plan_out, name)):
        failures.append("the demo plan did not write %s" % name)
# The pictures of an unsafe run: the corridor exits marked, the clamped
# commands shaded, the limits drawn.
from mrnav.charts import CLAMPED_RGB  # noqa: E402

failures += picture_checks.check_3d_annotations(os.path.join(plan_out, "scene.png"),
                                                "demo scene.png", exits=True)
failures += picture_checks.check_gradient_limits(os.path.join(plan_out, "gradients.png"),
                                                 "demo gradients.png")
failures += picture_checks.check_shaded(os.path.join(plan_out, "gradients.png"),
                                        "demo gradients.png", CLAMPED_RGB, 0.35)
# The S-curve is not safely navigable: no sequence for the scanner.
if os.path.exists(os.path.join(plan_out, "gradients.seq")):
    failures.append("the demo wrote gradients.seq for a plan that is not safe")
with open(os.path.join(plan_out, "report.json")) as f:
    report = json.load(f)
corridor_errors = [c for c in report["cues"] if c["kind"] == "corridor" and c["severity"] == "error"]
if report["feasible"] or not corridor_errors:
    failures.append("the S-curve should not be navigable (the sphere leaves the corridor): %s"
                    % report["cues"])
elif not 25.0 < corridor_errors[0]["from_mm"] <= corridor_errors[0]["to_mm"] <= report["path"]["length_mm"] + 1:
    failures.append("corridor exit at %s-%s mm, expected in the second bend"
                    % (corridor_errors[0]["from_mm"], corridor_errors[0]["to_mm"]))

# Judged over CLI.md's default ensemble, the S-curve fails in every member
# too; each parameter was searched, and a value found is proven by planning
# again with it.
robust = report.get("robust") or {}
if report.get("verdict") != "unsafe" or robust.get("members") != 32 or robust.get("succeeded"):
    failures.append("the demo's verdict under model error: %r, %r"
                    % (report.get("verdict"), robust))
OPTION_OF = {"gmax": "--gmax", "sphere-radius": "--sphere-radius", "tp": "--tp",
             "update-period": "--update-period", "flow-rate": "--flow-rate",
             "duty-cycle": "--duty-cycle", "disturbance-observer": "--disturbance-observer"}
searched = [s["parameter"] for s in report.get("suggestions", [])]
if sorted(searched) != sorted(OPTION_OF):
    failures.append("the search did not try every parameter: %s" % searched)
for change in report.get("suggestions", []):
    if change["value"] is None:
        if not change.get("note"):
            failures.append("%s has neither a value nor a note" % change["parameter"])
        continue
    from mrnav.plan import plan_parser, run_plan

    arguments = [OPTION_OF[change["parameter"]], repr(change["value"])]
    if change["parameter"] == "update-period":
        arguments += ["--tp", repr(min(change["value"], report["inputs"]["tp_s"]))]
    again = run_plan(plan_parser().parse_args(
        ["--centerline", os.path.join(plan_out, "centerline.vtp"), *arguments,
         "--out", plan_out + "-again-" + change["parameter"]]))
    if again.get("verdict") != "safe" or change["verdict_then"] != "safe":
        failures.append("the plan with %s is not safe: %s"
                        % (" ".join(arguments), again.get("unsafe_reasons")))

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
