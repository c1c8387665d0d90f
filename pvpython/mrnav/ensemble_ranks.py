"""``mrnav plan --np N``: the ensemble's members (--ensemble) judged on N MPI
ranks before the plan itself runs here.

This process finds the path and hands it to the ranks as a .vtp, with the
plan's options as JSON. Rank r judges the members k with k mod N = r on its
own VTK objects (the simulator's EnsembleShare), so the ranks need not run
in step. One collective brings the members to rank 0, which writes them in
member order. This process then gives the plan those judgements
(EnsembleOutcomes): the verdict is the one the members would give judged
here, whatever N is. The plan's files are written by this process alone,
never under mpirun."""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

from .files import write_polydata
from .mpi_ranks import (gather_rows, global_controller, mpirun_command, rank_and_size,
                        read_whole_centerline, threads_per_rank)
from .plugin import MRNavError, child_environment, say

RANK_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ensemble_rank.py")


def judge_members_on_ranks(args, centerline):
    """The JSON text of every member of args.ensemble judged on args.np
    ranks, for the simulator's EnsembleOutcomes."""
    launcher = mpirun_command(args.np)
    os.makedirs(args.out, exist_ok=True)
    scratch = tempfile.mkdtemp(prefix=".partial-ranks-", dir=args.out)
    path_file = os.path.join(scratch, "path.vtp")
    options_file = os.path.join(scratch, "plan.json")
    members_file = os.path.join(scratch, "members.json")
    try:
        write_polydata(centerline, path_file)
        with open(options_file, "w") as f:
            json.dump(vars(args), f)
        say("mrnav plan: judging %d plant members on %d MPI ranks ..." % (args.ensemble, args.np))
        command = launcher + ["pvbatch", "--symmetric", RANK_SCRIPT, "--options", options_file,
                              "--centerline", path_file, "--members-out", members_file]
        status = subprocess.call(command, env=child_environment(for_launcher=False))
        if status != 0 or not os.path.isfile(members_file):
            raise MRNavError("the MPI run of the ensemble failed (status %d); nothing written"
                             % status)
        with open(members_file) as f:
            return f.read()
    finally:
        # Whatever a failed rank left there too.
        shutil.rmtree(scratch, ignore_errors=True)


def _member_rows(field):
    """{member: row} of the members this rank judged (the simulator's
    EnsembleMember... field arrays)."""
    members = field.GetArray("EnsembleMember")
    if members is None:
        return {}
    succeeded = field.GetArray("EnsembleMemberSucceeded")
    deviation = field.GetArray("EnsembleMemberMaxDeviation")
    abscissa = field.GetArray("EnsembleMemberAbscissa")
    reason = field.GetAbstractArray("EnsembleMemberReason")
    plant = field.GetAbstractArray("EnsembleMemberMismatch")
    return {int(members.GetValue(n)): {"member": int(members.GetValue(n)),
                                       "succeeded": bool(succeeded.GetValue(n)),
                                       "max_deviation_mm": deviation.GetValue(n),
                                       "at_mm": abscissa.GetValue(n),
                                       "reason": reason.GetValue(n),
                                       "mismatch": plant.GetValue(n)}
            for n in range(members.GetNumberOfTuples())}


def _judge_share(options, centerline, rank, size):
    from .pipeline import FlowFiles, PlanPipeline
    from .plugin import load_plugin, quiet_vtk_errors

    simple = load_plugin()
    quiet_vtk_errors()
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(read_whole_centerline(centerline))
    pipeline = PlanPipeline(producer, FlowFiles(whole=True)).configure(options)
    pipeline.simulator.EnsembleShare = rank
    pipeline.simulator.EnsembleShares = size
    pipeline.simulator.EnsembleThreads = threads_per_rank()
    pipeline.run_locally(options)
    simulated = pipeline.simulator.GetClientSideObject().GetOutputDataObject(0)
    return _member_rows(simulated.GetFieldData())


def rank_main(argv):
    """One rank (run by pvbatch --symmetric under mpirun): judges its share;
    rank 0 writes every member to --members-out. 0 on success."""
    parser = argparse.ArgumentParser(prog="mrnav plan (MPI rank)")
    parser.add_argument("--options", required=True)
    parser.add_argument("--centerline", required=True)
    parser.add_argument("--members-out", required=True)
    given = parser.parse_args(argv)
    with open(given.options) as f:
        options = argparse.Namespace(**json.load(f))
    controller = global_controller()
    rank, size = rank_and_size(controller)
    try:
        rows = _judge_share(options, given.centerline, rank, size)
    except MRNavError as error:
        # Still into the collective below: the other ranks wait for this one.
        rows = {-1 - rank: {"error": str(error)}}
    if size > 1:
        rows = gather_rows(controller, rows)
    if rank != 0:
        return 0
    errors = [row["error"] for index, row in sorted(rows.items()) if index < 0]
    if errors:
        print("mrnav: %s" % errors[0], file=sys.__stderr__, flush=True)
        return 2
    if sorted(rows) != list(range(options.ensemble)):
        print("mrnav: internal: %d of %d members came back" % (len(rows), options.ensemble),
              file=sys.__stderr__, flush=True)
        return 1
    partial = given.members_out + ".partial"
    with open(partial, "w") as f:
        json.dump([rows[k] for k in sorted(rows)], f)
    os.replace(partial, given.members_out)
    return 0
