"""``mrnav plan``: corridor, closed-loop simulation and gradient waveforms for a
path, with the report, the data files and the pictures of CLI.md."""

import csv
import math
import os
import shutil
import tempfile
import time

from .centerline import extract_centerline, open_image, open_surface, parse_point
from .charts import (column_values, curvature_marks, dbdt_marks, field_value, gradient_marks,
                     pns_limit_marks, rounded, save_line_chart, symmetric_range)
from .files import write_polydata, write_report, write_waveform
from . import defaults
from .defaults import SIMULATOR
from .pipeline import (FLOW_DIRECTIONS, RADIUS_ARRAY, PlanPipeline, check_centerline,
                       is_named_flow)
from .plugin import MRNavError, load_plugin, progress, quiet_vtk_errors, say
from .scene import PlanMarks, render_scene, render_steps

# Plant members a plan is judged over unless told (CLI.md). The GUI's
# simulator has 0 (Ensemble Members): there every Apply would run them all.
DEFAULT_ENSEMBLE = 32


def add_plan_arguments(sub):
    """The plan options; those that set a filter property take its default
    (defaults.OPTION_PROPERTIES), the enumerations their names."""
    presets = defaults.names(SIMULATOR, "Preset")
    flows = defaults.names(SIMULATOR, "FlowProfile", without=("table",))
    drags = defaults.names(SIMULATOR, "DragLaw", without=("preset",))
    walls = defaults.names(SIMULATOR, "WallEffect", without=("preset",))
    positions = defaults.names(SIMULATOR, "PatientPosition")
    gains = defaults.names(SIMULATOR, "GainDesign")
    trackers = defaults.names(SIMULATOR, "TrackingFilter")
    bloods = defaults.names(SIMULATOR, "BloodModel")
    sub.add_argument("--image", metavar="PATH",
                     help="MR angiogram (.mha/.mhd, .nii/.nii.gz, .vti, .vtk or a DICOM folder), "
                          "with --source and --target")
    sub.add_argument("--surface", metavar="FILE",
                     help="lumen surface (.vtp, .stl, .vtk), closed or clipped, with --source and "
                          "--target (and --unit-scale for a surface not in mm)")
    sub.add_argument("--source", metavar="X,Y,Z",
                     help="injection site, patient LPS mm (RAS with --ras)")
    sub.add_argument("--target", metavar="X,Y,Z",
                     help="target, patient LPS mm (RAS with --ras); with --centerline, the path "
                          "ending nearest it (within 3 lumen radii of its end)")
    sub.add_argument("--centerline", metavar="FILE.vtp",
                     help="centerline (.vtp or legacy .vtk) with MaximumInscribedSphereRadius: "
                          "one polyline, VMTK's cells per path or SimVascular's segment tree; "
                          "--target or --path chooses the path")
    sub.add_argument("--path", type=int, metavar="N",
                     help="with --centerline: follow path N (0 first, in the file's order; "
                          "default: the path ending nearest --target, else the first)")
    sub.add_argument("--unit-scale", type=float, metavar="S",
                     help="with --centerline or --surface: its coordinates and radii times S "
                          "are mm (10 for "
                          "cm, 1000 for m) (default 1; a file with SimVascular's arrays, whose "
                          "unit is cm, needs it given)")
    sub.add_argument("--ras", action="store_true",
                     help="--centerline file, --source and --target in RAS (VMTK, 3D Slicer) "
                          "instead of patient LPS (default: LPS, or the frame the centerline "
                          "file records)")
    sub.add_argument("--preset", choices=presets,
                     help="model preset: physical (drag law, wall effect and gains from the "
                          "physics) or paper (the originating paper's model) "
                          "(default: %(default)s)")
    sub.add_argument("--flow", metavar="|".join(flows) + "|FILE.csv",
                     help="blood flow: constant, a pulsatile normal or high heart beat, or a "
                          "CSV table of time (s), flow (ml/s) (default: %(default)s)")
    sub.add_argument("--flow-rate", type=float, metavar="ML_PER_S",
                     help="constant flow, or the mean of a pulsatile one, ml/s "
                          "(default: %(default)s)")
    sub.add_argument("--heart-rate", type=float, metavar="BPM",
                     help="pulsatile heart rate (default %(default)s: the profile's, 70 normal, "
                          "120 high)")
    sub.add_argument("--flow-period", type=float, metavar="S",
                     help="period of a --flow FILE.csv whose samples do not close it "
                          "(default %(default)s: the last sample repeats the first)")
    sub.add_argument("--flow-direction", choices=FLOW_DIRECTIONS,
                     help="with: the blood flows from the source towards the target (downstream "
                          "in an artery); against: from the target towards the source (upstream, "
                          "e.g. away from the heart in a vein) (default: %(default)s)")
    sub.add_argument("--tp", type=float, metavar="S",
                     help="position sample period T_p of the tracking and the controller, s "
                          "(default: %(default)s)")
    sub.add_argument("--update-period", type=float, metavar="S",
                     help="the gradients change this often, s (default: %(default)s, the "
                          "paper's); a multiple of the physics step")
    sub.add_argument("--sphere-radius", type=float, metavar="MM",
                     help="radius of the ferromagnetic sphere, mm (default: %(default)s)")
    sub.add_argument("--gmax", type=float, metavar="MT_PER_M",
                     help="largest gradient per axis G_max, mT/m (default: %(default)s)")
    sub.add_argument("--slew", type=float, metavar="T_PER_M_PER_S",
                     help="largest slew rate per axis, T/m/s (default: %(default)s)")
    sub.add_argument("--drag", choices=drags, help="drag law (default: the preset's)")
    sub.add_argument("--wall-effect", choices=walls,
                     help="drag raised near the wall (default: the preset's)")
    sub.add_argument("--gravity-direction", metavar="X,Y,Z",
                     help="LPS direction of gravity (default: from --patient-position, "
                          "+Y for a supine patient)")
    sub.add_argument("--no-gravity", action="store_true",
                     help="leave gravity out (default: gravity on, from --patient-position)")
    sub.add_argument("--patient-position", metavar="|".join(positions),
                     help="how the patient lies in the bore: maps LPS onto the scanner's "
                          "gradient axes and gives gravity's direction (default %(default)s)")
    sub.add_argument("--start-offset", metavar="X,Y,Z",
                     help="the sphere starts this far from the path's first point, LPS mm "
                          "(default %(default)s)")
    sub.add_argument("--b0", type=float, metavar="T",
                     help="main field, T: below 0.82 T the sphere is not saturated "
                          "(default %(default)s)")
    sub.add_argument("--duty-cycle", type=float, metavar="D",
                     help="share of each interleave period the propulsion gradients are on; "
                          "the rest images the sphere, the force switched off. The commands "
                          "are divided by it. 1: continuous propulsion, tracked from outside "
                          "the gradients (default %(default)s)")
    sub.add_argument("--interleave-period", type=float, metavar="S",
                     help="interleave period, s: a propulsion window of D*S, then an imaging "
                          "window; --update-period must be a whole number of them "
                          "(default %(default)s)")
    sub.add_argument("--min-imaging-fraction", type=float, metavar="F",
                     help="the least share of each interleave period kept for imaging when "
                          "D < 1: D above 1 - F is refused (default %(default)s)")
    sub.add_argument("--wall-friction", type=float, metavar="MU",
                     help="Coulomb friction of a sphere sliding on the wall (0.1-0.3), with the "
                          "lubrication drag of the film under it; 0: frictionless contact "
                          "(default %(default)s)")
    sub.add_argument("--gradient-nonlinearity", type=float, metavar="K",
                     help="the coils' relative gradient error at 20 cm from the isocentre "
                          "(G (1 + K r^2 / (20 cm)^2), in (-1, 1]); the simulated sphere feels "
                          "it, the controller assumes linear coils (default %(default)s)")
    sub.add_argument("--isocentre", metavar="X,Y,Z",
                     help="where the coils' gradient is exact, LPS mm (DICOM's origin on most "
                          "scanners; default %(default)s)")
    sub.add_argument("--magnetisation", type=float, metavar="A_PER_M",
                     help="saturation magnetisation of the sphere, A/m (default %(default)g, "
                          "permendur)")
    sub.add_argument("--sphere-density", type=float, metavar="KG_PER_M3",
                     help="density of the sphere (default %(default)g, permendur)")
    sub.add_argument("--blood-viscosity", type=float, metavar="MPA_S",
                     help="dynamic viscosity of blood, mPa s: the Newtonian blood's, and the "
                          "controller's model of shear-thinning blood (default %(default)s)")
    sub.add_argument("--blood-model", metavar="|".join(bloods),
                     help="the simulated blood: newtonian, or carreau (shear-thinning, "
                          "Carreau-Yasuda with Cho and Kensey's parameters; the drag follows "
                          "the shear rate at the sphere, the controller plans with "
                          "--blood-viscosity) (default %(default)s)")
    sub.add_argument("--gains", metavar="|".join(gains),
                     help="PID gains: the preset's, the paper's printed ones, or designed "
                          "for the plant (default %(default)s)")
    sub.add_argument("--curvature-width", type=float, metavar="MM",
                     help="width of the fit curvature is taken from (default %(default)s: "
                          "automatic, about the lumen radius)")
    sub.add_argument("--rms-fraction", type=float, metavar="F",
                     help="coil heating: RMS gradient over --rms-window at most F x G_max "
                          "per axis, in (0, 1] (default %(default)s)")
    sub.add_argument("--rms-window", type=float, metavar="S",
                     help="window of the RMS gradient limit, s (default %(default)s)")
    sub.add_argument("--no-suggestions", action="store_true",
                     help="for an unsafe plan, do not search the smallest single change that "
                          "makes it safe (several more simulations) (default: the search runs)")
    sub.add_argument("--tracking-noise", type=float, metavar="MM",
                     help="standard deviation of the tracked position per axis "
                          "(default %(default)s)")
    sub.add_argument("--tracking-latency", type=float, metavar="S",
                     help="age of each tracked position when the controller gets it "
                          "(default %(default)s)")
    sub.add_argument("--seed", type=int, metavar="N",
                     help="seed of the tracking noise (default: %(default)s)")
    sub.add_argument("--tracking-filter", metavar="|".join(trackers),
                     help="how position and velocity come from the tracked positions: none "
                          "(the measurement and its difference over --tp) or kalman (a "
                          "constant-velocity Kalman filter) (default %(default)s)")
    sub.add_argument("--kalman-process-noise", type=float, metavar="MM_PER_S2",
                     help="with --tracking-filter kalman: the sphere's unmodelled acceleration "
                          "sigma_a, mm/s^2 (default %(default)s)")
    sub.add_argument("--kalman-measurement-noise", type=float, metavar="MM",
                     help="with --tracking-filter kalman: the position noise sigma_m it assumes "
                          "(default %(default)s: --tracking-noise, at least 0.05 mm)")
    sub.add_argument("--kalman-force-uncertainty", type=float, metavar="PERCENT",
                     help="with --tracking-filter kalman: the relative error of the magnetic "
                          "force it allows for, one sigma, %% (default %(default)s: the force "
                          "model is trusted; 4.1 matches the model-error set's +-5 %% "
                          "magnetisation and gradient)")
    sub.add_argument("--disturbance-observer", type=float, metavar="GAIN",
                     help="answer the force the model lacks (the velocity the controller's "
                          "prediction does not explain, low-passed with GAIN per sample, 0 to "
                          "1) with the force that cancels it; 0: off (default %(default)s)")
    sub.add_argument("--mismatch", metavar="NAME=VALUE,...",
                     help="what the plant knows and the controller does not: magnetisation, "
                          "drag, sphere-radius, flow-amplitude, gradient as relative changes "
                          "(-3%% or -0.03), flow-phase in s (default: none)")
    sub.add_argument("--ensemble", type=int, default=DEFAULT_ENSEMBLE, metavar="N",
                     help="judge the plan over N plant members drawn from the uncertainty set "
                          "(the controller nominal), verdict safe|marginal|unsafe; 0: the "
                          "nominal run alone (default %(default)s)")
    sub.add_argument("--uncertainty", metavar="NAME=SPREAD,...",
                     help="the members' spreads, uniform +-SPREAD: magnetisation 5%%, drag "
                          "20%%, sphere-radius 5%%, flow-amplitude 20%%, flow-phase 0.05 s, "
                          "gradient 5%% unless given (default: that set)")
    sub.add_argument("--override-safety", action="store_true",
                     help="write gradients.seq even when the plan is not safe (every reason "
                          "is recorded in the file) (default: written only for a safe plan)")
    sub.add_argument("--out", required=True, metavar="DIR",
                     help="output folder (required), made if missing")
    defaults.apply(sub, "plan")


