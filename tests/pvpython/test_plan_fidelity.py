"""The plan's fidelity options through the real command line, on straight
vessels of radius 2.4 mm (one along x, one along the x-z diagonal so that
the commands have x and z parts):

(a) --patient-position FFS against HFS: the scanner's x and z are mirrored
    (FFS: x, y, z = R, P, I), y is the same, the patient-frame commands are
    the same run; waveform.csv, timeseries.csv and report.json say so;
(b) the interleave as played: --duty-cycle 0.5 (without gravity, so that
    G_max is not reached) about doubles every command of --duty-cycle 1,
    waveform.csv has no gradient in the last 25 ms of every 50 ms period
    and its switches pass the PNS check; with gravity and --duty-cycle 0.8
    the sphere sinks between its image and the sample (timeseries.csv's
    y_mm below measured_y_mm), which it does not at --duty-cycle 1;
(c) --b0 0.5 T (below permendur's saturation) raises every command by
    Ms / (3 B0 / mu0) = 1.9496e6 / 1.19366e6;
(d) --start-offset 0,0,1 starts 1 mm off the path, and the controller brings
    it within 0.1 mm after 2 s;
(e) a bad value of each new option in a sweep's --param exits 2 with one
    line naming it (the plan's own refusals are in test_bad_input_matrix);
(f) an unsafe plan (G_max 20 mT/m against gravity) suggests a change; the
    plan with the first suggested value is judged safe.
Plans run three at a time (each draws its pictures for ~10 s, mostly
waiting on the virtual display)."""

import csv
import json
import math
import os
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, centerline_polydata, run_mrnav, scratch  # noqa: E402

tmp = scratch("plan-fidelity")
failures = Failures()
check = failures.check
AXES = "xyz"
SATURATED_A_PER_M = 1.9496e6
MU0 = 4e-7 * math.pi


def straight(name, direction, length_mm=40.0, step_mm=0.5, radius_mm=2.4):
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    norm = math.sqrt(sum(c * c for c in direction))
    count = int(round(length_mm / step_mm)) + 1
    points = [tuple(step_mm * k * c / norm for c in direction) for k in range(count)]
    data = centerline_polydata(points, [list(range(count))], {
        "MaximumInscribedSphereRadius": (vtkDoubleArray, [radius_mm] * count)})
    path = os.path.join(tmp, name)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.Write()
    return path


diagonal = straight("diagonal.vtp", (1.0, 0.0, 1.0))
along_x = straight("along-x.vtp", (1.0, 0.0, 0.0))


class Plan:
    """One `mrnav plan` run into its own folder, with its files read back."""

    def __init__(self, name, centerline, options):
        self.name, self.options = name, list(options)
        self.out = os.path.join(tmp, name)
        # The files against the nominal run (--ensemble 0).
        run = run_mrnav("plan", "--centerline", centerline, "--ensemble", "0", *options,
                        "--out", self.out)
        self.said = run.stdout + run.stderr
        self.ok = check(run.returncode == 0, "plan %s (%s) failed (%d): %s"
                        % (name, " ".join(options), run.returncode, run.stderr[-800:]))
        self.report, self.series, self.waveform = {}, [], []
        if self.ok:
            with open(os.path.join(self.out, "report.json")) as f:
                self.report = json.load(f)
            self.series = self._csv("timeseries.csv")
            self.waveform = self._csv("waveform.csv")

    def _csv(self, name):
        with open(os.path.join(self.out, name), newline="") as f:
            return list(csv.DictReader(f))

    def column(self, table, name):
        return [float(row[name]) for row in getattr(self, table)]


WORKERS = 3


def run_plans(specs):
    with ThreadPoolExecutor(max_workers=WORKERS) as pool:
        futures = {name: pool.submit(Plan, name, line, options)
                   for name, (line, options) in specs.items()}
        return {name: future.result() for name, future in futures.items()}


def ratio_spread(base, scaled, expected, floor=0.5):
    """The largest |scaled / base / expected - 1| over the commands of the
    patient-frame columns whose base is above `floor` mT/m, and their count."""
    worst, count = 0.0, 0
    for axis in AXES:
        name = "g%s_mT_per_m" % axis
        for a, b in zip(base.column("series", name), scaled.column("series", name)):
            if abs(a) > floor:
                worst = max(worst, abs(b / a / expected - 1.0))
                count += 1
    return worst, count


