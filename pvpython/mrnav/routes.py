"""``mrnav routes``: the routes through a vessel network from the injection
site to a target, each planned and judged by the plan chain, ranked by
verdict first and then by what the route asks of the scanner.

The network is a file `mrnav network` wrote (--network) or is built here
as `mrnav network` builds it: from a centerline file (--centerline), or
traced to every end of an image's or a surface's lumen (--image,
--surface). MRNav Vessel Routes searches the
k cheapest loopless routes and measures each (clearance, bends, distance
against the flow, the gradient it needs, each junction's steering margin);
each route then runs through the same corridor, simulator and waveform as
`mrnav plan`, with each branch's own share of the inlet's flow. A route
with a junction the scanner cannot steer into is unsafe whatever its
simulation says: the simulated path follows the chosen branch and does not
see the blood turning away.
"""

import copy
import csv
import json
import math
import os
import shutil
import tempfile

from . import defaults
from .centerline import parse_point
from .network import add_flow_split_arguments
from .plan import add_plan_arguments, run_plan
from .plugin import MRNavError, load_plugin, progress, quiet_vtk_errors, say

VERDICT_ORDER = {"safe": 0, "marginal": 1, "unsafe": 2}
CSV_COLUMNS = ["rank", "branches", "length_mm", "min_clearance_mm", "max_curvature_per_mm",
               "against_flow_mm", "max_required_mT_per_m", "bifurcation_margins", "verdict",
               "success_probability", "cost_mm", "folder"]


def add_routes_arguments(sub):
    add_plan_arguments(sub)
    sub.add_argument("--network", metavar="FILE.vtp",
                     help="a network written by 'mrnav network' (LPS mm, FlowRate per branch); "
                          "or give --centerline to build it here")
    sub.add_argument("--k", type=int, metavar="N",
                     help="routes at most, each planned (default %(default)s)")
    sub.add_argument("--target-radius", type=float, metavar="MM",
                     help="every end of the network within MM of --target is a target; the "
                          "routes are the cheapest to any of them (default %(default)s: the "
                          "junction or end nearest --target)")
    add_flow_split_arguments(sub, when="building the network here: ")


def _check_routes_values(args):
    given = [o for o, v in (("--network", args.network), ("--centerline", args.centerline),
                            ("--image", args.image), ("--surface", args.surface)) if v]
    if len(given) != 1:
        raise MRNavError("give one of --network FILE.vtp (from 'mrnav network'), --centerline, "
                         "--image and --surface%s"
                         % (", not " + " and ".join(given) if given else ""))
    if not (args.source and args.target):
        raise MRNavError("give --source X,Y,Z and --target X,Y,Z (patient LPS mm, RAS with "
                         "--ras)")
    if args.network and args.resistances:
        raise MRNavError("--resistances splits a network built here; the file from "
                         "'mrnav network' has its flow already")
    if args.path is not None:
        raise MRNavError("--path chooses one path of a centerline for 'plan'; routes searches "
                         "the network for its own")
    if args.flow_direction == "against":
        raise MRNavError("--flow-direction: the network's flow gives each branch its own "
                         "direction along a route; leave it out")
    if not (math.isfinite(args.target_radius) and args.target_radius >= 0.0):
        raise MRNavError("--target-radius must be a number of mm, not negative (got %s)"
                         % args.target_radius)
    if not 1 <= args.k <= 100:
        raise MRNavError("--k must be a whole number from 1 to 100 (got %s)" % args.k)
    if getattr(args, "np", 1) > 1:
        raise MRNavError("--np: routes plans its routes one after another here")


def _lps(point, args):
    x, y, z = point
    return (-x, -y, z) if args.ras else (x, y, z)


def _open_network(args):
    """(the network's proxy, its data) from --network or --centerline."""
    from paraview import servermanager

    simple = load_plugin()
    if not args.network:
        from .network import check_network_values, open_network

        check_network_values(args)
        return open_network(args)
    path = args.network
    if not os.path.isfile(path):
        raise MRNavError("network '%s' does not exist" % path)
    if not path.lower().endswith(".vtp"):
        raise MRNavError("network '%s': not a .vtp file ('mrnav network' writes one)" % path)
    reader = simple.XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    if data is None or data.GetNumberOfCells() == 0:
        raise MRNavError("network '%s' could not be read, or has no branches" % path)
    missing = [name for name, arrays in (("FlowRate", data.GetCellData()),
                                         ("MaximumInscribedSphereRadius", data.GetPointData()),
                                         ("InletFlowRate", data.GetFieldData()))
               if arrays.GetArray(name) is None]
    if missing:
        raise MRNavError("network '%s' has no %s: it is not 'mrnav network' output (build one "
                         "with it, or give the centerline with --centerline)"
                         % (path, " or ".join(missing)))
    return reader, data


