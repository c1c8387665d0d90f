"""`mrnav sweep` through the launcher, on the straight phantom's centerline:
- the grid and its members come in a fixed order with their seeds;
- a row equals the `mrnav plan` run of the same options;
- tracking-noise seeds make members differ;
- on 2 MPI ranks the file is byte-identical to the serial one;
- bad input exits 2 with one line naming the problem, and writes no file."""

import csv
import json
import math
import os
import shutil
import subprocess
import sys

import mrnav
from mrnav.plugin import child_environment

simple = mrnav.load_plugin()
ROOT = os.environ["MRNAV_ROOT"]
tmp = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "sweep-cli")
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
failures = []
# Parts that could not run here (no mpirun): the test then ends as a skip
# (status 77), never as a pass.
skipped = []
PICTURES = ["sweep-deviation.png", "sweep-feasible.png"]


def check(condition, message):
    if not condition:
        failures.append(message)


def mrnav_cli(*args):
    """./mrnav with this environment, as the launcher wants it."""
    env = child_environment(for_launcher=True)
    run = subprocess.run([os.path.join(ROOT, "mrnav")] + list(args), env=env,
                         capture_output=True, text=True, timeout=300)
    return run.returncode, run.stdout, run.stderr


def uniform(png):
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    return all(scalars.GetRange(c)[0] == scalars.GetRange(c)[1]
               for c in range(scalars.GetNumberOfComponents()))


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


phantom = simple.MRNavVesselPhantom(Shape=0)
centerline = os.path.join(tmp, "straight.vtp")
simple.SaveData(centerline, proxy=simple.OutputPort(phantom, 1), DataMode="Binary")

# The nominal verdict (--ensemble 0): the members' verdicts under model
# error are the robust sweep's below.
grid = ["--param", "sphere-radius=0.2,0.3", "--param", "flow=constant,normal", "--members", "2",
        "--tracking-noise", "0.05", "--seed", "5", "--ensemble", "0"]
serial = os.path.join(tmp, "serial")
status, out, err = mrnav_cli("sweep", "--centerline", centerline, *grid, "--out", serial)
check(status == 0, "the serial sweep failed (%s): %s" % (status, err.strip()))
rows = read_rows(os.path.join(serial, "sweep.csv")) if status == 0 else []
check(len(rows) == 8, "%d rows, expected 2 x 2 grid points x 2 members" % len(rows))
if rows:
    check(list(rows[0])[:4] == ["member", "sphere-radius", "flow", "seed"] and
          all(key in rows[0] for key in ("feasible", "reached_target", "max_deviation_mm",
                                         "max_norm_mT_per_m", "pns_max_percent")),
          "columns %s" % list(rows[0]))
    expected = [(r, f, s) for r in ("0.2", "0.3") for f in ("constant", "normal") for s in ("5", "6")]
    found = [(row["sphere-radius"], row["flow"], row["seed"]) for row in rows]
    check(found == expected, "grid order %s, expected the last --param fastest, then the seeds"
          % found)
    check([row["member"] for row in rows] == [str(n) for n in range(8)], "member numbers")
    for row in rows:
        check(row["feasible"] in ("0", "1") and row["reached_target"] in ("0", "1") and
              int(row["feasible"]) <= int(row["reached_target"]),
              "member %s: feasible %s, reached %s" % (row["member"], row["feasible"],
                                                      row["reached_target"]))
        check(float(row["max_deviation_mm"]) > 0.0 and float(row["max_norm_mT_per_m"]) > 0.0,
              "member %s has no deviation or no gradient" % row["member"])
        # --ensemble 0: the verdict is the nominal one, with no probability.
        check(row["verdict"] == ("safe" if row["feasible"] == "1" else "unsafe") and
              row["success_probability"] == "",
              "member %s: verdict %r, probability %r against feasible %s"
              % (row["member"], row["verdict"], row["success_probability"], row["feasible"]))
    for first, second in zip(rows[0::2], rows[1::2]):
        check(first["max_deviation_mm"] != second["max_deviation_mm"],
              "members %s and %s (seeds 5 and 6, tracking noise 0.05 mm) are identical"
              % (first["member"], second["member"]))
    # Under model error each member is judged by its ensemble: members whose
    # plants are all the nominal one succeed as the nominal run does.
    robust_dir = os.path.join(tmp, "robust")
    status, out, err = mrnav_cli(
        "sweep", "--centerline", centerline, "--param", "sphere-radius=0.3", "--ensemble", "3",
        "--uncertainty",
        "magnetisation=0,drag=0,sphere-radius=0,flow-amplitude=0,flow-phase=0,gradient=0",
        "--out", robust_dir)
    check(status == 0, "the sweep with --ensemble failed (%s): %s" % (status, err.strip()))
    robust = read_rows(os.path.join(robust_dir, "sweep.csv")) if status == 0 else []
    for row in robust:
        check(row["verdict"] == ("safe" if row["feasible"] == "1" else "unsafe") and
              float(row["success_probability"]) == (1.0 if row["feasible"] == "1" else 0.0),
              "--ensemble 3 of the nominal plant: verdict %r, probability %r, feasible %s"
              % (row["verdict"], row["success_probability"], row["feasible"]))
    check(len(robust) == 1, "%d rows of the one-point sweep" % len(robust))
    for picture in PICTURES:
        image = os.path.join(serial, picture)
        check(os.path.isfile(image) and not uniform(image), "%s is missing or blank" % picture)

    # The last member is the plan with its options.
    plan_dir = os.path.join(tmp, "plan")
    status, out, err = mrnav_cli("plan", "--centerline", centerline, "--sphere-radius", "0.3",
                                 "--flow", "normal", "--tracking-noise", "0.05", "--seed", "6",
                                 "--ensemble", "0", "--out", plan_dir)
    check(status == 0, "the reference plan failed: %s" % err.strip())
    if status == 0:
        with open(os.path.join(plan_dir, "report.json")) as f:
            report = json.load(f)
        last = rows[-1]
        pairs = [("max_deviation_mm", report["outcome"]["max_deviation_mm"]),
                 ("max_norm_mT_per_m", report["gradients"]["max_norm_mT_per_m"]),
                 ("pns_max_percent", report["gradients"]["pns_max_percent"])]
        for key, value in pairs:
            check(abs(float(last[key]) - value) <= 1e-8 * max(1.0, abs(value)),
                  "member 7 %s = %s, the plan says %r" % (key, last[key], value))
        check(last["feasible"] == str(int(report["feasible"])) and
              last["reached_target"] == str(int(report["outcome"]["reached_target"])),
              "member 7's verdict differs from the plan's")

