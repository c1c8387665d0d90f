"""The tracker of `mrnav plan` (--tracking-filter, --kalman-process-noise,
--kalman-measurement-noise) on the straight phantom's centerline:

- with 1 mm tracking noise, the same seed, none and kalman: report.json
  records the filter and its noises (the measurement noise as used: the
  tracking noise when 0 is asked), both runs reach the target, the runs
  differ, and the Kalman run's command is quieter (its update-to-update
  gradient steps, from timeseries.csv); the max deviations are printed;
- the simulator records explicit Kalman noises, and the 0.05 mm floor of an
  automatic measurement noise (in this process, no pictures);
- a sweep may vary tracking-filter;
- bad values exit 2 with one line naming the option, and write nothing.

What the Kalman filter does to the deviation is asserted in
tests/core/test_tracker.cpp over 16 seeds (here one seed prints it: max
1.01 -> 0.42 mm, RMS 0.42 -> 0.30 mm when last measured).
"""

import argparse
import csv
import json
import math
import os
import sys

import mrnav
from mrnav.files import write_polydata
from mrnav.pipeline import PlanPipeline
from mrnav.plan import plan_options
from mrnav.plugin import MRNavError
from mrnav.sweep import sweep_members

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav, scratch  # noqa: E402

simple = mrnav.load_plugin()
tmp = scratch("tracking-filter-cli")
failures = Failures()
check = failures.check

phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = write_polydata(simple.OutputPort(phantom, 1), os.path.join(tmp, "straight.vtp"))


def command_steps(folder):
    """RMS over the run of |G_k - G_(k-1)| (mT/m), the commands of timeseries.csv."""
    with open(os.path.join(folder, "timeseries.csv"), newline="") as f:
        rows = [[float(r[k]) for k in ("gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m")]
                for r in csv.DictReader(f)]
    steps = [sum((a - b) ** 2 for a, b in zip(rows[i], rows[i - 1])) for i in range(1, len(rows))]
    return math.sqrt(sum(steps) / len(steps)) if steps else float("nan")


def plan(name, *options):
    out = os.path.join(tmp, name)
    run = run_mrnav("plan", "--centerline", centerline, "--tracking-noise", "1",
                    "--no-suggestions", "--out", out, *options)
    if not check(run.returncode == 0, "plan %s failed (%d): %s"
                 % (options, run.returncode, run.stderr[-600:])):
        return None
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f), command_steps(out)


runs = {f: plan(f, "--tracking-filter", f) for f in ("none", "kalman")}
summary = "not run"
if runs["none"] and runs["kalman"]:
    (none, none_steps), (kalman, kalman_steps) = runs["none"], runs["kalman"]
    for name, report in (("none", none), ("kalman", kalman)):
        inputs = report["inputs"]
        check(inputs.get("tracking_filter") == name,
              "report inputs tracking_filter %r, the run was %s" % (inputs.get("tracking_filter"),
                                                                     name))
        check(inputs.get("tracking_noise_mm") == 1.0, "tracking_noise_mm %r"
              % inputs.get("tracking_noise_mm"))
        check(inputs.get("kalman_process_noise_mm_per_s2") == 20.0,
              "kalman_process_noise_mm_per_s2 %r, default 20"
              % inputs.get("kalman_process_noise_mm_per_s2"))
        # Asked 0: the tracking noise is used.
        check(inputs.get("kalman_measurement_noise_requested_mm") == 0.0,
              "kalman_measurement_noise_requested_mm %r"
              % inputs.get("kalman_measurement_noise_requested_mm"))
        check(inputs.get("kalman_measurement_noise_mm") == 1.0,
              "kalman_measurement_noise_mm %r, the tracking noise is 1 mm"
              % inputs.get("kalman_measurement_noise_mm"))
        check(inputs.get("seed") == 0, "seed %r" % inputs.get("seed"))
        check(inputs.get("kalman_force_uncertainty_percent") == 0.0,
              "kalman_force_uncertainty_percent %r, default 0"
              % inputs.get("kalman_force_uncertainty_percent"))
        check(report["outcome"]["reached_target"], "%s did not reach the target: %s"
              % (name, report["outcome"].get("termination")))
    # The filter's consistency: null without it; with it, the mean of a
    # chi-square 3 statistic on this exact plant (measured 1-3).
    check(none["outcome"].get("mean_innovation_squared", "absent") is None,
          "mean_innovation_squared %r without the filter"
          % none["outcome"].get("mean_innovation_squared", "absent"))
    nis = kalman["outcome"].get("mean_innovation_squared")
    check(isinstance(nis, float) and 0.5 < nis < 6.0, "mean_innovation_squared %r" % nis)
    none_max = none["outcome"]["max_deviation_mm"]
    kalman_max = kalman["outcome"]["max_deviation_mm"]
    check(none_max != kalman_max, "the filter changed nothing: max deviation %g mm both" % none_max)
    # Measured on this phantom (seeds 0, 1, 2): 4.15 / 2.46, 5.07 / 2.20,
    # 4.97 / 1.40 mT/m.
    check(kalman_steps < 0.75 * none_steps,
          "the Kalman run's command steps (RMS %.3f mT/m) are not below 0.75 x the finite "
          "difference's (%.3f mT/m)" % (kalman_steps, none_steps))
    summary = ("max deviation %.3f mm none, %.3f mm kalman; RMS deviation %.3f / %.3f mm; "
               "command step RMS %.2f / %.2f mT/m"
               % (none_max, kalman_max, none["outcome"]["rms_deviation_mm"],
                  kalman["outcome"]["rms_deviation_mm"], none_steps, kalman_steps))

