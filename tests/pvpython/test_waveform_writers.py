"""The scanner-side writers on a simulated plan (helix phantom, paper
preset): the Pulseq file read back by an independent reader (signature,
sections, waveform at every breakpoint), the CSV, the frame both state (the
scanner's axes and the patient position; feet first mirrors x and z), the
safety interlock (refusal writes nothing and names each violation; the
override is recorded) and report.json against the pipeline's own figures,
its suggestions included."""

import csv
import json
import os
import sys

import mrnav
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pulseq_reader import PulseqFile  # noqa: E402

simple = mrnav.load_plugin()
mrnav.plugin.quiet_vtk_errors()
tmp = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "waveform-writers")
os.makedirs(tmp, exist_ok=True)
for name in os.listdir(tmp):
    os.remove(os.path.join(tmp, name))
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def last_error(writer):
    writer.UpdatePropertyInformation()
    return writer.GetProperty("LastErrorMessage").GetData()


phantom = simple.MRNavVesselPhantom(Shape=1)
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1))
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), Preset=0)
simulator.UpdatePipeline(time=simulator.TimestepValues[-1])
waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1))
waveform.UpdatePipeline()
table = servermanager.Fetch(waveform)
times = [table.GetColumnByName("time_s").GetValue(n) for n in range(table.GetNumberOfRows())]
grads = [[table.GetColumnByName("g%s_mT_per_m" % a).GetValue(n) * 1e-3 for a in "xyz"]
         for n in range(table.GetNumberOfRows())]
peak = max(abs(g) for row in grads for g in row) * 1e3
check(peak > 0.5, "the paper preset should command some gradient (max %.3f mT/m)" % peak)

# Pulseq, within the limits.
seq_path = os.path.join(tmp, "gradients.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=waveform, FileName=seq_path)
writer.UpdatePipeline()
check(last_error(writer) == "", "writing the .seq failed: %s" % last_error(writer))
seq = PulseqFile(seq_path)
check(seq.version == (1, 4, 1), "version %s, expected 1.4.1" % (seq.version,))
check(seq.signature_valid(), "the MD5 signature does not match the file")
for key, value in (("GradientRasterTime", 1e-5), ("BlockDurationRaster", 1e-5),
                   ("AdcRasterTime", 1e-7), ("RadiofrequencyRasterTime", 1e-6)):
    check(abs(float(seq.definitions.get(key, "nan")) - value) < 1e-15,
          "definition %s = %s, expected %g" % (key, seq.definitions.get(key), value))
check(seq.definitions.get("MRNavSafetyInterlock") == "passed",
      "interlock recorded as %s" % seq.definitions.get("MRNavSafetyInterlock"))
check(all(b[2] == 0 and b[6] == 0 for b in seq.blocks), "a gradient-only file has no RF or ADC")
read_times, read_grads = seq.waveform()
offset = float(seq.definitions["MRNavTimeOffset"])
check(abs(read_times[-1] - float(seq.definitions["TotalDuration"])) < 1e-9,
      "blocks last %.6f s, TotalDuration says %s" % (read_times[-1], seq.definitions["TotalDuration"]))
# Every breakpoint of the filter's waveform is a breakpoint of the file, at
# the same amplitude (Hz/m written to 9 digits).
lookup = {round(t / 1e-5): g for t, g in zip(read_times, read_grads)}
worst = 0.0
for t, g in zip(times, grads):
    key = round((t - offset) / 1e-5)
    if key not in lookup:
        failures.append("breakpoint t = %.5f s is missing from the .seq" % t)
        break
    worst = max(worst, max(abs(a - b) for a, b in zip(g, lookup[key])))
check(worst < 1e-9 * max(1.0, peak), "largest amplitude difference %.3g T/m" % worst)
check(all(abs(g) < 1e-15 for g in read_grads[0] + read_grads[-1]),
      "the sequence must start and end at zero")
# Pulseq's x, y, z are the scanner's axes, for the position the run had.
check(seq.definitions.get("PatientPosition") == "HFS",
      "PatientPosition %s" % seq.definitions.get("PatientPosition"))
check(seq.definitions.get("MRNavGradientFrame") == "scanner x, y, z (HFS: L, P, S)",
      "frame %s" % seq.definitions.get("MRNavGradientFrame"))
check(seq.definitions.get("MRNavRmsFraction") == "1" and
      seq.definitions.get("MRNavRmsWindow_s") == "10",
      "RMS limit %s over %s s" % (seq.definitions.get("MRNavRmsFraction"),
                                  seq.definitions.get("MRNavRmsWindow_s")))

# CSV: the same breakpoints in mT/m.
csv_path = os.path.join(tmp, "waveform.csv")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=waveform, FileName=csv_path)
writer.UpdatePipeline()
with open(csv_path) as f:
    rows = list(csv.DictReader(f))
