"""``mrnav demo``: the built-in synthetic phantom, written and rendered.

For now the demo stops after the phantom: it writes the image (MetaImage and
NIfTI, orientation in the headers), the exact centerline and a 3D picture.
"""

import math
import os

from .plugin import MRNavError, load_plugin
from .scene import render_vessel_scene
from .files import write_image, write_polydata

# An oblique acquisition: rotated 20 degrees about the patient's z axis and
# placed away from the origin, so the files carry a real orientation.
_ANGLE = math.radians(20.0)
DEMO_DIRECTION = [math.cos(_ANGLE), -math.sin(_ANGLE), 0.0,
                  math.sin(_ANGLE), math.cos(_ANGLE), 0.0,
                  0.0, 0.0, 1.0]
DEMO_ORIGIN = [-40.0, -25.0, 10.0]


def run_demo(out_dir, shape="s-curve"):
    simple = load_plugin()
    shapes = {"straight": 0, "helix": 1, "s-curve": 2, "bifurcation": 3}
    if shape not in shapes:
        raise MRNavError("unknown phantom shape '%s'" % shape)
    os.makedirs(out_dir, exist_ok=True)

    phantom = simple.MRNavVesselPhantom(
        Shape=shapes[shape], Direction=DEMO_DIRECTION, Origin=DEMO_ORIGIN)
    phantom.UpdatePipeline()
    dims = phantom.Dimensions
    print("mrnav demo: %s phantom, %d x %d x %d voxels of %.2f x %.2f x %.2f mm"
          % ((shape,) + tuple(dims) + tuple(phantom.Spacing)), flush=True)

    written = []
    for name in ("phantom.mha", "phantom.nii.gz"):
        path = os.path.join(out_dir, name)
        write_image(phantom, path)
        written.append(path)
    path = os.path.join(out_dir, "phantom-centerline.vtp")
    write_polydata(simple.OutputPort(phantom, 1), path)
    written.append(path)

    path = os.path.join(out_dir, "phantom.png")
    render_vessel_scene(phantom, path)
    written.append(path)
    for path in written:
        print("mrnav demo: wrote %s" % path, flush=True)
    return written
