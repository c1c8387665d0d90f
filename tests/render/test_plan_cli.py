"""`mrnav plan` on a phantom centerline file: every file of CLI.md,
report.json in its schema, the timeseries columns, the whole run in
trajectory.vtp (the simulator is time-aware), a signed Pulseq file, the
pictures against their baselines, and refusal of bad input without output."""

import csv
import hashlib
import json
import math
import os
import shutil
import sys

import mrnav
from mrnav.cli import main
from mrnav.files import write_polydata

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "baselines"))
from compare import compare_to_baseline  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import picture_checks  # noqa: E402

simple = mrnav.load_plugin()
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
failures = []

phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = os.path.join(tmp, "plan-straight.vtp")
write_polydata(simple.OutputPort(phantom, 1), centerline)

out = os.path.join(tmp, "plan-out")
shutil.rmtree(out, ignore_errors=True)
status = main(["plan", "--centerline", centerline, "--preset", "paper", "--ensemble", "0",
               "--out", out])
if status != 0:
    failures.append("plan on the straight phantom failed with status %s" % status)
expected = ["report.json", "centerline.vtp", "corridor.vtp", "trajectory.vtp", "timeseries.csv",
            "waveform.csv", "gradients.seq", "scene.png", "curvature.png", "flow.png", "gradients.png", "dbdt.png"]
for name in expected:
    if not os.path.isfile(os.path.join(out, name)):
        failures.append("plan did not write %s" % name)