check(list(rows[0]) == ["time_s", "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m", "frame",
                        "patient_position"],
      "CSV columns %s" % list(rows[0]))
check(all(r["frame"] == "scanner" and r["patient_position"] == "HFS" for r in rows),
      "the CSV does not state the scanner frame and HFS: %s" % rows[0])
by_time = {round(float(r["time_s"]) / 1e-5): [float(r["g%s_mT_per_m" % a]) for a in "xyz"]
           for r in rows}
csv_worst = max(max(abs(a * 1e3 - b) for a, b in zip(g, by_time[round(t / 1e-5)]))
                for t, g in zip(times, grads))
check(csv_worst < 1e-9, "CSV amplitudes differ by %.3g mT/m" % csv_worst)

# The same run recorded feet first supine: the files say FFS, and the
# scanner's x and z are the head-first ones mirrored (y, posterior, stays).
from vtkmodules.vtkCommonCore import vtkStringArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkTable  # noqa: E402

series = vtkTable()
series.DeepCopy(servermanager.Fetch(simulator, idx=1))
series.GetFieldData().RemoveArray("PatientPosition")
ffs_position = vtkStringArray()
ffs_position.SetName("PatientPosition")
ffs_position.InsertNextValue("FFS")
series.GetFieldData().AddArray(ffs_position)
ffs_source = simple.PVTrivialProducer()
ffs_source.GetClientSideObject().SetOutput(series)
ffs_wave = simple.MRNavGradientWaveform(Input=ffs_source)
ffs_seq_path = os.path.join(tmp, "gradients-ffs.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=ffs_wave, FileName=ffs_seq_path)
writer.UpdatePipeline()
check(last_error(writer) == "", "writing the FFS .seq failed: %s" % last_error(writer))
if check(os.path.isfile(ffs_seq_path), "the FFS .seq was not written"):
    ffs_seq = PulseqFile(ffs_seq_path)
    check(ffs_seq.definitions.get("PatientPosition") == "FFS" and
          ffs_seq.definitions.get("MRNavGradientFrame") == "scanner x, y, z (FFS: R, P, I)",
          "FFS definitions %s" % ffs_seq.definitions)
    ffs_times, ffs_grads = ffs_seq.waveform()
    check(ffs_times == read_times, "feet first moved the breakpoints")
    mirrored = max(max(abs(f[0] + h[0]), abs(f[1] - h[1]), abs(f[2] + h[2]))
                   for f, h in zip(ffs_grads, read_grads))
    check(mirrored < 1e-12, "FFS is not HFS with x and z mirrored (%.3g T/m)" % mirrored)
ffs_csv_path = os.path.join(tmp, "waveform-ffs.csv")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=ffs_wave, FileName=ffs_csv_path)
writer.UpdatePipeline()
with open(ffs_csv_path) as f:
    ffs_rows = list(csv.DictReader(f))
check(len(ffs_rows) == len(rows), "the FFS CSV has %d rows, the HFS one %d"
      % (len(ffs_rows), len(rows)))
check(all(r["frame"] == "scanner" and r["patient_position"] == "FFS"
          for r in ffs_rows), "the FFS CSV does not say FFS")

# The interlock judges with the waveform filter's limits (one verdict): the
# same run judged against a G_max below its peak is not safe, and the writer
# refuses it. Nothing is written; each reason is named.
strict = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1),
                                      MaximumGradient=0.5 * peak)
strict.UpdatePipeline()
strict_field = servermanager.Fetch(strict).GetFieldData()
check(strict_field.GetArray("Feasible").GetValue(0) == 0,
      "a G_max of half the peak should make the plan unsafe")
reasons = strict_field.GetAbstractArray("VerdictReasons")
check(reasons is not None and reasons.GetNumberOfValues() > 0 and
      "above G_max" in reasons.GetValue(0), "the verdict's reasons are not recorded")