# In this process: explicit noises are recorded as given; an automatic
# measurement noise never goes below 0.05 mm.
for options, expected in (
        (("--tracking-filter", "kalman", "--kalman-process-noise", "50",
          "--kalman-measurement-noise", "0.5", "--tracking-noise", "1"), (50.0, 0.5)),
        (("--tracking-filter", "kalman", "--tracking-noise", "0.01"), (20.0, 0.05))):
    from paraview import servermanager

    pipeline = PlanPipeline(simple.OutputPort(phantom, 1)).configure(plan_options(*options))
    pipeline.simulator.UpdatePipeline()
    field = servermanager.Fetch(pipeline.simulator).GetFieldData()

    def value(name):
        array = field.GetAbstractArray("Parameter." + name)
        return None if array is None else array.GetValue(0)

    check(value("tracking_filter") == "kalman", "%s: Parameter.tracking_filter %r"
          % (options, value("tracking_filter")))
    got = (value("kalman_process_noise_mm_per_s2"), value("kalman_measurement_noise_mm"))
    check(got[0] == expected[0] and got[1] is not None and abs(got[1] - expected[1]) < 1e-12,
          "%s: recorded process and measurement noise %s, expected %s" % (options, got, expected))
    for proxy in (pipeline.waveform, pipeline.simulator, pipeline.corridor):
        simple.Delete(proxy)

# A sweep varies the filter like any choice, and checks its values.
members = sweep_members(argparse.Namespace(param=["tracking-filter=none,kalman"], members=2),
                        ["--centerline", centerline, "--out", tmp])[1]
check([(m.tracking_filter, m.seed) for _, m in members] ==
      [("none", 0), ("none", 1), ("kalman", 0), ("kalman", 1)],
      "sweep members %s" % [(m.tracking_filter, m.seed) for _, m in members])
try:
    sweep_members(argparse.Namespace(param=["tracking-filter=none,fancy"], members=1),
                  ["--centerline", centerline, "--out", tmp])
    failures.add("a sweep accepted tracking-filter=fancy")
except MRNavError as error:
    check("--tracking-filter" in str(error) and "fancy" in str(error),
          "the sweep's error does not name the option and value: %s" % error)

# Bad values: status 2, one line naming the option, nothing written.
for option, value in (("--tracking-filter", "fancy"), ("--kalman-process-noise", "0"),
                      ("--kalman-process-noise", "nan"), ("--kalman-measurement-noise", "-1"),
                      ("--kalman-force-uncertainty", "-1"), ("--kalman-force-uncertainty", "80")):
    out = os.path.join(tmp, "bad")
    run = run_mrnav("plan", "--centerline", centerline, option, value, "--out", out)
    said = [line for line in run.stderr.splitlines() if line.startswith("mrnav: ")]
    check(run.returncode == 2, "%s %s: status %d, expected 2" % (option, value, run.returncode))
    check(len(said) == 1 and option in said[0] and "Traceback" not in run.stderr,
          "%s %s: expected one 'mrnav:' line naming it, got: %s"
          % (option, value, run.stderr.strip()[-400:]))
    check(not os.path.exists(out), "%s %s left %s behind" % (option, value, out))

failures.finish("tracking filter: " + summary)
