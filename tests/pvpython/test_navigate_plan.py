"""`mrnav navigate --plan DIR` as a user runs it: a plan written by `mrnav
plan` on the S-curve phantom's exact centerline at 0.4 ml/s, then the real-time navigator on
that plan's own pipeline (the same corridor, gains and limits) against the
built-in scanner simulator over loopback OpenIGTLink:

- without a fault it reaches the target, with zero final gradient, the
  navigate JSON keys of CLI.md, and a tracked deviation near the plan's;
- an injected abort stops it with the gradients ramped to zero;
- bad input exits 2 with one 'mrnav:' line naming the problem: a folder
  that is no plan, a plan from before plan_options, --fault without
  --scanner-simulator, an unwritable --json.
"""

import json
import os
import sys

import mrnav
from mrnav.files import write_polydata

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("navigate-plan")
failures = Failures()
check = failures.check

phantom = simple.MRNavVesselPhantom(Shape=2)
centerline = write_polydata(simple.OutputPort(phantom, 1), os.path.join(tmp, "s-curve.vtp"))
plan_dir = os.path.join(tmp, "plan")
# Judged nominally (--ensemble 0): the S-curve at 0.4 ml/s is safe on its own
# plant, marginal over an ensemble, which navigate refuses (checked below).
run = run_mrnav("plan", "--centerline", centerline, "--flow-rate", "0.4", "--no-suggestions",
                "--ensemble", "0", "--out", plan_dir)