check(abs(strict_field.GetArray("Limit.gmax_mT_per_m").GetValue(0) - 0.5 * peak) < 1e-12,
      "the strict filter's G_max is not recorded")
refused = os.path.join(tmp, "refused.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=strict, FileName=refused)
writer.UpdatePipeline()
message = last_error(writer)
check(not os.path.exists(refused), "the interlock let a file be written")
check(not [n for n in os.listdir(tmp) if n.startswith(".partial")], "a partial file was left")
writer.UpdatePropertyInformation()
check(writer.GetProperty("RefusedBySafetyInterlock").GetData() == 1,
      "the writer does not report the refusal")
check(message.startswith("safety interlock") and "above G_max" in message and
      ("%.2f mT/m" % (0.5 * peak)) in message, "refusal message: %r" % message)
writer.OverrideSafetyInterlock = 1
writer.UpdatePipeline()
if check(os.path.isfile(refused), "the override did not write the file"):
    overridden = PulseqFile(refused)
    check(overridden.definitions.get("MRNavSafetyInterlock") == "overridden",
          "override recorded as %s" % overridden.definitions.get("MRNavSafetyInterlock"))
    check("above G_max" in overridden.definitions.get("MRNavSafetyViolations", ""),
          "violations not recorded: %s" % overridden.definitions.get("MRNavSafetyViolations"))
    check(overridden.signature_valid(), "the overridden file's signature does not match")

# report.json from the same table.
report_path = os.path.join(tmp, "report.json")
writer = servermanager.writers.MRNavReportWriter(
    Input=waveform, FileName=report_path, InputsJson='{"image": "none", "tp_s": 0.1}',
    TimingJson='{"total": 12.5}')
writer.UpdatePipeline()
check(last_error(writer) == "", "report failed: %s" % last_error(writer))
with open(report_path) as f:
    report = json.load(f)
for key in ("version", "preset", "inputs", "path", "outcome", "gradients", "limits",
            "feasible", "cues", "timing_ms"):
    check(key in report, "report.json lacks '%s'" % key)
field = table.GetFieldData()
check(report["preset"] == "paper", "preset %s" % report["preset"])
check(report["inputs"]["image"] == "none" and report["inputs"]["tp_s"] == 0.1 and
      report["inputs"]["drag"] == "paper", "inputs %s" % report["inputs"])
check(report["timing_ms"] == {"total": 12.5}, "timing %s" % report["timing_ms"])
check(abs(report["gradients"]["max_abs_mT_per_m"][1] - field.GetArray("MaxAbsGradient").GetComponent(0, 1)) < 1e-12,
      "max |Gy| differs from the waveform's field data")
check(report["feasible"] == bool(field.GetArray("Feasible").GetValue(0)) and
      report["outcome"]["reached_target"], "verdict %s" % report["feasible"])
check(report["limits"]["gmax_mT_per_m"] == 40.0 and report["limits"]["pns_mode"] == "normal",
      "limits %s" % report["limits"])
check(report["limits"].get("rms_fraction") == 1.0 and report["limits"].get("rms_window_s") == 10.0,
      "RMS limits %s" % report["limits"])
gradients = report["gradients"]
check(gradients.get("frame") == "scanner" and gradients.get("patient_position") == "HFS",
      "gradients' frame %s, %s" % (gradients.get("frame"), gradients.get("patient_position")))
rms = gradients.get("max_rms_mT_per_m", [])
check(len(rms) == 3 and all(0.0 <= r <= m + 1e-9 for r, m in zip(rms, gradients["max_abs_mT_per_m"]))
      and any(r > 0.0 for r in rms), "max_rms_mT_per_m %s" % rms)
check(abs(rms[2] - field.GetArray("MaxRmsGradient").GetComponent(0, 2)) < 1e-12 if rms else False,
      "max RMS differs from the waveform's field data")
check(gradients.get("rms_window_s", 0.0) > 0.0 and
      gradients.get("rms_over_whole_run") == (gradients["rms_window_s"] < 10.0),
      "RMS window %s, whole run %s" % (gradients.get("rms_window_s"),
                                       gradients.get("rms_over_whole_run")))
check(isinstance(report.get("suggestions"), list), "suggestions %r" % report.get("suggestions"))
check(0.0 < report["path"]["min_corridor_radius_mm"] < report["path"]["min_vessel_radius_mm"],
      "path %s" % report["path"])

# A run that stops short of the target is not safe, whatever its gradients:
# the same commands without a finished run (ReachedTarget 0) are refused.
short = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), Preset=0,
                                        TimeLimit=0.5)
