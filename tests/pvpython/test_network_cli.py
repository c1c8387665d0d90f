"""`mrnav network` (CLI.md): the whole network of centerline files shaped as
other tools write them, with the flow in every branch.

- VMTK's network extraction (one cell per branch, the junction copied a
  few tenths of a mm apart per branch, vmtk#324): three branches whose
  junction is one shared point, ParentBranchId from the inlet, Length and
  MeanRadius of each, and the inlet's 5 ml/s split as Murray's law says
  (r^3: 27/91 and 64/91) and as a Poiseuille network says (daughters at a
  common outlet pressure share by conductance r^4/L); --picture draws it;
- vmtkcenterlines' paths that repeat their shared trunk: the trunk once;
- SimVascular's tree of two-point segments in cm: refused without
  --unit-scale (naming the unit), joined into its three branches with it;
- a collateral loop: refused by Murray's law (naming the loop and the
  Poiseuille split), solved as a network with Loops = 1 and flow conserved
  at the junctions;
- VMTK's branch extraction (each centerline cut into tracts at the
  bifurcations, CenterlineIds/TractIds/GroupIds/Blanking, cells shuffled):
  the same branches, junctions and lengths as the whole centerlines; no
  TractIds, two tracts of a centerline numbered alike or ids that are not
  whole numbers are refused naming TractIds;
- bad input exits 2 with one line naming it and no output file."""

import math
import os
import random
import sys

import mrnav  # noqa: F401  (the plugin's environment)
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

tmp = scratch("network-cli")
failures = Failures()
check = failures.check


class Lines:
    def __init__(self):
        self.points, self.radius, self.lines = vtkPoints(), vtkDoubleArray(), vtkCellArray()
        self.radius.SetName("MaximumInscribedSphereRadius")
        self.extra = {}

    def add(self, a, b, n, r):
        ids = []
        for i in range(n + 1):
            t = i / n
            ids.append(self.points.InsertNextPoint(*[a[k] * (1 - t) + b[k] * t for k in range(3)]))
            self.radius.InsertNextValue(r)
        self.lines.InsertNextCell(len(ids))
        for i in ids:
            self.lines.InsertCellPoint(i)

    def write(self, name):
        data = vtkPolyData()
        data.SetPoints(self.points)
        data.SetLines(self.lines)
        data.GetPointData().AddArray(self.radius)
        for array in self.extra.values():
            data.GetPointData().AddArray(array)
        path = os.path.join(tmp, name)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(path)
        writer.SetInputData(data)
        writer.Write()
        return path


