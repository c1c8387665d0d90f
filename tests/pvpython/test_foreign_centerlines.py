"""`mrnav plan --centerline` on centerline files as other tools write them,
made here from their formats' descriptions, on a Y of known geometry (a
30 mm trunk of radius 4 mm along z, two 30.4 mm branches of radius 3 mm to
x = +-5, z = 60):

- VMTK (`vmtkcenterlines`): RAS, one cell per source-target path, the trunk
  repeated in each, no Abscissas, raw appended binary data;
- SimVascular: centimetres, a tree of two-point line cells in no particular
  order with CenterlineId, BranchId, Path and GlobalNodeId arrays;
- legacy .vtk with one polyline (3D Slicer's export).

For each: the plan follows the requested path (--target or --path), the
followed path's length is within 2 % of the polyline's, centerline.vtp is in
LPS mm from the inlet, and the whole file set is written."""

import json
import math
import os
import sys

import mrnav
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

mrnav.load_plugin()
tmp = scratch("foreign-centerlines")
failures = Failures()
check = failures.check


def lerp(a, b, t):
    return [a[i] + (b[i] - a[i]) * t for i in range(3)]


INLET, JOINT = [0.0, 0.0, 0.0], [0.0, 0.0, 30.0]
ENDS = {"left": [5.0, 0.0, 60.0], "right": [-5.0, 0.0, 60.0]}  # LPS mm


def branch_points(side):
    """LPS mm points and lumen radii of the trunk and one branch."""
    points = [lerp(INLET, JOINT, k / 30.0) for k in range(30)]
    points += [lerp(JOINT, ENDS[side], k / 30.0) for k in range(31)]
    radii = [4.0] * 30 + [4.0 - k / 30.0 for k in range(31)]
    return points, radii


def length(points):
    return sum(math.dist(points[k], points[k - 1]) for k in range(1, len(points)))


EXPECTED = length(branch_points("left")[0])


def write_xml(data, name, raw=False):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(tmp, name))
    writer.SetInputData(data)
    if raw:
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
    writer.Write()
    return os.path.join(tmp, name)


# VMTK: RAS (x and y negated), one cell per path, the trunk repeated.
points, radii, cells = [], [], []
for side in ("left", "right"):
    p, r = branch_points(side)
    cells.append(list(range(len(points), len(points) + len(p))))
    points += [[-q[0], -q[1], q[2]] for q in p]
    radii += r
vmtk = write_xml(centerline_polydata(points, cells, {"MaximumInscribedSphereRadius": (vtkDoubleArray, radii)}),
                 "vmtk-centerlines.vtp", raw=True)

# SimVascular: cm, two-point segments, shuffled, some reversed.
points, cells, arrays = [], [], {name: [] for name in ("radius", "path", "cid", "bid", "gid")}
for centerline_id, side in enumerate(("left", "right")):
    p, r = branch_points(side)
    s = 0.0
    for k in range(len(p) - 1):
        start = len(points)
        for q, radius, at in ((p[k], r[k], s), (p[k + 1], r[k + 1], s + math.dist(p[k], p[k + 1]))):
            points.append([c / 10.0 for c in q])
            arrays["radius"].append(radius / 10.0)
            arrays["path"].append(at / 10.0)
            arrays["cid"].append(centerline_id)
            arrays["bid"].append(0 if k < 30 else 1 + centerline_id)
            arrays["gid"].append(k if k < 30 else 100 * (centerline_id + 1) + k)
        s += math.dist(p[k], p[k + 1])
        cells.append([start + 1, start] if k % 4 == 1 else [start, start + 1])
cells = cells[1::2] + cells[0::2]
simvascular = write_xml(centerline_polydata(points, cells, {
    "MaximumInscribedSphereRadius": (vtkDoubleArray, arrays["radius"]),
    "Path": (vtkDoubleArray, arrays["path"]), "CenterlineId": (vtkIntArray, arrays["cid"]),
    "BranchId": (vtkIntArray, arrays["bid"]), "GlobalNodeId": (vtkIntArray, arrays["gid"])}),
    "sv-centerlines.vtp")

# Legacy .vtk, one polyline, LPS mm.
p, r = branch_points("right")
legacy = os.path.join(tmp, "slicer-centerline.vtk")
writer = vtkPolyDataWriter()
writer.SetFileName(legacy)
writer.SetInputData(centerline_polydata(p, [list(range(len(p)))],
                             {"MaximumInscribedSphereRadius": (vtkDoubleArray, r)}))
writer.Write()


def plan(name, *options):
    out = os.path.join(tmp, name)
    run = run_mrnav("plan", "--out", out, "--preset", "paper", *options)
    return run, out