summary = "not run"
if check(run.returncode == 0, "plan failed (%d): %s" % (run.returncode, run.stderr[-600:])):
    with open(os.path.join(plan_dir, "report.json")) as f:
        planned = json.load(f)
    check("plan_options" in planned["inputs"], "report.json has no plan_options")
    results = {}
    # CLI.md: 0 at the target, 1 after any other stop with the gradients at zero.
    for fault, reason, status in (("none", "reached-target", 0), ("abort", "abort", 1)):
        out = os.path.join(tmp, "navigate-%s.json" % fault)
        nav = run_mrnav("navigate", "--plan", plan_dir, "--scanner-simulator", "--fault", fault,
                        "--fault-at", "1", "--json", out, timeout=300)
        if not check(nav.returncode == status, "navigate --fault %s exited %d: %s"
                     % (fault, nav.returncode, nav.stderr[-800:])):
            continue
        with open(out) as f:
            result = json.load(f)
        results[fault] = result
        for key in ("reached_target", "max_deviation_mm", "control_latency_us", "deadline_misses",
                    "messages_in", "messages_out", "stopped_reason", "ramp_down_ms",
                    "final_gradient_mT_per_m"):
            check(key in result, "--fault %s: no '%s' in the JSON" % (fault, key))
        check(result.get("stopped_reason") == reason, "--fault %s stopped for %s, not %s"
              % (fault, result.get("stopped_reason"), reason))
        check(result.get("final_gradient_mT_per_m") == [0.0, 0.0, 0.0],
              "--fault %s left %s mT/m" % (fault, result.get("final_gradient_mT_per_m")))
        check(result["scanner_simulator"]["final_coils_mT_per_m"] == [0.0, 0.0, 0.0],
              "--fault %s: the scanner's coils stayed on" % fault)
    if "none" in results:
        r = results["none"]
        check(r["reached_target"], "the navigation did not reach the target")
        # The plan's run and the loop share the model; the loop adds latency
        # and jitter of a fraction of a millisecond. (The bends of the
        # S-curve make the deviation 0.1-0.2 mm.)
        check(planned["outcome"]["max_deviation_mm"] > 0.05, "the plan's deviation is trivial")
        # On a loaded machine (a CI running tests side by side) the loop's
        # threads miss their deadlines and its commands come milliseconds
        # late: the run is then another run, not the plan's. It must still
        # reach the target, within half a millimetre of the plan's deviation;
        # the close comparison is for a loop that kept its deadlines.
        updates = max(1, r["control_latency_us"]["count"])
        if r["deadline_misses"] > 0.1 * updates:
            print("note: the loop missed %d of %d deadlines (machine loaded): the deviation "
                  "(%.3f mm) is not compared with the plan's" % (
                      r["deadline_misses"], updates,
                      r["scanner_simulator"]["true_max_deviation_mm"]))
            check(r["scanner_simulator"]["true_max_deviation_mm"] <
                  planned["outcome"]["max_deviation_mm"] + 0.5,
                  "late commands took the sphere %.3f mm off the path"
                  % r["scanner_simulator"]["true_max_deviation_mm"])
        else:
            check(abs(r["scanner_simulator"]["true_max_deviation_mm"] -
                      planned["outcome"]["max_deviation_mm"]) < 0.05,
                  "the true deviation on the wall clock (%.3f mm) is not the plan's (%.3f mm); "
                  "deadline misses %s, latency %s, tracking age %s"
                  % (r["scanner_simulator"]["true_max_deviation_mm"],
                     planned["outcome"]["max_deviation_mm"], r.get("deadline_misses"),
                     r.get("control_latency_us"), r.get("tracking_age_us")))
        summary = ("reached the target, deviation %.3f mm (plan %.3f mm), latency median %.0f us, "
                   "%d deadline misses"
                   % (r["scanner_simulator"]["true_max_deviation_mm"],
                      planned["outcome"]["max_deviation_mm"], r["control_latency_us"]["median"],
                      r["deadline_misses"]))

    # A plan from before plan_options was recorded.
    old = os.path.join(tmp, "old-plan")
    os.makedirs(old)
    with open(os.path.join(old, "report.json"), "w") as f:
        inputs = dict(planned["inputs"])
        inputs.pop("plan_options", None)
        json.dump({"inputs": inputs}, f)
    write_polydata(simple.OutputPort(phantom, 1), os.path.join(old, "centerline.vtp"))
    for arguments, words in ((["--plan", tmp], "is not a plan folder"),
                             (["--plan", old], "plan_options"),
                             (["--plan", plan_dir, "--fault", "abort"], "--scanner-simulator"),
                             (["--plan", plan_dir, "--scanner-simulator", "--json",
                               "/proc/none/x.json"], "cannot write")):
        bad = run_mrnav("navigate", *arguments)
        said = [line for line in bad.stderr.splitlines() if line.startswith("mrnav: ")]
        check(bad.returncode == 2 and len(said) == 1 and words in said[0]
              and "Traceback" not in bad.stderr,
              "navigate %s: status %d, stderr %r (wanted exit 2 and one line naming %r)"
              % (" ".join(arguments), bad.returncode, bad.stderr.strip()[-400:], words))

# The same plan judged over the default ensemble is marginal: not flown.
marginal_dir = os.path.join(tmp, "marginal-plan")
run = run_mrnav("plan", "--centerline", centerline, "--flow-rate", "0.4", "--no-suggestions",
                "--out", marginal_dir)
if check(run.returncode == 0, "the marginal plan failed (%d): %s"
         % (run.returncode, run.stderr[-600:])):
    with open(os.path.join(marginal_dir, "report.json")) as f:
        verdict = json.load(f)["verdict"]
    check(verdict == "marginal", "the S-curve at 0.4 ml/s over 32 members: %r" % verdict)
    nav = run_mrnav("navigate", "--plan", marginal_dir, "--scanner-simulator", timeout=300)
    said = [line for line in nav.stderr.splitlines() if line.startswith("mrnav: ")]
    check(nav.returncode == 2 and len(said) == 1 and "marginal under model error" in said[0]
          and "--override-safety" in said[0],
          "navigate of a marginal plan: status %d, %r" % (nav.returncode, nav.stderr[-400:]))

failures.finish("navigate --plan: " + summary)