def add_plan_ranks_argument(sub):
    """`plan --np N` (the sweep has its own: its members on the ranks)."""
    sub.add_argument("--np", type=int, default=1, metavar="N",
                     help="judge the --ensemble members on N MPI ranks (mpirun pvbatch); the "
                          "plan and its suggestions run in this process (default 1: here, on "
                          "every core)")


def plan_parser(prog="mrnav plan"):
    """The plan options on their own, raising argparse.ArgumentError on a bad
    value instead of exiting (for the sweep's values and the bench's runs)."""
    import argparse

    parser = argparse.ArgumentParser(prog=prog, add_help=False, exit_on_error=False)
    add_plan_arguments(parser)
    return parser


def plan_options(*argv):
    """The plan options of `argv` (e.g. "--preset", "paper"), the rest at
    their defaults: for scripts that build the plan's pipeline themselves."""
    return plan_parser().parse_args(list(argv) + ["--out", os.curdir])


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


POSITIVE_OPTIONS = ("tp", "update_period", "interleave_period", "sphere_radius", "gmax", "slew",
                    "b0", "magnetisation", "sphere_density", "blood_viscosity", "rms_window",
                    "kalman_process_noise")
NON_NEGATIVE_OPTIONS = ("flow_rate", "heart_rate", "flow_period", "tracking_noise",
                        "tracking_latency", "curvature_width", "kalman_measurement_noise",
                        "kalman_force_uncertainty", "min_imaging_fraction", "wall_friction")
