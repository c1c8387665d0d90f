"""`plan --np N` (CLI.md, "Model error and the verdict"): the ensemble's
members judged on MPI ranks give the verdict they give judged here.

- the straight phantom over 7 members of a wide magnetisation spread (some
  pass, some fail) on 3 ranks (shares of 3, 2 and 2): report.json's
  "robust" and "verdict" equal those of the same plan on one process, the
  CLI says it used the ranks, and no scratch file is left;
- the simulator summarises judgements handed to it (EnsembleOutcomes)
  instead of running the members: the verdict, count and worst member are
  the given ones; a set that misses a member, names one twice, was judged
  on another member's plant or is not JSON is refused in one line;
- --np 2 with --ensemble 0 says there is nothing to share and plans;
- --np 0 exits 2 naming it, with nothing written."""

import json
import os
import shutil
import sys

import mrnav
from mrnav.files import write_polydata

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("plan-ranks")
failures = Failures()
check = failures.check

phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = write_polydata(simple.OutputPort(phantom, 1), os.path.join(tmp, "straight.vtp"))
ENSEMBLE = ("--ensemble", "7", "--uncertainty", "magnetisation=30%", "--seed", "3",
            "--no-suggestions")


def plan(name, *extra):
    out = os.path.join(tmp, name)
    run = run_mrnav("plan", "--centerline", centerline, "--out", out, *ENSEMBLE, *extra)
    report = None
    if check(run.returncode == 0, "%s: plan exited %d: %s" % (name, run.returncode,
                                                             run.stderr[-600:])):
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
    return run, report, out


if shutil.which("mpirun") is None:
    failures.skipped.append("plan --np 3: mpirun is missing (apt-get install openmpi-bin)")
else:
    _, here, _ = plan("here")
    run, ranks, out = plan("ranks", "--np", "3")
    if here and ranks:
        check(0 < here["robust"]["succeeded"] < 7,
              "the spread should split the members: %r" % here["robust"])
        check(ranks["robust"] == here["robust"],
              "on 3 ranks %r, here %r" % (ranks["robust"], here["robust"]))
        check(ranks["verdict"] == here["verdict"] == "marginal",
              "verdicts %r / %r" % (ranks["verdict"], here["verdict"]))
        check("judging 7 plant members on 3 MPI ranks" in run.stdout + run.stderr,
              "the CLI does not say it used the ranks: %s" % run.stdout[-400:])
        left = [name for name in os.listdir(out) if name.startswith(".partial")]
        check(not left, "scratch left in the plan folder: %r" % left)

# Judgements handed to the simulator.
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1))
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1),
                                            EnsembleMembers=2)


def judged(outcomes):
    simulator.EnsembleOutcomes = outcomes
    simulator.UpdatePipeline()
    from paraview import servermanager

    simulator.UpdatePropertyInformation()
    error = simulator.GetProperty("LastErrorMessage").GetData()
    return servermanager.Fetch(simulator).GetFieldData(), error


GIVEN = [{"member": 1, "succeeded": False, "max_deviation_mm": 9.5, "at_mm": 12.0,
          "reason": "given by another process"},
         {"member": 0, "succeeded": True, "max_deviation_mm": 0.25, "at_mm": 3.0, "reason": ""}]
field, error = judged(json.dumps(GIVEN))
if check(not error, "the given judgements are refused: %s" % error):
    check(field.GetAbstractArray("RobustVerdict").GetValue(0) == "marginal",
          "verdict %r" % field.GetAbstractArray("RobustVerdict").GetValue(0))
    check(field.GetArray("RobustSucceeded").GetValue(0) == 1, "succeeded")
    check(field.GetArray("RobustWorstMember").GetValue(0) == 1, "worst member")
    check(abs(field.GetArray("RobustWorstMaxDeviation").GetValue(0) - 9.5) < 1e-12,
          "worst deviation %r" % field.GetArray("RobustWorstMaxDeviation").GetValue(0))
    check(field.GetAbstractArray("RobustWorstReason").GetValue(0) == "given by another process",
          "worst reason")
    members = field.GetArray("EnsembleMember")
    check(members is not None and members.GetNumberOfTuples() == 2,
          "the members are not listed in the field data")

for outcomes, expected in ((json.dumps(GIVEN[:1]), "1 of 2 members judged"),
                           (json.dumps([GIVEN[1], GIVEN[1]]), "member 0 is judged twice"),
                           ("[{]", "not a JSON array"),
                           (json.dumps([GIVEN[0], dict(GIVEN[1], mismatch="gradient=+1%")]),
                            "member 0 was judged on another plant (\"gradient=+1%\")"),
                           (json.dumps([GIVEN[0], dict(GIVEN[1], max_deviation_mm="x")]),
                            "member 0 has no finite \"max_deviation_mm\"")):
    _, error = judged(outcomes)
    check(expected in (error or "") and "\n" not in (error or ""),
          "outcomes %s: error %r, expected %r" % (outcomes[:60], error, expected))

run = run_mrnav("plan", "--centerline", centerline, "--np", "2", "--ensemble", "0",
                "--no-suggestions", "--out", os.path.join(tmp, "nothing-to-share"))
check(run.returncode == 0 and "--ensemble 0 has none" in run.stdout + run.stderr,
      "--np 2 --ensemble 0: exit %d, %s" % (run.returncode, (run.stdout + run.stderr)[-300:]))

out = os.path.join(tmp, "no-ranks")
run = run_mrnav("plan", "--centerline", centerline, "--np", "0", "--out", out)
check(run.returncode == 2 and "--np must be at least 1" in run.stderr,
      "--np 0: exit %d, %s" % (run.returncode, run.stderr[-300:]))
check(not os.path.exists(out), "--np 0 wrote %s" % out)

failures.finish("plan --np: the ranks' verdict is the one judged here")