plans = run_plans({
    "hfs": (diagonal, ["--no-suggestions"]),
    "ffs": (diagonal, ["--patient-position", "FFS", "--no-suggestions"]),
    "duty-1": (diagonal, ["--no-gravity", "--no-suggestions"]),
    "duty-0.5": (diagonal, ["--no-gravity", "--duty-cycle", "0.5", "--no-suggestions"]),
    "duty-0.8-gravity": (along_x, ["--duty-cycle", "0.8", "--gmax", "80", "--no-suggestions"]),
    "b0-0.5": (diagonal, ["--no-gravity", "--b0", "0.5", "--no-suggestions"]),
    "offset": (along_x, ["--start-offset", "0,0,1", "--no-suggestions"]),
    "unsafe": (along_x, ["--gmax", "20"]),
})
summary = []

# (a) The patient position: the scanner's axes, not the physics.
hfs, ffs = plans["hfs"], plans["ffs"]
if hfs.ok and ffs.ok:
    check(len(hfs.waveform) == len(ffs.waveform) > 2 and len(hfs.series) == len(ffs.series),
          "HFS and FFS runs differ in length: waveform %d / %d rows, series %d / %d"
          % (len(hfs.waveform), len(ffs.waveform), len(hfs.series), len(ffs.series)))
    for table, pattern in (("waveform", "g%s_mT_per_m"), ("series", "g%s_scanner_mT_per_m")):
        for axis, sign in zip(AXES, (-1.0, 1.0, -1.0)):
            name = pattern % axis
            if table == "series" and name not in hfs.series[0]:
                failures.add("timeseries.csv has no %s column" % name)
                continue
            a, b = hfs.column(table, name), ffs.column(table, name)
            worst = max(abs(sign * x - y) for x, y in zip(a, b))
            largest = max(abs(x) for x in a)
            check(worst <= 1e-6 * max(1.0, largest),
                  "%s %s: FFS should be %s HFS's; differs by up to %g mT/m (of %g)"
                  % (table, name, "minus" if sign < 0 else "equal to", worst, largest))
            if axis != "y":
                check(largest > 1.0, "%s %s is ~0 (%g): the mirroring is not seen"
                      % (table, name, largest))
    for axis in AXES:
        lps = hfs.column("series", "g%s_mT_per_m" % axis)
        check(lps == ffs.column("series", "g%s_mT_per_m" % axis),
              "the patient-frame g%s differs between HFS and FFS: not the same run" % axis)
        if "g%s_scanner_mT_per_m" % axis in hfs.series[0]:
            check(max(abs(x - y) for x, y in zip(
                lps, hfs.column("series", "g%s_scanner_mT_per_m" % axis))) < 1e-9,
                "HFS: the scanner's %s is not patient L, P, S's" % axis)
    check({row["patient_position"] for row in ffs.waveform} == {"FFS"},
          "waveform.csv of the FFS plan says %s" % {row["patient_position"]
                                                    for row in ffs.waveform})
    check(ffs.report["inputs"].get("patient_position") == "FFS" and
          ffs.report["gradients"].get("patient_position") == "FFS",
          "report.json of the FFS plan: inputs %s, gradients %s"
          % (ffs.report["inputs"].get("patient_position"),
             ffs.report["gradients"].get("patient_position")))
    check(ffs.report["inputs"].get("gravity_direction") == [0.0, 1.0, 0.0],
          "FFS is supine: gravity along +P, not %s" % ffs.report["inputs"].get("gravity_direction"))
    check("scanner frame (FFS: x, y, z = R, P, I)" in ffs.said and
          "scanner frame (HFS: x, y, z = L, P, S)" in hfs.said,
          "the frame is not said: %s / %s" % (hfs.said[-400:], ffs.said[-400:]))
    summary.append("(a) FFS mirrors x, z of HFS (max |gx| %.1f mT/m)"
                   % max(abs(x) for x in hfs.column("waveform", "gx_mT_per_m")))