def blank(png):
    """Whether the picture is missing or one colour throughout."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    if not os.path.isfile(png):
        return True
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    low, high = reader.GetOutput().GetPointData().GetScalars().GetRange(0)
    return low == high


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def cell_ids(data, n):
    ids = data.GetCell(n).GetPointIds()
    return [ids.GetId(k) for k in range(ids.GetNumberOfIds())]


def network(name, *arguments):
    out = os.path.join(tmp, name + ".vtp")
    run = run_mrnav("network", *arguments, "--out", out)
    return run, out


# VMTK's network extraction: the junction copied per branch.
vmtk = Lines()
vmtk.add((0, 0, 0), (0, 0, 60), 60, 6.0)
vmtk.add((0.4, 0, 60.3), (-20, 0, 100), 45, 4.0)
vmtk.add((-0.3, 0.2, 60.2), (20, 0, 100), 45, 3.0)
vmtk_file = vmtk.write("vmtk-network.vtp")
for split in ("murray", "poiseuille"):
    picture = os.path.join(tmp, "vmtk-%s.png" % split)
    run, out = network("vmtk-" + split, "--centerline", vmtk_file, "--source", "0,0,1",
                       "--flow-rate", "5", "--flow-split", split, "--picture", picture)
    if not check(run.returncode == 0, "%s: exit %d: %s" % (split, run.returncode, run.stderr)):
        continue
    data = read(out)
    cells = data.GetCellData()
    check(data.GetNumberOfCells() == 3, "%s: %d branches" % (split, data.GetNumberOfCells()))
    trunk, left, right = (cell_ids(data, n) for n in range(3))
    check(trunk[-1] == left[0] == right[0], "%s: the junction is not one shared point: %s %s %s"
          % (split, trunk[-1], left[0], right[0]))
    check([cells.GetArray("ParentBranchId").GetValue(n) for n in range(3)] == [-1, 0, 0],
          "%s: parents" % split)
    radii = [cells.GetArray("MeanRadius").GetValue(n) for n in range(3)]
    lengths = [cells.GetArray("Length").GetValue(n) for n in range(3)]
    flows = [cells.GetArray("FlowRate").GetValue(n) for n in range(3)]
    check(abs(radii[0] - 6.0) < 1e-9 and abs(min(radii[1:]) - 3.0) < 1e-9
          and abs(max(radii[1:]) - 4.0) < 1e-9, "radii %s" % radii)
    check(abs(lengths[0] - 60.2) < 0.2, "trunk length %s" % lengths[0])
    small, large = (1, 2) if radii[1] < radii[2] else (2, 1)
    if split == "murray":
        expected = (5 * 27 / 91, 5 * 64 / 91)
    else:
        g_small, g_large = 3.0 ** 4 / lengths[small], 4.0 ** 4 / lengths[large]
        expected = (5 * g_small / (g_small + g_large), 5 * g_large / (g_small + g_large))
    check(abs(flows[0] - 5) < 1e-9 and abs(flows[small] - expected[0]) < 1e-6
          and abs(flows[large] - expected[1]) < 1e-6,
          "%s: flows %s, expected 5 then %s" % (split, flows, expected))
    check(data.GetPointData().GetArray("Abscissas").GetRange()[0] == 0.0, "abscissas from 0")
    check("3 branches, 1 junction, 3 ends, 0 loops" in run.stdout, "summary: %s" % run.stdout)
    check(not blank(picture), "%s: the picture is missing or blank" % split)

# Outlet resistances (--resistances, Poiseuille): the outlets' own
# resistances in series with their branches', the outlets at one pressure
# behind them: Q_i in proportion to 1 / (8 mu L_i / (pi r_i^4) + R_i).
resistances = os.path.join(tmp, "resistances.csv")
with open(resistances, "w") as stream:
    stream.write("x_mm,y_mm,z_mm,resistance_Pa_s_per_m3\n-20,0,100,5e8\n20,0,100,1e8\n")
run, out = network("vmtk-resistances", "--centerline", vmtk_file, "--source", "0,0,1",
                   "--flow-rate", "5", "--flow-split", "poiseuille", "--resistances", resistances)
if check(run.returncode == 0, "resistances: %s" % run.stderr):
    data = read(out)
    cells = data.GetCellData()
    flows = [cells.GetArray("FlowRate").GetValue(n) for n in range(3)]
    conductance = []
    for n in (1, 2):
        ids = cell_ids(data, n)
        end = data.GetPoint(ids[-1])
        r_m, length_m = 1e-3 * cells.GetArray("MeanRadius").GetValue(n), \
            1e-3 * cells.GetArray("Length").GetValue(n)
        own = 8 * 3.5e-3 * length_m / (math.pi * r_m ** 4)
        conductance.append(1.0 / (own + (5e8 if end[0] < 0 else 1e8)))
    expected = [5 * g / sum(conductance) for g in conductance]
    check(all(abs(flows[n + 1] - expected[n]) < 1e-6 * 5 for n in range(2)),
          "resistances: flows %s, expected %s" % (flows[1:], expected))
for name, rows, words in (("murray", None, "poiseuille"),
                          ("header", "x,y,z,R\n", "needs a header"),
                          ("far", "x_mm,y_mm,z_mm,resistance_Pa_s_per_m3\n0,0,200,1e8\n",
                           "from the nearest end"),
                          ("inlet", "x_mm,y_mm,z_mm,resistance_Pa_s_per_m3\n0,0,0,1e8\n",
                           "inlet")):
    path = resistances
    if rows is not None:
        path = os.path.join(tmp, "resistances-%s.csv" % name)
        with open(path, "w") as stream:
            stream.write(rows)
    run, out = network("bad-resistances-" + name, "--centerline", vmtk_file, "--source", "0,0,1",
                       "--flow-split", "murray" if name == "murray" else "poiseuille",
                       "--resistances", path)
    check(run.returncode == 2 and words in run.stderr and not os.path.exists(out),
          "resistances %s: %d %s" % (name, run.returncode, run.stderr))

# TubeTK's vessel tree (.tre): a parent tube and a child starting on its
# interior, in TubeTK's own layout (a scene, PointDim naming the columns,
# world transform per tube): three branches at the child's start.
tre = os.path.join(tmp, "vessels.tre")
with open(tre, "w") as stream:
    stream.write("ObjectType = Scene\nNDims = 3\nNObjects = 2\n")
    stream.write("ObjectType = Tube\nNDims = 3\nID = 1\nParentID = -1\n"
                 "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 0\n"
                 "ElementSpacing = 1 1 1\nPointDim = x y z r red green blue alpha\n"
                 "NPoints = 61\nPoints =\n")
    for i in range(61):
        stream.write("0 0 %d 3 1 0 0 1\n" % i)
    stream.write("ObjectType = Tube\nNDims = 3\nID = 2\nParentID = 1\n"
                 "TransformMatrix = 1 0 0 0 1 0 0 0 1\nOffset = 0 0 30\n"
                 "ElementSpacing = 1 1 1\nPointDim = x y z r red green blue alpha\n"
                 "NPoints = 31\nPoints =\n")
    for i in range(31):
        stream.write("%d 0 0 2 1 0 0 1\n" % i)
run, out = network("tubetk", "--centerline", tre, "--source", "0,0,0", "--flow-rate", "5")
if check(run.returncode == 0, "TubeTK: %s" % run.stderr):
    data = read(out)
    cells = data.GetCellData()
    lengths = sorted(cells.GetArray("Length").GetValue(n) for n in range(data.GetNumberOfCells()))
    check(data.GetNumberOfCells() == 3 and all(abs(a - b) < 1e-6 for a, b
                                                 in zip(lengths, [30.0, 30.0, 30.0])),
          "TubeTK: the child splits its parent at z = 30: %s" % lengths)
    flows = sorted(cells.GetArray("FlowRate").GetValue(n) for n in range(3))
    check(abs(flows[0] - 5 * 8 / 35) < 1e-6 and abs(flows[1] - 5 * 27 / 35) < 1e-6,
          "TubeTK: Murray's split of the child (r 2) and the parent's rest (r 3): %s" % flows)
bad_tre = os.path.join(tmp, "bad.tre")
with open(bad_tre, "w") as stream:
    stream.write("ObjectType = Tube\nNPoints = 2\nPoints =\n0 0 0 1\n0 0 x 1\n")
run, out = network("tubetk-bad", "--centerline", bad_tre, "--source", "0,0,0")
check(run.returncode == 2 and "line 5" in run.stderr and "\n" not in run.stderr.strip()
      and not os.path.exists(out), "a bad .tre: %d %s" % (run.returncode, run.stderr))

# vmtkcenterlines: one cell per source-target path, the trunk repeated in
# each (0.2 mm apart after the common seed: two computations), parting at
# z = 30.
paths = Lines()
for side, offset in ((-1, 0.0), (1, 0.2)):
    ids = []
    for i in range(61):
        z = float(i)
        x = (offset if z <= 30 else side * (z - 30) * 0.5) if i else 0.0  # one source seed
        ids.append(paths.points.InsertNextPoint(x, 0.0, z))
        paths.radius.InsertNextValue(2.0)
    paths.lines.InsertNextCell(len(ids))
    for i in ids:
        paths.lines.InsertCellPoint(i)
paths_file = paths.write("vmtk-centerlines.vtp")
run, out = network("vmtk-paths", "--centerline", paths_file, "--source", "0,0,0")
if check(run.returncode == 0, "vmtkcenterlines' paths: %s" % run.stderr):
    data = read(out)
    lengths = sorted(data.GetCellData().GetArray("Length").GetValue(n)
                     for n in range(data.GetNumberOfCells()))
    # The trunk once (30 mm), and each daughter 30 * sqrt(1.25) from the parting.
    check(data.GetNumberOfCells() == 3 and abs(lengths[0] - 30.0) < 0.5
          and all(abs(n - 30 * 1.25 ** 0.5) < 0.5 for n in lengths[1:]),
          "the shared trunk laid once: %s" % lengths)

# SimVascular: two-point segments, in cm, with its arrays.
sv = Lines()
segments = [((0, 0, 0), (0, 0, 6), 6), ((0, 0, 6), (-2, 0, 10), 4), ((0, 0, 6), (2, 0, 10), 4)]
for a, b, n in segments:
    for i in range(n):
        t0, t1 = i / n, (i + 1) / n
        sv.add([a[k] * (1 - t0) + b[k] * t0 for k in range(3)],
               [a[k] * (1 - t1) + b[k] * t1 for k in range(3)], 1, 0.4)
for name in ("CenterlineId", "BranchId"):
    array = vtkIntArray()
    array.SetName(name)
    for _ in range(sv.points.GetNumberOfPoints()):
        array.InsertNextValue(0)
    sv.extra[name] = array
sv_file = sv.write("simvascular.vtp")
run, out = network("sv-no-unit", "--centerline", sv_file, "--source", "0,0,0")
check(run.returncode == 2 and "--unit-scale 10" in run.stderr and not os.path.exists(out),
      "SimVascular without --unit-scale: %d %s" % (run.returncode, run.stderr))
run, out = network("sv", "--centerline", sv_file, "--source", "0,0,0", "--unit-scale", "10",
                   "--merge-tolerance", "0.01")
if check(run.returncode == 0, "SimVascular: %s" % run.stderr):
    data = read(out)
    lengths = sorted(data.GetCellData().GetArray("Length").GetValue(n)
                     for n in range(data.GetNumberOfCells()))
    check(data.GetNumberOfCells() == 3 and abs(lengths[2] - 60.0) < 1e-6
          and abs(lengths[0] - 10 * 20 ** 0.5) < 1e-6,
          "SimVascular's segments as branches: %s" % lengths)

# A collateral loop: inlet, two arcs between the same junctions, outlet.
loop = Lines()
loop.add((0, 0, -20), (0, 0, 0), 20, 3.0)
loop.add((0, 0, 0), (8, 0, 20), 20, 2.0)
loop.add((8, 0, 20), (0, 0, 40), 20, 2.0)
loop.add((0, 0, 0), (-8, 0, 20), 20, 1.0)
loop.add((-8, 0, 20), (0, 0, 40), 20, 1.0)
loop.add((0, 0, 40), (0, 0, 60), 20, 3.0)
loop_file = loop.write("loop.vtp")
run, out = network("loop-murray", "--centerline", loop_file, "--source", "0,0,-20")
check(run.returncode == 2 and "1 loop" in run.stderr and "--flow-split poiseuille" in run.stderr
      and not os.path.exists(out), "Murray on a loop: %d %s" % (run.returncode, run.stderr))
run, out = network("loop", "--centerline", loop_file, "--source", "0,0,-20",
                   "--flow-split", "poiseuille", "--flow-rate", "2")
if check(run.returncode == 0, "the loop as a network: %s" % run.stderr):
    data = read(out)
    check(data.GetFieldData().GetArray("Loops").GetValue(0) == 1, "Loops")
    flows = [data.GetCellData().GetArray("FlowRate").GetValue(n)
             for n in range(data.GetNumberOfCells())]
    arms = sorted(flows)[:2]
    # The arms share by r^4 (equal lengths): 16 : 1 of 2 ml/s.
    check(data.GetNumberOfCells() == 4 and abs(arms[0] - 2 / 17) < 1e-6
          and abs(arms[1] - 32 / 17) < 1e-6, "the loop's flows %s" % flows)

# VMTK's branch extraction (vmtkbranchextractor): each source-outlet
# centerline cut into tracts at the bifurcations, one cell per tract with
# its own copy of the joint point, cell data CenterlineIds, TractIds (order
# along the centerline), GroupIds and Blanking (1 inside a bifurcation),
# cells in any order. Three centerlines of a tree with two bifurcations,
# written once as whole paths and once as tracts, are one network.
def sampled(waypoints, radii, offset):
    """Points about 1 mm apart through `waypoints`, all but the first moved
    `offset` mm in y (each centerline its own computation, VMTK's way: the
    ones that run together a little apart), each leg's radius, and each
    waypoint's index among them."""
    points, radius, marks = [tuple(map(float, waypoints[0]))], [radii[0]], [0]
    for (a, b), r in zip(zip(waypoints, waypoints[1:]), radii):
        n = max(1, int(round(math.dist(a, b))))
        for i in range(1, n + 1):
            points.append(tuple(a[k] + (b[k] - a[k]) * i / n + (offset if k == 1 else 0.0)
                                for k in range(3)))
            radius.append(r)
        marks.append(len(points) - 1)
    return points, radius, marks