if not failures:
    report = json.load(open(os.path.join(out, "report.json")))
    for key in ("version", "preset", "inputs", "path", "outcome", "gradients", "limits",
                "feasible", "cues", "timing_ms"):
        if key not in report:
            failures.append("report.json has no '%s'" % key)
    for section, keys in (("path", ["length_mm", "max_curvature_per_mm", "min_vessel_radius_mm",
                                    "min_corridor_radius_mm"]),
                          ("outcome", ["reached_target", "transit_time_s", "max_deviation_mm",
                                       "rms_deviation_mm", "corridor_violations"]),
                          ("gradients", ["max_abs_mT_per_m", "max_norm_mT_per_m",
                                         "max_slew_T_per_m_per_s", "max_dbdt_T_per_s",
                                         "pns_max_percent"]),
                          ("timing_ms", ["centerline", "simulation", "waveform", "total"])):
        for key in keys:
            if key not in report.get(section, {}):
                failures.append("report.json %s has no '%s'" % (section, key))
    if report.get("version") != mrnav.__version__:
        failures.append("report.json version %s, the package is %s (CMake's project "
                        "version and pvpython/mrnav/__init__.py must agree)"
                        % (report.get("version"), mrnav.__version__))
    if report.get("preset") != "paper":
        failures.append("report.json records preset %s" % report.get("preset"))
    if not report["outcome"]["reached_target"] or not report["feasible"]:
        failures.append("the paper preset should navigate the straight phantom: %s" % report["cues"])
    if abs(report["path"]["min_vessel_radius_mm"] - 3.0) > 1e-6:
        failures.append("min vessel radius %s, the phantom has 3 mm" % report["path"]["min_vessel_radius_mm"])
    if abs(report["path"]["min_corridor_radius_mm"] - 2.6) > 1e-6:
        failures.append("min corridor radius %s, expected 3 - 0.3 - 0.1 mm" % report["path"]["min_corridor_radius_mm"])
    # The analytic steady gradient (the default flow: constant, 1 ml/s): the
    # feed-forward balances the drag of the blood passing the sphere. Paper
    # preset (PHYSICS.md): F = 1/2 rho C_d A (u - v)^2 with rho 1025 kg/m3,
    # C_d 0.47, A = pi r_s^2, r_s 0.3 mm, no gravity; G = F / (M V), M 1.9496e6
    # A/m, V = 4/3 pi r_s^3. Blood at the centreline of the 3 mm vessel:
    # u = 2 Q / (pi R^2) = 70.74 mm/s (Poiseuille); the sphere at the paper's
    # setpoint V0 + (R_s - R_GC)/R0 v_R on a straight path = 10 + (0.3 - 2.6)
    # = 7.7 mm/s, with the flow. G = 1.2274 mT/m, all on the vessel's axis.
    r_s, moment = 0.3e-3, 1.9496e6
    u = 2 * 1e-6 / (math.pi * 3e-3 ** 2)
    v = 10e-3 + (0.3e-3 - 2.6e-3) / 1e-3 * 1e-3
    steady = (0.5 * 1025 * 0.47 * math.pi * r_s ** 2 * (u - v) ** 2
              / (moment * 4.0 / 3.0 * math.pi * r_s ** 3) * 1e3)
    # The PID settles to within 0.4 % (measured 1.2242 mT/m at most, the
    # sphere 0.1 mm/s faster than the setpoint); 1 % is the tolerance.
    peak = report["gradients"]["max_norm_mT_per_m"]
    if abs(peak - steady) > 0.01 * steady:
        failures.append("paper-preset max |G| %.4f mT/m, the steady gradient is %.4f mT/m +- 1 %%"
                        % (peak, steady))
    if max(report["gradients"]["max_abs_mT_per_m"][:2]) > 1e-6:
        failures.append("the straight vessel runs along z, yet Gx, Gy reach %s mT/m"
                        % report["gradients"]["max_abs_mT_per_m"][:2])
    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
    middle = rows[len(rows) // 4: 3 * len(rows) // 4]
    norms = sorted(math.sqrt(sum(float(row["g%s_mT_per_m" % a]) ** 2 for a in "xyz"))
                   for row in middle)
    if not norms or abs(norms[len(norms) // 2] - steady) > 0.01 * steady:
        failures.append("the steady middle of the run commands %s mT/m (median), expected %.4f"
                        % (norms[len(norms) // 2] if norms else None, steady))
    header = next(csv.reader(open(os.path.join(out, "timeseries.csv"))))
    for column in ("time_s", "abscissa_mm", "x_mm", "y_mm", "z_mm", "speed_m_per_s",
                   "setpoint_speed_m_per_s", "blood_speed_m_per_s", "deviation_mm",
                   "curvature_per_mm", "flow_ml_per_s", "gx_mT_per_m", "gy_mT_per_m",
                   "gz_mT_per_m", "dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s"):
        if column not in header:
            failures.append("timeseries.csv has no %s column" % column)
    with open(os.path.join(out, "gradients.seq"), "rb") as f:
        seq = f.read()
    signed, _, signature = seq.partition(b"\n[SIGNATURE]")
    if b"Hash " + hashlib.md5(signed).hexdigest().encode() not in signature:
        failures.append("gradients.seq: the MD5 signature does not match")
    trajectory = simple.XMLPolyDataReader(FileName=[os.path.join(out, "trajectory.vtp")])
    trajectory.UpdatePipeline()
    last_time = trajectory.PointData["Time"].GetRange()[1]
    if abs(last_time - report["outcome"]["transit_time_s"]) > 0.05:
        failures.append("trajectory.vtp ends at t = %.2f s, the run at %.2f s"
                        % (last_time, report["outcome"]["transit_time_s"]))
    for name in ("scene.png", "curvature.png", "flow.png", "gradients.png", "dbdt.png"):
        problem = compare_to_baseline(os.path.join(out, name), "plan-straight-" + name)
        if problem:
            failures.append(problem)
    # What the pictures must show besides matching: +-G_max, the curvature
    # over the whole path (and not past it), the 3D marks (a centerline file
    # has no lumen surface: the vessel of its radius stands in).
    from mrnav.charts import PATH_RGB

    failures += picture_checks.check_gradient_limits(os.path.join(out, "gradients.png"),
                                                     "gradients.png")
    failures += picture_checks.check_curve_spans(os.path.join(out, "curvature.png"),
                                                 "curvature.png", PATH_RGB)
    failures += picture_checks.check_3d_annotations(os.path.join(out, "scene.png"), "scene.png")
    if any(name.startswith(".partial") for name in os.listdir(out)):
        failures.append("a scratch folder was left behind")

# Bad input: a centerline without radius, a negative Tp, an unknown flow file.
noradius = os.path.join(tmp, "plan-noradius.vtp")
bare = simple.PassArrays(Input=simple.OutputPort(phantom, 1), PointDataArrays=["Abscissas"])
write_polydata(bare, noradius)
for arguments, why in ((["--centerline", noradius], "centerline without radius"),
                       (["--centerline", centerline, "--tp", "-1"], "negative Tp"),
                       (["--centerline", centerline, "--flow", "nosuch.csv"], "missing flow file")):
    bad = os.path.join(tmp, "plan-bad")
    shutil.rmtree(bad, ignore_errors=True)
    status = main(["plan", "--out", bad] + arguments)
    if status != 2:
        failures.append("%s: exit status %s, expected 2" % (why, status))
    if os.path.isdir(bad) and os.listdir(bad):
        failures.append("%s: files were written: %s" % (why, os.listdir(bad)))

for failure in failures:
    print("FAIL:", failure, file=sys.__stdout__)
sys.exit(1 if failures else 0)