# (b) The interleave: half of every period on, about twice the command,
# nothing played while imaging.
one, half = plans["duty-1"], plans["duty-0.5"]
PERIOD, WINDOW, RASTER = 0.05, 0.025, 1e-5
if one.ok and half.ok:
    worst, count = ratio_spread(one, half, 2.0)
    # The pulsed force meets nonlinear drag: not exactly twice.
    check(count > 10 and worst < 0.15, "duty cycle 0.5 / 1: commands x%.3f-x%.3f of %d, "
          "expected about x2" % (2.0 * (1 - worst), 2.0 * (1 + worst), count))
    peak = max(half.report["gradients"]["max_abs_mT_per_m"])
    check(peak < 40.0, "duty 0.5 reached G_max (%g mT/m): the doubling is clamped" % peak)
    inputs = half.report["inputs"]
    check(inputs.get("duty_cycle") == 0.5 and inputs.get("interleave_period_s") == PERIOD,
          "report inputs duty_cycle %s, interleave_period_s %s"
          % (inputs.get("duty_cycle"), inputs.get("interleave_period_s")))
    time = half.column("waveform", "time_s")
    g = list(zip(*(half.column("waveform", "g%s_mT_per_m" % a) for a in AXES)))
    clean = 0
    periods = int(time[-1] / PERIOD) - 1
    for k in range(periods):
        start = k * PERIOD
        middle = start + WINDOW + 0.5 * (PERIOD - WINDOW)
        i = max(j for j in range(len(time)) if time[j] <= middle)
        # The piece across the imaging window's middle spans all of it, at zero.
        if (i + 1 < len(time) and time[i] <= start + WINDOW + RASTER and
                time[i + 1] >= start + PERIOD - RASTER and
                max(map(abs, g[i] + g[i + 1])) == 0.0):
            clean += 1
        on = [max(map(abs, g[j])) for j in range(len(time))
              if start + 0.005 < time[j] < start + WINDOW - 0.005]
        check(not on or min(on) > 0.5, "period %d: the propulsion window carries %s mT/m"
              % (k, min(on) if on else None))
    check(periods > 10 and clean == periods,
          "waveform.csv: %d of %d imaging windows free of gradient" % (clean, periods))
    pns = half.report["gradients"].get("pns_max_percent", 1e9)
    check(pns <= 100.0, "the switches stimulate nerves: PNS %s %%" % pns)
    summary.append("(b) duty 0.5: x2 within %.0f %% on %d commands (peak %.1f mT/m), %d clean "
                   "imaging windows, PNS %.0f %%" % (100 * worst, count, peak, clean, pns))

# (b) With gravity: the sphere sinks from its image to the sample.
sinking = plans["duty-0.8-gravity"]
if sinking.ok and plans["hfs"].ok:
    late = [row for row in sinking.series if float(row["time_s"]) > 1.0]
    drops = [float(r["y_mm"]) - float(r["measured_y_mm"]) for r in late]
    check(len(drops) > 5 and min(drops) > 0.02,
          "duty 0.8 with gravity: the sphere should be below (+y) its last image at every "
          "sample, by %s mm" % (["%.3f" % d for d in drops[:8]]))
    steady = [abs(float(r["y_mm"]) - float(r["measured_y_mm"])) for r in plans["hfs"].series]
    check(max(steady) < 1e-9, "duty 1 without noise or latency: measured differs from true "
          "by %g mm" % max(steady))
    summary.append("(b) duty 0.8 with gravity: %.3f-%.3f mm sunk since the image"
                   % (min(drops), max(drops)))

# (c) B0 below saturation: M = 3 B0 / mu0, the command up by Ms / M.
low = plans["b0-0.5"]
if one.ok and low.ok:
    expected = SATURATED_A_PER_M / (3.0 * 0.5 / MU0)
    worst, count = ratio_spread(one, low, expected)
    check(count > 10 and worst < 1e-4, "B0 0.5 T / 3 T: commands off x%.6f by up to %.2e "
          "(%d)" % (expected, worst, count))
    effective = low.report["inputs"].get("effective_magnetisation_A_per_m")
    check(effective is not None and abs(effective / 1.19366e6 - 1) < 1e-5,
          "report inputs effective_magnetisation_A_per_m %s, expected 1.19366e6" % effective)
    check(low.report["inputs"].get("b0_T") == 0.5, "report inputs b0_T %s"
          % low.report["inputs"].get("b0_T"))
    summary.append("(c) B0 0.5 T: x%.5f within %.1e" % (expected, worst))

