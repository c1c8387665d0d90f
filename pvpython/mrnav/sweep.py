"""``mrnav sweep``: the plan over a grid of parameter values, with Monte Carlo
members (tracking-noise seeds) per grid point, serially or on MPI ranks.

The grid is the product of the --param lists, in the order given (the last
one varies fastest); each grid point has --members members with seeds
--seed, --seed + 1, ... Member k runs on rank k mod N. Each rank builds the
pipeline once and runs its members one after another through it. In pvbatch's
symmetric mode every rank runs this script. Each member runs on the rank's
own VTK objects and never asks ParaView to gather data across ranks, so the
ranks need not run in step. One collective at the end brings the rows to
rank 0, which writes sweep.csv in member order. The file is therefore the
same whatever N is.
"""

import argparse
import copy
import csv
import itertools
import os
import subprocess
import tempfile
import time

from .mpi_ranks import (gather_rows, global_controller, mpirun_command, rank_and_size,
                        read_whole_centerline, threads_per_rank)
from .pipeline import FlowFiles, PlanPipeline
from .plan import add_plan_arguments, check_plan_values, open_centerline, plan_parser
from .plugin import (MRNavError, child_environment, load_plugin, progress, quiet_vtk_errors,
                     say)

# Plan options a sweep may vary (NAME is the option without its dashes).
# Seeds are the members' business; the inputs and the output stay fixed.
SWEEPABLE = ["preset", "flow", "flow-direction", "flow-rate", "heart-rate", "flow-period", "tp",
             "update-period",
             "sphere-radius", "gmax",
             "slew", "drag", "wall-effect", "tracking-noise", "tracking-latency",
             "patient-position", "gravity-direction", "start-offset", "b0", "duty-cycle",
             "interleave-period", "min-imaging-fraction", "gradient-nonlinearity", "isocentre",
             "wall-friction", "blood-model",
             "magnetisation", "sphere-density", "blood-viscosity", "gains", "curvature-width",
             "rms-fraction", "rms-window", "tracking-filter", "kalman-process-noise",
             "kalman-measurement-noise", "kalman-force-uncertainty"]
# Options whose value is X,Y,Z: their values are separated by ';', or else
# the numbers are taken three at a time (start-offset=0,0,0,0,0,1).
VECTOR_PARAMS = ("gravity-direction", "start-offset", "isocentre")
RESULTS = ["feasible", "reached_target", "max_deviation_mm", "max_norm_mT_per_m",
           "pns_max_percent", "transit_time_s", "corridor_violations", "termination", "verdict",
           "success_probability", "error"]
PROGRESS_EVERY_S = 5.0


def add_sweep_arguments(sub):
    add_plan_arguments(sub)
    sub.add_argument("--param", action="append", required=True, metavar="NAME=V1,V2,...",
                     help="(required) a plan option to vary (%s); repeat for a grid; X,Y,Z values "
                          "(%s) as X,Y,Z;X,Y,Z or six numbers" % (", ".join(SWEEPABLE),
                                                                  ", ".join(VECTOR_PARAMS)))
    sub.add_argument("--members", type=int, default=1, metavar="N",
                     help="Monte Carlo members per grid point: tracking-noise seeds "
                          "--seed, --seed + 1, ... (default 1)")
    sub.add_argument("--np", type=int, default=1, metavar="N",
                     help="MPI ranks (mpirun pvbatch) (default 1: this process)")


def sweep_members(args, argv):
    """[(grid values, namespace of plan options)] in member order, every
    value checked as plan checks it. `argv` holds the fixed plan options as
    given; each swept value is appended to it and parsed again, so a later
    value wins and goes through the plan options' own types and choices."""
    names, lists = [], []
    for spec in args.param:
        name, _, values = spec.partition("=")
        name = name.strip().lstrip("-")
        if name not in SWEEPABLE:
            raise MRNavError("--param %s: not a plan option a sweep can vary (one of %s)"
                             % (name or spec, ", ".join(SWEEPABLE)))
        if name in names:
            raise MRNavError("--param %s is given twice" % name)
        if name in VECTOR_PARAMS:
            items = _vector_values(name, values)
        else:
            items = [v.strip() for v in values.split(",") if v.strip()]
        if not items:
            raise MRNavError("--param %s has no values (NAME=V1,V2,...)" % name)
        names.append(name)
        lists.append(items)
    if args.members < 1:
        raise MRNavError("--members must be at least 1")
    parser = plan_parser("mrnav sweep")
    grid = []
    for values in itertools.product(*lists):
        # "--name=value": a value may start with a minus sign.
        extra = ["--%s=%s" % pair for pair in zip(names, values)]
        where = ", ".join("%s=%s" % pair for pair in zip(names, values))
        try:
            plan = parser.parse_args(argv + extra)
            check_plan_values(plan)
        except (argparse.ArgumentError, SystemExit, MRNavError) as error:
            raise MRNavError("--param %s: %s" % (where, error))
        grid.append((values, plan))
    members = []
    for values, plan in grid:
        for m in range(args.members):
            member = copy.copy(plan)
            member.seed = plan.seed + m
            members.append((values, member))
    return names, members