def _search(network, args):
    """MRNav Vessel Routes on the network: its output."""
    from paraview import servermanager

    simple = load_plugin()
    source = _lps(parse_point(args.source, "--source"), args)
    target = _lps(parse_point(args.target, "--target"), args)
    routes = simple.MRNavVesselRoutes(
        Input=network, NumberOfRoutes=args.k, TargetRadius=args.target_radius,
        Preset=defaults.label(defaults.ROUTES, "Preset", args.preset),
        SphereRadius=args.sphere_radius, Magnetisation=args.magnetisation,
        SphereDensity=args.sphere_density, MaximumGradient=args.gmax,
        Gravity=defaults.label(defaults.ROUTES, "Gravity", "off" if args.no_gravity else "preset"),
        GravityDirection=(0.0, 0.0, 0.0) if args.gravity_direction is None
        else parse_point(args.gravity_direction, "--gravity-direction"),
        PatientPosition=defaults.label(defaults.ROUTES, "PatientPosition",
                                       args.patient_position.upper()))
    # After the proxy is made: its input's bounds give the points' defaults.
    routes.SourcePoint, routes.TargetPoint = source, target
    quiet_vtk_errors()
    routes.UpdatePipeline()
    routes.UpdatePropertyInformation()
    message = routes.GetProperty("LastErrorMessage").GetData()
    if message:
        raise MRNavError("routes: %s" % message)
    return servermanager.Fetch(routes)


def _route_polydata(routes, cell):
    """Route `cell` of the routes' output as a polydata of its own."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    ids = routes.GetCell(cell).GetPointIds()
    points, line = vtkPoints(), vtkCellArray()
    points.SetDataTypeToDouble()
    arrays = []
    for name in ("MaximumInscribedSphereRadius", "Abscissas", "FlowShare"):
        array = vtkDoubleArray()
        array.SetName(name)
        arrays.append((routes.GetPointData().GetArray(name), array))
    line.InsertNextCell(ids.GetNumberOfIds())
    for k in range(ids.GetNumberOfIds()):
        p = [0.0, 0.0, 0.0]
        routes.GetPoint(ids.GetId(k), p)
        line.InsertCellPoint(points.InsertNextPoint(p))
        for source, target in arrays:
            target.InsertNextValue(source.GetValue(ids.GetId(k)))
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(line)
    for _, array in arrays:
        data.GetPointData().AddArray(array)
    return data


def _write_vtp(data, path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.SetDataModeToAscii()  # small, and readable on every expat
    if not writer.Write():
        raise MRNavError("could not write '%s'" % path)


def _measures(routes, cell):
    cells, field = routes.GetCellData(), routes.GetFieldData()
    value = lambda name: cells.GetArray(name).GetValue(cell)  # noqa: E731
    junctions = json.loads(field.GetAbstractArray("RouteJunctions").GetValue(cell))
    return {
        "branches": [int(b) for b in
                     field.GetAbstractArray("RouteBranches").GetValue(cell).split()],
        "length_mm": value("Length"),
        "min_clearance_mm": value("MinClearance"),
        "max_curvature_per_mm": value("MaxCurvature"),
        "against_flow_mm": value("AgainstFlowLength"),
        "max_required_mT_per_m": value("MaxRequiredGradient"),
        "worst_junction_margin_mT_per_m": value("WorstJunctionMargin"),
        "cost_mm": value("Cost"),
        "target_mm": list(cells.GetArray("RouteTarget").GetTuple3(cell)),
        "junctions": junctions,
    }


def _bifurcation_cues(junctions, gmax):
    """A cue per junction the scanner cannot steer into (kind bifurcation)."""
    cues = []
    for j in junctions:
        if j["steerable"]:
            continue
        x, y, z = j["point_mm"]
        cues.append({
            "kind": "bifurcation", "severity": "error", "point_mm": j["point_mm"],
            "angle_deg": j["angle_deg"], "away_share": j["away_share"],
            "lateral_mT_per_m": j["lateral_mT_per_m"], "required_mT_per_m": j["required_mT_per_m"],
            "margin_mT_per_m": j["margin_mT_per_m"],
            "message": "the junction at %.1f,%.1f,%.1f mm cannot be steered: entering the "
                       "chosen branch (%.0f deg turn) against the %.0f %% of the blood turning "
                       "away needs a %.1f mT/m push across the lumen while the sphere is held "
                       "at its speed, %.1f mT/m on one axis in all, over G_max %g mT/m by "
                       "%.1f mT/m"
                       % (x, y, z, j["angle_deg"], 100.0 * j["away_share"],
                          j["lateral_mT_per_m"], j["required_mT_per_m"], gmax,
                          -j["margin_mT_per_m"])})
    return cues


def _judge(folder, report, measures, gmax, override=False):
    """The route's verdict: the plan's, made unsafe by a junction the
    scanner cannot steer; report.json and gradients.seq in `folder` follow
    it, so that 'mrnav navigate --plan' refuses such a route too (unless
    `override`: --override-safety keeps what the plan wrote)."""
    cues = _bifurcation_cues(measures["junctions"], gmax)
    verdict = report.get("verdict", "safe" if report.get("feasible") else "unsafe")
    report["route"] = dict(measures)
    if cues:
        verdict = "unsafe"
        report["feasible"] = False
        report["verdict"] = "unsafe"
        report.setdefault("cues", []).extend(cues)
        report.setdefault("unsafe_reasons", []).extend(c["message"] for c in cues)
        stale = os.path.join(folder, "gradients.seq")
        if os.path.exists(stale) and not override:
            os.remove(stale)
    with open(os.path.join(folder, "report.json"), "w") as stream:
        json.dump(report, stream, indent=2)
    robust = report.get("robust") or {}
    return verdict, robust.get("success_probability"), cues


def _clear_old_routes(out):
    """route-N folders of an earlier run (a report.json in each) go: the
    folders in DIR are this run's routes."""
    for name in os.listdir(out):
        path = os.path.join(out, name)
        if name.startswith("route-") and name[6:].isdigit() and os.path.isdir(path) \
                and os.path.exists(os.path.join(path, "report.json")):
            shutil.rmtree(path)


