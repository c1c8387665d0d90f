"""Frames, units and targets of centerline files are never mixed up silently
(`plan --centerline`, `sweep --centerline`):

- a file that records its frame (CoordinateSystemIsRAS, as `mrnav centerline
  --ras` writes) is read in that frame: without --ras a RAS file is read as
  RAS, and said; --ras on a file that records LPS is refused, naming LPS;
- a path whose lumen radius is outside 0.2-30 mm, or that is shorter than its
  radius, is refused with the --unit-scale that fits (SimVascular's
  centimetres: "if the file is in cm, give --unit-scale 10");
- a --target farther than 3 lumen radii from every path end is refused,
  naming the nearest end and its distance.

Each refusal exits 2 with its message on stderr and writes nothing."""

import math
import os
import sys

import mrnav
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

mrnav.load_plugin()
tmp = scratch("frames-units-targets")
failures = Failures()
check = failures.check


def lerp(a, b, t):
    return [a[i] + (b[i] - a[i]) * t for i in range(3)]


# A Y in LPS mm: a 30 mm trunk of radius 4 mm along z, branches of radius
# 3 mm to x = +-5, z = 60 (as test_foreign_centerlines).
INLET, JOINT = [0.0, 0.0, 0.0], [0.0, 0.0, 30.0]
ENDS = [[5.0, 0.0, 60.0], [-5.0, 0.0, 60.0]]


def y_centerline(scale=1.0, ras=False, frame=None, tool=True):
    """VMTK's layout (one cell per path, the trunk repeated), coordinates and
    radii divided by `scale` (10: cm), in RAS with `ras`; `frame` records
    CoordinateSystemIsRAS as `mrnav centerline` does."""
    points, radii, cells = [], [], []
    for end in ENDS:
        path = [lerp(INLET, JOINT, k / 30.0) for k in range(30)]
        path += [lerp(JOINT, end, k / 30.0) for k in range(31)]
        cells.append(list(range(len(points), len(points) + len(path))))
        points += [[(-p[0] if ras else p[0]) / scale, (-p[1] if ras else p[1]) / scale,
                    p[2] / scale] for p in path]
        radii += [r / scale for r in [4.0] * 30 + [4.0 - k / 30.0 for k in range(31)]]
    data = centerline_polydata(points, cells,
                               {"MaximumInscribedSphereRadius": (vtkDoubleArray, radii)})
    if scale == 10.0 and tool:  # SimVascular's arrays
        for name in ("CenterlineId", "GlobalNodeId"):
            array = vtkIntArray()
            array.SetName(name)
            for n in range(len(points)):
                array.InsertNextValue(n if name == "GlobalNodeId" else n // 61)
            data.GetPointData().AddArray(array)
    if frame is not None:
        recorded = vtkIntArray()
        recorded.SetName("CoordinateSystemIsRAS")
        recorded.InsertNextValue(frame)
        data.GetFieldData().AddArray(recorded)
    return data


def write(data, name):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(tmp, name))
    writer.SetInputData(data)
    writer.Write()
    return os.path.join(tmp, name)


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def wrote_nothing(out):
    return not os.path.exists(out) or not os.listdir(out)


def refused(name, expected, *options, command="plan"):
    """`command` with `options` exits 2, says every text of `expected` on
    stderr, and writes nothing."""
    out = os.path.join(tmp, name)
    extra = ["--param", "gmax=40,60"] if command == "sweep" else []
    run = run_mrnav(command, "--out", out, "--preset", "paper", *(list(options) + extra))
    message = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else ""
    check(run.returncode == 2, "%s: exit %d, expected 2 (%s)" % (name, run.returncode,
                                                                 run.stderr[-400:]))
    for text in expected:
        check(text in message, "%s: the message lacks '%s': %s" % (name, text, message))
    check(message.startswith("mrnav: ") and len(run.stderr.strip().splitlines()) <= 2,
          "%s: not a one-line message: %s" % (name, run.stderr[-400:]))
    check(wrote_nothing(out), "%s: refused but wrote %s" % (name, os.listdir(out)
                                                             if os.path.isdir(out) else out))
    print("%s: %s" % (name, message), file=sys.__stdout__)


# Frames. An LPS file that says so, given --ras: refused, naming LPS.
lps_recorded = write(y_centerline(frame=0), "lps-recorded.vtp")
refused("lps-given-ras", ["records that it is in patient LPS", "--ras contradicts it"],
        "--centerline", lps_recorded, "--ras")
refused("lps-given-ras-sweep", ["records that it is in patient LPS"],
        "--centerline", lps_recorded, "--ras", command="sweep")

# A RAS file that says so, without --ras: read as RAS (said), in LPS out.
ras_recorded = write(y_centerline(ras=True, frame=1), "ras-recorded.vtp")
out = os.path.join(tmp, "ras-without-ras")
run = run_mrnav("plan", "--out", out, "--preset", "paper", "--no-suggestions",
                "--centerline", ras_recorded, "--target", "5,0,60")
check(run.returncode == 0, "RAS file without --ras: exit %d: %s" % (run.returncode,
                                                                     run.stderr[-400:]))