# In (0, 1].
FRACTION_OPTIONS = ("duty_cycle", "rms_fraction")


def _option(name):
    return "--" + name.replace("_", "-")


def check_interleave(args):
    """D < 1 interleaves propulsion with imaging: it must leave the minimum
    imaging fraction, and the gradients change at window starts."""
    fraction = args.min_imaging_fraction
    if fraction >= 1:
        raise MRNavError("--min-imaging-fraction must be below 1 (got %g)" % fraction)
    duty = args.duty_cycle
    if duty < 1:
        if duty > 1 - fraction + 1e-12:
            raise MRNavError("--duty-cycle %g leaves less than --min-imaging-fraction %g of each "
                             "interleave period to image in: at most %g (1 = continuous "
                             "propulsion, tracked from outside the gradients)"
                             % (duty, fraction, 1 - fraction))
        periods = args.update_period / args.interleave_period
        if periods < 1 - 1e-9 or abs(periods - round(periods)) > 1e-6 * periods:
            raise MRNavError("--update-period %g s is not a whole number of interleave periods "
                             "(--interleave-period %g s): the gradients change at the start of "
                             "a propulsion window" % (args.update_period, args.interleave_period))


def check_plan_values(args):
    """The plan options' values, checked before anything runs: each bad one
    is named with its value."""
    for name in POSITIVE_OPTIONS + NON_NEGATIVE_OPTIONS + FRACTION_OPTIONS:
        value = getattr(args, name)
        if not math.isfinite(value):
            raise MRNavError("%s must be a finite number (got %s)" % (_option(name), value))
        if name in POSITIVE_OPTIONS and value <= 0:
            raise MRNavError("%s must be positive (got %g)" % (_option(name), value))
        if name in FRACTION_OPTIONS and not 0 < value <= 1:
            raise MRNavError("%s must be in (0, 1] (got %g)" % (_option(name), value))
        if value < 0:
            raise MRNavError("%s must not be negative (got %g)" % (_option(name), value))
    if getattr(args, "kalman_force_uncertainty", 0.0) > 50.0:
        raise MRNavError("--kalman-force-uncertainty is a percentage, at most 50 (got %g)"
                         % args.kalman_force_uncertainty)
    check_interleave(args)
    gain = getattr(args, "disturbance_observer", 0.0)
    if not (math.isfinite(gain) and 0.0 <= gain <= 1.0):
        raise MRNavError("--disturbance-observer must be in [0, 1] (got %s)" % gain)
    if getattr(args, "np", 1) < 1:
        raise MRNavError("--np must be at least 1 (got %d)" % args.np)
    if getattr(args, "ensemble", 0) < 0:
        raise MRNavError("--ensemble must be 0 or more (got %d)" % args.ensemble)
    # Upper bounds of the filters' own ranges (beyond them the filter would
    # run with a value its panel cannot show).
    if args.curvature_width > 100:
        raise MRNavError("--curvature-width must be at most 100 mm (got %g)"
                         % args.curvature_width)
    for option, prop in (("patient_position", "PatientPosition"), ("gains", "GainDesign"),
                         ("tracking_filter", "TrackingFilter"), ("blood_model", "BloodModel")):
        choices = defaults.names(SIMULATOR, prop)
        if option == "patient_position":
            setattr(args, option, getattr(args, option).upper())
        if getattr(args, option) not in choices:
            raise MRNavError("%s must be one of %s (got '%s')"
                             % (_option(option), ", ".join(choices), getattr(args, option)))
    if args.wall_friction > 2:
        raise MRNavError("--wall-friction must be at most 2 (got %g)" % args.wall_friction)
    nonlinearity = args.gradient_nonlinearity
    if not (math.isfinite(nonlinearity) and -1 < nonlinearity <= 1):
        raise MRNavError("--gradient-nonlinearity must be in (-1, 1] (got %s)" % nonlinearity)
    isocentre = parse_point(args.isocentre, "--isocentre")
    if not all(math.isfinite(v) for v in isocentre):
        raise MRNavError("--isocentre must be X,Y,Z in finite mm (got '%s')" % args.isocentre)
    offset = parse_point(args.start_offset, "--start-offset")
    if not all(math.isfinite(v) for v in offset):
        raise MRNavError("--start-offset must be X,Y,Z in finite mm (got '%s')" % args.start_offset)
    if not is_named_flow(args.flow) and not os.path.isfile(args.flow):
        raise MRNavError("--flow must be constant, normal, high or an existing CSV file "
                         "(got '%s')" % args.flow)
    if args.gravity_direction is None:
        return
    gravity = parse_point(args.gravity_direction, "--gravity-direction")
    if not all(math.isfinite(g) for g in gravity) or not any(gravity):
        raise MRNavError("--gravity-direction must be a finite, non-zero direction (got '%s'); "
                         "--no-gravity turns gravity off" % args.gravity_direction)