TREE = [([(0, 0, 0), (0, 0, 40), (-20, 0, 80)], [4.0, 3.0], 0.0),
        ([(0, 0, 0), (0, 0, 40), (15, 0, 60), (10, 0, 90)], [4.0, 3.0, 2.0], 0.2),
        ([(0, 0, 0), (0, 0, 40), (15, 0, 60), (35, 0, 80)], [4.0, 3.0, 2.5], -0.3)]
whole_paths = Lines()
tract_rows = []  # (centerline, tract, group, blanking, points, radii)
for c, (waypoints, radii, offset) in enumerate(TREE):
    points, radius, marks = sampled(waypoints, radii, offset)
    ids = [whole_paths.points.InsertNextPoint(*p) for p in points]
    for r in radius:
        whole_paths.radius.InsertNextValue(r)
    whole_paths.lines.InsertNextCell(len(ids))
    for i in ids:
        whole_paths.lines.InsertCellPoint(i)
    # Cut 4 points before and after each bifurcation (the waypoints between
    # the first and the last), the stretch between them blanked.
    cuts = [0]
    for mark in marks[1:-1]:
        cuts += [mark - 4, mark + 4]
    cuts.append(len(points) - 1)
    # The groups of the tree's tracts: the trunk, the first bifurcation,
    # the left daughter, the right one to the second bifurcation, the
    # second bifurcation, its two daughters.
    groups = {0: [0, 1, 2], 1: [0, 1, 3, 4, 5], 2: [0, 1, 3, 4, 6]}[c]
    for tract, (start, end) in enumerate(zip(cuts, cuts[1:])):
        first = start
        if c == 2 and tract == 4:
            first = start + 1  # a tract that does not repeat its joint point
        tract_rows.append((c, tract, groups[tract], tract % 2, points[first:end + 1],
                           radius[first:end + 1]))
