"""`mrnav network --image` and `mrnav routes --image` on a loop: an
angiogram made here (bright lumen, partial-volume edge, noise) of a ring of
vessel between an inlet trunk and an outlet trunk. Traced from the inlet,
the loop's two sides meet by the outlet; the network must keep them as a
loop (4 branches: inlet, the two sides, outlet; as many branches as
nodes), not as a tree with a dead end, and `routes` must find both ways
round to the outlet, each about half the ring plus the trunks long, and
with the loop's flow split between its sides. A Y made the same way stays
a tree (no loop closed where its tips end)."""

import json
import math
import os
import sys

import numpy

import mrnav  # noqa: F401  (the plugin's environment)
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkMetaImageWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

failures = Failures()
check = failures.check
tmp = scratch("network-loop-image")
SPACING = 0.5
RING, RADIUS = 15.0, 2.5  # mm
CENTRE = numpy.array([25.0, 8.0, 45.0])


def angiogram(name, segments, shape):
    """An image of the union of capsules `segments` ((a, b, r) in mm):
    lumen 2000, background 300, a one-voxel partial-volume edge, noise."""
    grid = numpy.stack(numpy.meshgrid(*(numpy.arange(n) * SPACING for n in shape),
                                      indexing="ij"), axis=-1)
    depth = numpy.full(shape, -numpy.inf)
    for a, b, r in segments:
        a, b = numpy.asarray(a, float), numpy.asarray(b, float)
        ab = b - a
        s = numpy.clip(((grid - a) @ ab) / (ab @ ab), 0.0, 1.0)
        distance = numpy.linalg.norm(grid - (a + s[..., None] * ab), axis=-1)
        depth = numpy.maximum(depth, r - distance)
    fraction = numpy.clip(0.5 + depth / SPACING, 0.0, 1.0)
    noise = numpy.random.default_rng(7).normal(0.0, 40.0, shape)
    values = (300.0 + 1700.0 * fraction + noise).astype(numpy.float32)
    image = vtkImageData()
    image.SetDimensions(*shape)
    image.SetSpacing(SPACING, SPACING, SPACING)
    array = numpy_support.numpy_to_vtk(values.ravel(order="F"), deep=True)
    array.SetName("MRA")
    image.GetPointData().SetScalars(array)
    path = os.path.join(tmp, name + ".mha")
    writer = vtkMetaImageWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    return path


def on_ring(n, sides=32):
    a = 2.0 * math.pi * n / sides
    return CENTRE + RING * numpy.array([math.sin(a), 0.0, -math.cos(a)])


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def nodes_of(data):
    ends = set()
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        ends.update((ids.GetId(0), ids.GetId(ids.GetNumberOfIds() - 1)))
    return ends


inlet = CENTRE - numpy.array([0.0, 0.0, RING + 20.0])
outlet = CENTRE + numpy.array([0.0, 0.0, RING + 20.0])
ring = [(on_ring(n), on_ring(n + 1), RADIUS) for n in range(32)]
loop_image = angiogram("loop", ring + [(inlet, on_ring(0), RADIUS), (on_ring(16), outlet, RADIUS)],
                       (100, 32, 180))
source = ",".join("%g" % v for v in inlet + numpy.array([0.0, 0.0, 1.0]))

out = os.path.join(tmp, "loop.vtp")
run = run_mrnav("network", "--image", loop_image, "--source", source, "--flow-split",
                "poiseuille", "--out", out)
if check(run.returncode == 0, "loop network: exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    data = read(out)
    branches, nodes = data.GetNumberOfCells(), len(nodes_of(data))
    check(branches == 4 and nodes == 4,
          "loop network: %d branches between %d nodes; the ring with its two trunks is 4 "
          "branches between 4 nodes (one loop)" % (branches, nodes))
    check("1 loop closed" in run.stdout, "loop network: not said: %s" % run.stdout[-1500:])
    lengths = data.GetCellData().GetArray("Length")
    sides = sorted(lengths.GetValue(c) for c in range(branches))[-2:]
    check(all(abs(s - math.pi * RING) < 0.2 * math.pi * RING for s in sides),
          "loop network: the ring's sides %s mm, each about %.1f" % (sides, math.pi * RING))
    flow = data.GetCellData().GetArray("FlowRate")
    values = sorted(abs(flow.GetValue(c)) for c in range(branches))
    check(abs(values[0] + values[1] - values[-1]) < 0.02 * values[-1],
          "loop network: the sides' flows %s do not add up to the trunk's" % values)

    target = ",".join("%g" % v for v in outlet - numpy.array([0.0, 0.0, 2.0]))
    routes_out = os.path.join(tmp, "loop-routes")
    run = run_mrnav("routes", "--network", out, "--source", source, "--target", target,
                    "--target-radius", "10", "--ensemble", "0", "--no-suggestions",
                    "--sphere-radius", "0.5", "--gmax", "200", "--out", routes_out)
    if check(run.returncode == 0, "loop routes: %s" % run.stderr[-2000:]):
        with open(os.path.join(routes_out, "routes.json")) as stream:
            rows = json.load(stream)["routes"]
        check(len(rows) == 2, "loop routes: %d routes round the ring, not 2" % len(rows))
        expected = math.pi * RING + 2 * 20.0
        check(all(abs(r["length_mm"] - expected) < 0.2 * expected for r in rows),
              "loop routes: lengths %s, each about %.0f" % ([r["length_mm"] for r in rows],
                                                            expected))
        check(len({tuple(r["branches"]) for r in rows}) == 2,
              "loop routes: the two routes take the same branches")

# A Y: its tips end in the lumen's caps, no loop.
fork = CENTRE + numpy.array([0.0, 0.0, -10.0])
y_image = angiogram("y", [(inlet, fork, RADIUS), (fork, fork + [14.0, 0.0, 30.0], 2.0),
                          (fork, fork + [-14.0, 0.0, 30.0], 2.0)], (100, 32, 180))
out = os.path.join(tmp, "y.vtp")
run = run_mrnav("network", "--image", y_image, "--source", source, "--out", out)
if check(run.returncode == 0, "Y network: %s" % run.stderr[-2000:]):
    data = read(out)
    branches, nodes = data.GetNumberOfCells(), len(nodes_of(data))
    check(branches == 3 and nodes == 4 and "loop closed" not in run.stdout,
          "Y network: %d branches between %d nodes (a tree of 3 between 4): %s"
          % (branches, nodes, run.stdout[-800:]))

failures.finish("network --image: a ring between two trunks kept as a loop, both ways round "
                "it routed; a Y left a tree")
