"""``mrnav network``: the whole vessel network of a centerline file (VMTK's
network extraction, centerlines or branch extraction, SimVascular's segment
trees, MRNav's own), one branch per vessel between junctions, with the mean
flow in every branch (Murray's law or a Poiseuille network solve), as a .vtp
ready for route planning."""

import math
import os

from . import defaults
from .centerline import parse_point
from .pipeline import check_centerline
from .plan import (CENTERLINE_READERS, centerline_frame, centimetre_tool)
from .plugin import MRNavError, load_plugin, quiet_vtk_errors, say


# A traced path's point that its wall does not enclose (a vessel thinner than
# the image resolves, at a slab's edge) has no radius: given this, far below
# any sphere's room, so that the branch carries its share of the flow.
TRACED_MINIMUM_RADIUS_MM = 0.1


def add_flow_split_arguments(sub, when=""):
    """--flow-split, --resistances and --merge-tolerance, as `network` and
    `routes` take them (`when`: what they need, said in their help)."""
    sub.add_argument("--flow-split", choices=defaults.names(defaults.NETWORK, "FlowSplit"),
                     help=when + "murray: daughters share a junction's flow as r^3 (trees); "
                          "poiseuille: a resistance network, outlets at one pressure, loops "
                          "included (default %(default)s)")
    sub.add_argument("--resistances", metavar="FILE.csv",
                     help="with --flow-split poiseuille: outlet resistances, a CSV with columns "
                          "x_mm, y_mm, z_mm (the outlet, in the file's frame) and "
                          "resistance_Pa_s_per_m3; other outlets at the common pressure")
    sub.add_argument("--merge-tolerance", type=float, metavar="MM",
                     help=when + "polyline ends closer than this are one junction (default "
                          "%(default)s mm)")


def add_network_arguments(sub):
    sub.add_argument("--centerline", metavar="FILE",
                     help="centerline network (.vtp or legacy .vtk) with "
                          "MaximumInscribedSphereRadius: VMTK's network extraction (junctions "
                          "merged within --merge-tolerance), vmtkcenterlines' paths, their "
                          "tracts from vmtkbranchextractor (CenterlineIds, TractIds), "
                          "SimVascular's segment tree, polylines branching off one another, or "
                          "a TubeTK vessel tree (.tre)")
    sub.add_argument("--image", metavar="PATH",
                     help="or an MR angiogram: the centerline is traced from --source to every "
                          "end of its lumen (spurs shorter than three lumen radii pruned)")
    sub.add_argument("--surface", metavar="FILE",
                     help="or a lumen surface (.vtp, .stl, .vtk), open or closed, traced the "
                          "same way (--unit-scale for one not in mm)")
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
    add_flow_split_arguments(sub)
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


RESISTANCE_COLUMNS = ("x_mm", "y_mm", "z_mm", "resistance_Pa_s_per_m3")


def read_resistances(args):
    """--resistances as the filter's "x y z R ..." text ("" without)."""
    path = getattr(args, "resistances", None)
    if not path:
        return ""
    if args.flow_split != "poiseuille":
        raise MRNavError("--resistances '%s': outlet resistances are for --flow-split "
                         "poiseuille (Murray's law has no pressures)" % path)
    import csv

    try:
        with open(path, newline="") as stream:
            rows = list(csv.DictReader(stream))
    except OSError as error:
        raise MRNavError("--resistances '%s' cannot be read (%s)"
                         % (path, error.strerror or error))
    if not rows or any(c not in rows[0] for c in RESISTANCE_COLUMNS):
        raise MRNavError("--resistances '%s': needs a header with %s and a row per outlet"
                         % (path, ", ".join(RESISTANCE_COLUMNS)))
    numbers = []
    for n, row in enumerate(rows, 2):
        try:
            values = [float(row[c]) for c in RESISTANCE_COLUMNS]
        except (TypeError, ValueError):
            raise MRNavError("--resistances '%s', line %d: %s must be numbers"
                             % (path, n, ", ".join(RESISTANCE_COLUMNS)))
        if not all(math.isfinite(v) for v in values) or values[3] <= 0:
            raise MRNavError("--resistances '%s', line %d: finite numbers and a positive "
                             "resistance are needed" % (path, n))
        numbers.extend(values)
    return " ".join(repr(v) for v in numbers)


