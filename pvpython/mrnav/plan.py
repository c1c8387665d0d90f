"""``mrnav plan``: corridor, closed-loop simulation and gradient waveforms for a
path, with the report, the data files and the pictures of CLI.md."""

import csv
import os
import shutil
import tempfile
import time

from .centerline import extract_centerline, open_image, parse_point
from .charts import save_line_chart
from .files import write_polydata, write_report, write_waveform
from .plugin import MRNavError, load_plugin, quiet_vtk_errors, say
from .scene import render_scene, render_steps

PRESETS = {"paper": 0, "physical": 1}
FLOWS = {"constant": 0, "normal": 1, "high": 2}
DRAG_LAWS = {"paper": 0, "stokes": 1, "schiller-naumann": 2}


def add_plan_arguments(sub):
    sub.add_argument("--image", metavar="PATH", help="MR angiogram (with --source and --target)")
    sub.add_argument("--source", metavar="X,Y,Z", help="injection site, patient LPS mm")
    sub.add_argument("--target", metavar="X,Y,Z", help="target, patient LPS mm")
    sub.add_argument("--centerline", metavar="FILE.vtp",
                     help="VMTK-style centerline with MaximumInscribedSphereRadius (mm)")
    sub.add_argument("--preset", choices=sorted(PRESETS), default="physical")
    sub.add_argument("--flow", default="constant", metavar="constant|normal|high|FILE.csv")
    sub.add_argument("--flow-rate", type=float, default=1.0, metavar="ML_PER_S")
    sub.add_argument("--heart-rate", type=float, default=0.0, metavar="BPM",
                     help="pulsatile heart rate (default 70 normal, 120 high)")
    sub.add_argument("--flow-period", type=float, default=0.0, metavar="S",
                     help="period of a --flow FILE.csv whose samples do not close it "
                          "(default 0: the last sample repeats the first)")
    sub.add_argument("--tp", type=float, default=0.1, metavar="S", help="position sample period")
    sub.add_argument("--sphere-radius", type=float, default=0.3, metavar="MM")
    sub.add_argument("--gmax", type=float, default=40.0, metavar="MT_PER_M")
    sub.add_argument("--slew", type=float, default=200.0, metavar="T_PER_M_PER_S")
    sub.add_argument("--drag", choices=sorted(DRAG_LAWS), help="drag law (default: the preset's)")
    sub.add_argument("--wall-effect", choices=["on", "off"], help="(default: the preset's)")
    sub.add_argument("--gravity-direction", metavar="X,Y,Z", default="0,1,0",
                     help="LPS direction of gravity (default +Y, supine)")
    sub.add_argument("--no-gravity", action="store_true")
    sub.add_argument("--tracking-noise", type=float, default=0.0, metavar="MM",
                     help="standard deviation of the tracked position per axis (default 0)")
    sub.add_argument("--tracking-latency", type=float, default=0.0, metavar="S",
                     help="age of each tracked position when the controller gets it (default 0)")
    sub.add_argument("--seed", type=int, default=0, help="seed of the tracking noise")
    sub.add_argument("--override-safety", action="store_true",
                     help="write gradients.seq even when it breaks G_max, slew or PNS limits "
                          "(recorded in the file)")
    sub.add_argument("--out", required=True, metavar="DIR")


def plan_parser(prog="mrnav plan"):
    """The plan options on their own, raising argparse.ArgumentError on a bad
    value instead of exiting (for the sweep's values and the bench's runs)."""
    import argparse

    parser = argparse.ArgumentParser(prog=prog, add_help=False, exit_on_error=False)
    add_plan_arguments(parser)
    return parser


def _check(proxy, what):
    proxy.UpdatePipeline()
    proxy.UpdatePropertyInformation()
    message = proxy.GetProperty("LastErrorMessage").GetData()
    if message:
        raise MRNavError("%s: %s" % (what, message))


def _fetch(proxy, port=0):
    from paraview import servermanager

    return servermanager.Fetch(proxy, idx=port) if port else servermanager.Fetch(proxy)


def _table_columns(table):
    return {table.GetColumnName(c): table.GetColumn(c) for c in range(table.GetNumberOfColumns())}


def _write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)


def check_plan_values(args):
    """The plan options' values, checked before anything runs."""
    if args.tp <= 0 or args.sphere_radius <= 0 or args.gmax <= 0 or args.slew <= 0:
        raise MRNavError("--tp, --sphere-radius, --gmax and --slew must be positive")
    if args.flow_rate < 0 or args.heart_rate < 0:
        raise MRNavError("--flow-rate and --heart-rate must not be negative")
    if args.flow_period < 0:
        raise MRNavError("--flow-period must not be negative")
    if args.tracking_noise < 0 or args.tracking_latency < 0:
        raise MRNavError("--tracking-noise and --tracking-latency must not be negative")
    if args.flow not in FLOWS and not os.path.isfile(args.flow):
        raise MRNavError("--flow must be constant, normal, high or an existing CSV file "
                         "(got '%s')" % args.flow)
    parse_point(args.gravity_direction, "--gravity-direction")


