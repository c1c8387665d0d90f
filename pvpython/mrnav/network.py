"""``mrnav network``: the whole vessel network of a centerline file (VMTK's
network extraction, SimVascular's segment trees, MRNav's own), one branch
per vessel between junctions, with the mean flow in every branch (Murray's
law or a Poiseuille network solve), as a .vtp ready for route planning."""

import math
import os

from . import defaults
from .centerline import parse_point
from .pipeline import check_centerline
from .plan import (CENTERLINE_READERS, centerline_frame, centimetre_tool)
from .plugin import MRNavError, load_plugin, quiet_vtk_errors, say


def add_network_arguments(sub):
    sub.add_argument("--centerline", required=True, metavar="FILE",
                     help="(required) centerline network (.vtp or legacy .vtk) with "
                          "MaximumInscribedSphereRadius: VMTK's network extraction (junctions "
                          "merged within --merge-tolerance), SimVascular's segment tree, or "
                          "polylines branching off one another")
    sub.add_argument("--source", required=True, metavar="X,Y,Z",
                     help="(required) injection site, patient LPS mm (RAS with --ras): the "
                          "network end nearest it is the inlet")
    sub.add_argument("--ras", action="store_true",
                     help="the file and --source are in RAS (VMTK, 3D Slicer) (default: LPS, "
                          "or the frame the file records)")
    sub.add_argument("--unit-scale", type=float, metavar="S",
                     help="the file's coordinates and radii times S are mm (10 for cm) "
                          "(default 1)")
    sub.add_argument("--flow-rate", type=float, metavar="ML_PER_S",
                     help="mean flow entering at the inlet (default %(default)s ml/s)")
    sub.add_argument("--flow-split", choices=defaults.names(defaults.NETWORK, "FlowSplit"),
                     help="murray: daughters share a junction's flow as r^3 (trees); "
                          "poiseuille: a resistance network, outlets at one pressure, loops "
                          "included (default %(default)s)")
    sub.add_argument("--merge-tolerance", type=float, metavar="MM",
                     help="polyline ends closer than this are one junction (default "
                          "%(default)s mm)")
    sub.add_argument("--picture", metavar="FILE.png",
                     help="also draw the network: each branch the tube of its lumen radius, "
                          "coloured by its share of the inlet's flow and labelled with it")
    sub.add_argument("--out", required=True, metavar="FILE.vtp",
                     help="(required) the network: one cell per branch, junction points "
                          "shared, BranchId, ParentBranchId, Length, MeanRadius, FlowRate")


def check_network_values(args):
    """The network's own options, checked before any work."""
    if not (math.isfinite(args.flow_rate) and args.flow_rate >= 0):
        raise MRNavError("--flow-rate must be a number of ml/s, not negative (got %s)"
                         % args.flow_rate)
    if not (math.isfinite(args.merge_tolerance) and args.merge_tolerance > 0):
        raise MRNavError("--merge-tolerance must be a positive number of mm (got %s)"
                         % args.merge_tolerance)
    scale = 1.0 if args.unit_scale is None else args.unit_scale
    if not (math.isfinite(scale) and scale > 0):
        raise MRNavError("--unit-scale must be a positive number (got %s)" % scale)


def open_network(args):
    """MRNav Vessel Network on the centerline file args.centerline, its
    inlet the end nearest args.source: (the proxy, its output). Sets
    args.ras to the frame the file records."""
    from paraview import servermanager

    scale = 1.0 if args.unit_scale is None else args.unit_scale
    source = parse_point(args.source, "--source")
    path = args.centerline
    if not os.path.isfile(path):
        raise MRNavError("centerline '%s' does not exist" % path)
    kind, file_property = CENTERLINE_READERS.get(os.path.splitext(path)[1].lower(), (None, None))
    if kind is None:
        raise MRNavError("centerline '%s': not a .vtp or legacy .vtk file" % path)
    simple = load_plugin()
    reader = getattr(simple, kind)(**{file_property: [path]})
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    if data is None or data.GetNumberOfPoints() < 2:
        raise MRNavError("centerline '%s' could not be read, or has fewer than two points" % path)
    check_centerline(data, path)
    args.ras = centerline_frame(data, path, args.ras)
    if args.unit_scale is None and centimetre_tool(data):
        raise MRNavError("centerline '%s' carries %s, whose unit is cm: give --unit-scale 10 "
                         "(or 1 if it is in mm)" % (path, centimetre_tool(data)))
    network = simple.MRNavVesselNetwork(
        Input=reader, UnitScale=scale, InputIsRAS=1 if args.ras else 0,
        MergeTolerance=args.merge_tolerance, SourcePoint=source, InletFlowRate=args.flow_rate,
        FlowSplit=defaults.label(defaults.NETWORK, "FlowSplit", args.flow_split))
    quiet_vtk_errors()  # the filter's refusal is said once, below
    network.UpdatePipeline()
    network.UpdatePropertyInformation()
    message = network.GetProperty("LastErrorMessage").GetData()
    if message:
        if "loop" in message and args.flow_split == "murray":
            message += " (--flow-split poiseuille)"
        raise MRNavError("centerline '%s': %s" % (path, message))
    return network, servermanager.Fetch(network)


def run_network(args):
    from .files import write_polydata

    if not args.out.lower().endswith(".vtp"):
        raise MRNavError("--out '%s': the network is written as a .vtp file" % args.out)
    if args.picture and not args.picture.lower().endswith(".png"):
        raise MRNavError("--picture '%s': the picture is written as a .png file" % args.picture)
    check_network_values(args)
    network, result = open_network(args)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    write_polydata(network, args.out)
    say_network_summary(result, args, "mrnav network")
    say("mrnav network: wrote %s" % args.out)
    if args.picture:
        from .network_picture import render_network

        os.makedirs(os.path.dirname(os.path.abspath(args.picture)), exist_ok=True)
        render_network(result, args.picture, args.flow_rate)
        say("mrnav network: wrote %s" % args.picture)


def say_network_summary(result, args, command):
    """The network's branches, one line each, prefixed by `command`."""
    cells, field = result.GetCellData(), result.GetFieldData()
    count = result.GetNumberOfCells()
    length, radius = cells.GetArray("Length"), cells.GetArray("MeanRadius")
    flow, parent = cells.GetArray("FlowRate"), cells.GetArray("ParentBranchId")
    junctions = field.GetArray("NumberOfJunctions").GetValue(0)
    say("%s: %d branches, %d junction%s, %d ends, %d loop%s; %.1f mm of vessel"
        % (command, count, junctions, "" if junctions == 1 else "s",
           field.GetArray("NumberOfEnds").GetValue(0), field.GetArray("Loops").GetValue(0),
           "" if field.GetArray("Loops").GetValue(0) == 1 else "s",
           sum(length.GetValue(n) for n in range(count))))
    say("%s: %g ml/s at the inlet split by %s" % (
        command, args.flow_rate, "Murray's law" if args.flow_split == "murray"
        else "a Poiseuille network"))
    say("%s:   branch  parent  length mm  mean radius mm  flow ml/s" % command)
    for n in range(count):
        say("%s:   %6d  %6d  %9.1f  %14.2f  %9.3f"
            % (command, n, parent.GetValue(n), length.GetValue(n), radius.GetValue(n),
               flow.GetValue(n)))
