"""From a clipped (open) branched lumen surface to a plan, through the
command line, as a VMTK or SimVascular user would: `mrnav centerline
--surface` on an open Y (parent radius 1.56 mm, daughters 1.25 mm, each end
cut open), then `mrnav plan --centerline` into the left daughter.

The centerline keeps the vessel's radius at the openings (within 20 % of
the rim's), starts at the inlet, and the plan runs from there: the corridor
is open at the injection site, which the cut once closed."""

import json
import math
import os
import sys

import numpy

import mrnav
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
from vtkmodules.vtkFiltersCore import vtkClipPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

mrnav.load_plugin()
tmp = scratch("open-surface-plan")
failures = Failures()
check = failures.check


inlet, joint = numpy.array([0.0, 0.0, 0.0]), numpy.array([0.0, 0.0, 20.0])
angle = math.radians(35.0)
left = joint + 18.0 * numpy.array([-math.sin(angle), 0.0, math.cos(angle)])
right = joint + 18.0 * numpy.array([math.sin(angle), 0.0, math.cos(angle)])
PARENT, DAUGHTER = 1.56, 1.25
branches = [(joint, inlet, PARENT), (joint, left, DAUGHTER), (joint, right, DAUGHTER)]

# The lumen: the union of three tubes running 5 mm past their ends, sampled
# and contoured, then each end cut by the plane across its tube.
spacing = 0.15
low = numpy.array([-14.0, -3.0, -7.0])
high = numpy.array([14.0, 3.0, 40.0])
dims = numpy.ceil((high - low) / spacing).astype(int) + 1
axes = [low[a] + spacing * numpy.arange(dims[a]) for a in range(3)]
z, y, x = numpy.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
grid = numpy.stack([x, y, z], axis=-1)
inside = numpy.full(x.shape, -1e9)
for start, end, radius in branches:
    beyond = end + 5.0 * (end - start) / numpy.linalg.norm(end - start)
    d = beyond - start
    t = numpy.clip(((grid - start) @ d) / (d @ d), 0.0, 1.0)
    distance = numpy.linalg.norm(grid - (start + t[..., None] * d), axis=-1)
    inside = numpy.maximum(inside, radius - distance)
image = vtkImageData()
image.SetDimensions(*[int(n) for n in dims])
image.SetOrigin(*low)
image.SetSpacing(spacing, spacing, spacing)
image.GetPointData().SetScalars(numpy_to_vtk(inside.ravel().astype(numpy.float32), deep=1))
contour = vtkFlyingEdges3D()
contour.SetInputData(image)
contour.SetValue(0, 0.0)
contour.Update()
surface = contour.GetOutput()
for start, end, _ in branches:
    plane = vtkPlane()
    plane.SetOrigin(*end)
    plane.SetNormal(*(start - end))
    clip = vtkClipPolyData()
    clip.SetInputData(surface)
    clip.SetClipFunction(plane)
    clip.Update()
    surface = clip.GetOutput()
surface_file = os.path.join(tmp, "open-y.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(surface_file)
writer.SetInputData(surface)
writer.Write()


def point(p):
    return "%.3f,%.3f,%.3f" % tuple(p)


centerline = os.path.join(tmp, "open-y-centerline.vtp")
# The source 1 mm outside the inlet's opening: it starts at the opening.
run = run_mrnav("centerline", "--surface", surface_file, "--source",
                    point(inlet - [0.0, 0.0, 1.0]), "--target", point(left), "--target",
                    point(right), "--out", centerline)
check(run.returncode == 0, "centerline --surface failed: %s" % run.stderr[-600:])
# Voxels chosen from the lumen at the seeds: the daughters' radius over 6
# (the first look measures it a little short, never long).
used = [line for line in run.stdout.splitlines() if "surface voxelised at" in line]
check(len(used) == 1, "no voxel size said: %r" % run.stdout[-400:])
if used:
    size = float(used[0].split("surface voxelised at ")[1].split(" mm")[0])
    check(0.8 * DAUGHTER / 6 <= size <= 1.02 * DAUGHTER / 6,
          "voxels of %.3f mm for a %.2f mm daughter" % (size, DAUGHTER))
for bad, says in ((["--voxel-size", "-1"], "--voxel-size must be positive"),):
    refused = run_mrnav("centerline", "--surface", surface_file, "--source", point(inlet),
                        "--target", point(left), "--out", os.path.join(tmp, "bad.vtp"), *bad)
    check(refused.returncode != 0 and says in refused.stderr,
          "%s: exit %d, %r" % (bad, refused.returncode, refused.stderr[-300:]))
    check(not os.path.exists(os.path.join(tmp, "bad.vtp")), "%s wrote an output" % bad)
if run.returncode == 0:
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(centerline)
    reader.Update()
    data = reader.GetOutput()
    radius = data.GetPointData().GetArray("MaximumInscribedSphereRadius")
    check(data.GetNumberOfCells() == 2, "%d paths, expected 2" % data.GetNumberOfCells())
    ids = data.GetCell(0).GetPointIds()
    first, last = ids.GetId(0), ids.GetId(ids.GetNumberOfIds() - 1)
    check(math.dist(data.GetPoint(first), inlet) < 0.5,
          "the path starts at %s, not at the inlet's opening" % (data.GetPoint(first),))
    check(abs(radius.GetValue(first) / PARENT - 1) < 0.2,
          "radius %.3f mm at the inlet, its rim is %.2f mm" % (radius.GetValue(first), PARENT))
    check(abs(radius.GetValue(last) / DAUGHTER - 1) < 0.2,
          "radius %.3f mm at the outlet, its rim is %.2f mm" % (radius.GetValue(last), DAUGHTER))
    print("open Y: inlet radius %.3f mm (rim %.2f), outlet %.3f mm (rim %.2f)"
          % (radius.GetValue(first), PARENT, radius.GetValue(last), DAUGHTER), file=sys.__stdout__)

    out = os.path.join(tmp, "plan")
    run = run_mrnav("plan", "--centerline", centerline, "--target", point(left),
                        "--preset", "paper", "--out", out)
    check(run.returncode == 0, "plan on the open Y's centerline failed: %s" % run.stderr[-600:])
    if run.returncode == 0:
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
        check(report["path"]["min_corridor_radius_mm"] > 0.0, "the corridor closes somewhere")
        check(report["outcome"]["transit_time_s"] is not None or
              report["outcome"]["termination"] != "not-run", "the plan did not run")
        followed = vtkXMLPolyDataReader()
        followed.SetFileName(os.path.join(out, "centerline.vtp"))
        followed.Update()
        end = followed.GetOutput().GetPoint(followed.GetOutput().GetNumberOfPoints() - 1)
        check(math.dist(end, left) < 1.0, "the plan follows the path to %s, not the left" % (end,))
        print("open Y plan: %s, %.1f mm, termination %s" % (
            "feasible" if report["feasible"] else "not safe", report["path"]["length_mm"],
            report["outcome"]["termination"]), file=sys.__stdout__)

failures.finish()