whole_file = whole_paths.write("three-outlets-whole.vtp")

random.Random(7).shuffle(tract_rows)


def branch_extractor_file(name, leave_out=(), tract_ids=None, array_kind=vtkIntArray):
    """The tracts as vmtkbranchextractor writes them, without the cell
    arrays named in `leave_out`; `tract_ids` replaces the TractIds values,
    `array_kind` the class of the id arrays."""
    tracts = Lines()
    for _, _, _, _, points, radii in tract_rows:
        ids = [tracts.points.InsertNextPoint(*p) for p in points]
        for r in radii:
            tracts.radius.InsertNextValue(r)
        tracts.lines.InsertNextCell(len(ids))
        for i in ids:
            tracts.lines.InsertCellPoint(i)
    columns = {"CenterlineIds": [row[0] for row in tract_rows],
               "TractIds": tract_ids or [row[1] for row in tract_rows],
               "GroupIds": [row[2] for row in tract_rows],
               "Blanking": [row[3] for row in tract_rows]}
    data = vtkPolyData()
    data.SetPoints(tracts.points)
    data.SetLines(tracts.lines)
    data.GetPointData().AddArray(tracts.radius)
    for array_name, values in columns.items():
        if array_name in leave_out:
            continue
        array = (array_kind if array_name in ("CenterlineIds", "TractIds") else vtkIntArray)()
        array.SetName(array_name)
        for v in values:
            array.InsertNextValue(v)
        data.GetCellData().AddArray(array)
    path = os.path.join(tmp, name)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.Write()
    return path


