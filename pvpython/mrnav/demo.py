"""``mrnav demo``: the built-in synthetic phantom, written and rendered, and
the whole plan on it (corridor, closed-loop simulation, gradient waveforms,
report and pictures, as ``mrnav plan`` writes them)."""

import math
import os

from . import defaults
from .plugin import MRNavError, load_plugin, say
from .scene import render_vessel_scene
from .files import write_image, write_polydata

# An oblique acquisition: rotated 20 degrees about the patient's z axis and
# placed away from the origin, so the files carry a real orientation.
_ANGLE = math.radians(20.0)
DEMO_DIRECTION = [math.cos(_ANGLE), -math.sin(_ANGLE), 0.0,
                  math.sin(_ANGLE), math.cos(_ANGLE), 0.0,
                  0.0, 0.0, 1.0]
DEMO_ORIGIN = [-40.0, -25.0, 10.0]


def run_demo(out_dir, shape=None, plan=True):
    """The demo on the phantom of `shape` (a name of the phantom's Shape;
    None: its default)."""
    simple = load_plugin()
    shapes = defaults.names(defaults.PHANTOM, "Shape")
    if shape is None:
        shape = defaults.option_default(defaults.PHANTOM, "Shape", "name")
    if shape not in shapes:
        raise MRNavError("unknown phantom shape '%s' (expected %s)" % (shape, ", ".join(shapes)))
    os.makedirs(out_dir, exist_ok=True)

    phantom = simple.MRNavVesselPhantom(
        Shape=defaults.label(defaults.PHANTOM, "Shape", shape), Direction=DEMO_DIRECTION,
        Origin=DEMO_ORIGIN)
    phantom.UpdatePipeline()
    dims = phantom.Dimensions
    say("mrnav demo: %s phantom, %d x %d x %d voxels of %.2f x %.2f x %.2f mm"
        % ((shape,) + tuple(dims) + tuple(phantom.Spacing)))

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
        say("mrnav demo: wrote %s" % path)
    if plan:
        import argparse

        from .plan import add_plan_arguments, run_plan

        parser = argparse.ArgumentParser()
        add_plan_arguments(parser)
        run_plan(parser.parse_args(["--out", out_dir]), phantom=phantom)
    return written
