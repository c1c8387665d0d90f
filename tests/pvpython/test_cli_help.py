"""`--help` of plan, sweep, centerline and navigate states every option's
default (an option with a default value shows "default" in its help; one
whose default is the preset's or automatic says so) and marks the required
ones as required; and the plan's defaults are the ones of their owners, the
filters' XML defaults (MRNav Trajectory Simulator, MRNav Gradient Waveform,
MRNav Centerline Path, MRNav Vessel Centerline), so that a changed default
cannot leave the command line behind."""

import argparse
import os
import re
import sys

import mrnav
from mrnav.cli import _parser

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_support import Failures, run_mrnav  # noqa: E402

failures = Failures()
# The inputs, one of which is given: no default to state.
INPUTS = ("--image", "--surface", "--source", "--target", "--centerline")
check = failures.check


def subparser(name):
    parser = _parser()
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return action.choices[name]
    raise KeyError(name)


def help_blocks(text):
    """{option: its help text} from argparse's --help output."""
    blocks, current = {}, None
    for line in text.splitlines():
        match = re.match(r"^  (--[a-z0-9-]+)", line)
        if match:
            current = match.group(1)
            blocks[current] = line
        elif current and line.startswith("    "):
            blocks[current] += " " + line.strip()
        else:
            current = None
    return {k: re.sub(r"\s+", " ", v) for k, v in blocks.items()}


for command in ("plan", "sweep", "centerline", "navigate"):
    # `navigate --demo` is the C++ navigator's; `navigate --plan` is this parser.
    run = run_mrnav(*([command, "--plan", "DIR", "--help"] if command == "navigate"
                      else [command, "--help"]))
    if not check(run.returncode == 0, "%s --help: exit %d" % (command, run.returncode)):
        continue
    blocks = help_blocks(run.stdout)
    shown = 0
    for action in subparser(command)._actions:
        option = next((o for o in action.option_strings if o.startswith("--")), None)
        if option in (None, "--help"):
            continue
        text = blocks.get(option, "")
        check(text, "%s --help does not show %s" % (command, option))
        check(action.help and len(action.help) > 10,
              "%s %s has no meaning in --help" % (command, option))
        if action.required:
            check("required" in text, "%s --help does not mark %s as required: %s"
                  % (command, option, text))
        elif isinstance(action, argparse._StoreTrueAction) or action.default is not None:
            check("default" in text, "%s --help shows no default for %s: %s"
                  % (command, option, text))
            if action.default not in (None, False, True) and "%(default)s" not in action.help:
                # An explicit default must be the option's value.
                value = "%g" % action.default if isinstance(action.default, float) \
                    else str(action.default)
                check(value in text or str(action.default) in text,
                      "%s %s: the help's default is not %s: %s"
                      % (command, option, action.default, text))
        elif option not in INPUTS:
            check("default" in text, "%s --help does not say what %s is without it: %s"
                  % (command, option, text))
        shown += 1
    print("%s --help: %d options, each with its default" % (command, shown), file=sys.__stdout__)

# `plan --surface` is a plan option, not the top-level usage.
run = run_mrnav("plan", "--surface", "missing.vtp", "--source", "0,0,0", "--target", "0,0,1",
                "--out", os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "no-plan"))
check(run.returncode == 2 and "surface 'missing.vtp' does not exist" in run.stderr,
      "plan --surface: %d %s" % (run.returncode, run.stderr[-300:]))

# The defaults' owners.
simple = mrnav.load_plugin()
from mrnav.plan import plan_options  # noqa: E402

plan = plan_options()
phantom = simple.MRNavVesselPhantom()
simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(phantom, 1))
waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1))
path = simple.MRNavCenterlinePath(Input=simple.OutputPort(phantom, 1))
centerline = simple.MRNavVesselCenterline(Input=phantom)
OWNED = [  # (plan option, proxy, property)
    ("flow_rate", simulator, "FlowRate"), ("heart_rate", simulator, "HeartRate"),
    ("flow_period", simulator, "FlowPeriod"), ("tp", simulator, "SamplePeriod"),
    ("update_period", simulator, "UpdatePeriod"),
    ("sphere_radius", simulator, "SphereRadius"), ("gmax", simulator, "MaximumGradient"),
    ("slew", simulator, "MaximumSlewRate"), ("b0", simulator, "B0"),
    ("duty_cycle", simulator, "DutyCycle"), ("magnetisation", simulator, "Magnetisation"),
    ("sphere_density", simulator, "SphereDensity"),
    ("blood_viscosity", simulator, "BloodViscosity"),
    ("curvature_width", simulator, "CurvatureWidth"),
    ("tracking_noise", simulator, "TrackingNoise"),
    ("tracking_latency", simulator, "TrackingLatency"), ("seed", simulator, "Seed"),
    ("kalman_process_noise", simulator, "KalmanProcessNoise"),
    ("kalman_measurement_noise", simulator, "KalmanMeasurementNoise"),
    ("kalman_force_uncertainty", simulator, "KalmanForceUncertainty"),
    ("rms_fraction", waveform, "MaximumRmsFraction"), ("rms_window", waveform, "RmsWindow"),
]
for option, proxy, name in OWNED:
    owned = proxy.GetProperty(name).GetData()
    given = getattr(plan, option)
    check(owned is not None and abs(float(owned) - float(given)) <= 1e-9 * max(1.0, abs(given)),
          "--%s defaults to %s, its owner %s.%s to %s"
          % (option.replace("_", "-"), given, proxy.GetXMLLabel(), name, owned))
check(plan.flow_direction == ("with" if simulator.FlowWithTravel else "against"),
      "--flow-direction defaults to %s, the simulator's FlowWithTravel to %s"
      % (plan.flow_direction, simulator.FlowWithTravel))
preset = simulator.GetProperty("Preset").GetData()
check(plan.preset == str(preset).strip("'"), "--preset %s, the simulator's %s"
      % (plan.preset, preset))
check(float(path.UnitScale[0] if hasattr(path.UnitScale, "__getitem__") else path.UnitScale)
      == 1.0, "MRNav Centerline Path's UnitScale is not 1 (--unit-scale's default)")
spacing = subparser("centerline").get_default("spacing")
check(abs(float(centerline.ResampleSpacing) - spacing) < 1e-12,
      "centerline --spacing defaults to %g, MRNav Vessel Centerline's ResampleSpacing to %s"
      % (spacing, centerline.ResampleSpacing))
print("%d plan defaults checked against their filters" % (len(OWNED) + 2), file=sys.__stdout__)
failures.finish()