def junctions_and_lengths(data):
    """The points where three or more branches meet, and the branches'
    lengths, sorted."""
    ends = {}
    for n in range(data.GetNumberOfCells()):
        ids = cell_ids(data, n)
        for i in (ids[0], ids[-1]):
            ends[i] = ends.get(i, 0) + 1
    junctions = sorted(data.GetPoint(i) for i, count in ends.items() if count >= 3)
    lengths = sorted(data.GetCellData().GetArray("Length").GetValue(n)
                     for n in range(data.GetNumberOfCells()))
    return junctions, lengths


tracts_file = branch_extractor_file("three-outlets-tracts.vtp")
built = {}
for name, path in (("whole", whole_file), ("tracts", tracts_file)):
    run, out = network("three-outlets-network-" + name, "--centerline", path,
                       "--source", "0,0,0")
    if check(run.returncode == 0, "three outlets, %s: exit %d: %s"
             % (name, run.returncode, run.stderr)):
        built[name] = read(out)
if len(built) == 2:
    whole, tracts = (junctions_and_lengths(built[k]) for k in ("whole", "tracts"))
    counts = [built[k].GetNumberOfCells() for k in ("whole", "tracts")]
    check(counts == [5, 5], "three outlets: %s branches from whole paths and tracts, wanted 5"
          % counts)
    check(len(whole[0]) == len(tracts[0]) == 2
          and all(math.dist(a, b) < 0.5 for a, b in zip(whole[0], tracts[0])),
          "three outlets: junctions %s from whole paths, %s from tracts" % (whole[0], tracts[0]))
    check(len(whole[1]) == len(tracts[1])
          and all(abs(a - b) <= 0.01 * a for a, b in zip(whole[1], tracts[1])),
          "three outlets: branch lengths %s from whole paths, %s from tracts"
          % (whole[1], tracts[1]))
    check(abs(sum(tracts[1]) - sum(whole[1])) <= 0.01 * sum(whole[1]),
          "three outlets: %.1f mm of vessel from tracts, %.1f from whole paths"
          % (sum(tracts[1]), sum(whole[1])))