SCANNER_COLUMNS = ("gx_scanner_mT_per_m", "gy_scanner_mT_per_m", "gz_scanner_mT_per_m")
# The position the controller was given (noise, latency, or the image of
# the last imaging window when interleaved), LPS mm.
MEASURED_COLUMNS = ("measured_x_mm", "measured_y_mm", "measured_z_mm")

# Scanner y (down) and z (into the bore, from the patient's end that enters
# first) in patient LPS, per position; x = y x z (as MRNav's PatientFrame).
_DOWN_AND_BORE = {"HFS": ("+P", "+S"), "HFP": ("-P", "+S"), "FFS": ("+P", "-S"),
                  "FFP": ("-P", "-S"), "HFDL": ("+L", "+S"), "HFDR": ("-L", "+S"),
                  "FFDL": ("+L", "-S"), "FFDR": ("-L", "-S")}
_AXIS_NAMES = {(1, 0, 0): "L", (-1, 0, 0): "R", (0, 1, 0): "P", (0, -1, 0): "A",
               (0, 0, 1): "S", (0, 0, -1): "I"}


def scanner_frame(position):
    """'HFS: x, y, z = L, P, S': the patient direction of each scanner axis."""
    def vector(text):
        axis = "LPS".index(text[1])
        return tuple((1 if text[0] == "+" else -1) if n == axis else 0 for n in range(3))

    down, bore = (vector(t) for t in _DOWN_AND_BORE[position])
    x = (down[1] * bore[2] - down[2] * bore[1], down[2] * bore[0] - down[0] * bore[2],
         down[0] * bore[1] - down[1] * bore[0])
    return "%s: x, y, z = %s" % (position, ", ".join(_AXIS_NAMES[v] for v in (x, down, bore)))


def proof_text(item):
    """The re-planned value's proof as the CLI says it: the plant members it
    passed in (with the Wilson interval) and the margins left."""
    parts = []
    robust = item.get("robust")
    if robust:
        low, high = robust["ci95"]
        parts.append("in %d of %d plant members, %.0f-%.0f %%"
                     % (robust["succeeded"], robust["members"], 100 * low, 100 * high))
    margin = item.get("margin")
    if margin:
        parts.append("margins: G_max %.0f %%, PNS %.0f %%, corridor %.2f mm"
                     % (100 * margin["gradient"], 100 * (margin["pns"] or 0.0),
                        margin["corridor_mm"] or 0.0))
    return "; " + "; ".join(parts) if parts else ""


def suggestion_lines(suggestions, tp_s=None):
    """What report.json's "suggestions" say would make an unsafe plan safe:
    one line per change found, or one line saying none was. None when the
    search did not run (no suggestions at all). `tp_s`, the plan's T_p: a
    faster gradient update lowers it too when it is slower."""
    if not suggestions:
        return []
    found, tried = [], []
    for item in suggestions:
        option = "--" + item["parameter"]
        tried.append(option)
        if item.get("value") is not None and item.get("verdict_then") == "safe":
            unit = item.get("unit") or "1"
            proof = proof_text(item)
            if item["parameter"] == "flow-rate":
                # The blood flow is the patient's, not a setting: say what it
                # would take, not what to type.
                found.append("would be safe if the mean blood flow were at most %g ml/s "
                             "(%s %g), e.g. timed to a low-flow phase or with the flow "
                             "reduced%s" % (item["value"], option, item["value"], proof))
                continue
            also = ""
            if item["parameter"] == "update-period" and tp_s and tp_s > item["value"] + 1e-12:
                also = " --tp %g" % item["value"]
            found.append("would be safe with %s %g%s%s%s" % (
                option, item["value"], "" if unit == "1" else " (%s)" % unit, also, proof))
    if found:
        return found
    return ["no single change was found that makes it safe (tried %s)" % ", ".join(tried)]


