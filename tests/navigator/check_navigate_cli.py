"""./mrnav navigate as a user runs it: the demo loop over loopback OpenIGTLink,
its JSON (CLI.md keys), an injected fault's stop, and bad input."""

import json
import os
import re
import subprocess
import sys
import tempfile

launcher = sys.argv[1]
failures = []


def run(*args):
    return subprocess.run([launcher, "navigate"] + list(args), capture_output=True, text=True,
                          timeout=120)


with tempfile.TemporaryDirectory() as folder:
    # CLI.md: 0 at the target, 1 after any other stop (gradients at zero).
    for fault, reason, status in (("none", "reached-target", 0), ("abort", "abort", 1)):
        out = os.path.join(folder, fault + ".json")
        result = run("--demo", "--fault", fault, "--fault-at", "1", "--quiet", "--json", out)
        if result.returncode != status:
            failures.append("--fault %s exited %d: %s" % (fault, result.returncode, result.stderr))
            continue
        report = json.load(open(out))
        for key in ("reached_target", "max_deviation_mm", "control_latency_us", "deadline_misses",
                    "messages_in", "messages_out", "stopped_reason", "ramp_down_ms",
                    "final_gradient_mT_per_m", "positions_without_timestamp",
                    "future_timestamps", "override_safety", "exit_status"):
            if key not in report:
                failures.append("--fault %s: no '%s' in the JSON" % (fault, key))
        if report.get("stopped_reason") != reason:
            failures.append("--fault %s stopped for %s, not %s" % (
                fault, report.get("stopped_reason"), reason))
        if report.get("final_gradient_mT_per_m") != [0.0, 0.0, 0.0]:
            failures.append("--fault %s left %s mT/m" % (fault, report.get("final_gradient_mT_per_m")))
        latency = report.get("control_latency_us", {})
        if not (0 < latency.get("median", 0) <= latency.get("p99", 0) <= latency.get("max", 0)):
            failures.append("--fault %s: latency summary out of order: %s" % (fault, latency))
        if reason == "reached-target" and not report.get("reached_target"):
            failures.append("the demo did not reach the target")
        if report["scanner_simulator"]["final_coils_mT_per_m"] != [0.0, 0.0, 0.0]:
            failures.append("--fault %s: the scanner's coils stayed on" % fault)
    for args, words in ((["--demo", "--fault", "meteor"], "unknown fault"),
                        (["--demo", "--tracking-noise", "-1"], "--tracking-noise"),
                        (["--demo", "--tracking-filter", "magic"], "tracking filter"),
                        (["--demo", "--json", "/proc/none/x.json"], "cannot write"),
                        ([], "--demo")):
        result = run(*args)
        if result.returncode != 2 or words not in result.stderr:
            failures.append("%s: exit %d, stderr %r (wanted exit 2 naming %r)" % (
                args, result.returncode, result.stderr.strip(), words))
    # One rule for unsafe plans: refused before anything connects, exit 2, one line.
    plan = os.path.join(folder, "unsafe-plan")
    os.mkdir(plan)
    with open(os.path.join(plan, "report.json"), "w") as stream:
        json.dump({"feasible": False, "unsafe_reasons": ["the corridor closes at s = 12 mm"],
                   "inputs": {"plan_options": {}}}, stream)
    open(os.path.join(plan, "centerline.vtp"), "w").close()
    result = run("--plan", plan)
    lines = result.stderr.strip().splitlines()
    if (result.returncode != 2 or len(lines) != 1 or "not safe" not in lines[0]
            or "the corridor closes at s = 12 mm" not in lines[0]
            or "--override-safety" not in lines[0]):
        failures.append("an unsafe plan: exit %d, stderr %r (wanted exit 2, one line naming the "
                        "reason and --override-safety)" % (result.returncode, result.stderr))
    if os.path.exists("/proc/none/x.json.part"):
        failures.append("a half-written JSON was left")

# The connect timeout's one owner is the navigator's link options: the
# navigation proxy's constructor takes it from there (the defaults test
# compares the XML and the CLI with it), navigate.py writes no number.
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
header = open(os.path.join(root, "Navigator", "IgtlScannerLink.h")).read()
navigate = open(os.path.join(root, "pvpython", "mrnav", "navigate.py")).read()
if "constexpr double kDefaultConnectTimeout_s = 30.0;" not in header:
    failures.append("IgtlScannerLink.h does not own the connect timeout's default (30 s)")
if re.search(r'"--connect-timeout"[^)]*default=', navigate):
    failures.append("navigate --connect-timeout has a default of its own")

for failure in failures:
    print("FAIL:", failure)
print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
sys.exit(1 if failures else 0)