def _vector_values(name, values):
    """The X,Y,Z values of a vector option's --param list: separated by ';',
    or, with none, its numbers three at a time."""
    if ";" in values:
        return [v.strip() for v in values.split(";") if v.strip()]
    numbers = [v.strip() for v in values.split(",") if v.strip()]
    if len(numbers) % 3:
        raise MRNavError("--param %s: %d numbers, not X,Y,Z triples (give X,Y,Z,X,Y,Z,... "
                         "or X,Y,Z;X,Y,Z;...)" % (name, len(numbers)))
    return [",".join(numbers[n:n + 3]) for n in range(0, len(numbers), 3)]


def _field_number(field, name):
    array = field.GetArray(name)
    if array is None:
        raise MRNavError("internal: the waveform's field data lacks %s" % name)
    return array.GetValue(0)


class MemberRunner:
    """The plan's pipeline, built once and re-run for each member."""

    def __init__(self, args, on_ranks):
        simple = load_plugin()
        flow_files = FlowFiles(whole=on_ranks)
        if on_ranks:
            # ./mrnav sweep --np N has put the path into a .vtp already.
            if not args.centerline:
                raise MRNavError("on MPI ranks the sweep reads a --centerline FILE.vtp; "
                                 "'./mrnav sweep --np N' extracts it from --image first")
            self.path = read_whole_centerline(args.centerline)
            centerline = simple.PVTrivialProducer()
            centerline.GetClientSideObject().SetOutput(self.path)
        else:
            centerline, _, _ = open_centerline(args)
        quiet_vtk_errors()
        self.pipeline = PlanPipeline(centerline, flow_files)
        self.on_ranks = on_ranks

    def run(self, plan):
        self.pipeline.configure(plan)
        if self.on_ranks:
            self.pipeline.simulator.EnsembleThreads = threads_per_rank()
        field = self.pipeline.run_locally(plan)
        feasible = _field_number(field, "Feasible") > 0.5
        # Under model error (--ensemble N) the ensemble's verdict and share
        # of members that succeed; otherwise the nominal verdict alone.
        robust = field.GetAbstractArray("RobustVerdict")
        return {"feasible": int(feasible),
                "reached_target": int(_field_number(field, "ReachedTarget") > 0.5),
                "max_deviation_mm": _field_number(field, "MaxDeviation"),
                "max_norm_mT_per_m": _field_number(field, "MaxGradientNorm"),
                "pns_max_percent": _field_number(field, "PnsPercentTotal"),
                "transit_time_s": _field_number(field, "TransitTime"),
                "corridor_violations": int(_field_number(field, "CorridorViolations")),
                "termination": field.GetAbstractArray("Termination").GetValue(0),
                "verdict": robust.GetValue(0) if robust is not None
                else ("safe" if feasible else "unsafe"),
                "success_probability": _field_number(field, "RobustSuccessProbability")
                if robust is not None else None,
                "error": ""}


def _failed_member(message):
    """The row of a member that could not run (e.g. a sphere too large for
    the vessel: the corridor is closed at the start) — a result of the
    sweep, not a reason to stop it."""
    return {"feasible": 0, "reached_target": 0, "max_deviation_mm": None,
            "max_norm_mT_per_m": None, "pns_max_percent": None, "transit_time_s": None,
            "corridor_violations": None, "termination": "not-run", "verdict": "unsafe",
            "success_probability": None, "error": message}


def _format(value):
    if value is None or value != value:
        return ""
    if isinstance(value, float):
        return "%.9g" % value
    return str(value)


def _write_sweep_csv(path, names, members, rows):
    directory = os.path.dirname(os.path.abspath(path))
    handle, partial = tempfile.mkstemp(prefix=".partial-", suffix=".csv", dir=directory)
    try:
        with os.fdopen(handle, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["member"] + names + ["seed"] + RESULTS)
            for index, (values, plan) in enumerate(members):
                writer.writerow([index] + list(values) + [plan.seed] +
                                [_format(rows[index][name]) for name in RESULTS])
        os.replace(partial, path)
    finally:
        if os.path.exists(partial):
            os.remove(partial)


def _without(argv, options, flags=()):
    """argv without `options` and their values ('--opt V' or '--opt=V'), and
    without the value-less `flags`."""
    kept, n = [], 0
    while n < len(argv):
        option = argv[n].split("=", 1)[0]
        if option in flags:
            n += 1
            continue
        if option in options:
            n += 1 if "=" in argv[n] else 2
            continue
        kept.append(argv[n])
        n += 1
    return kept