# `plan --centerline` reads the same file (MRNav Centerline Path): its paths
# are the three centerlines, the second as long as written whole.
simple = mrnav.load_plugin()
from paraview import servermanager  # noqa: E402

paths = {}
for name, path in (("whole", whole_file), ("tracts", tracts_file)):
    follow = simple.MRNavCenterlinePath(Input=simple.XMLPolyDataReader(FileName=[path]),
                                        PathIndex=1)
    follow.UpdatePipeline()
    data = servermanager.Fetch(follow)
    field = data.GetFieldData()
    ends = field.GetArray("PathEnds")
    paths[name] = (ends.GetNumberOfTuples() if ends else 0,
                   data.GetPointData().GetArray("Abscissas").GetRange()[1],
                   data.GetPoint(data.GetNumberOfPoints() - 1))
check(paths["tracts"][0] == 3 and abs(paths["tracts"][1] - paths["whole"][1])
      <= 0.01 * paths["whole"][1] and math.dist(paths["tracts"][2], (10, 0.2, 90)) < 1.0,
      "the tracts' path 1 as MRNav Centerline Path reads it: %s (whole: %s)"
      % (paths["tracts"], paths["whole"]))

# The tracts' ids must say their order: a file without TractIds, one with
# two tracts of a centerline numbered alike, and one with ids that are not
# whole numbers are refused, naming the array, and nothing is written.
duplicated = [row[1] for row in tract_rows]
duplicated[[row[:2] for row in tract_rows].index((1, 3))] = 2
for name, path, words in (
        ("no-tract-ids", branch_extractor_file("tracts-no-tract-ids.vtp", ("TractIds",)),
         "'TractIds'"),
        ("duplicated", branch_extractor_file("tracts-duplicated.vtp", tract_ids=duplicated),
         "'TractIds'"),
        ("fractional", branch_extractor_file(
            "tracts-fractional.vtp", tract_ids=[row[1] + 0.5 for row in tract_rows],
            array_kind=vtkDoubleArray), "'TractIds'")):
    out = os.path.join(tmp, "bad-tracts-%s.vtp" % name)
    bad = run_mrnav("network", "--centerline", path, "--source", "0,0,0", "--out", out)
    said = [line for line in bad.stderr.splitlines() if line.startswith("mrnav")]
    check(bad.returncode == 2 and len(said) == 1 and words in said[0]
          and "Traceback" not in bad.stderr and not os.path.exists(out),
          "tracts %s: status %d, %r (wanted exit 2, one line naming %s)"
          % (name, bad.returncode, bad.stderr.strip()[-300:], words))


# Bad input: exit 2, one line naming it, nothing written.
missing_radius = Lines()
missing_radius.add((0, 0, 0), (0, 0, 10), 10, 1.0)
missing_radius.radius.SetName("Radius")
bare = missing_radius.write("no-radius.vtp")
for arguments, words in (
        (["--centerline", os.path.join(tmp, "none.vtp"), "--source", "0,0,0"], "does not exist"),
        (["--centerline", vmtk_file, "--source", "50,0,0"], "from the nearest end"),
        (["--centerline", bare, "--source", "0,0,0"], "MaximumInscribedSphereRadius"),
        (["--centerline", vmtk_file, "--source", "0,0,0", "--flow-rate", "-1"], "--flow-rate"),
        (["--centerline", vmtk_file, "--source", "0,0,0", "--merge-tolerance", "0"],
         "--merge-tolerance")):
    out = os.path.join(tmp, "bad.vtp")
    bad = run_mrnav("network", *arguments, "--out", out)
    said = [line for line in bad.stderr.splitlines() if line.startswith("mrnav")]
    check(bad.returncode == 2 and len(said) == 1 and words in said[0]
          and "Traceback" not in bad.stderr and not os.path.exists(out),
          "network %s: status %d, %r (wanted exit 2, one line naming %r)"
          % (" ".join(arguments), bad.returncode, bad.stderr.strip()[-300:], words))

failures.finish("network: VMTK's (network and branch extraction), SimVascular's and a loop's "
                "networks with their flows")
