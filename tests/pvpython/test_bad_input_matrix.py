"""Bad input, as users bring it, through the real command line: every case
must end with status 2, one line on stderr that names the problem
("mrnav: ..."), no traceback and no signal, and no file left behind.

Inputs are made here from a phantom of known geometry (written by MRNav's
own writers, then damaged as files get damaged: emptied, cut after the
header, cut halfway, overwritten with garbage), from a DICOM series the
tests write (bin/mrnav_test_dicom_series), and from the DICOM series of
../shared/data when it is there (its cases are skipped, and the test
reported as skipped, when it is not). The cases run two at a time."""

import gzip
import itertools
import os
import shutil
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import mrnav
from mrnav.files import write_image, write_polydata
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import SHARED_DATA, Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("bad-input")
failures = Failures()
cases = 0


def path(name):
    return os.path.join(tmp, name)


def write_bytes(name, data):
    with open(path(name), "wb") as f:
        f.write(data)
    return path(name)


def cut_halfway(file):
    """Cuts `file` to its first half, as an interrupted copy leaves it."""
    with open(file, "rb") as f:
        data = f.read()
    with open(file, "wb") as f:
        f.write(data[: len(data) // 2])


def read_bytes(name):
    with open(path(name), "rb") as f:
        return f.read()


# A straight vessel of radius 2.4 mm along z; its exact centerline.
phantom = simple.MRNavVesselPhantom(Shape=0)
phantom.UpdatePipeline()
truth = servermanager.Fetch(phantom, idx=1)
first = truth.GetPoint(0)
last = truth.GetPoint(truth.GetNumberOfPoints() - 1)
bounds = servermanager.Fetch(phantom).GetBounds()


def point(p):
    return "%.3f,%.3f,%.3f" % tuple(p)


write_image(phantom, path("good.mha"))
write_image(phantom, path("good.nii"))
write_polydata(simple.OutputPort(phantom, 1), path("good-centerline.vtp"))

# MetaImage: the header ends after "ElementDataFile = LOCAL\n".
mha = read_bytes("good.mha")
header_end = mha.index(b"ElementDataFile = LOCAL") + len(b"ElementDataFile = LOCAL\n")
write_bytes("empty.mha", b"")
write_bytes("header-only.mha", mha[:header_end])
write_bytes("half.mha", mha[:header_end + (len(mha) - header_end) // 2])
# NIfTI-1: 348 header bytes and 4 extension bytes before the voxels.
nii = read_bytes("good.nii")
write_bytes("empty.nii", b"")
write_bytes("header-only.nii", nii[:352])
write_bytes("half.nii", nii[:352 + (len(nii) - 352) // 2])
bad_offset = bytearray(nii)
bad_offset[108:112] = struct.pack("<f", float(len(nii) + 4096))  # vox_offset, past the end
write_bytes("bad-offset.nii", bytes(bad_offset))
write_bytes("garbage.nii.gz", bytes((n * 7919 + 13) % 256 for n in range(4000)))
write_bytes("cut.nii.gz", gzip.compress(nii)[: len(gzip.compress(nii)) // 2])
os.makedirs(path("no-dicom"))
write_bytes("no-dicom/notes.txt", b"not an image\n")

# Centerlines as other tools write them, damaged.
from vtkmodules.vtkCommonCore import vtkDoubleArray  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402


def polyline(name, points, radius=None):
    arrays = {} if radius is None else {
        "MaximumInscribedSphereRadius": (vtkDoubleArray, [radius] * len(points))}
    data = centerline_polydata(points, [list(range(len(points)))], arrays)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path(name))
    writer.SetInputData(data)
    writer.Write()
    return path(name)


straight = [(0.0, 0.0, float(z)) for z in range(0, 40, 2)]
polyline("nan-point.vtp", straight[:5] + [(float("nan"), 0.0, 10.0)] + straight[6:], radius=2.0)
polyline("one-point.vtp", straight[:1], radius=2.0)
polyline("no-radius.vtp", straight)
polyline("narrow.vtp", straight, radius=0.35)
polyline("straight.vtp", straight, radius=2.0)
polyline("negative-radius.vtp", straight, radius=-1.0)

write_bytes("non-monotone.csv", b"time_s,flow_ml_per_s\n0,1\n0.2,2\n0.1,3\n0.4,1\n")
write_bytes("one-row.csv", b"time_s,flow_ml_per_s\n0,1\n")
write_bytes("existing-file", b"in the way\n")

good_line = path("good-centerline.vtp")
seeds = ["--source", point(first), "--target", point(last)]
outside = [bounds[1] + 50.0, bounds[3] + 50.0, bounds[5] + 50.0]
# Inside the image, 5 mm beside the vessel's wall: tissue, not lumen.
background = [first[0] + 2.4 + 5.0, first[1], 0.5 * (first[2] + last[2])]


# Each case writes (or must not write) into its own output: they run two at a time.
made = itertools.count()


def centerline_case(image, expect, extra=seeds):
    out = path("out-%d.vtp" % next(made))
    return ["centerline", "--image", image] + extra + ["--out", out], out, expect


def plan_case(arguments, expect, out=None):
    out = out or path("plan-out-%d" % next(made))
    return ["plan"] + arguments + ["--out", out], out, expect


def run_case(why, arguments, out, expect):
    """One bad input: status 2, one 'mrnav:' line naming it, nothing written.
    Returns (why, problems, the line said)."""
    run = run_mrnav(*arguments)
    said = [line for line in run.stderr.splitlines() if line.startswith("mrnav: ")
            and not line.startswith(("mrnav plan:", "mrnav centerline:"))]
    problems = []
    if run.returncode != 2:
        problems.append("status %d, expected 2" % run.returncode)
    if "Traceback" in run.stderr or "internal error" in run.stderr:
        problems.append("a traceback")
    if len(said) != 1:
        problems.append("%d 'mrnav:' lines, expected one" % len(said))
    elif not any(word.lower() in said[0].lower() for word in expect):
        problems.append("the message names none of %s" % (expect,))
    if out and os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)):
        if out != path("existing-file"):
            problems.append("it left %s behind" % out)
    if problems:
        problems.append("stderr: %s" % run.stderr.strip()[-600:])
    return why, problems, said[0] if said else ""


matrix = [
    ("missing MetaImage", centerline_case(path("missing.mha"), ["missing.mha"])),
    ("empty MetaImage", centerline_case(path("empty.mha"), ["empty.mha"])),
    ("MetaImage cut after its header", centerline_case(path("header-only.mha"), ["header-only.mha"])),
    ("MetaImage cut halfway", centerline_case(path("half.mha"), ["half.mha"])),
    ("empty NIfTI", centerline_case(path("empty.nii"), ["empty.nii"])),
    ("NIfTI cut after its header", centerline_case(path("header-only.nii"), ["header-only.nii"])),
    ("NIfTI cut halfway", centerline_case(path("half.nii"), ["half.nii"])),
    ("NIfTI vox_offset past the end", centerline_case(path("bad-offset.nii"), ["bad-offset.nii"])),
    ("garbage .nii.gz", centerline_case(path("garbage.nii.gz"), ["garbage.nii.gz"])),
    ("truncated .nii.gz", centerline_case(path("cut.nii.gz"), ["cut.nii.gz"])),
    ("folder without DICOM", centerline_case(path("no-dicom"), ["no-dicom"])),
    ("seed outside the image", centerline_case(path("good.mha"), ["outside"], extra=[
        "--source", point(outside), "--target", point(last)])),
    ("seed in the background", centerline_case(path("good.mha"), ["source", "vessel", "lumen"],
                                               extra=["--source", point(background),
                                                      "--target", point(last)])),
    ("centerline with a NaN point", plan_case(["--centerline", path("nan-point.vtp")],
                                              ["point 5 of 20 is not a finite number"])),
    ("centerline of one point", plan_case(["--centerline", path("one-point.vtp")],
                                          ["one point"])),
    ("centerline with a negative radius", plan_case(["--centerline", path("negative-radius.vtp")],
                                                    ["lumen radius must be a positive"])),
    ("centerline without radius", plan_case(["--centerline", path("no-radius.vtp")],
                                            ["MaximumInscribedSphereRadius"])),
    ("flow file with time going back", plan_case(["--centerline", good_line, "--flow",
                                                  path("non-monotone.csv")], ["increas"])),
    ("flow file of one row", plan_case(["--centerline", good_line, "--flow", path("one-row.csv")],
                                       ["one-row.csv"])),
    ("--out an existing file", plan_case(["--centerline", good_line], ["is a file"],
                                         out=path("existing-file"))),
    ("--out unwritable", plan_case(["--centerline", good_line], ["cannot be written"],
                                   out="/proc/mrnav-no-such-folder/out")),
    ("sphere larger than the vessel", plan_case(["--centerline", path("narrow.vtp")],
                                                ["corridor is closed"])),
    ("start offset outside the lumen", plan_case(["--centerline", path("straight.vtp"),
                                                  "--start-offset=5,0,0"],
                                                 ["outside the lumen", "1.7 mm of room"])),
    ("NaN parameter", plan_case(["--centerline", good_line, "--tp", "nan"], ["--tp"])),
    ("negative parameter", plan_case(["--centerline", good_line, "--gmax", "-1"], ["--gmax"])),
    ("zero parameter", plan_case(["--centerline", good_line, "--slew", "0"], ["--slew"])),
    ("zero gravity direction", plan_case(["--centerline", good_line, "--gravity-direction",
                                          "0,0,0"], ["--gravity-direction"])),
]
# The fidelity options: a value out of each one's range, named with it.
for option, value in (("--b0", "0"), ("--duty-cycle", "1.5"), ("--duty-cycle", "0"),
                      ("--magnetisation", "-1"), ("--sphere-density", "0"),
                      ("--blood-viscosity", "nan"), ("--gains", "fancy"),
                      ("--patient-position", "XYZ"), ("--curvature-width", "-1"),
                      ("--rms-fraction", "0"), ("--rms-window", "-2"),
                      ("--start-offset", "1,2"), ("--start-offset", "0,inf,0")):
    matrix.append(("%s %s" % (option, value),
                   plan_case(["--centerline", good_line, option + "=" + value], [option])))
# The interleave: no time left to image, updates between window starts.
matrix += [
    ("duty cycle without time to image",
     plan_case(["--centerline", good_line, "--duty-cycle", "0.95"],
               ["--duty-cycle 0.95", "--min-imaging-fraction 0.1", "at most 0.9"])),
    ("update period not a whole number of interleave periods",
     plan_case(["--centerline", good_line, "--duty-cycle", "0.5", "--interleave-period", "0.03"],
               ["--update-period 0.1 s", "whole number of interleave periods"])),
    ("unknown blood model",
     plan_case(["--centerline", good_line, "--blood-model", "casson"],
               ["--blood-model must be one of", "newtonian", "carreau", "casson"])),
    ("gradient non-linearity of -1",
     plan_case(["--centerline", good_line, "--gradient-nonlinearity=-1"],
               ["--gradient-nonlinearity must be in (-1, 1]"])),
    ("wall friction above 2",
     plan_case(["--centerline", good_line, "--wall-friction", "3"],
               ["--wall-friction must be at most 2"])),
    ("negative wall friction",
     plan_case(["--centerline", good_line, "--wall-friction=-0.1"], ["--wall-friction"])),
    ("isocentre of two numbers",
     plan_case(["--centerline", good_line, "--isocentre", "1,2"], ["--isocentre"])),
    ("minimum imaging fraction of 1",
     plan_case(["--centerline", good_line, "--min-imaging-fraction", "1"],
               ["--min-imaging-fraction must be below 1"])),
]

# A DICOM series the tests write themselves (tests/vtk/DICOMTestSeries.h:
# 8 slices 1.25 mm apart, 24 x 20 pixels), so that these cases run in a
# fresh clone: one slice left out, one file cut halfway.
writer = os.path.join(os.environ["MRNAV_BUILD_DIR"], "bin", "mrnav_test_dicom_series")
written = subprocess.run([writer, path("written-missing-slice"), "--skip", "3"],
                         capture_output=True, text=True)
if failures.check(written.returncode == 0, "%s failed: %s" % (writer, written.stderr)):
    order = written.stdout.split()
    subprocess.run([writer, path("written-cut-file")], check=True, capture_output=True)
    cut_halfway(os.path.join(path("written-cut-file"), order[5]))
    inside = ["--source", "-41.5,17.25,102", "--target", "-37,19,104"]
    matrix += [
        ("written DICOM series with a slice missing",
         centerline_case(path("written-missing-slice"),
                         ["1 slice is missing", order[2], order[4], "2.5 mm apart", "1.25 mm"],
                         extra=inside)),
        ("written DICOM series with a file cut halfway",
         centerline_case(path("written-cut-file"), [order[5], "cut short"], extra=inside)),
    ]
os.makedirs(path("dicom-empty"))
matrix.append(("empty DICOM folder", centerline_case(path("dicom-empty"), ["dicom-empty"])))

series = os.path.join(SHARED_DATA, "dicom", "aorta-mra")
if os.path.isdir(series):
    names = sorted(os.listdir(series))
    shutil.copytree(series, path("dicom-missing-slice"))
    os.remove(os.path.join(path("dicom-missing-slice"), names[len(names) // 2]))
    shutil.copytree(series, path("dicom-cut-file"))
    cut_halfway(os.path.join(path("dicom-cut-file"), names[3]))
    aorta = ["--source", "-217.97,-279.5,24", "--target", "-189,-46.6,42"]
    matrix += [
        ("DICOM series with a slice missing",
         centerline_case(path("dicom-missing-slice"), ["missing", "gap", "spacing"], extra=aorta)),
        ("DICOM series with a file cut halfway",
         centerline_case(path("dicom-cut-file"), [names[3]], extra=aorta)),
    ]
else:
    failures.skipped.append("the DICOM cases (%s is missing)" % series)

with ThreadPoolExecutor(max_workers=2) as pool:
    results = list(pool.map(lambda case: run_case(case[0], *case[1]), matrix))
for why, problems, said in results:
    cases += 1
    if problems:
        failures.add("%s: %s" % (why, ", ".join(problems)))
    else:
        print("ok: %s -> %s" % (why, said), file=sys.__stdout__)

failures.finish("%d bad inputs refused as they should be" % cases)
