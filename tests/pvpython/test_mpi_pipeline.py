"""The MRNav pipeline under MPI pvbatch (mpirun -np 2) gives what it gives
serially: each output once, held by rank 0, not once per rank (which would
draw a translucent corridor twice as opaque and chart every time series
twice), and the same time steps. Skips without mpirun."""

import json
import os
import shutil
import subprocess
import sys

from mrnav.plugin import child_environment

HELPER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mpi_pipeline_counts.py")


def counts(command):
    run = subprocess.run(command + [HELPER], env=child_environment(for_launcher=False),
                         capture_output=True, text=True, timeout=300)
    for line in run.stdout.splitlines():
        if line.startswith("COUNTS "):
            return json.loads(line[len("COUNTS "):])
    raise RuntimeError("%s gave no counts (status %s): %s"
                       % (" ".join(command), run.returncode, run.stderr[-800:]))


if shutil.which("mpirun") is None:
    print("SKIP: mpirun is missing (apt-get install openmpi-bin)", file=sys.__stdout__)
    sys.exit(77)
serial = counts(["pvbatch"])
parallel = counts(["mpirun", "-np", "2", "--oversubscribe", "pvbatch"])
failures = []
if serial["simulator"][1][1] < 10:
    failures.append("the serial run has no time series: %s" % serial)
for name in ("lumen", "corridor", "simulator", "waveform", "time_steps"):
    if parallel[name] != serial[name]:
        failures.append("%s: %s on 2 ranks, %s serially" % (name, parallel[name], serial[name]))
for failure in failures:
    print("FAIL:", failure, file=sys.__stderr__)
sys.exit(1 if failures else 0)