def open_centerline(args, phantom=None):
    """The path the plan runs on: (centerline output, lumen surface or None,
    image or None). `phantom` (a MRNavVesselPhantom proxy) replaces the
    --centerline / --image input for the demo."""
    simple = load_plugin()
    if phantom is not None:
        lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1, Isovalue=0.5 * (
            phantom.LumenIntensity + phantom.TissueIntensity))
        return simple.OutputPort(phantom, 1), lumen, phantom
    if args.centerline:
        if args.image:
            raise MRNavError("give either --centerline or --image, not both")
        if not os.path.isfile(args.centerline):
            raise MRNavError("centerline '%s' does not exist" % args.centerline)
        reader = simple.XMLPolyDataReader(FileName=[args.centerline])
        reader.UpdatePipeline()
        if reader.GetDataInformation().GetNumberOfPoints() < 2:
            raise MRNavError("centerline '%s' has no points" % args.centerline)
        if reader.PointData.GetArray("MaximumInscribedSphereRadius") is None:
            raise MRNavError("centerline '%s' has no MaximumInscribedSphereRadius point array "
                             "(the lumen radius in mm)" % args.centerline)
        return reader, None, None
    if not (args.image and args.source and args.target):
        raise MRNavError("give --centerline FILE.vtp, or --image with --source and --target")
    image = open_image(args.image)
    centerline = extract_centerline(image, parse_point(args.source, "--source"),
                                    [parse_point(args.target, "--target")])
    return centerline, simple.OutputPort(centerline, 1), image


class FlowFiles:
    """One MRNavFlowWaveformReader per flow file, read once. With `whole`
    (MPI ranks, where a reader gives each rank only its piece of the file)
    this process reads the whole table into a producer of its own."""

    def __init__(self, whole=False):
        self._readers = {}
        self._whole = whole

    def reader(self, path):
        if path in self._readers:
            return self._readers[path]
        simple = load_plugin()
        reader = simple.MRNavFlowWaveformReader(FileName=path)
        if self._whole:
            from vtkmodules.vtkCommonDataModel import vtkTable

            algorithm = reader.GetClientSideObject()
            algorithm.UpdatePiece(0, 1, 0)
            table = vtkTable()
            table.ShallowCopy(algorithm.GetOutputDataObject(0))
            rows = table.GetNumberOfRows()
            source = simple.PVTrivialProducer()
            source.GetClientSideObject().SetOutput(table)
        else:
            reader.UpdatePipeline()
            rows = reader.GetDataInformation().GetNumberOfRows()
            source = reader
        if rows < 2:
            raise MRNavError("flow file '%s' could not be read as time, flow (ml/s)" % path)
        self._readers[path] = source
        return source


def simulator_properties(args, flow_files):
    """The MRNavTrajectorySimulator properties of the plan options."""
    options = dict(Preset=PRESETS[args.preset], FlowRate=args.flow_rate,
                   HeartRate=args.heart_rate, SamplePeriod=args.tp,
                   SphereRadius=args.sphere_radius, MaximumGradient=args.gmax,
                   MaximumSlewRate=args.slew,
                   GravityDirection=parse_point(args.gravity_direction, "--gravity-direction"),
                   TrackingNoise=args.tracking_noise, TrackingLatency=args.tracking_latency,
                   Seed=args.seed, DragLaw=DRAG_LAWS[args.drag] if args.drag else -1,
                   WallEffect={"on": 1, "off": 0}.get(args.wall_effect, -1),
                   Gravity=0 if args.no_gravity else -1)
    if args.flow in FLOWS:
        options["FlowProfile"] = FLOWS[args.flow]
    else:
        options["FlowProfile"] = 3
        options["FlowWaveform"] = flow_files.reader(args.flow)
        options["FlowPeriod"] = args.flow_period
    return options