short.UpdatePipeline(time=short.TimestepValues[-1])
short_wave = simple.MRNavGradientWaveform(Input=simple.OutputPort(short, 1))
short_path = os.path.join(tmp, "short.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=short_wave, FileName=short_path)
writer.UpdatePipeline()
check(servermanager.Fetch(short_wave).GetFieldData().GetArray("Feasible").GetValue(0) == 0,
      "a run stopped after 0.5 s is called feasible")
check(not os.path.exists(short_path) and "does not reach the target" in last_error(writer),
      "a run short of the target was written or not named: %r" % last_error(writer))

# The simulator's suggestions, one tuple per array, come out as a list.
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray  # noqa: E402

suggested = vtkTable()
suggested.DeepCopy(table)
for name, kind, values in (("SuggestionParameter", vtkStringArray, ["gmax", "tp"]),
                           ("SuggestionValue", vtkDoubleArray, [60.0, 0.05]),
                           ("SuggestionUnit", vtkStringArray, ["mT/m", "s"]),
                           ("SuggestionFeasible", vtkIntArray, [1, 0]),
                           ("SuggestionNote", vtkStringArray, ["holds the sphere", "too fast"])):
    array = kind()
    array.SetName(name)
    for value in values:
        array.InsertNextValue(value)
    suggested.GetFieldData().AddArray(array)
suggested_source = simple.PVTrivialProducer()
suggested_source.GetClientSideObject().SetOutput(suggested)
suggested_path = os.path.join(tmp, "report-suggestions.json")
writer = servermanager.writers.MRNavReportWriter(Input=suggested_source, FileName=suggested_path)
writer.UpdatePipeline()
check(last_error(writer) == "", "report with suggestions failed: %s" % last_error(writer))
if check(os.path.isfile(suggested_path), "the report with suggestions was not written"):
    with open(suggested_path) as f:
        listed = json.load(f).get("suggestions")
    check(listed == [{"parameter": "gmax", "value": 60.0, "unit": "mT/m", "verdict_then": "safe",
                      "note": "holds the sphere"},
                     {"parameter": "tp", "value": 0.05, "unit": "s", "verdict_then": "unsafe",
                      "note": "too fast"}], "suggestions %r" % listed)

# A waveform table without the filter's limits (a hand-made table) is
# refused: the interlock has no limits to judge with.

bare = vtkTable()
for column in range(4):
    bare.AddColumn(table.GetColumn(column))
producer = simple.PVTrivialProducer()
producer.GetClientSideObject().SetOutput(bare)
bare_path = os.path.join(tmp, "bare.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=producer, FileName=bare_path)
writer.UpdatePipeline()
check("no scanner limit" in last_error(writer) and not os.path.exists(bare_path),
      "a table without limits: %r" % last_error(writer))

# A table without the columns is refused by name.
bad = servermanager.writers.MRNavGradientWaveformWriter(
    Input=simple.OutputPort(waveform, 1), FileName=os.path.join(tmp, "bad.seq"))
bad.UpdatePipeline()
check("no 'time_s' column" in last_error(bad), "bad input message: %r" % last_error(bad))
check(not os.path.exists(os.path.join(tmp, "bad.seq")), "bad input left a file")

# A folder that does not exist: an error that names the file, nothing left.
missing = os.path.join(tmp, "no-such-folder", "gradients.seq")
writer = servermanager.writers.MRNavGradientWaveformWriter(Input=waveform, FileName=missing)
writer.UpdatePipeline()
check("cannot write" in last_error(writer) and missing in last_error(writer),
      "unwritable target message: %r" % last_error(writer))
check(not os.path.exists(os.path.dirname(missing)), "the writer created the missing folder")

if failures:
    for f in failures:
        print("FAIL:", f, file=sys.__stderr__)
    sys.exit(1)
print("waveform writers: %d breakpoints round-trip (worst %.2g T/m), interlock and report checked"
      % (len(times), worst), file=sys.__stdout__)
