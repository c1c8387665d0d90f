"""`mrnav network --image` on the aorta angiogram (../shared/data, skipped
when absent): traced from a seed in the supra-renal aorta to every end of
its lumen, the network holds the aorta, both renal arteries and both iliac
arteries with their divisions, as a tree (0 loops), the stub of aorta above
the seed left out, and the inlet's flow conserved at every junction.

Anatomy in patient LPS (the image's header flips x and y): the aorta runs
along y from the seed at y = -279.5 down to its bifurcation near y = -140;
the renal arteries leave it sideways near y = -230, 40 mm and more to
either side of it; the iliacs end below y = -20 (less negative)."""

import os
import sys

import mrnav  # noqa: F401  (the plugin's environment)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import SHARED_DATA, Failures, run_mrnav, scratch  # noqa: E402

failures = Failures()
check = failures.check
image = os.path.join(SHARED_DATA, "vmtk", "aorta.mha")
if not os.path.isfile(image):
    failures.skipped.append("%s is absent" % image)
    failures.finish()

tmp = scratch("network-image")
out = os.path.join(tmp, "aorta-network.vtp")
SEED = (-217.97, -279.5, 24.0)
run = run_mrnav("network", "--image", image, "--source", ",".join(map(str, SEED)),
                "--flow-rate", "10", "--out", out)
if check(run.returncode == 0, "exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(out)
    reader.Update()
    data = reader.GetOutput()
    cells = data.GetCellData()
    check(data.GetFieldData().GetArray("Loops").GetValue(0) == 0, "the aorta's tree has loops")
    check("behind it" in run.stdout, "the stub above the seed is not said: %s" % run.stdout)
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

failures.finish("network --image: the aorta, both renals and both iliacs, a tree")