def _run_on_ranks(args, argv):
    """Runs this sweep under mpirun on --np ranks (pvbatch --symmetric). The
    path is found here, once, and handed to the ranks as a .vtp, so that an
    image's centerline is not extracted on every rank and bad input is
    reported before any rank starts."""
    from .files import write_polydata

    launcher = mpirun_command(args.np)
    centerline, _, _ = open_centerline(args)
    os.makedirs(args.out, exist_ok=True)
    handle, path_file = tempfile.mkstemp(prefix=".partial-path-", suffix=".vtp", dir=args.out)
    os.close(handle)
    try:
        write_polydata(centerline, path_file)
        # The ranks read the followed path as written here: in LPS mm.
        inner = _without(argv, ("--np", "--image", "--surface", "--source", "--target",
                                "--centerline",
                                "--unit-scale", "--path"), flags=("--ras",))
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "__main__.py")
        command = launcher + ["pvbatch", "--symmetric", script, "sweep",
                              "--centerline", path_file] + inner
        say("mrnav sweep: starting %d MPI ranks" % args.np)
        status = subprocess.call(command, env=child_environment(for_launcher=False))
    finally:
        os.remove(path_file)
    if status != 0:
        raise MRNavError("the MPI run failed (status %d); sweep.csv not written" % status)


def run_sweep(args, argv):
    if args.np < 1:
        raise MRNavError("--np must be at least 1")
    names, members = sweep_members(args, _without(argv, ("--param", "--members", "--np")))
    controller = global_controller()
    rank, size = rank_and_size(controller)
    # This process is one of several ranks (started by mpirun), or alone.
    on_ranks = size > 1
    if args.np > 1 and not on_ranks:
        _run_on_ranks(args, argv)
        path = os.path.join(args.out, "sweep.csv")
        _draw(args.out, names, members, _read_sweep_csv(path))
        say("mrnav sweep: wrote %s" % path)
        return
    if rank == 0:
        noise = any(plan.tracking_noise > 0 for _, plan in members)
        if args.members > 1 and not noise:
            say("mrnav sweep: warning: without --tracking-noise the %d members of each grid "
                "point are identical" % args.members)
        say("mrnav sweep: %d members (%d grid points x %d) on %d rank%s"
            % (len(members), len(members) // args.members, args.members, size,
               "s" if size > 1 else ""))

    runner = MemberRunner(args, on_ranks)
    os.makedirs(args.out, exist_ok=True)
    mine = list(range(rank, len(members), size))
    rows, started, reported = {}, time.time(), time.time()
    for done, index in enumerate(mine, 1):
        try:
            rows[index] = runner.run(members[index][1])
        except MRNavError as error:
            rows[index] = _failed_member(str(error))
        if rank == 0 and time.time() - reported > PROGRESS_EVERY_S:
            reported = time.time()
            left = (reported - started) / done * (len(mine) - done)
            progress("mrnav sweep: %d of %d members on this rank, about %.0f s left"
                % (done, len(mine), left))
    if size > 1:
        rows = gather_rows(controller, rows)
    if rank != 0:
        return
    if sorted(rows) != list(range(len(members))):
        raise MRNavError("internal: %d of %d members came back" % (len(rows), len(members)))
    path = os.path.join(args.out, "sweep.csv")
    _write_sweep_csv(path, names, members, rows)
    failed = [index for index in sorted(rows) if rows[index]["error"]]
    if failed:
        say("mrnav sweep: warning: %d member%s could not run (the error column says why), "
            "e.g. member %d: %s" % (len(failed), "s" if len(failed) > 1 else "", failed[0],
                                    rows[failed[0]]["error"]))
    feasible = sum(row["feasible"] for row in rows.values())
    say("mrnav sweep: %d of %d members feasible; %.1f s" % (feasible, len(rows),
                                                            time.time() - started))
    if not on_ranks:
        # Under mpirun the launching process draws, once the ranks are done.
        _draw(args.out, names, members, rows)
        say("mrnav sweep: wrote %s" % path)


def _draw(directory, names, members, rows):
    from .sweep_charts import draw_sweep

    say("mrnav sweep: drawing the pictures ...")
    for picture in draw_sweep(directory, names, members, rows):
        say("mrnav sweep: wrote %s" % picture)


def _read_sweep_csv(path):
    """{member: row} back from sweep.csv, with the types the pictures need."""
    rows = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            deviation = row["max_deviation_mm"]
            rows[int(row["member"])] = {"feasible": int(row["feasible"]),
                                        "max_deviation_mm": float(deviation) if deviation
                                        else None}
    return rows