def run_routes(args):
    from .files import write_polydata
    from .plan import check_output_folder, check_plan_values

    _check_routes_values(args)
    check_plan_values(args)
    check_output_folder(args.out)
    network, data = _open_network(args)
    if not args.network:
        from .network import say_network_summary

        say_network_summary(data, args, "mrnav routes")
    routes = _search(network, args)
    count = routes.GetNumberOfCells()
    if args.target_radius > 0.0:
        ends = {tuple(routes.GetCellData().GetArray("RouteTarget").GetTuple3(c))
                for c in range(count)}
        say("mrnav routes: %d route%s from the source to %d end%s within %g mm of the target "
            "(at most --k %d)" % (count, "" if count == 1 else "s", len(ends),
                                  "" if len(ends) == 1 else "s", args.target_radius, args.k))
    else:
        say("mrnav routes: %d route%s from the source to the target (at most --k %d)"
            % (count, "" if count == 1 else "s", args.k))

    out = args.out
    os.makedirs(out, exist_ok=True)
    scratch = tempfile.mkdtemp(prefix=".routes-", dir=out)
    rows = []
    try:
        for cell in range(count):
            measures = _measures(routes, cell)
            folder = os.path.join(scratch, "candidate-%d" % (cell + 1))
            os.makedirs(folder)
            route_file = os.path.join(folder, "route.vtp")
            _write_vtp(_route_polydata(routes, cell), route_file)
            progress("mrnav routes: planning route %d of %d (branches %s, %.1f mm) ..."
                     % (cell + 1, count, " ".join(map(str, measures["branches"])),
                        measures["length_mm"]))
            plan_args = copy.copy(args)
            plan_args.centerline, plan_args.image, plan_args.surface = route_file, None, None
            plan_args.target, plan_args.path, plan_args.ras = None, None, False
            plan_args.unit_scale = 1.0
            plan_args.out = folder
            try:
                report = run_plan(plan_args)
            except MRNavError as error:
                # A route the chain refuses (a corridor closed at the start,
                # say) is an unsafe route, not the end of the search.
                report = {"feasible": False, "verdict": "unsafe", "cues": [],
                          "unsafe_reasons": [str(error)]}
            verdict, probability, cues = _judge(folder, report, measures, args.gmax,
                                                args.override_safety)
            rows.append(dict(measures, verdict=verdict, success_probability=probability,
                             search_rank=cell + 1, candidate=folder, cues=cues,
                             unsafe_reasons=report.get("unsafe_reasons", [])))
        rows.sort(key=lambda r: (VERDICT_ORDER[r["verdict"]], r["cost_mm"]))
        ranks = routes.GetCellData().GetArray("RouteRank")
        for rank, row in enumerate(rows, 1):
            row["rank"] = rank
            row["folder"] = "route-%d" % rank
            ranks.SetValue(row["search_rank"] - 1, rank)
        # Everything is made in the scratch folder; only then does it replace
        # what an earlier run left in DIR.
        _write_tables(rows, args, routes, os.path.join(scratch, "routes"))
        write_polydata(network, os.path.join(scratch, "network.vtp"))
        _write_vtp(routes, os.path.join(scratch, "routes.vtp"))
        from .network_picture import render_routes

        render_routes(data, routes, rows, os.path.join(scratch, "routes.png"))
        _clear_old_routes(out)
        for row in rows:
            final = os.path.join(out, row["folder"])
            os.replace(row.pop("candidate"), final)
            _relocate_report(final)
        for name in ("routes.csv", "routes.json", "network.vtp", "routes.vtp", "routes.png"):
            os.replace(os.path.join(scratch, name), os.path.join(out, name))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    _say_table(rows, args)
    say("mrnav routes: wrote %s" % out)
    return rows


