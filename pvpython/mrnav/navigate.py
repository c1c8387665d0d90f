"""``mrnav navigate --plan DIR``: the real-time navigator on a plan's path.

The plan's own options (report.json "inputs" → "plan_options") rebuild the
same corridor and simulator as ``mrnav plan`` ran; the navigator's proxy
(MRNavNavigation, the navigator's session in Navigator/) then flies the
simulator's model on the wall clock: tracked positions from the scanner over
OpenIGTLink, gradient commands back. ``--demo`` (the built-in phantom
against the built-in scanner simulator) is the C++ program mrnav-navigator,
which the ./mrnav launcher runs directly; both fly through the same session.
"""

import argparse
import json
import os

from . import defaults
from .pipeline import PlanPipeline
from .plugin import MRNavError, load_plugin, progress, quiet_vtk_errors, say



def add_navigate_arguments(sub):
    faults = defaults.names(defaults.NAVIGATION, "ScannerFault")
    sub.add_argument("--plan", required=True, metavar="DIR",
                     help="a folder written by 'mrnav plan' (its report.json and centerline.vtp) "
                          "(required)")
    sub.add_argument("--host", help="the scanner's OpenIGTLink server (default %(default)s)")
    sub.add_argument("--port", type=int, help="its port (default %(default)s)")
    sub.add_argument("--listen", action="store_true",
                     help="wait for the scanner to connect to --host:--port instead (default: "
                          "connect to it)")
    sub.add_argument("--device", metavar="NAME",
                     help="the tracked positions' device name (default: any)")
    sub.add_argument("--ras", action="store_true",
                     help="the tracked positions are in RAS (3D Slicer) rather than LPS "
                          "(default: LPS)")
    sub.add_argument("--connect-timeout", type=float, metavar="S",
                     help="how long to wait for the scanner, s (default %(default)s)")
    sub.add_argument("--override-safety", action="store_true",
                     help="fly a plan whose verdict is not safe (default: refused, exit 2); "
                          "recorded in the JSON and in the first STATUS message")
    sub.add_argument("--scanner-simulator", action="store_true",
                     help="drive the built-in scanner simulator on this plan instead of a "
                          "scanner (default: a real scanner's link)")
    sub.add_argument("--fault", choices=faults,
                     help="with --scanner-simulator: a fault to inject (default: %(default)s)")
    sub.add_argument("--fault-at", type=float, metavar="S",
                     help="when the fault starts, s after the release (default %(default)s)")
    sub.add_argument("--monitor-port", type=int, metavar="P",
                     help="serve the operator view (MRNavNavigatorMonitor) on 127.0.0.1:P "
                          "(default %(default)s: not served)")
    sub.add_argument("--json", metavar="FILE",
                     help="also write the navigator's report as JSON (default: not written)")


def _plan_options(folder):
    report_path = os.path.join(folder, "report.json")
    centerline = os.path.join(folder, "centerline.vtp")
    for path in (report_path, centerline):
        if not os.path.isfile(path):
            raise MRNavError("--plan '%s' is not a plan folder: %s is missing" % (folder, path))
    try:
        with open(report_path) as stream:
            report = json.load(stream)
    except (OSError, ValueError) as error:
        raise MRNavError("--plan: cannot read %s: %s" % (report_path, error))
    options = report.get("inputs", {}).get("plan_options")
    if not isinstance(options, dict):
        raise MRNavError("--plan: %s has no plan_options (written by an older MRNav): "
                         "run 'mrnav plan' again" % report_path)
    plan = argparse.Namespace(**options)
    # The path the plan followed, as it wrote it (LPS mm, one polyline).
    plan.centerline, plan.image, plan.unit_scale, plan.ras = centerline, None, 1.0, False
    plan.path, plan.target, plan.source = None, None, None
    # The flight needs the nominal model only: the verdict is the report's.
    plan.ensemble = 0
    return plan, report


def _check_json_target(path):
    probe = path + ".part"
    try:
        with open(probe, "w"):
            pass
        os.remove(probe)
    except OSError as error:
        raise MRNavError("cannot write '%s': %s" % (path, error.strerror or error))