def check_output_folder(out):
    """--out, checked before any work: a folder, or one that can be made,
    that this process can write into (tried, for a read-only file system or
    rights that access() does not see). Leaves nothing behind."""
    if os.path.exists(out) and not os.path.isdir(out):
        raise MRNavError("--out '%s' is a file, not a folder" % out)
    existing = os.path.abspath(out)
    while not os.path.exists(existing):
        existing = os.path.dirname(existing)
    if not os.path.isdir(existing):
        raise MRNavError("--out '%s': '%s' is a file, not a folder" % (out, existing))
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".mrnav-write-test-", dir=existing))
    except OSError as error:
        raise MRNavError("--out '%s': the folder '%s' cannot be written (%s)"
                         % (out, existing, error.strerror or error))


def _patient(point, args):
    """A point given on the command line in patient LPS (RAS with --ras)."""
    return [-point[0], -point[1], point[2]] if args.ras else point


# Reader proxy and the name of its file property, by extension.
CENTERLINE_READERS = {".vtp": ("XMLPolyDataReader", "FileName"),
                      ".vtk": ("LegacyVTKReader", "FileNames"),
                      ".tre": ("MRNavTubeTreeReader", "FileName")}


# Lumen radii of human vessels, mm: a path whose median radius lies outside
# is in another unit (SimVascular writes cm) and is refused.
RADIUS_RANGE_MM = (0.2, 30.0)
# --unit-scale values and the file units they mean.
UNIT_SCALES = ((1.0, "mm"), (10.0, "cm"), (1000.0, "m"), (0.001, "um"))


# SimVascular's centerline arrays: its models are in cm.
SIMVASCULAR_ARRAYS = ("CenterlineId", "GlobalNodeId", "BranchId", "BifurcationId")
# A centimetre file read as mm has radii below this (arteries up to 3 cm).
CENTIMETRE_RADIUS_MM = 3.0


def centimetre_tool(data):
    """'SimVascular's arrays (...)' when the centerline `data` carries them
    (its unit is then cm, unless the user says otherwise), else None."""
    names = [n for n in SIMVASCULAR_ARRAYS if data.GetPointData().GetArray(n) is not None]
    return "SimVascular's arrays (%s)" % ", ".join(names) if len(names) >= 2 else None


