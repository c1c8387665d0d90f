"""`mrnav centerline` on a phantom file: a VMTK-style .vtp on success; on
bad input (run through ./mrnav as a user runs it) exit status 2, no file,
and one error line on stderr that names the problem."""

import os
import sys

import mrnav
from mrnav.cli import main
from mrnav.files import write_image
from paraview import servermanager
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import run_mrnav  # noqa: E402

simple = mrnav.load_plugin()
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
failures = []

phantom = simple.MRNavVesselPhantom(Shape=1, Origin=[-20.0, 35.0, -60.0])
phantom.UpdatePipeline()
truth = servermanager.Fetch(phantom, idx=1)
image = write_image(phantom, os.path.join(tmp, "cli-helix.nii.gz"))
first = truth.GetPoint(0)
last = truth.GetPoint(truth.GetNumberOfPoints() - 1)
point = lambda p: "%.3f,%.3f,%.3f" % tuple(p)

out = os.path.join(tmp, "cli-helix.vtp")
if os.path.exists(out):
    os.remove(out)
status = main(["centerline", "--image", image, "--source", point(first), "--target", point(last),
               "--spacing", "0.4", "--out", out])
if status != 0 or not os.path.isfile(out):
    failures.append("centerline on the helix phantom failed (status %s)" % status)
else:
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    data = reader.GetOutput()
    for name in ("MaximumInscribedSphereRadius", "Abscissas", "Curvature", "Torsion",
                 "FrenetTangent", "FrenetNormal", "FrenetBinormal"):
        if data.GetPointData().GetArray(name) is None:
            failures.append("the written centerline has no %s array" % name)
    abscissa = data.GetPointData().GetArray("Abscissas")
    step = abscissa.GetValue(1) - abscissa.GetValue(0)
    if abs(step - 0.4) > 1e-6:
        failures.append("--spacing 0.4 gave points %.4f mm apart" % step)
    # Helix of radius 8 mm and pitch 20 mm: curvature a / (a^2 + b^2).
    b = 20.0 / (2 * 3.141592653589793)
    expected = 8.0 / (8.0 ** 2 + b ** 2)
    values = sorted(data.GetPointData().GetArray("Curvature").GetValue(n)
                    for n in range(data.GetNumberOfPoints()))
    median = values[len(values) // 2]
    if abs(median - expected) > 0.15 * expected:
        failures.append("median curvature %.4f /mm, helix has %.4f /mm" % (median, expected))

# Bad input through ./mrnav, as a user runs it: exit status 2, no file, and
# on stderr one error line that names the problem (the last line; before it
# only argparse's usage or the command's progress lines).
bad = os.path.join(tmp, "cli-bad.vtp")
missing = os.path.join(tmp, "missing.mha")
cases = (
    (["--image", image, "--source", "500,500,500", "--target", point(last)],
     "seed outside the image", ["source (500, 500, 500) mm lies outside the image"]),
    (["--image", image, "--source", "1,2", "--target", point(last)],
     "malformed point", ["--source must be X,Y,Z", "'1,2'"]),
    (["--image", image, "--source", point(first)], "no target", ["required", "--target"]),
    (["--image", missing, "--source", "0,0,0", "--target", "1,1,1"], "missing image",
     [missing, "does not exist"]),
)


def error_lines(stderr):
    lines = [line for line in stderr.splitlines() if line.strip()]
    return lines, [line for line in lines
                   if line.startswith("mrnav: ") or line.startswith("mrnav centerline: error:")]


for arguments, why, named in cases:
    if os.path.exists(bad):
        os.remove(bad)
    run = run_mrnav("centerline", *arguments, "--out", bad)
    lines, errors = error_lines(run.stderr)
    if run.returncode != 2:
        failures.append("%s: exit status %s, expected 2" % (why, run.returncode))
    if os.path.exists(bad):
        failures.append("%s: a file was written" % why)
    if len(errors) != 1 or lines[-1] != errors[0] or not all(n in errors[0] for n in named):
        failures.append("%s: stderr %r is not one last line naming %s"
                        % (why, run.stderr[-600:], " and ".join(repr(n) for n in named)))

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
