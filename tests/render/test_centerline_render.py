"""Centerlines on the real angiograms render offscreen, and the red paths lie
in the translucent lumen: in 3D, the angiogram at every path point is at
least the threshold the lumen surface is drawn at; in the picture, the
pixels next to the red tube are the lumen's tint, not the white background
(pictures kept as test artefacts; skipped, and reported as skipped, without
the real data)."""

import os
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

from mrnav.centerline import extract_centerline, open_image
from mrnav.scene import render_centerline_scene

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import picture_checks  # noqa: E402

data = os.environ.get("MRNAV_SHARED_DATA_DIR", "")
out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "centerline-render")
os.makedirs(out, exist_ok=True)
aorta = os.path.join(data, "vmtk", "aorta.mha")
carotid = os.path.join(data, "niivue", "chris_MRA.nii.gz")
if not (os.path.isfile(aorta) and os.path.isfile(carotid)):
    print("skipping: real data not available in %s" % data)
    sys.exit(77)


def index_to_patient(reader, i, j, k):
    from paraview import servermanager

    image = servermanager.Fetch(reader)
    point = [0.0, 0.0, 0.0]
    image.TransformContinuousIndexToPhysicalPoint(i, j, k, point)
    return point


failures = []
cases = [
    ("aorta.png", aorta, (70, 290, 16), [(37, 25, 28), (127, 25, 28)], {}, (0.0, 0.0, 1.0), (0.0, -1.0, 0.0)),
    ("carotid.png", carotid, (36, 118, 8), [(40, 171, 56)], {"MinimumScale": 0.5, "MaximumScale": 1.5},
     (-1.0, -0.6, 0.2), (0.0, 0.0, 1.0)),
]
for name, path, source, targets, options, camera, up in cases:
    reader = open_image(path)
    centerline = extract_centerline(reader, index_to_patient(reader, *source),
                                    [index_to_patient(reader, *t) for t in targets])
    for key, value in options.items():
        setattr(centerline, key, value)
    centerline.UpdatePipeline()
    from paraview import servermanager

    paths = servermanager.Fetch(centerline)
    threshold = paths.GetFieldData().GetArray("Threshold").GetValue(0)
    failures += picture_checks.check_points_in_lumen(servermanager.Fetch(reader), paths,
                                                     threshold, name)
    picture = render_centerline_scene(centerline, os.path.join(out, name), image=reader,
                                      camera_position=camera, view_up=up)
    png = vtkPNGReader()
    png.SetFileName(picture)
    png.Update()
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).astype(int)[:, :3]
    red = ((rgb[:, 0] > 120) & (rgb[:, 1] < 70) & (rgb[:, 2] < 70)).mean()
    vessel = ((rgb[:, 0] > rgb[:, 2] + 15) & (rgb[:, 1] > 100) & (rgb[:, 0] < 250)).mean()
    print("%s: red path %.2f %%, lumen %.1f %%" % (name, 100 * red, 100 * vessel), file=sys.__stdout__)
    if red < 0.0002:
        failures.append("%s: the red centerline is missing" % name)
    failures += picture_checks.check_path_in_lumen(picture, name)
    if vessel < 0.01:
        failures.append("%s: the lumen surface is missing" % name)

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
