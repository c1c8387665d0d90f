"""The simulator is time-aware: its time steps are the controller samples
of the run, at time t output 0 is the path travelled until t (what the
animation toolbar plays), at the last step the whole run, and the time
series (output 1) is always the whole run. Changing a property re-runs it,
with new time steps."""

import sys

import mrnav
from paraview import servermanager

simple = mrnav.load_plugin()
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


phantom = simple.MRNavVesselPhantom(Shape=0)
corridor = simple.MRNavCorridorTube(Input=simple.OutputPort(phantom, 1))
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1), Preset=0)
times = list(simulator.TimestepValues)
series = servermanager.Fetch(simulator, idx=1)
sample_times = [series.GetColumnByName("time_s").GetValue(n) for n in range(series.GetNumberOfRows())]
check(len(times) > 10, "only %d time steps" % len(times))
check(times == sample_times, "time steps differ from the controller samples")

counts = []
for t in (times[0], times[len(times) // 3], times[2 * len(times) // 3], times[-1]):
    simulator.UpdatePipeline(time=t)
    path = servermanager.Fetch(simulator)
    array = path.GetPointData().GetArray("Time")
    last = array.GetValue(array.GetNumberOfTuples() - 1)
    counts.append(path.GetNumberOfPoints())
    check(last <= t + 1e-9, "at t = %.2f s the path reaches t = %.4f s" % (t, last))
    check(path.GetFieldData().GetArray("ReachedTarget").GetValue(0) == 1,
          "the summary is of the whole run at every time")
    rows = servermanager.Fetch(simulator, idx=1).GetNumberOfRows()
    check(rows == len(sample_times), "at t = %.2f s the time series has %d rows" % (t, rows))
check(counts == sorted(counts) and counts[0] < counts[-1], "the path does not grow: %s" % counts)
check(counts[0] >= 1, "the path at the first step is empty")
transit = path.GetFieldData().GetArray("TransitTime").GetValue(0)
check(abs(last - transit) < times[1] - times[0] + 1e-9,
      "the last step ends at %.3f s, the transit at %.3f s" % (last, transit))

# A new setting re-runs it, with new time steps.
simulator.SamplePeriod = 0.2
simulator.UpdatePipelineInformation()  # what Apply does in the GUI
changed = list(simulator.TimestepValues)
check(abs((changed[1] - changed[0]) - 0.2) < 1e-9, "Tp 0.2 s gives steps %s" % changed[:3])

if failures:
    for f in failures:
        print("FAIL:", f, file=sys.__stderr__)
    sys.exit(1)
print("simulator time: %d steps, path %s points" % (len(times), counts), file=sys.__stdout__)