# On two MPI ranks: the same file, byte for byte.
if shutil.which("mpirun") is None:
    skipped.append("the byte-equality on 2 MPI ranks and the flow file on 2 ranks: mpirun is "
                   "missing (apt-get install openmpi-bin)")
elif not rows:
    failures.append("no serial sweep.csv to compare the 2-rank run with")
else:
    ranks = os.path.join(tmp, "ranks")
    status, out, err = mrnav_cli("sweep", "--centerline", centerline, *grid, "--np", "2",
                                 "--out", ranks)
    check(status == 0, "the sweep on 2 ranks failed (%s): %s %s" % (status, out, err))
    check("on 2 ranks" in out, "the sweep did not run on 2 ranks: %s" % out)
    if status == 0:
        with open(os.path.join(serial, "sweep.csv"), "rb") as a, \
                open(os.path.join(ranks, "sweep.csv"), "rb") as b:
            check(a.read() == b.read(), "sweep.csv on 2 ranks differs from the serial one")
        check(sorted(os.listdir(ranks)) == PICTURES + ["sweep.csv"],
              "the MPI run left %s" % sorted(os.listdir(ranks)))

# A sphere too large for the vessel is a result of the sweep, not its end:
# the row says why it could not run, and the other members still run.
status, out, err = mrnav_cli("sweep", "--centerline", centerline, "--param",
                             "sphere-radius=0.3,2.9", "--out", os.path.join(tmp, "too-large"))
check(status == 0, "a member that cannot run stopped the sweep: %s" % err.strip())
if status == 0:
    fits, too_large = read_rows(os.path.join(tmp, "too-large", "sweep.csv"))
    check(fits["error"] == "" and fits["termination"] == "reached-target",
          "the 0.3 mm sphere: %s / %s" % (fits["termination"], fits["error"]))
    check(too_large["feasible"] == "0" and too_large["termination"] == "not-run" and
          "corridor" in too_large["error"] and too_large["max_deviation_mm"] == "",
          "the 2.9 mm sphere in a 3 mm vessel: %s" % dict(too_large))
    check("could not run" in out, "no warning about the member that could not run: %s" % out)