def run_navigate(args):
    from paraview import servermanager

    from .plan import open_centerline_file

    if not 0 <= args.port <= 65535:
        raise MRNavError("--port must be a port number 0..65535 (got %d)" % args.port)
    if not -1 <= args.monitor_port <= 65535:
        raise MRNavError("--monitor-port must be a port number 0..65535")
    if not args.connect_timeout > 0:
        raise MRNavError("--connect-timeout must be a positive number of seconds (got %s)"
                         % args.connect_timeout)
    if args.fault != "none" and not args.scanner_simulator:
        raise MRNavError("--fault needs --scanner-simulator")
    if args.json:
        _check_json_target(args.json)
    plan, report = _plan_options(args.plan)
    # One rule for unsafe plans (as 'plan' refuses gradients.seq): refused
    # unless the operator overrides the verdict, and then on record.
    unsafe = "; ".join(report.get("unsafe_reasons", [])) or "the plan's verdict is not safe"
    robust = report.get("robust") or {}
    if report.get("feasible") and report.get("verdict") == "marginal":
        unsafe = ("marginal under model error: %d of %d plant members fail"
                  % (robust.get("members", 0) - robust.get("succeeded", 0),
                     robust.get("members", 0)))
    if report.get("verdict", "safe" if report.get("feasible") else "unsafe") != "safe" \
            and not args.override_safety:
        raise MRNavError("the plan in %s is not safe (%s): not flown; --override-safety flies it "
                         "anyway" % (args.plan, unsafe))
    load_plugin()
    quiet_vtk_errors()  # a failure is said once, in one line, below
    centerline = open_centerline_file(plan)
    pipeline = PlanPipeline(centerline).configure(plan, suggest=False)
    navigation = servermanager.misc.MRNavNavigation()
    navigation.Simulator = pipeline.simulator
    navigation.ScannerHost = args.host
    navigation.ScannerPort = args.port
    navigation.ScannerListen = 1 if args.listen else 0
    navigation.ConnectTimeout = args.connect_timeout
    judged_safe = report.get("verdict", "safe" if report.get("feasible") else "unsafe") == "safe"
    navigation.SafetyOverride = "" if judged_safe else unsafe
    navigation.PositionDevice = args.device
    navigation.PositionsInRAS = 1 if args.ras else 0
    navigation.BuiltInScanner = 1 if args.scanner_simulator else 0
    navigation.ScannerFault = args.fault
    navigation.FaultTime = args.fault_at
    navigation.MonitorPort = args.monitor_port
    where = ("the built-in scanner simulator" if args.scanner_simulator else
             "%s %s:%d" % ("listening for the scanner on" if args.listen else "the scanner at",
                           args.host, args.port))
    progress("mrnav navigate: the plan in %s (%.1f mm, %s), %s ..."
             % (args.plan, report.get("path", {}).get("length_mm", 0.0),
                "safe" if judged_safe else "NOT judged safe", where))
    if not judged_safe:
        say("mrnav navigate: warning: flying a plan whose verdict is not safe "
            "(--override-safety): %s" % unsafe)
    pipeline.corridor.UpdatePipeline()
    pipeline._check(plan)
    pipeline.simulator.UpdatePipeline()
    pipeline._check(plan)
    navigation.UpdateVTKObjects()
    navigation.SMProxy.InvokeCommand("Fly")
    navigation.SMProxy.UpdatePropertyInformation()
    error = navigation.SMProxy.GetProperty("Error").GetElement(0)
    text = navigation.SMProxy.GetProperty("Report").GetElement(0)
    if error or not text:
        # Nothing connected: said in one line, exit 2.
        raise MRNavError(error or "the navigator gave no report")
    result = json.loads(text)
    if args.json:
        # Every run that connected is accounted for, whatever its end.
        partial = args.json + ".part"
        with open(partial, "w") as stream:
            stream.write(text)
        os.replace(partial, args.json)
    latency = result["control_latency_us"]
    stop = "mrnav navigate: stopped: %s (%s)" % (result["stopped_reason"], result["message"])
    # The stop that is a failure on standard error, the target on standard output.
    (say if result["reached_target"] else progress)(stop)
    say("mrnav navigate: %d updates in %.2f s; tracked deviation max %.3f mm; control latency "
        "median %.0f us, p99 %.0f us; %d deadline misses; ramp-down %.2f ms; final gradient %s mT/m"
        % (result["updates"], result["duration_s"], result["max_deviation_mm"], latency["median"],
           latency["p99"], result["deadline_misses"], result["ramp_down_ms"],
           result["final_gradient_mT_per_m"]))
    say("mrnav navigate: control thread on %s" % result["control_scheduling"])
    # CLI.md: 0 at the target, 1 after any other stop, 2 for a refused start.
    return result["exit_status"]
