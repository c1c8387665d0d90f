"""./mrnav navigate as a user runs it: the demo loop over loopback OpenIGTLink,
its JSON (CLI.md keys), an injected fault's stop, and bad input."""

import json
import os
import subprocess
import sys
import tempfile

launcher = sys.argv[1]
failures = []


def run(*args):
    return subprocess.run([launcher, "navigate"] + list(args), capture_output=True, text=True,
                          timeout=120)


with tempfile.TemporaryDirectory() as folder:
    for fault, reason in (("none", "reached-target"), ("abort", "abort")):
        out = os.path.join(folder, fault + ".json")
        result = run("--demo", "--fault", fault, "--fault-at", "1", "--quiet", "--json", out)
        if result.returncode != 0:
            failures.append("--fault %s exited %d: %s" % (fault, result.returncode, result.stderr))
            continue
        report = json.load(open(out))
        for key in ("reached_target", "max_deviation_mm", "control_latency_us", "deadline_misses",
                    "messages_in", "messages_out", "stopped_reason", "ramp_down_ms",
                    "final_gradient_mT_per_m"):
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
    if os.path.exists("/proc/none/x.json.part"):
        failures.append("a half-written JSON was left")

for failure in failures:
    print("FAIL:", failure)
print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
sys.exit(1 if failures else 0)
