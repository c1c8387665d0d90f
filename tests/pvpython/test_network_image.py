"""`mrnav network --image` and `--surface` on real data (../shared/data,
skipped when absent).

The aorta angiogram: traced from a seed in the supra-renal aorta to every
end of its lumen, the network holds the aorta, both renal arteries and both
iliac arteries with their divisions, as a tree (0 loops), no end in the
stub of aorta above the seed, and the inlet's flow conserved at every junction.

SimVascular's aorta surface (cm, its caps marked by ModelFaceID): traced
from the inlet cap, the aorta and two iliacs, each iliac ending within
5 mm of the centre of its outlet cap.

Anatomy in patient LPS (the image's header flips x and y): the aorta runs
along y from the seed at y = -279.5 down to its bifurcation near y = -140;
the renal arteries leave it sideways near y = -230, 40 mm and more to
either side of it; the iliacs end below y = -20 (less negative)."""

import math
import os
import sys

import mrnav  # noqa: F401  (the plugin's environment)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import SHARED_DATA, Failures, run_mrnav, scratch  # noqa: E402

failures = Failures()
check = failures.check
tmp = scratch("network-image")


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def tips(data):
    """(point, branch) of each network end a branch runs to."""
    degree = {}
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        for node in (ids.GetId(0), ids.GetId(ids.GetNumberOfIds() - 1)):
            degree[node] = degree.get(node, 0) + 1
    found = []
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        last = ids.GetId(ids.GetNumberOfIds() - 1)
        if degree[last] == 1:
            found.append((data.GetPoint(last), c))
    return found


surface = os.path.join(SHARED_DATA, "simvascular", "model_surface.vtp")
if os.path.isfile(surface):
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

    # The caps' centres (mm): each ModelFaceID but the wall's (the largest).
    mesh = read(surface)
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(mesh)
    sizes.ComputeAreaOn()
    sizes.Update()
    measured = sizes.GetOutput()
    faces, areas = measured.GetCellData().GetArray("ModelFaceID"), \
        measured.GetCellData().GetArray("Area")
    sums = {}
    for c in range(measured.GetNumberOfCells()):
        ids = measured.GetCell(c).GetPointIds()
        centre = [sum(measured.GetPoint(ids.GetId(k))[a] for k in range(ids.GetNumberOfIds()))
                  / ids.GetNumberOfIds() for a in range(3)]
        face, area = int(faces.GetValue(c)), areas.GetValue(c)
        total = sums.setdefault(face, [0.0, [0.0, 0.0, 0.0]])
        total[0] += area
        total[1] = [total[1][a] + area * centre[a] for a in range(3)]
    wall = max(sums, key=lambda f: sums[f][0])
    caps = [[10.0 * v / sums[f][0] for v in sums[f][1]] for f in sums if f != wall]
    inlet = max(caps, key=lambda p: p[2])  # the aorta's cap, highest
    out = os.path.join(tmp, "sv-network.vtp")
    run = run_mrnav("network", "--surface", surface, "--unit-scale", "10",
                    "--source=" + ",".join("%.3f" % v for v in inlet), "--out", out)
    if check(run.returncode == 0, "SimVascular: exit %d: %s" % (run.returncode,
                                                                run.stderr[-2000:])):
        data = read(out)
        ends = tips(data)
        check(data.GetNumberOfCells() == 3 and len(ends) == 2,
              "SimVascular: %d branches, ends %s" % (data.GetNumberOfCells(), ends))
        outlets = [p for p in caps if p is not inlet]
        for point, _ in ends:
            nearest = min(math.dist(point, p) for p in outlets)
            print("SimVascular end %s: %.1f mm from its cap" % (point, nearest), file=sys.__stdout__)
            check(nearest < 5.0, "SimVascular: the end %s is %.1f mm from the nearest outlet "
                  "cap's centre" % (point, nearest))
else:
    failures.skipped.append("%s is absent" % surface)

image = os.path.join(SHARED_DATA, "vmtk", "aorta.mha")
if not os.path.isfile(image):
    failures.skipped.append("%s is absent" % image)
    failures.finish()

out = os.path.join(tmp, "aorta-network.vtp")
SEED = (-217.97, -279.5, 24.0)
run = run_mrnav("network", "--image", image, "--source", ",".join(map(str, SEED)),
                "--flow-rate", "10", "--out", out)
if check(run.returncode == 0, "exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    data = read(out)
    cells = data.GetCellData()
    check(data.GetFieldData().GetArray("Loops").GetValue(0) == 0, "the aorta's tree has loops")
    # The stub of aorta above the seed is left out: no end there (below).
    # Whether it is long enough to count as an end of its own, and so be
    # said, hangs on the lumen's level at the image's edge; the core's
    # tests check the rule.
    # Each branch's first and last point, and the nodes' degrees.
    ends, degree = [], {}
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        first, last = ids.GetId(0), ids.GetId(ids.GetNumberOfIds() - 1)
        ends.append((first, last))
        for node in (first, last):
            degree[node] = degree.get(node, 0) + 1
    flow = [cells.GetArray("FlowRate").GetValue(c) for c in range(data.GetNumberOfCells())]
    length = [cells.GetArray("Length").GetValue(c) for c in range(data.GetNumberOfCells())]
    # Kirchhoff at every junction: what arrives leaves.
    for node, count in degree.items():
        if count < 3:
            continue
        balance = sum(flow[c] for c, (a, b) in enumerate(ends) if b == node) - \
            sum(flow[c] for c, (a, b) in enumerate(ends) if a == node)
        check(abs(balance) < 1e-9, "flow not conserved at node %d: %g" % (node, balance))
    tips = []
    for c, (a, b) in enumerate(ends):
        if degree[b] == 1:
            tips.append((data.GetPoint(b), length[c], flow[c]))
    renals = [t for t in tips if -250 < t[0][1] < -210 and abs(t[0][0] - SEED[0]) > 30]
    iliacs = [t for t in tips if t[0][1] > -40]
    check(len(renals) == 2 and {t[0][0] < SEED[0] for t in renals} == {True, False},
          "the two renal arteries, one either side: %s" % [t[0] for t in tips])
    check(len(iliacs) == 2 and {t[0][0] < SEED[0] for t in iliacs} == {True, False},
          "the two iliac arteries' ends, one either side: %s" % [t[0] for t in tips])
    check(not [t for t in tips if t[0][1] < SEED[1] - 5],
          "an end above the seed (the stub behind it): %s" % [t[0] for t in tips])
    # Murray's law gives the renals little of the aorta's flow, the iliacs most.
    check(all(t[2] < 1.0 for t in renals) and sum(t[2] for t in iliacs) > 4.0,
          "renal flows %s, iliac flows %s" % ([t[2] for t in renals], [t[2] for t in iliacs]))

failures.finish("network --image and --surface: the aorta, both renals and both iliacs, a "
                "tree; SimVascular's iliacs at their caps")