def followed(name, run, out, end):
    """The followed path: from the inlet to `end` (LPS), 2 % of the length."""
    if run.returncode != 0:
        failures.add("%s: plan failed (%d): %s" % (name, run.returncode, run.stderr[-800:]))
        return
    for f in ("report.json", "centerline.vtp", "corridor.vtp", "trajectory.vtp",
              "timeseries.csv", "waveform.csv", "scene.png", "curvature.png", "flow.png",
              "gradients.png", "dbdt.png"):
        check(os.path.isfile(os.path.join(out, f)), "%s: %s not written" % (name, f))
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, "centerline.vtp"))
    reader.Update()
    data = reader.GetOutput()
    n = data.GetNumberOfPoints()
    first, last = data.GetPoint(0), data.GetPoint(n - 1)
    check(math.dist(first, INLET) < 1e-6, "%s: starts at %s, not at the inlet" % (name, first))
    check(math.dist(last, end) < 1e-6, "%s: ends at %s, expected %s" % (name, last, end))
    abscissas = data.GetPointData().GetArray("Abscissas")
    radius = data.GetPointData().GetArray("MaximumInscribedSphereRadius")
    check(abscissas is not None and abs(abscissas.GetValue(n - 1) / EXPECTED - 1) < 0.02,
          "%s: path length %s mm, the polyline's %.2f mm"
          % (name, abscissas and abscissas.GetValue(n - 1), EXPECTED))
    check(radius is not None and abs(radius.GetValue(0) - 4.0) < 1e-9,
          "%s: inlet radius %s mm, expected 4 mm" % (name, radius and radius.GetValue(0)))
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    check(abs(report["path"]["length_mm"] / EXPECTED - 1) < 0.02,
          "%s: the report's path length %.2f mm" % (name, report["path"]["length_mm"]))
    print("%s: %d points, %.2f mm (polyline %.2f mm), %s" % (
        name, n, abscissas.GetValue(n - 1), EXPECTED,
        [line for line in run.stdout.splitlines() if "path" in line][:3]), file=sys.__stdout__)


right_ras = "%g,%g,%g" % (-ENDS["right"][0], -ENDS["right"][1], ENDS["right"][2])
run, out = plan("vmtk", "--centerline", vmtk, "--ras", "--target", right_ras)
followed("VMTK, RAS, --target", run, out, ENDS["right"])
check("holds 2 paths (paths sharing their start)" in run.stdout,
      "the plan does not say that the VMTK file holds two paths: %s" % run.stdout)

run, out = plan("simvascular", "--centerline", simvascular, "--unit-scale", "10", "--path", "1")
followed("SimVascular, cm, --path 1", run, out, ENDS["right"])
run, out = plan("simvascular-0", "--centerline", simvascular, "--unit-scale", "10")
followed("SimVascular, cm, first path", run, out, ENDS["left"])
check("tree of segments" in run.stdout and "choose with --target" in run.stdout,
      "without --path the plan does not name the other paths: %s" % run.stdout)

run, out = plan("legacy", "--centerline", legacy)
followed("legacy .vtk", run, out, ENDS["right"])

run, out = plan("bad-path", "--centerline", simvascular, "--unit-scale", "10", "--path", "5")
check(run.returncode == 2 and "path 5 was asked for; the centerline has 2" in run.stderr
      and not os.path.exists(out), "--path 5 of 2: %d %s" % (run.returncode, run.stderr[-300:]))

# RAS round trip: `centerline --ras` (seeds and output in RAS) read back by
# `plan --ras` follows the same path, written in LPS.
from mrnav.files import write_image  # noqa: E402
from paraview import servermanager  # noqa: E402

phantom = mrnav.load_plugin().MRNavVesselPhantom(Shape=0)
phantom.UpdatePipeline()
truth = servermanager.Fetch(phantom, idx=1)
image = write_image(phantom, os.path.join(tmp, "straight.nii.gz"))
ras = [truth.GetPoint(0), truth.GetPoint(truth.GetNumberOfPoints() - 1)]
ras = ["%.4f,%.4f,%.4f" % (-p[0], -p[1], p[2]) for p in ras]
ras_file = os.path.join(tmp, "straight-ras.vtp")
run = run_mrnav("centerline", "--image", image, "--ras", "--source", ras[0], "--target", ras[1],
                "--out", ras_file)
check(run.returncode == 0, "centerline --ras failed: %s" % run.stderr[-500:])
check("mrnav centerline:" in run.stderr, "centerline shows no progress on stderr: %s"
      % run.stderr[-300:])
if run.returncode == 0:
    written = vtkXMLPolyDataReader()
    written.SetFileName(ras_file)
    written.Update()
    run, out = plan("ras", "--centerline", ras_file, "--ras")
    check(run.returncode == 0, "plan --ras failed: %s" % run.stderr[-500:])
    check("drawing picture 6 of 6" in run.stderr, "plan shows no progress on stderr")
    if run.returncode == 0:
        back = vtkXMLPolyDataReader()
        back.SetFileName(os.path.join(out, "centerline.vtp"))
        back.Update()
        a, b = written.GetOutput(), back.GetOutput()
        check(a.GetNumberOfPoints() == b.GetNumberOfPoints(), "the round trip changed the points")
        worst = max(math.dist((-a.GetPoint(n)[0], -a.GetPoint(n)[1], a.GetPoint(n)[2]),
                              b.GetPoint(n)) for n in range(min(a.GetNumberOfPoints(),
                                                                b.GetNumberOfPoints())))
        check(worst < 1e-6, "RAS round trip: the plan's LPS path is %.3g mm off the file's" % worst)
        print("RAS round trip: %d points, worst %.2g mm" % (b.GetNumberOfPoints(), worst),
              file=sys.__stdout__)

failures.finish()