# A flow file on MPI ranks: each rank must read all of it (a ParaView reader
# gives a rank only its piece), so the rows match the serial ones.
flow_file = os.path.join(tmp, "flow.csv")
with open(flow_file, "w") as f:
    f.write("time,flow\n")
    for k in range(21):  # one 1 s period, closed: the last sample repeats the first
        f.write("%.2f,%.6f\n" % (0.05 * k, 1.0 + 0.5 * math.sin(2.0 * math.pi * 0.05 * k)))
flow_grid = ["--param", "flow=constant,%s" % flow_file, "--preset", "paper", "--ensemble", "0"]
outputs = []
for ranks in ("1", "2") if shutil.which("mpirun") else ("1",):
    folder = os.path.join(tmp, "flow-file-np" + ranks)
    status, out, err = mrnav_cli("sweep", "--centerline", centerline, *flow_grid, "--np", ranks,
                                 "--out", folder)
    check(status == 0, "the flow-file sweep on %s rank(s) failed: %s" % (ranks, err.strip()))
    if status == 0:
        outputs.append(read_rows(os.path.join(folder, "sweep.csv")))
for rows_of_run in outputs:
    check(all(row["error"] == "" for row in rows_of_run),
          "a flow-file member did not run: %s" % [row["error"] for row in rows_of_run])
if len(outputs) == 2:
    check(outputs[0] == outputs[1], "the flow-file sweep differs on 2 ranks")

# Members without noise are the same run: said, not hidden.
status, out, err = mrnav_cli("sweep", "--centerline", centerline, "--ensemble", "0", "--param", "gmax=40",
                             "--members", "2", "--out", os.path.join(tmp, "no-noise"))
check(status == 0 and "identical" in out, "no warning about noiseless members: %s" % out)

# The fidelity options vary like the others; an X,Y,Z option's values are
# separated by ';'. The patient position turns the scanner's axes, not the
# run: the same deviation and |G| (a norm) either way.
status, out, err = mrnav_cli("sweep", "--centerline", centerline, "--ensemble", "0", "--param",
                             "start-offset=0,0,0;1,0,0", "--param", "patient-position=HFS,FFS",
                             "--out", os.path.join(tmp, "fidelity"))
check(status == 0, "the sweep of start-offset and patient-position failed: %s" % err.strip())
if status == 0:
    rows = read_rows(os.path.join(tmp, "fidelity", "sweep.csv"))
    check([(row["start-offset"], row["patient-position"]) for row in rows] ==
          [("0,0,0", "HFS"), ("0,0,0", "FFS"), ("1,0,0", "HFS"), ("1,0,0", "FFS")],
          "fidelity grid %s" % [(row["start-offset"], row["patient-position"]) for row in rows])
    if len(rows) == 4:
        for hfs, ffs in (rows[0:2], rows[2:4]):
            check(all(hfs[key] == ffs[key] for key in ("max_deviation_mm", "max_norm_mT_per_m",
                                                       "feasible")),
                  "HFS and FFS members differ: %s / %s" % (dict(hfs), dict(ffs)))
        check(abs(float(rows[2]["max_deviation_mm"]) - 1.0) < 0.01 and
              float(rows[0]["max_deviation_mm"]) < 0.1,
              "a 1 mm start offset gives a largest deviation of %s mm (none: %s mm)"
              % (rows[2]["max_deviation_mm"], rows[0]["max_deviation_mm"]))

# Bad input: exit 2, one line that names it, nothing written.
for param, named in (("color=1,2", "color"), ("tp=0.1,-1", "tp=-1"), ("tp=0.1,abc", "abc"),
                     ("flow=constant,pulsing", "pulsing")):
    bad = os.path.join(tmp, "bad-" + param.split("=")[0])
    status, out, err = mrnav_cli("sweep", "--centerline", centerline, "--param", param,
                                 "--out", bad)
    lines = [line for line in err.splitlines() if line.strip()]
    check(status == 2 and len(lines) == 1 and named in lines[0],
          "--param %s: status %s, message %r" % (param, status, err))
    check(not os.path.exists(os.path.join(bad, "sweep.csv")), "--param %s wrote a file" % param)

for failure in failures:
    print("FAIL:", failure, file=sys.__stderr__)
if skipped and not failures:
    print("SKIPPED: %s" % "; ".join(skipped), file=sys.__stdout__)
sys.exit(1 if failures else 77 if skipped else 0)
