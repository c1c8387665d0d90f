"""`mrnav routes` (CLI.md) on networks built here, each route planned by the
plan chain (--ensemble 0 and no suggestions: the routes' ranking and the
junctions are what is tested, not the plans' robustness):

- a loop whose shorter way is 0.35 mm in radius, under the 0.3 mm sphere
  and its 0.1 mm margin: the only route planned goes round the other way,
  and the route's plan has each branch's share of the flow (FlowShare);
- a loop whose shorter way ends against the flow (its outlet drains the
  blood from the target's side): the route against the flow ranks below
  the longer one with it, and says how far it runs against it;
- a fork whose small daughter takes 6 % of the flow at a wide angle: at a
  G_max between its demand and the large daughter's the junction is cued
  (kind bifurcation) and the route unsafe, with no gradients.seq, while
  the large daughter's route is steerable;
- with --target-radius, both daughters' ends are targets and a route goes
  to each; the routes panel's RouteTable lists every route whatever the
  chosen one;
- the files CLI.md lists (routes.csv, routes.json, route-N/, and the
  network and the picture), and bad input exits 2 with one line."""

import csv
import json
import math
import os
import sys

import mrnav  # noqa: F401  (the plugin's environment)
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

tmp = scratch("routes-cli")
failures = Failures()
check = failures.check
FAST = ("--ensemble", "0", "--no-suggestions")


class Network:
    """Polylines sampled every millimetre or so, one lumen radius each."""

    def __init__(self):
        self.points, self.radius, self.lines = vtkPoints(), vtkDoubleArray(), vtkCellArray()
        self.radius.SetName("MaximumInscribedSphereRadius")

    def add(self, points, r):
        self.lines.InsertNextCell(len(points))
        for p in points:
            self.lines.InsertCellPoint(self.points.InsertNextPoint(*p))
            self.radius.InsertNextValue(r)

    def write(self, name):
        data = vtkPolyData()
        data.SetPoints(self.points)
        data.SetLines(self.lines)
        data.GetPointData().AddArray(self.radius)
        path = os.path.join(tmp, name)
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(path)
        writer.SetInputData(data)
        writer.Write()
        return path


def straight(a, b):
    n = max(1, round(math.dist(a, b)))
    return [tuple(a[k] + (b[k] - a[k]) * i / n for k in range(3)) for i in range(n + 1)]


def bowed(a, b, height):
    """From a to b (along z), bowing out by `height` along x, leaving and
    joining tangentially (sin²)."""
    n = max(2, round(1.2 * math.dist(a, b)))
    return [(a[0] + (b[0] - a[0]) * i / n + height * math.sin(math.pi * i / n) ** 2, 0.0,
             a[2] + (b[2] - a[2]) * i / n) for i in range(n + 1)]


def routes(name, network_file, *arguments):
    out = os.path.join(tmp, name)
    run = run_mrnav("routes", "--centerline", network_file, *FAST, *arguments, "--out", out)
    return run, out


def table(out):
    with open(os.path.join(out, "routes.csv")) as stream:
        return list(csv.DictReader(stream))


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


# 1. The loop with a way too narrow for the sphere.
loop = Network()
loop.add(straight((0, 0, 0), (0, 0, 30)), 3.0)
loop.add(straight((0, 0, 30), (0, 0, 70)), 0.35)
loop.add(bowed((0, 0, 30), (0, 0, 70), 12.0), 2.5)
loop.add(straight((0, 0, 70), (0, 0, 100)), 2.5)
loop_file = loop.write("loop.vtp")
run, out = routes("loop", loop_file, "--source", "0,0,0", "--target", "0,0,100",
                  "--flow-split", "poiseuille", "--k", "3")
