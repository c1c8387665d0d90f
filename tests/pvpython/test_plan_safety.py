"""One verdict, and no sequence for an unsafe plan: `mrnav plan` on the
straight phantom's centerline

- with the paper preset is safe: report.json says feasible, and
  gradients.seq is written, its interlock recorded as passed;
- with the physical preset and G_max 20 mT/m (below the 35.5 mT/m that
  holds this sphere against gravity) is not: no gradients.seq, and the one
  left in the folder by the earlier safe run is removed and the removal said;
- the same with --override-safety writes gradients.seq, recording the
  override and exactly the report's reasons.
"""

import json
import os
import sys

import mrnav
from mrnav.files import write_polydata

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402
from pulseq_reader import PulseqFile  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("plan-safety")
failures = Failures()
check = failures.check


phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = write_polydata(simple.OutputPort(phantom, 1), os.path.join(tmp, "straight.vtp"))
out = os.path.join(tmp, "plan")


def plan(*options):
    # The nominal interlocks (--ensemble 0); under model error: test_plan_ensemble.
    run = run_mrnav("plan", "--centerline", centerline, "--out", out, "--ensemble", "0", *options)
    check(run.returncode == 0, "plan %s failed (%d): %s" % (options, run.returncode, run.stderr))
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f), run.stdout + run.stderr


seq = os.path.join(out, "gradients.seq")
safe, _ = plan("--preset", "paper")
check(safe["feasible"] and safe["unsafe_reasons"] == [],
      "the paper preset on the straight vessel should be safe: %s" % safe["unsafe_reasons"])
check(os.path.isfile(seq), "a safe plan must write gradients.seq")
if os.path.isfile(seq):
    check(PulseqFile(seq).definitions.get("MRNavSafetyInterlock") == "passed",
          "the safe plan's interlock is not recorded as passed")

unsafe, said = plan("--preset", "physical", "--gmax", "20")
check(not unsafe["feasible"], "G_max 20 mT/m cannot hold the sphere against gravity: feasible?")
check(unsafe["unsafe_reasons"], "an unsafe plan must say why")
check(not os.path.exists(seq), "gradients.seq of the earlier safe run stayed beside an unsafe report")
check("gradients.seq not written, the plan is not safe" in said and "removed the gradients.seq"
      in said, "the plan does not say that it wrote no sequence and removed the old one: %s" % said)
errors = [c for c in unsafe["cues"] if c["severity"] == "error"]
check(errors, "an unsafe plan must have an error cue")
check(unsafe["limits"]["gmax_mT_per_m"] == 20.0, "the report's limits are not the plan's")

overridden, said = plan("--preset", "physical", "--gmax", "20", "--override-safety")
check(overridden["unsafe_reasons"] == unsafe["unsafe_reasons"],
      "the same plan judged twice gave %s and %s" % (unsafe["unsafe_reasons"],
                                                      overridden["unsafe_reasons"]))
check(os.path.isfile(seq), "--override-safety must write gradients.seq")
if os.path.isfile(seq):
    definitions = PulseqFile(seq).definitions
    check(definitions.get("MRNavSafetyInterlock") == "overridden", "override not recorded")
    check(definitions.get("MRNavSafetyViolations", "").split("; ") == unsafe["unsafe_reasons"],
          "the sequence records %r, the report %r"
          % (definitions.get("MRNavSafetyViolations"), unsafe["unsafe_reasons"]))
check("written for an unsafe plan" in said, "the override is not announced: %s" % said)

failures.finish("plan safety: safe plan written, unsafe refused (%s), override recorded"
                % "; ".join(unsafe["unsafe_reasons"]))