# (d) A start 1 mm off the path, corrected.
offset = plans["offset"]
if offset.ok:
    times = offset.column("series", "time_s")
    deviation = offset.column("series", "deviation_mm")
    late = [d for t, d in zip(times, deviation) if t >= 2.0 - 1e-9]
    check(abs(deviation[0] - 1.0) < 0.01, "the first deviation is %g mm, expected 1 mm"
          % deviation[0])
    check(late and max(late) < 0.1, "the deviation after 2 s reaches %s mm (< 0.1 expected)"
          % (max(late) if late else "no sample"))
    check(offset.report["inputs"].get("start_offset_mm") == [0.0, 0.0, 1.0],
          "report inputs start_offset_mm %s" % offset.report["inputs"].get("start_offset_mm"))
    summary.append("(d) offset: first deviation %.3f mm, after 2 s <= %.3f mm"
                   % (deviation[0], max(late) if late else float("nan")))

# (e) Bad values of the new options as a sweep's --param.
bad_params = [("b0=3,0", "b0"), ("duty-cycle=1,1.5", "duty-cycle"),
              ("magnetisation=-1", "magnetisation"), ("sphere-density=0", "sphere-density"),
              ("blood-viscosity=nan", "blood-viscosity"), ("gains=fancy", "gains"),
              ("patient-position=HFS,XYZ", "patient-position"),
              ("curvature-width=-1", "curvature-width"), ("rms-fraction=2", "rms-fraction"),
              ("rms-window=0", "rms-window"), ("start-offset=1,2", "start-offset"),
              ("gravity-direction=0,0,0", "gravity-direction")]


def bad_sweep(case):
    param, named = case
    out = os.path.join(tmp, "bad-" + named)
    run = run_mrnav("sweep", "--centerline", along_x, "--param", param, "--out", out)
    lines = [line for line in run.stderr.splitlines() if line.strip()]
    problems = []
    if run.returncode != 2:
        problems.append("status %d" % run.returncode)
    if len(lines) != 1 or named not in lines[0]:
        problems.append("message %r does not name %s in one line" % (run.stderr[-400:], named))
    if os.path.exists(os.path.join(out, "sweep.csv")):
        problems.append("sweep.csv written")
    return param, problems, lines[:1]


# (f) What would make an unsafe plan safe, tried (the second plan runs
# beside (e)).
unsafe = plans["unsafe"]
extra = ThreadPoolExecutor(max_workers=WORKERS)
rerun = None
if unsafe.ok:
    check(not unsafe.report["feasible"], "G_max 20 mT/m against gravity was judged safe")
    suggestions = unsafe.report.get("suggestions")
    # An unsafe plan always gets its suggestions (the plan's default): none
    # is a failure, never a skip.
    if not suggestions:
        failures.add("(f): the unsafe plan's report.json has %s"
                     % ("no 'suggestions'" if suggestions is None else "'suggestions': []"))
    else:
        usable = [s for s in suggestions if s.get("value") is not None
                  and s.get("verdict_then") == "safe"]
        for s in usable:
            line = "would be safe with --%s %g" % (s["parameter"], s["value"])
            check(line in unsafe.said, "the plan does not say '%s': %s" % (line, unsafe.said[-600:]))
        if not usable:
            check("no single change was found" in unsafe.said,
                  "no suggestion has a value and the plan does not say so: %s"
                  % unsafe.said[-600:])
            failures.add("no suggestion makes G_max 20 mT/m safe: %s" % suggestions)
        else:
            first = usable[0]
            option = "--" + first["parameter"]
            value = "%r" % first["value"]
            gmax = [] if first["parameter"] == "gmax" else ["--gmax", "20"]
            rerun = extra.submit(Plan, "suggested", along_x, gmax + [
                "%s=%s" % (option, value), "--no-suggestions"])

bad_runs = [extra.submit(bad_sweep, case) for case in bad_params]

for param, problems, said in (future.result() for future in bad_runs):
    if check(not problems, "sweep --param %s: %s" % (param, "; ".join(problems))):
        print("ok: --param %s -> %s" % (param, said[0]), file=sys.__stdout__)
summary.append("(e) %d bad --param values refused" % len(bad_params))
if rerun is not None:
    rerun = rerun.result()
    if rerun.ok:
        check(rerun.report["feasible"], "%s %s was suggested, but the plan with it is "
              "not safe: %s" % (option, value, rerun.report["unsafe_reasons"]))
    summary.append("(f) %s %s suggested, judged %s" % (
        option, value, "safe" if rerun.ok and rerun.report["feasible"] else "NOT safe"))
extra.shutdown()

failures.finish("plan fidelity: " + "; ".join(summary))
