"""`mrnav paper-figures` draws the paper's figure set on the phantom with the
paper preset: every chart, the 3D view and a summary of each run."""

import json
import os
import shutil
import sys

from mrnav.cli import main

out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "paper-figures")
shutil.rmtree(out, ignore_errors=True)
failures = []
status = main(["paper-figures", "--out", out])
if status != 0:
    failures.append("paper-figures failed with status %s" % status)
expected = ["phantom-curvature.png", "phantom-flow.png", "phantom-scene.png", "phantom-steps.png",
            "phantom-summary.json"]
expected += ["phantom-g%s-%s.png" % (a, f) for a in "xyz" for f in ("constant", "normal", "high")]
expected += ["phantom-dbdt-%s.png" % f for f in ("constant", "normal", "high")]
for name in expected:
    path = os.path.join(out, name)
    if not os.path.isfile(path) or os.path.getsize(path) < 1000:
        failures.append("missing or empty: %s" % name)
if not failures:
    summary = json.load(open(os.path.join(out, "phantom-summary.json")))
    if len(summary) != 6:
        failures.append("expected 6 runs (3 flows x 2 Tp), got %d" % len(summary))
    constant = summary.get("constant, Tp 0.1 s", {})
    if not constant.get("reached_target"):
        failures.append("the paper preset did not reach the target in constant flow")
    # The paper reports 0.93-3.84 mT/m per axis for its constant-flow runs.
    if not 0.5 < max(constant.get("max_abs_mT_per_m", [0])) < 4.0:
        failures.append("constant-flow gradients %s mT/m" % constant.get("max_abs_mT_per_m"))

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