def _traced_centerline(args):
    """The centerline from --source to every end of the lumen of --image or
    --surface (MRNav Vessel Centerline's Find Ends), in LPS mm."""
    from paraview import servermanager

    from .centerline import extract_centerline, open_image, open_surface
    from .plugin import progress

    x, y, z = parse_point(args.source, "--source")
    source = [-x, -y, z] if args.ras else [x, y, z]
    scale = 1.0 if args.unit_scale is None else args.unit_scale
    data = open_image(args.image) if args.image else open_surface(args.surface)
    progress("mrnav network: tracing the lumen from the source to every end ...")
    centerline = extract_centerline(data, source, [], unit_scale=scale, find_ends=True)
    field = servermanager.Fetch(centerline).GetFieldData()
    ends = int(field.GetArray("FoundEnds").GetValue(0))
    behind = int(field.GetArray("EndsBehindSource").GetValue(0))
    loops = int(field.GetArray("LoopsClosed").GetValue(0))
    say("mrnav network: %d lumen ends found from the source%s%s%s" % (
        ends - loops, " (the search stopped at its maximum)"
        if field.GetArray("EndsTruncated").GetValue(0) else "",
        "; %d loop%s closed where two traced ways meet" % (loops, "" if loops == 1 else "s")
        if loops else "",
        "; %d behind it (the vessel's stub upstream of the seed) left out" % behind
        if behind else ""))
    return centerline, source


def open_network(args):
    """MRNav Vessel Network, its inlet the end nearest args.source: on the
    centerline file args.centerline, or on the paths traced to every end of
    args.image's or args.surface's lumen: (the proxy, its output). Sets
    args.ras to the frame the file records."""
    from paraview import servermanager

    given = [o for o, v in (("--centerline", args.centerline), ("--image", args.image),
                            ("--surface", getattr(args, "surface", None))) if v]
    if len(given) != 1:
        raise MRNavError("give one of --centerline, --image and --surface%s"
                         % (", not " + " and ".join(given) if given else ""))
    scale = 1.0 if args.unit_scale is None else args.unit_scale
    if args.image or args.surface:
        centerline, source = _traced_centerline(args)
        # The traced paths start at the source: its end is the inlet, however
        # small the lumen's radius at the seed.
        return _network_of(args, centerline, source, 1.0, False, "the traced centerline",
                           minimum_radius=TRACED_MINIMUM_RADIUS_MM, source_tolerance=0.0)
    source = parse_point(args.source, "--source")
    path = args.centerline
    if not os.path.isfile(path):
        raise MRNavError("centerline '%s' does not exist" % path)
    kind, file_property = CENTERLINE_READERS.get(os.path.splitext(path)[1].lower(), (None, None))
    if kind is None:
        raise MRNavError("centerline '%s': not a .vtp, legacy .vtk or TubeTK .tre file" % path)
    simple = load_plugin()
    reader = getattr(simple, kind)(**{file_property: [path]})
    quiet_vtk_errors()  # a reader's own message is said once, below
    reader.UpdatePipeline()
    if reader.GetProperty("LastErrorMessage") is not None:
        reader.UpdatePropertyInformation()
        message = reader.GetProperty("LastErrorMessage").GetData()
        if message:
            raise MRNavError("centerline %s" % message)
    data = servermanager.Fetch(reader)
    if data is None or data.GetNumberOfPoints() < 2:
        raise MRNavError("centerline '%s' could not be read, or has fewer than two points" % path)
    check_centerline(data, path)
    args.ras = centerline_frame(data, path, args.ras)
    if args.unit_scale is None and centimetre_tool(data):
        raise MRNavError("centerline '%s' carries %s, whose unit is cm: give --unit-scale 10 "
                         "(or 1 if it is in mm)" % (path, centimetre_tool(data)))
    return _network_of(args, reader, source, scale, args.ras, "centerline '%s'" % path)


def _network_of(args, centerline, source, scale, ras, what, minimum_radius=0.0,
                source_tolerance=None):
    """MRNav Vessel Network on the proxy `centerline`: (proxy, output)."""
    from paraview import servermanager

    simple = load_plugin()
    network = simple.MRNavVesselNetwork(
        Input=centerline, UnitScale=scale, InputIsRAS=1 if ras else 0,
        MinimumRadius=minimum_radius,
        MergeTolerance=args.merge_tolerance, SourcePoint=source, InletFlowRate=args.flow_rate,
        FlowSplit=defaults.label(defaults.NETWORK, "FlowSplit", args.flow_split),
        OutletResistances=read_resistances(args))
    if source_tolerance is not None:
        network.SourceTolerance = source_tolerance
    quiet_vtk_errors()  # the filter's refusal is said once, below
    network.UpdatePipeline()
    network.UpdatePropertyInformation()
    message = network.GetProperty("LastErrorMessage").GetData()
    if message:
        if "loop" in message and args.flow_split == "murray":
            message += " (--flow-split poiseuille)"
        raise MRNavError("%s: %s" % (what, message))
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