if check(run.returncode == 0, "loop: exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    rows = table(out)
    check(len(rows) == 1, "loop: %d routes; the narrow way should have none" % len(rows))
    row = rows[0]
    check(float(row["length_mm"]) > 100.0, "loop: the route goes round: %s" % row["length_mm"])
    check(abs(float(row["min_clearance_mm"]) - (2.5 - 0.3 - 0.1)) < 1e-6,
          "loop: clearance %s" % row["min_clearance_mm"])
    for name in ("routes.csv", "routes.json", "routes.png", "routes.vtp", "network.vtp",
                 "route-1/report.json", "route-1/centerline.vtp", "route-1/route.vtp",
                 "route-1/timeseries.csv"):
        check(os.path.isfile(os.path.join(out, name)), "loop: %s not written" % name)
    check(not [n for n in os.listdir(out) if n.startswith(".")],
          "loop: scratch left in %s: %s" % (out, os.listdir(out)))
    # The route's plan sees each branch's share: the detour carries most of
    # the inlet's flow (the narrow way the rest), the trunk and the last
    # branch all of it.
    path = read(os.path.join(out, "route-1", "centerline.vtp"))
    share = path.GetPointData().GetArray("FlowShare")
    if check(share is not None, "loop: the route's centerline has no FlowShare"):
        values = [share.GetValue(n) for n in range(share.GetNumberOfTuples())]
        check(abs(values[0] - 1.0) < 1e-9 and abs(values[-1] - 1.0) < 1e-9
              and 0.9 < min(values) < 1.0, "loop: shares %g..%g" % (min(values), max(values)))
    with open(os.path.join(out, "route-1", "report.json")) as stream:
        report = json.load(stream)
    check(report.get("route", {}).get("branches") == [int(b) for b in row["branches"].split()],
          "loop: report.json's route %s" % report.get("route"))
    with open(os.path.join(out, "routes.json")) as stream:
        record = json.load(stream)
    check(record["routes"][0]["folder"] == "route-1" and record["routes"][0]["verdict"]
          == row["verdict"], "loop: routes.json %s" % record["routes"][0].get("folder"))

# 2. A loop whose shorter way ends against the flow: from A either along a
# gentle arc to C (with the flow), or by B and a bridge B-C whose blood runs
# from C to B (B drains by a wide outlet, C by a narrow one).
against = Network()
against.add(straight((0, 0, 0), (0, 0, 20)), 3.0)
against.add(bowed((0, 0, 20), (0, 0, 60), 8.0), 2.0)
against.add(bowed((0, 0, 20), (-6, 0, 40), -0.0), 2.0)
against.add(bowed((-6, 0, 40), (0, 0, 60), 0.0), 2.0)
against.add(straight((-6, 0, 40), (-26, 0, 40)), 2.5)
against.add(straight((0, 0, 60), (0, 0, 80)), 0.8)
against_file = against.write("against.vtp")
run, out = routes("against", against_file, "--source", "0,0,0", "--target", "0,0,60",
                  "--flow-split", "poiseuille", "--k", "2", "--gmax", "80")
if check(run.returncode == 0, "against: exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    rows = table(out)
    if check(len(rows) == 2, "against: %d routes" % len(rows)):
        with_flow = [r for r in rows if float(r["against_flow_mm"]) == 0.0]
        upstream = [r for r in rows if float(r["against_flow_mm"]) > 0.0]
        check(len(with_flow) == 1 and len(upstream) == 1,
              "against: one route with the flow, one against: %s"
              % [r["against_flow_mm"] for r in rows])
        if with_flow and upstream:
            check(float(upstream[0]["length_mm"]) < float(with_flow[0]["length_mm"]),
                  "against: the way against the flow is the shorter")
            check(abs(float(upstream[0]["against_flow_mm"]) - math.hypot(6, 20)) < 0.5,
                  "against: %s mm against the flow" % upstream[0]["against_flow_mm"])
            order = {"safe": 0, "marginal": 1, "unsafe": 2}
            if order[with_flow[0]["verdict"]] == order[upstream[0]["verdict"]]:
                check(int(with_flow[0]["rank"]) < int(upstream[0]["rank"]),
                      "against: the route against the flow ranks above the one with it")
            else:
                check(order[with_flow[0]["verdict"]] < order[upstream[0]["verdict"]],
                      "against: the route with the flow has the worse verdict: %s vs %s"
                      % (with_flow[0]["verdict"], upstream[0]["verdict"]))

# 3. A fork: a 1.2 mm daughter taking 6 % of the flow at 50 degrees, and a
# 3 mm one.
fork = Network()
angle = math.radians(50.0)
fork.add(straight((0, 0, 0), (0, 0, 40)), 3.0)
small_end = (30 * math.sin(angle), 0.0, 40 + 30 * math.cos(angle))
large_end = (-30 * math.sin(angle), 0.0, 40 + 30 * math.cos(angle))
fork.add(straight((0, 0, 40), small_end), 1.2)
fork.add(straight((0, 0, 40), large_end), 3.0)
fork_file = fork.write("fork.vtp")
target = ",".join("%g" % v for v in small_end)
run, out = routes("fork-probe", fork_file, "--source", "0,0,0", "--target", target,
                  "--flow-rate", "2", "--no-gravity", "--gmax", "400")
demands = {}
if check(run.returncode == 0, "fork: exit %d: %s" % (run.returncode, run.stderr[-2000:])):
    with open(os.path.join(out, "routes.json")) as stream:
        junction = json.load(stream)["routes"][0]["junctions"][0]
    demands["small"] = junction["required_mT_per_m"]
    check(abs(junction["away_share"] - 27 / (27 + 1.728)) < 1e-6,
          "fork: the share turning away %s" % junction["away_share"])
    check(abs(junction["angle_deg"] - 50.0) < 2.0, "fork: the turn %s" % junction["angle_deg"])
run, out = routes("fork-large", fork_file, "--source", "0,0,0", "--target",
                  ",".join("%g" % v for v in large_end), "--flow-rate", "2", "--no-gravity",
                  "--gmax", "400")
if check(run.returncode == 0, "fork large: %s" % run.stderr[-2000:]):
    with open(os.path.join(out, "routes.json")) as stream:
        demands["large"] = json.load(stream)["routes"][0]["junctions"][0]["required_mT_per_m"]
if check(len(demands) == 2 and demands["small"] > demands["large"],
         "fork: the small daughter asks more: %s" % demands):
    between = "%.3f" % (0.5 * (demands["small"] + demands["large"]))
    run, out = routes("fork", fork_file, "--source", "0,0,0", "--target", target,
                      "--flow-rate", "2", "--no-gravity", "--gmax", between)
    if check(run.returncode == 0, "fork at %s mT/m: %s" % (between, run.stderr[-2000:])):
        row = table(out)[0]
        check(row["verdict"] == "unsafe", "fork: verdict %s" % row["verdict"])
        check(float(row["bifurcation_margins"]) < 0, "fork: margin %s" % row["bifurcation_margins"])
        with open(os.path.join(out, "route-1", "report.json")) as stream:
            report = json.load(stream)
        cues = [c for c in report["cues"] if c.get("kind") == "bifurcation"]
        check(len(cues) == 1 and report["verdict"] == "unsafe" and not report["feasible"],
              "fork: report.json's bifurcation cue %s" % cues)
        check(not os.path.exists(os.path.join(out, "route-1", "gradients.seq")),
              "fork: gradients.seq written for a junction that cannot be steered")
        check("cannot be steered" in run.stdout, "fork: not said: %s" % run.stdout[-1500:])
    run, out = routes("fork-large-between", fork_file, "--source", "0,0,0", "--target",
                      ",".join("%g" % v for v in large_end), "--flow-rate", "2", "--no-gravity",
                      "--gmax", between)
    if check(run.returncode == 0, "fork large at %s: %s" % (between, run.stderr[-2000:])):
        check(float(table(out)[0]["bifurcation_margins"]) >= 0,
              "fork: the large daughter is steerable at %s mT/m" % between)

# 3b. Either daughter will do: with --target-radius every end within it of
# the target is one, and the routes go to both, each ending at its own.
between_ends = (0.0, 0.0, 40 + 30 * math.cos(angle))  # 23 mm from either end
run, out = routes("fork-radius", fork_file, "--source", "0,0,0", "--target",
                  ",".join("%g" % v for v in between_ends), "--target-radius", "25",
                  "--flow-rate", "2", "--no-gravity", "--gmax", "400")
if check(run.returncode == 0, "fork radius: %s" % run.stderr[-2000:]):
    with open(os.path.join(out, "routes.json")) as stream:
        record = json.load(stream)
    ends = sorted(tuple(round(v, 3) for v in r["target_mm"]) for r in record["routes"])
    check(ends == sorted(tuple(round(v, 3) for v in e) for e in (small_end, large_end)),
          "fork radius: the routes end at %s" % ends)
    check(record["target_radius_mm"] == 25.0, "fork radius: %s" % record.get("target_radius_mm"))
    for r in record["routes"]:
        path = read(os.path.join(out, r["folder"], "centerline.vtp"))
        last = path.GetPoint(path.GetNumberOfPoints() - 1)
        check(math.dist(last, r["target_mm"]) < 1e-3,
              "fork radius: %s's path ends at %s, not %s" % (r["folder"], last, r["target_mm"]))
    check("2 routes from the source to 2 ends within 25 mm" in run.stdout,
          "fork radius: not said: %s" % run.stdout[-1500:])
# Within a radius that holds one end only, that end alone.
run, out = routes("fork-radius-one", fork_file, "--source", "0,0,0", "--target",
                  ",".join("%g" % (v + 2.0) for v in small_end), "--target-radius", "5",
                  "--flow-rate", "2", "--no-gravity", "--gmax", "400")
if check(run.returncode == 0, "fork radius one: %s" % run.stderr[-2000:]):
    rows = table(out)
    check(len(rows) == 1, "fork radius one: %d routes" % len(rows))

# 4. The GUI's way: the filters in a pipeline, Chosen Route picking the
# second (the way against the flow) for the simulator, which sees its
# branches' own flow (the bridge's runs against travel).
simple = mrnav.load_plugin()
reader = simple.XMLPolyDataReader(FileName=[against_file])
network = simple.MRNavVesselNetwork(Input=reader, SourcePoint=[0, 0, 0],
                                    FlowSplit="Poiseuille network")
chosen = simple.MRNavVesselRoutes(Input=network, NumberOfRoutes=2, ChosenRoute=2,
                                  MaximumGradient=80)
chosen.SourcePoint, chosen.TargetPoint = [0, 0, 0], [0, 0, 60]
chosen.UpdatePipeline()
from paraview import servermanager  # noqa: E402

picked = servermanager.Fetch(chosen)
if check(picked.GetNumberOfCells() == 1, "Chosen Route 2: %d cells" % picked.GetNumberOfCells()):
    check(picked.GetCellData().GetArray("RouteRank").GetValue(0) == 2
          and picked.GetCellData().GetArray("AgainstFlowLength").GetValue(0) > 0,
          "Chosen Route 2 is not the way against the flow")
    path = simple.MRNavCenterlinePath(Input=chosen)
    corridor = simple.MRNavCorridorTube(Input=path)
    simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1),
                                                MaximumGradient=80, FlowRate=3.0)
    simulator.UpdatePipeline()
    series = servermanager.Fetch(simulator, idx=1)
    flow = series.GetColumnByName("flow_ml_per_s")
    values = [flow.GetValue(n) for n in range(flow.GetNumberOfTuples())] if flow else []
    check(values and min(values) < 0.0 < max(values),
          "the simulator's flow along the chosen route %s..%s: the bridge's is not against "
          "travel" % (min(values or [0]), max(values or [0])))
    # The routes panel lists every route whatever the choice (RouteTable).
    table_text = picked.GetFieldData().GetAbstractArray("RouteTable")
    listed = json.loads(table_text.GetValue(0)) if table_text else []
    check([r["rank"] for r in listed] == [1, 2]
          and listed[1]["against_flow_mm"] > 0 == listed[0]["against_flow_mm"]
          and abs(listed[1]["length_mm"] - picked.GetCellData().GetArray("Length").GetValue(0))
          < 1e-9, "RouteTable with Chosen Route 2: %s" % listed)
