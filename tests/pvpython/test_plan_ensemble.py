"""The verdict under model error, as a user asks for it (CLI.md, "Model error
and the verdict"): `plan --ensemble N [--uncertainty ...] [--mismatch ...]`
on the straight phantom's exact centerline, where the coils must hold the
sphere against gravity (35.5 mT/m of the 40):

- with --ensemble 0 the report says the nominal verdict and no "robust";
- without --ensemble 32 members judge it: the straight hold at 0.1 s updates
  is marginal, the search suggests a faster gradient update (with T_p) that
  holds in every member, and planned with it the plan is safe;
- members whose plants are the nominal one (every spread 0) all succeed:
  "safe", success probability 1, gradients.seq written;
- members with up to 30 % less magnetisation include plants that cannot be
  held at 40 mT/m (0.7 x 40 < 35.5): "marginal", the worst member named, and
  no gradients.seq; the CLI says so in one line each;
- at --gmax 37 the plan is marginal and at 45 safe (16 members, the
  disturbance observer on); the marginal plan's G_max suggestion is judged
  over the same members (all pass, with its interval and margins), and
  re-planned with it the plan is safe;
- a plant with 30 % less magnetisation (--mismatch) fails its nominal run:
  "unsafe";
- a bad --mismatch exits 2 with one line naming the term.
"""

import json
import os
import sys

import mrnav
from mrnav.files import write_polydata

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("plan-ensemble")
failures = Failures()
check = failures.check

phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = write_polydata(simple.OutputPort(phantom, 1), os.path.join(tmp, "straight.vtp"))
NOMINAL_SET = "magnetisation=0,drag=0,sphere-radius=0,flow-amplitude=0,flow-phase=0,gradient=0"


def plan(name, *extra, suggest=False):
    out = os.path.join(tmp, name)
    run = run_mrnav("plan", "--centerline", centerline, *([] if suggest else ["--no-suggestions"]),
                    "--out", out, *extra)
    report = None
    if check(run.returncode == 0, "%s: plan exited %d: %s" % (name, run.returncode,
                                                             run.stderr[-600:])):
        with open(os.path.join(out, "report.json")) as f:
            report = json.load(f)
    return run, report, out


run, nominal, out = plan("nominal", "--ensemble", "0")
if nominal:
    check(nominal["robust"] is None, "--ensemble 0, yet robust = %r" % nominal["robust"])
    check(nominal["verdict"] == ("safe" if nominal["feasible"] else "unsafe"),
          "the nominal verdict %r against feasible %r" % (nominal["verdict"], nominal["feasible"]))
    check(nominal["feasible"], "the straight phantom's nominal plan is not safe: %s"
          % nominal["unsafe_reasons"])

# Unless told, the plan is judged over 32 members (CLI.md). At the paper's
# 0.1 s gradient updates the straight gravity hold is marginal: a member's
# 5 % force error sinks the sphere at millimetres per second, faster than
# a 0.1 s loop answers it. The search finds the faster loop that holds in
# every member, and planned with it the plan is safe.
run, default, out = plan("default", suggest=True)
faster = None
if default:
    check(default["robust"] and default["robust"]["members"] == 32,
          "the default ensemble: %r" % default["robust"])
    check(default["verdict"] == "marginal", "the straight hold at 0.1 s updates: verdict %r"
          % default["verdict"])
    found = [s for s in default["suggestions"] if s["parameter"] == "update-period"]
    if check(found and found[0]["verdict_then"] == "safe" and found[0]["value"] < 0.1,
             "no faster gradient update is suggested: %r" % default["suggestions"]):
        faster = found[0]["value"]
        check("would be safe with --update-period %g (s) --tp %g; in 32 of 32" % (faster, faster)
              in run.stdout + run.stderr, "the CLI does not say the faster loop: %s"
              % (run.stdout + run.stderr)[-800:])
if faster:
    run, again, out = plan("faster-loop", "--update-period", "%g" % faster, "--tp", "%g" % faster)
    if again:
        check(again["verdict"] == "safe" and again["robust"]["succeeded"] == 32,
              "re-planned at %g s updates: verdict %r (%r)"
              % (faster, again["verdict"], again["robust"]))

run, same, out = plan("same-plant", "--ensemble", "4", "--uncertainty", NOMINAL_SET)
if same:
    robust = same["robust"]
    check(same["verdict"] == "safe", "identical plants: verdict %r" % same["verdict"])
    check(robust["members"] == 4 and robust["succeeded"] == 4, "identical plants: %r" % robust)
    check(robust["success_probability"] == 1.0, "probability %r" % robust["success_probability"])
    low, high = robust["ci95"]
    # Wilson at 4 of 4: 4 / (4 + 1.96^2) = 0.510.
    check(0.50 < low < 0.52 and high == 1.0, "Wilson interval of 4/4: %r" % robust["ci95"])
    check(os.path.isfile(os.path.join(out, "gradients.seq")), "a safe plan without gradients.seq")
    check("under model error the plan is SAFE: 4 of 4" in run.stdout + run.stderr,
          "the CLI does not say the robust verdict: %s" % run.stdout[-400:])