check("records that it is in RAS" in run.stdout + run.stderr and "as RAS" in run.stdout,
      "RAS file without --ras: reading it as RAS is not said: %s" % run.stdout[-400:])
if run.returncode == 0:
    path = read(os.path.join(out, "centerline.vtp"))
    last = path.GetPoint(path.GetNumberOfPoints() - 1)
    # RAS 5,0,60 is LPS -5,0,60: the file's second path, not mirrored.
    check(math.dist(last, ENDS[1]) < 1e-6 and math.dist(path.GetPoint(0), INLET) < 1e-6,
          "RAS file without --ras: the plan's LPS path ends at %s, expected %s" % (last, ENDS[1]))
    recorded = path.GetFieldData().GetArray("CoordinateSystemIsRAS")
    check(recorded is not None and recorded.GetValue(0) == 0,
          "the plan's centerline.vtp does not record that it is LPS")
    # And that file, given --ras, is refused in turn.
    refused("plan-output-given-ras", ["records that it is in patient LPS"],
            "--centerline", os.path.join(out, "centerline.vtp"), "--ras")

# The real round trip: `centerline --ras` on an image, then plan without --ras.
from mrnav.files import write_image  # noqa: E402
from paraview import servermanager  # noqa: E402

phantom = mrnav.load_plugin().MRNavVesselPhantom(Shape=0)
phantom.UpdatePipeline()
truth = servermanager.Fetch(phantom, idx=1)
image = write_image(phantom, os.path.join(tmp, "straight.nii.gz"))
ends = [truth.GetPoint(0), truth.GetPoint(truth.GetNumberOfPoints() - 1)]
seeds = ["%.4f,%.4f,%.4f" % (-p[0], -p[1], p[2]) for p in ends]
ras_file = os.path.join(tmp, "straight-ras.vtp")
run = run_mrnav("centerline", "--image", image, "--ras", "--source", seeds[0],
                "--target", seeds[1], "--out", ras_file)
check(run.returncode == 0, "centerline --ras failed: %s" % run.stderr[-500:])
if run.returncode == 0:
    out = os.path.join(tmp, "centerline-ras-plan")
    run = run_mrnav("plan", "--out", out, "--preset", "paper", "--no-suggestions",
                    "--centerline", ras_file, "--target", seeds[1])
    check(run.returncode == 0 and "records that it is in RAS" in run.stdout,
          "centerline --ras, then plan without --ras: %d %s %s"
          % (run.returncode, run.stdout[-300:], run.stderr[-300:]))
    if run.returncode == 0:
        path = read(os.path.join(out, "centerline.vtp"))
        start = path.GetPoint(0)
        check(math.dist(start, ends[0]) < 1.0,
              "centerline --ras read back without --ras starts at %s, not at the LPS source %s "
              "(mirrored?)" % (start, ends[0]))

# Units. SimVascular's centimetres without --unit-scale 10.
centimetres = write(y_centerline(scale=10.0), "sv-cm.vtp")
refused("cm-without-unit-scale", ["lumen radius 0.4 mm and length 6.04 mm",
                                  "SimVascular's arrays (CenterlineId, GlobalNodeId)",
                                  "if the file is in cm, give --unit-scale 10"],
        "--centerline", centimetres)
# Any file whose radius is no vessel's: a file in cm without SimVascular's arrays
# (a Y ten times thinner, 0.4 mm, written in cm: 0.04, read as mm).
refused("radius-out-of-range", ["lumen radius 0.04 mm (median along the path), outside the "
                                "0.2-30 mm", "if the file is in cm, give --unit-scale 10"],
        "--centerline", write(y_centerline(scale=100.0), "small-cm.vtp"))
refused("cm-without-unit-scale-sweep", ["if the file is in cm, give --unit-scale 10"],
        "--centerline", centimetres, command="sweep")
# A millimetre file given --unit-scale 10.
millimetres = write(y_centerline(), "mm.vtp")
refused("mm-with-unit-scale-10", ["lumen radius 40 mm", "with --unit-scale 10",
                                  "if the file is in mm, give --unit-scale 1"],
        "--centerline", millimetres, "--unit-scale", "10")
# A path shorter than its radius: a 2 mm stub of radius 4 mm.
stub = write(centerline_polydata([[0, 0, 0], [0, 0, 1], [0, 0, 2]], [[0, 1, 2]], {
    "MaximumInscribedSphereRadius": (vtkDoubleArray, [4.0, 4.0, 4.0])}), "stub.vtp")
refused("shorter-than-radius", ["the path is 2 mm long, shorter than its lumen radius 4 mm"],
        "--centerline", stub)

# Targets. 140 mm from every end: refused, naming the nearest end.
refused("far-target", ["the target 5.0,0.0,200.0 is 140.0 mm from the nearest path end",
                       "path 0, ending at 5.0,0.0,60.0", "within 3 lumen radii (9.0 mm)",
                       "--path N"],
        "--centerline", millimetres, "--target", "5,0,200")
refused("far-target-sweep", ["140.0 mm from the nearest path end"],
        "--centerline", millimetres, "--target", "5,0,200", command="sweep")

failures.finish()