chosen.ChosenRoute = 3
chosen.UpdatePipeline()
chosen.UpdatePropertyInformation()
check("route 3 was chosen; 2 routes lead there" in (chosen.GetProperty("LastErrorMessage")
                                                    .GetData() or ""),
      "Chosen Route 3 of 2: %r" % chosen.GetProperty("LastErrorMessage").GetData())

# 5. Bad input: one line, exit 2, nothing written. A vessel narrower than
# the sphere's room is said with its narrowest point.
narrow = Network()
narrow.add(straight((0, 0, 0), (0, 0, 30)), 0.3)
narrow_file = narrow.write("narrow.vtp")

for name, arguments, words in (
        ("no-target", ("--centerline", loop_file, "--source", "0,0,0"), "--target"),
        ("far-target", ("--centerline", loop_file, "--source", "0,0,0", "--target", "80,0,100",
                        "--flow-split", "poiseuille"), "from the nearest junction"),
        ("murray-loop", ("--centerline", loop_file, "--source", "0,0,0", "--target", "0,0,100"),
         "--flow-split poiseuille"),
        ("no-room", ("--centerline", narrow_file, "--source", "0,0,0", "--target", "0,0,30"),
         "the shortest way (30.0 mm) narrows to a lumen radius of 0.3 mm"),
        ("radius-no-end", ("--centerline", loop_file, "--source", "0,0,0", "--target",
                           "0,0,50", "--target-radius", "10", "--flow-split", "poiseuille"),
         "no end of the network lies within the target radius (10.0 mm) of the target: the "
         "nearest is 50.0 mm away"),
        ("radius-negative", ("--centerline", loop_file, "--source", "0,0,0", "--target",
                             "0,0,100", "--target-radius", "-1"),
         "--target-radius must be a number of mm"),
        ("two-inputs", ("--network", loop_file, "--centerline", loop_file, "--source", "0,0,0",
                        "--target", "0,0,100"), "not --network and --centerline"),
        ("no-network", ("--network", os.path.join(tmp, "missing.vtp"), "--source", "0,0,0",
                        "--target", "0,0,100"), "does not exist")):
    out = os.path.join(tmp, "bad-" + name)
    run = run_mrnav("routes", *arguments, *FAST, "--out", out)
    lines = [line for line in run.stderr.splitlines() if line.startswith("mrnav:")]
    check(run.returncode == 2 and len(lines) == 1 and words in lines[0]
          and not os.path.exists(os.path.join(out, "routes.csv")),
          "%s: exit %d, %s" % (name, run.returncode, run.stderr[-800:]))

failures.finish("routes: the narrow loop, the route against the flow, the fork's junction "
                "and bad input")