def check_lumen_scale(polydata, what, unit_scale, centimetres_likely=None):
    """Refuses a path whose lumen radius (median over its points, mm after
    `unit_scale`) lies outside RADIUS_RANGE_MM, or that is shorter than that
    radius: such a file is in another unit. The message names the radius
    and the --unit-scale that would put it in range. `centimetres_likely`
    (why the file is likely in cm, --unit-scale not given) also refuses
    radii below CENTIMETRE_RADIUS_MM, asking for the unit."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    radii = vtk_to_numpy(polydata.GetPointData().GetArray(RADIUS_ARRAY))
    points = vtk_to_numpy(polydata.GetPoints().GetData())
    radius = float(numpy.median(radii))
    length = float(numpy.linalg.norm(numpy.diff(points, axis=0), axis=1).sum())
    low, high = RADIUS_RANGE_MM
    if centimetres_likely and radius < CENTIMETRE_RADIUS_MM and length >= radius:
        raise MRNavError("%s: lumen radius %.2g mm and length %.3g mm if its unit were mm, but "
                         "the file has %s, and SimVascular works in cm: if the file is in cm, "
                         "give --unit-scale 10 (if it is in mm, --unit-scale 1)"
                         % (what, radius, length, centimetres_likely))
    if low <= radius <= high and length >= radius:
        return
    if low <= radius <= high:
        problem = "the path is %.3g mm long, shorter than its lumen radius %.2g mm" % (length,
                                                                                       radius)
    else:
        problem = "lumen radius %.2g mm (median along the path), outside the %g-%g mm of " \
                  "human vessels" % (radius, low, high)
    hints = ["if the file is in %s, give --unit-scale %g" % (unit, scale)
             for scale, unit in UNIT_SCALES
             if abs(scale / unit_scale - 1) > 1e-9
             and low <= radius * scale / unit_scale <= high
             and length * scale / unit_scale >= radius * scale / unit_scale]
    scale_text = "--unit-scale %g" % unit_scale
    raise MRNavError("%s: %s with %s%s" % (
        what, problem, scale_text,
        ": " + "; ".join(hints) if hints else
        ": check the unit of its coordinates and radii (--unit-scale S: times S is mm)"))


def centerline_frame(data, path, ras):
    """Whether to read the centerline `data` (from the file `path`) as RAS:
    the frame the file records (CoordinateSystemIsRAS, as `mrnav centerline`
    writes it), else as `ras` (--ras) says. A --ras that contradicts the
    record is refused; a RAS record without --ras is followed, and said."""
    recorded = data.GetFieldData().GetArray("CoordinateSystemIsRAS")
    if recorded is None or recorded.GetNumberOfTuples() < 1:
        return ras
    is_ras = recorded.GetTuple1(0) > 0.5
    if ras and not is_ras:
        raise MRNavError("centerline '%s' records that it is in patient LPS "
                         "(CoordinateSystemIsRAS = 0): --ras contradicts it; leave --ras out, "
                         "and give --target in LPS" % path)
    if is_ras and not ras:
        say("mrnav: %s records that it is in RAS (CoordinateSystemIsRAS = 1, as "
            "'mrnav centerline --ras' writes): reading it, and --target, as RAS, as with --ras"
            % path)
    return is_ras


def open_centerline_file(args):
    """The path to follow in a centerline file of MRNav's or another tool's
    (MRNav Centerline Path: VMTK's cells per path, SimVascular's segment
    trees, centimetres, RAS), in LPS mm. Says which path it follows when the
    file has several."""
    simple = load_plugin()
    path = args.centerline
    if not os.path.isfile(path):
        raise MRNavError("centerline '%s' does not exist" % path)
    kind, file_property = CENTERLINE_READERS.get(os.path.splitext(path)[1].lower(), (None, None))
    if kind is None:
        raise MRNavError("centerline '%s': not a .vtp or legacy .vtk file" % path)
    scale_given = args.unit_scale is not None
    args.unit_scale = 1.0 if args.unit_scale is None else args.unit_scale
    if not (args.unit_scale > 0 and math.isfinite(args.unit_scale)):
        raise MRNavError("--unit-scale must be a positive number (got %s)" % args.unit_scale)
    from paraview import servermanager

    reader = getattr(simple, kind)(**{file_property: [path]})
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    if data is None or data.GetNumberOfPoints() == 0:
        raise MRNavError("centerline '%s' could not be read, or has no points" % path)
    if data.GetNumberOfPoints() == 1:
        raise MRNavError("centerline '%s' has only one point: a path needs at least two" % path)
    # The frame the file records wins; --target and the coordinates said
    # below are then in it too.
    args.ras = centerline_frame(data, path, args.ras)
    chooser = simple.MRNavCenterlinePath(Input=reader, UnitScale=args.unit_scale,
                                         InputIsRAS=1 if args.ras else 0)
    if args.target:
        chooser.UseTargetPoint = 1
        chooser.TargetPoint = parse_point(args.target, "--target")
    elif args.path is not None:
        chooser.PathIndex = args.path
    check_centerline(data, path)
    quiet_vtk_errors()  # the filter's refusal is said once, below
    chooser.UpdatePipeline()
    chooser.UpdatePropertyInformation()
    message = chooser.GetProperty("LastErrorMessage").GetData()
    if message:
        # The filter's words for its properties, as this command's options.
        message = message.replace("check its frame and unit, or choose the path by number",
                                  "check --ras and --unit-scale, or choose the path with --path N")
        raise MRNavError("centerline '%s': %s" % (path, message))
    followed = servermanager.Fetch(chooser)
    check_centerline(followed, path)
    check_lumen_scale(followed, "centerline '%s'" % path, args.unit_scale,
                      None if scale_given else centimetre_tool(data))
    field = followed.GetFieldData()
    count = int(field.GetArray("NumberOfPaths").GetValue(0))
    if count > 1:
        chosen = int(field.GetArray("ChosenPath").GetValue(0))
        ends, lengths = field.GetArray("PathEnds"), field.GetArray("PathLengths")
        say("mrnav plan: %s holds %d paths (%s); following path %d%s:"
            % (path, count, field.GetAbstractArray("PathLayout").GetValue(0), chosen,
               "" if args.target or args.path is not None
               else " (choose with --target X,Y,Z or --path N)"))
        for n in range(count):
            end = _patient(ends.GetTuple3(n), args)
            say("mrnav plan:   path %d: %.1f mm, ends at %.1f,%.1f,%.1f%s"
                % (n, lengths.GetValue(n), end[0], end[1], end[2],
                   " <- followed" if n == chosen else ""))
    return chooser


def open_centerline(args, phantom=None):
    """The path the plan runs on: (centerline output, lumen surface or None,
    image or None). `phantom` (a MRNavVesselPhantom proxy) replaces the
    --centerline / --image input for the demo."""
    simple = load_plugin()
    if phantom is not None:
        lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1, Isovalue=0.5 * (
            phantom.LumenIntensity + phantom.TissueIntensity))
        return simple.OutputPort(phantom, 1), lumen, phantom
    given = [o for o, v in (("--centerline", args.centerline), ("--image", args.image),
                            ("--surface", getattr(args, "surface", None))) if v]
    if len(given) > 1:
        raise MRNavError("give one of --centerline, --image and --surface, not %s"
                         % " and ".join(given))
    if args.centerline:
        return open_centerline_file(args), None, None
    if not (given and args.source and args.target):
        raise MRNavError("give --centerline FILE.vtp, or --image PATH or --surface FILE with "
                         "--source and --target")
    source = _patient(parse_point(args.source, "--source"), args)
    target = _patient(parse_point(args.target, "--target"), args)
    if args.image:
        image = open_image(args.image)
        centerline = extract_centerline(image, source, [target])
        return centerline, simple.OutputPort(centerline, 1), image
    # A lumen surface, as `mrnav centerline --surface` takes it.
    scale_given = args.unit_scale is not None
    args.unit_scale = 1.0 if args.unit_scale is None else args.unit_scale
    if not (args.unit_scale > 0 and math.isfinite(args.unit_scale)):
        raise MRNavError("--unit-scale must be a positive number (got %s)" % args.unit_scale)
    surface = open_surface(args.surface)
    centerline = extract_centerline(surface, source, [target], unit_scale=args.unit_scale)
    from paraview import servermanager

    surface.UpdatePipeline()
    faces = servermanager.Fetch(surface).GetCellData().GetArray("ModelFaceID")
    check_lumen_scale(servermanager.Fetch(centerline), "surface '%s'" % args.surface,
                      args.unit_scale, None if scale_given or faces is None
                      else "SimVascular's ModelFaceID array")
    return centerline, simple.OutputPort(centerline, 1), None


def _plan_options_record(args):
    """The plan's options as JSON values (a flow file's path made absolute)."""
    record = {}
    for key, value in vars(args).items():
        if key in ("command", "func"):
            continue
        if value is None or isinstance(value, (str, int, float, bool)):
            record[key] = value
        elif isinstance(value, (list, tuple)) and all(isinstance(v, (str, int, float))
                                                       for v in value):
            record[key] = list(value)
    if record.get("flow") and not is_named_flow(record["flow"]):
        record["flow"] = os.path.abspath(record["flow"])
    return record


def run_plan(args, phantom=None):
    """Runs the plan; `phantom` (a MRNavVesselPhantom proxy) replaces the
    centerline input for the demo."""
    check_plan_values(args)
    check_output_folder(args.out)
    started = time.time()
    timing = {}

    centerline, lumen, image = open_centerline(args, phantom)
    timing["centerline"] = 1000.0 * (time.time() - started)
    quiet_vtk_errors()

    stage = time.time()
    suggest = not args.no_suggestions
    if suggest:
        progress("mrnav plan: simulating the navigation (an unsafe plan is run again "
                 "to find what would make it safe) ...")
    else:
        progress("mrnav plan: simulating the navigation ...")
    plan = PlanPipeline(centerline).configure(args, suggest=suggest)
    if getattr(args, "np", 1) > 1 and args.ensemble:
        from .ensemble_ranks import judge_members_on_ranks

        plan.simulator.EnsembleOutcomes = judge_members_on_ranks(args, centerline)
    elif getattr(args, "np", 1) > 1:
        say("mrnav plan: warning: --np %d shares the ensemble's members, and --ensemble 0 has "
            "none: the plan runs here alone" % args.np)
    plan.simulate(args)
    timing["simulation"] = 1000.0 * (time.time() - stage)
    stage = time.time()
    plan.assess()
    timing["waveform"] = 1000.0 * (time.time() - stage)
    corridor, simulator, waveform = plan.corridor, plan.simulator, plan.waveform

    out = args.out
    os.makedirs(out, exist_ok=True)
    # Everything is written into a scratch folder first and moved into place
    # at the end, so a failure leaves no half-written set.
    scratch = tempfile.mkdtemp(prefix=".partial-", dir=out)
    try:
        write_polydata(centerline, os.path.join(scratch, "centerline.vtp"))
        write_polydata(corridor, os.path.join(scratch, "corridor.vtp"))
        write_polydata(simulator, os.path.join(scratch, "trajectory.vtp"))
        series_table = _fetch(simulator, 1)
        series = _table_columns(series_table)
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
        # The commands in the scanner's axes (--patient-position), as the
        # coils play them; the columns above are patient LPS.
        scanner = [c for c in SCANNER_COLUMNS if c in series]
        measured = series_table.GetFieldData().GetArray("MeasuredPosition")
        rows = []
        for n in range(len(sample_times)):
            rows.append([series[c].GetValue(n) for c in columns] +
                        [dbdt["x"][n], dbdt["y"][n], dbdt["z"][n]] +
                        [series[c].GetValue(n) for c in scanner] +
                        (list(measured.GetTuple3(n)) if measured else []))
        _write_csv(os.path.join(scratch, "timeseries.csv"),
                   columns + ["dbdt_x_T_per_s", "dbdt_y_T_per_s", "dbdt_z_T_per_s"] + scanner +
                   (list(MEASURED_COLUMNS) if measured else []),
                   rows)
        # waveform.csv is the data for study, unsafe or not; gradients.seq is
        # what a scanner plays: written only behind the interlock.
        write_waveform(waveform, os.path.join(scratch, "waveform.csv"), override=True)
        # Under model error (--ensemble) only a safe verdict plays: a
        # marginal plan is refused as an unsafe one is (CLI.md).
        robust = field_value(wave_table.GetFieldData(), "RobustVerdict", None)
        if robust == "marginal" and not args.override_safety:
            refusal = "marginal under model error"
        else:
            refusal = write_waveform(waveform, os.path.join(scratch, "gradients.seq"),
                                     override=args.override_safety)
        stage = time.time()
        # What the pictures mark, as the run recorded it: the limits, the
        # verdict and the frames (the waveform's field data), the clamped
        # commands (the time series), the path's own curvature (the C² fit
        # of the run's width, MRNav Centerline Path on the simulator's input).
        marks = wave_table.GetFieldData()
        run_end = wave_times[-1] if wave_times else sample_times[-1]
        width = field_value(marks, "Parameter.curvature_width_mm", 0.0)
        simple = load_plugin()
        fit = simple.MRNavCenterlinePath(Input=simple.OutputPort(corridor, 1),
                                         CurvatureWidth=width)
        length = field_value(marks, "PathLength")
        frame = field_value(marks, "GradientFrame", "scanner x, y, z")
        pns = field_value(marks, "PnsPercentTotal")
        charts = [
            (None, 0, "curvature.png", None, [],
             "Curvature K(s) of the path (C\u00b2 fit over %s mm), max %.3g /mm"
             % (rounded(width), field_value(marks, "MaxPathCurvature", 0.0)),
             "path distance s (mm)", "curvature K (1/mm)",
             {"marks": curvature_marks(_fetch(fit)), "x_range": (0.0, length),
              "y_range": tuple(f * max(field_value(marks, "MaxPathCurvature", 0.0), 1e-3)
                               for f in (-0.04, 1.1))}),
            (simulator, 1, "flow.png", "time_s", ["flow_ml_per_s"], "Blood flow", "time (s)",
             "flow (ml/s)", {"x_range": (0.0, run_end)}),
            (simulator, 1, "gradients.png", "time_s", ["gx_mT_per_m", "gy_mT_per_m", "gz_mT_per_m"],
             "Gradient commands in patient LPS axes (Gx along L, Gy along P, Gz along S)",
             "time (s)", "gradient (mT/m)",
             {"marks": gradient_marks(marks, sample_times, column_values(series, "saturated"),
                                      run_end),
              "x_range": (0.0, run_end), "y_range": symmetric_range(marks, series)}),
            (None, 0, "dbdt.png", None, [],
             "dB/dt at %s m, %s; PNS at most %.0f %% of the limit"
             % (rounded(field_value(marks, "Limit.dbdt_radius_m", 0.5)), frame, pns or 0.0),
             "time (s)", "dB/dt (T/s)",
             {"marks": dbdt_marks(wave_table) + pns_limit_marks(marks, wave_table),
              "x_range": (0.0, run_end),
              "y_range": (0.0, 1.25 * max([field_value(marks, "MaxDbdt", 0.0, c)
                                            for c in range(3)] + [1e-3]))}),
        ]
        # Each picture timed on its own (timing_ms.pictures_by_name); the
        # charts share one chart view and the scenes one render view.
        pictures = [(name, save_line_chart, (source, os.path.join(scratch, name), x, ys, title,
                                             xt, yt), dict(extra, port=port))
                    for source, port, name, x, ys, title, xt, yt, extra in charts]
        # The 3D pictures' verdict, sphere radius, source and target.
        planned = PlanMarks(marks, simple.OutputPort(corridor, 1))
        pictures.append(("scene.png", render_scene,
                         (lumen, simulator, os.path.join(scratch, "scene.png")),
                         {"outline": image, "corridor": corridor, "plan": planned}))
        pictures.append(("steps.png", render_steps,
                         (lumen, simulator, os.path.join(scratch, "steps.png")),
                         {"corridor": corridor, "plan": planned}))
        by_name = {}
        for n, (name, draw, positional, keywords) in enumerate(pictures, 1):
            progress("mrnav plan: drawing picture %d of %d (%s)" % (n, len(pictures), name))
            drawn = time.time()
            draw(*positional, **keywords)
            by_name[name] = 1000.0 * (time.time() - drawn)
        timing["pictures"] = 1000.0 * (time.time() - stage)
        timing["pictures_by_name"] = by_name
        timing["total"] = 1000.0 * (time.time() - started)
        extra_inputs = {"image": args.image, "surface": getattr(args, "surface", None),
                        "centerline": args.centerline,
                        "centerline_unit_scale": args.unit_scale, "ras": bool(args.ras),
                        "centerline_path": args.path,
                        "source_mm": args.source, "target_mm": args.target,
                        "flow_file": None if is_named_flow(args.flow) else args.flow,
                        "corridor_margin_mm": corridor.SafetyMargin,
                        # What the simulator records as it ran (gravity_direction,
                        # curvature_width_mm, kalman_measurement_noise_mm) is
                        # resolved; these are as asked.
                        "gravity_from_patient_position": args.gravity_direction is None,
                        "curvature_width_requested_mm": args.curvature_width,
                        "kalman_measurement_noise_requested_mm":
                            args.kalman_measurement_noise,
                        "gains": args.gains,
                        "rms_fraction": args.rms_fraction,
                        "rms_window_s": args.rms_window,
                        "suggestions_searched": suggest,
                        # The options as given: `mrnav navigate --plan DIR` rebuilds
                        # this plan's simulator from them.
                        "plan_options": _plan_options_record(args)}
        report = write_report(waveform, os.path.join(scratch, "report.json"), extra_inputs, timing)
        # The set of files in DIR is one run's: a gradients.seq of an earlier
        # run must not stay beside a report that calls this plan unsafe.
        stale = os.path.join(out, "gradients.seq")
        removed_stale = refusal is not None and os.path.exists(stale)
        if removed_stale:
            os.remove(stale)
        for name in sorted(os.listdir(scratch)):
            os.replace(os.path.join(scratch, name), os.path.join(out, name))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    verdict = "can be navigated safely" if report["feasible"] else "is NOT safely navigable"
    gradients = report["gradients"]
    # G_max limits each axis; the norm is said beside it, labelled.
    say("mrnav plan: the path (%.1f mm) %s; largest per-axis |G| %.2f mT/m (limit G_max %g "
        "mT/m per axis), vector norm up to %.2f mT/m; PNS %.0f %% of the limit"
        % (report["path"]["length_mm"], verdict, max(gradients["max_abs_mT_per_m"]),
           report["limits"]["gmax_mT_per_m"], gradients["max_norm_mT_per_m"],
           gradients["pns_max_percent"]))
    robust = report.get("robust")
    if robust:
        worst = robust.get("worst") or {}
        say("mrnav plan: under model error the plan is %s: %d of %d plant members succeed "
            "(%.0f %%, 95 %% interval %.0f-%.0f %%)%s"
            % (report["verdict"].upper(), robust["succeeded"], robust["members"],
               100.0 * robust["success_probability"], 100.0 * robust["ci95"][0],
               100.0 * robust["ci95"][1],
               "; worst member %d (%s): max deviation %.2f mm at %.1f mm%s"
               % (worst["member"], worst["mismatch"], worst["max_deviation_mm"],
                  max(worst["at_mm"], 0.0), ", " + worst["reason"] if worst["reason"] else "")
               if worst else ""))
    if refusal and report.get("verdict") == "marginal":
        say("mrnav plan: gradients.seq not written, the plan is marginal: its nominal run is "
            "safe but %d of %d plant members fail (--override-safety writes it anyway)"
            % (robust["members"] - robust["succeeded"], robust["members"]))
        if removed_stale:
            say("mrnav plan: removed the gradients.seq of an earlier run from %s" % out)
    elif refusal:
        say("mrnav plan: gradients.seq not written, the plan is not safe: %s "
            "(--override-safety writes it anyway)" % "; ".join(report["unsafe_reasons"]))
        if removed_stale:
            say("mrnav plan: removed the gradients.seq of an earlier run from %s" % out)
    elif args.override_safety and not report["feasible"]:
        say("mrnav plan: warning: gradients.seq written for an unsafe plan (--override-safety); "
            "the reasons are recorded in its [DEFINITIONS]")
    for cue in report["cues"]:
        if cue["severity"] != "info":
            say("mrnav plan: %s: %s" % (cue["severity"], cue["message"]))
    if report.get("verdict", "safe" if report["feasible"] else "unsafe") != "safe" and suggest:
        for line in suggestion_lines(report.get("suggestions"), args.tp):
            say("mrnav plan: " + line)
    held = report.get("outcome", {}).get("localisation_time_s", 0.0)
    if held:
        say("mrnav plan: the sphere was held %.2f s to be localised before it was steered "
            "(the Kalman filter's position spread above a fifth of the corridor radius)" % held)
    say("mrnav plan: gradients in the scanner frame (%s)" % scanner_frame(
        report.get("gradients", {}).get("patient_position", args.patient_position)))
    say("mrnav plan: wrote %s" % out)
    return report