def run_plan(args, phantom=None):
    """Runs the plan; `phantom` (a MRNavVesselPhantom proxy) replaces the
    centerline input for the demo."""
    simple = load_plugin()
    check_plan_values(args)
    started = time.time()
    timing = {}

    centerline, lumen, image = open_centerline(args, phantom)
    timing["centerline"] = 1000.0 * (time.time() - started)
    quiet_vtk_errors()

    stage = time.time()
    corridor = simple.MRNavCorridorTube(Input=centerline, SphereRadius=args.sphere_radius)
    _check(corridor, "corridor")
    simulator = simple.MRNavTrajectorySimulator(Input=simple.OutputPort(corridor, 1),
                                                **simulator_properties(args, FlowFiles()))
    say("mrnav plan: simulating the navigation ...")
    try:
        _check(simulator, "simulation")
    except MRNavError as error:
        if args.flow not in FLOWS and "period" in str(error):
            raise MRNavError("%s: with --flow-period S" % error)
        raise
    timing["simulation"] = 1000.0 * (time.time() - stage)
    if simulator.GetDataInformation(1).GetNumberOfRows() < 2:
        summary = _fetch(simulator).GetFieldData().GetAbstractArray("Termination")
        raise MRNavError("the navigation stopped at once: %s" % summary.GetValue(1))
    # The simulator is time-aware (the animation plays the run); everything
    # below is of the whole run, its last time step.
    simulator.UpdatePipeline(time=simulator.TimestepValues[-1])

    stage = time.time()
    waveform = simple.MRNavGradientWaveform(Input=simple.OutputPort(simulator, 1),
                                            MaximumGradient=args.gmax, MaximumSlewRate=args.slew)
    _check(waveform, "gradient waveform")
    timing["waveform"] = 1000.0 * (time.time() - stage)

    out = args.out
    os.makedirs(out, exist_ok=True)
    # Everything is written into a scratch folder first and moved into place
    # at the end, so a failure leaves no half-written set.
    scratch = tempfile.mkdtemp(prefix=".partial-", dir=out)
    try:
        write_polydata(centerline, os.path.join(scratch, "centerline.vtp"))
        write_polydata(corridor, os.path.join(scratch, "corridor.vtp"))
        write_polydata(simulator, os.path.join(scratch, "trajectory.vtp"))
        series = _table_columns(_fetch(simulator, 1))
        wave_table = _fetch(waveform, 0)
        wave = _table_columns(wave_table)

        # dB/dt per controller sample: the largest of the coil segments in it.
        sample_times = [series["time_s"].GetValue(n) for n in range(series["time_s"].GetNumberOfTuples())]
        wave_times = [wave["time_s"].GetValue(n) for n in range(wave["time_s"].GetNumberOfTuples())]
        dbdt = {axis: [0.0] * len(sample_times) for axis in "xyz"}
        k = 0
        for n, t in enumerate(sample_times):
            end = sample_times[n + 1] if n + 1 < len(sample_times) else float("inf")
            while k < len(wave_times) and wave_times[k] < end:
                if wave_times[k] >= t - 1e-12:
                    for axis in "xyz":
                        dbdt[axis][n] = max(dbdt[axis][n], abs(wave["dbdt_%s_T_per_s" % axis].GetValue(k)))
                k += 1
        columns = ["time_s", "abscissa_mm", "x_mm", "y_mm", "z_mm", "speed_m_per_s",
                   "setpoint_speed_m_per_s", "blood_speed_m_per_s", "deviation_mm",
                   "curvature_per_mm", "flow_ml_per_s", "gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m"]
        rows = []
        for n in range(len(sample_times)):
            rows.append([series[c].GetValue(n) for c in columns] +
                        [dbdt["x"][n], dbdt["y"][n], dbdt["z"][n]])
        _write_csv(os.path.join(scratch, "timeseries.csv"),
                   columns + ["dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s"], rows)
        write_waveform(waveform, os.path.join(scratch, "waveform.csv"), args, override=True)
        refusal = write_waveform(waveform, os.path.join(scratch, "gradients.seq"), args,
                                 override=args.override_safety)
        say("mrnav plan: drawing the pictures ...")
        stage = time.time()
        pictures = [
            ("curvature.png", "abscissa_mm", ["curvature_per_mm"], "Curvature along the path",
             "path distance (mm)", "curvature (1/mm)"),
            ("flow.png", "time_s", ["flow_ml_per_s"], "Blood flow", "time (s)", "flow (ml/s)"),
            ("gradients.png", "time_s", ["gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m"],
             "Gradient commands", "time (s)", "gradient (mT/m)"),
        ]
        for name, x, ys, title, xt, yt in pictures:
            save_line_chart(simulator, os.path.join(scratch, name), x, ys, title, xt, yt, port=1)
        save_line_chart(waveform, os.path.join(scratch, "dbdt.png"), "time_s",
                        ["dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s"],
                        "dB/dt at 0.5 m per axis", "time (s)", "dB/dt (T/s)")
        render_scene(lumen, simulator, os.path.join(scratch, "scene.png"), outline=image,
                     corridor=corridor)
        render_steps(lumen, simulator, os.path.join(scratch, "steps.png"), corridor=corridor)
        timing["pictures"] = 1000.0 * (time.time() - stage)
        timing["total"] = 1000.0 * (time.time() - started)
        extra_inputs = {"image": args.image, "centerline": args.centerline,
                        "source_mm": args.source, "target_mm": args.target,
                        "flow_file": None if args.flow in FLOWS else args.flow,
                        "corridor_margin_mm": corridor.SafetyMargin}
        report = write_report(waveform, os.path.join(scratch, "report.json"), extra_inputs, timing)
        for name in sorted(os.listdir(scratch)):
            os.replace(os.path.join(scratch, name), os.path.join(out, name))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    verdict = "can be navigated safely" if report["feasible"] else "is NOT safely navigable"
    say("mrnav plan: the path (%.1f mm) %s; max |G| %.2f mT/m, PNS %.0f %% of the limit"
          % (report["path"]["length_mm"], verdict, report["gradients"]["max_norm_mT_per_m"],
           report["gradients"]["pns_max_percent"]))
    if refusal:
        say("mrnav plan: gradients.seq not written: %s" % refusal)
    for cue in report["cues"]:
        if cue["severity"] != "info":
            say("mrnav plan: %s: %s" % (cue["severity"], cue["message"]))
    say("mrnav plan: wrote %s" % out)
    return report
