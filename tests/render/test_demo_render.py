"""The demo renders offscreen: the picture shows the red centerline inside the
translucent lumen, not a blank or error window."""

import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

from mrnav.demo import run_demo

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
if red < 0.003 * total:
    failures.append("the red centerline is missing from the picture")
if background < 0.5 * total:
    failures.append("the background is not the white of the scene")
if vessel < 0.01 * total:
    failures.append("the translucent lumen surface is missing from the picture")

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