run, weak, out = plan("weak-magnets", "--ensemble", "8", "--uncertainty", "magnetisation=30%",
                      "--seed", "3")
if weak:
    robust = weak["robust"]
    check(weak["feasible"], "the nominal run should still be safe")
    check(weak["verdict"] == "marginal", "30 %% weaker magnets: verdict %r" % weak["verdict"])
    check(robust["succeeded"] < robust["members"] == 8, "members %r" % robust)
    worst = robust["worst"] or {}
    check(worst.get("reason"), "the worst member has no reason: %r" % worst)
    check("magnetisation=" in worst.get("mismatch", ""),
          "the worst member's plant is not named: %r" % worst.get("mismatch"))
    check(robust["ci95"][0] <= robust["success_probability"] <= robust["ci95"][1],
          "the interval %r misses %r" % (robust["ci95"], robust["success_probability"]))
    check(not os.path.exists(os.path.join(out, "gradients.seq")), "gradients.seq for a marginal plan")
    said = run.stdout + run.stderr
    check("gradients.seq not written, the plan is marginal" in said,
          "the CLI does not say why gradients.seq is missing: %s" % said[-600:])

# CLI.md's case: the straight vessel at --gmax 37 holds its nominal plant
# (35.5 mT/m) but not every member: marginal, no gradients.seq; at 45 mT/m,
# with the disturbance observer answering the members' force errors, safe.
for gmax, verdict in (("37", "marginal"), ("45", "safe")):
    run, judged, out = plan("gmax-" + gmax, "--gmax", gmax, "--ensemble", "16",
                            "--disturbance-observer", "0.8")
    if judged:
        check(judged["verdict"] == verdict, "--gmax %s: verdict %r (%s)"
              % (gmax, judged["verdict"], judged["robust"]))
        check(os.path.isfile(os.path.join(out, "gradients.seq")) == (verdict == "safe"),
              "--gmax %s: gradients.seq %s" % (gmax, "missing" if verdict == "safe" else "written"))

# The marginal plan's suggestions are judged over the same ensemble: the
# G_max found passes in every member, with its Wilson interval and the
# margins left; the CLI says so; and re-planned with it the plan is safe.
OBSERVED = ("--ensemble", "16", "--disturbance-observer", "0.8")
run, judged, out = plan("gmax-37-suggested", "--gmax", "37", *OBSERVED, suggest=True)
gmax = None
if judged:
    found = [s for s in judged["suggestions"] if s["parameter"] == "gmax"]
    if check(found and found[0]["verdict_then"] == "safe" and found[0]["value"] > 37,
             "the marginal plan's G_max suggestion: %r" % (found,)):
        gmax = found[0]
        robust, margin = gmax.get("robust"), gmax.get("margin")
        check(robust and robust["members"] == 16 and robust["succeeded"] == 16
              and robust["success_probability"] == 1.0 and robust["ci95"][0] < 1.0,
              "the suggestion's robust record: %r" % (robust,))
        check(margin and 0.0 < margin["gradient"] < 1.0 and margin["pns"] > 0.0
              and margin["corridor_mm"] > 0.0, "the suggestion's margins: %r" % (margin,))
        check("would be safe with --gmax %g (mT/m); in 16 of 16 plant members" % gmax["value"]
              in run.stderr + run.stdout, "the CLI does not give the suggestion's proof: %s"
              % (run.stderr + run.stdout)[-800:])
if gmax:
    run, again, out = plan("gmax-suggested", "--gmax", "%g" % gmax["value"], *OBSERVED)
    if again:
        check(again["verdict"] == "safe" and os.path.isfile(os.path.join(out, "gradients.seq")),
              "re-planned with --gmax %g: verdict %r" % (gmax["value"], again["verdict"]))

run, broken, out = plan("weak-plant", "--mismatch", "magnetisation=-30%")
if broken:
    check(not broken["feasible"] and broken["verdict"] == "unsafe",
          "a plant 30 %% weaker: feasible %r, verdict %r" % (broken["feasible"], broken["verdict"]))

bad = run_mrnav("plan", "--centerline", centerline, "--out", os.path.join(tmp, "bad"),
                "--mismatch", "flux=3%")
lines = [line for line in bad.stderr.splitlines() if line.startswith("mrnav:")]
check(bad.returncode == 2 and len(lines) == 1 and "unknown term 'flux'" in lines[0],
      "--mismatch flux=3%%: exit %d, stderr %r" % (bad.returncode, bad.stderr[-400:]))
check(not os.path.exists(os.path.join(tmp, "bad", "report.json")), "a report for a refused plan")

failures.finish()