def _relocate_report(folder):
    """report.json names the route file where it now lies."""
    path = os.path.join(folder, "report.json")
    with open(path) as stream:
        report = json.load(stream)
    route_file = os.path.abspath(os.path.join(folder, "route.vtp"))
    inputs = report.get("inputs")
    if isinstance(inputs, dict):
        inputs["centerline"] = route_file
        if isinstance(inputs.get("plan_options"), dict):
            inputs["plan_options"]["centerline"] = route_file
            inputs["plan_options"]["out"] = os.path.abspath(folder)
    with open(path, "w") as stream:
        json.dump(report, stream, indent=2)


def _write_tables(rows, args, routes, stem):
    with open(stem + ".csv", "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(CSV_COLUMNS)
        for r in rows:
            writer.writerow([
                r["rank"], " ".join(map(str, r["branches"])), "%.3f" % r["length_mm"],
                "%.4f" % r["min_clearance_mm"], "%.5f" % r["max_curvature_per_mm"],
                "%.3f" % r["against_flow_mm"], "%.3f" % r["max_required_mT_per_m"],
                ";".join("%.3f" % j["margin_mT_per_m"] for j in r["junctions"]), r["verdict"],
                "" if r["success_probability"] is None else "%.4f" % r["success_probability"],
                "%.3f" % r["cost_mm"], r["folder"]])
    field = routes.GetFieldData()
    record = {
        "source_mm": list(field.GetArray("SourceNode").GetTuple3(0)),
        "target_mm": list(field.GetArray("TargetNode").GetTuple3(0)),
        "target_radius_mm": args.target_radius,
        "inlet_flow_ml_per_s": args.flow_rate,
        "network_inlet_flow_ml_per_s": field.GetArray("InletFlowRate").GetValue(0),
        "gmax_mT_per_m": args.gmax,
        "ensemble": args.ensemble,
        "routes": [{key: r[key] for key in r if key not in ("search_rank", "candidate")}
                   for r in rows],
    }
    with open(stem + ".json", "w") as stream:
        json.dump(record, stream, indent=2)


def _say_table(rows, args):
    say("mrnav routes:   rank  verdict   success  length mm  clearance mm  against mm  "
        "needs mT/m  worst junction margin mT/m  branches")
    for r in rows:
        p = r["success_probability"]
        margins = [j["margin_mT_per_m"] for j in r["junctions"]]
        say("mrnav routes:   %4d  %-8s  %7s  %9.1f  %12.2f  %10.1f  %10.1f  %26s  %s"
            % (r["rank"], r["verdict"], "-" if p is None else "%.0f %%" % (100.0 * p),
               r["length_mm"], r["min_clearance_mm"], r["against_flow_mm"],
               r["max_required_mT_per_m"], "%.1f" % min(margins) if margins else "-",
               " ".join(map(str, r["branches"]))))
        if args.target_radius > 0.0:
            say("mrnav routes:         ends at %.1f,%.1f,%.1f mm" % tuple(r["target_mm"]))
        for cue in r["cues"]:
            say("mrnav routes:         %s" % cue["message"])
    best = rows[0]
    say("mrnav routes: best route %s (%s): %s/" % (best["rank"], best["verdict"],
                                                    os.path.join(args.out, best["folder"])))
