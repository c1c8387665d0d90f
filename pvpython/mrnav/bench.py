"""``mrnav bench``: timings of the standard scenarios, printed and optionally
written as JSON (keys of CLI.md). The timings cover:
- the controller update and the physics step, from the Google Benchmark
  programs;
- the paper's whole run, and its real-time factor; the same for the lab's
  heavy-sphere semicircle (Kalman tracking of 1 mm noise, 22 s simulated);
- the plan on the VMTK aorta, by stage (when ../shared/data is there; the
  model alone, --ensemble 0), and what 32 ensemble members add to its
  simulation (--ensemble 32);
- the centerline on the aorta (1 and 2 threads), on the aorta up-sampled 2x
  per axis and on a 512 x 512 x 400 synthetic angiogram (time and peak
  memory above the image, bench_large.py), and on the SimVascular surface;
- a 1000-member sweep on the straight phantom (each member its nominal
  run, --ensemble 0), on as many MPI ranks as there are cores.

Numbers, never pass/fail: the tests assert properties, this measures."""

import json
import os
import platform
import shutil
import subprocess
import tempfile
import time

from .plugin import MRNavError, child_environment, load_plugin, say

SWEEP_MEMBERS = 1000
# The VMTK aorta from above the renal arteries into the left iliac (LPS mm),
# as in the README's centerline example.
AORTA_SOURCE = "-217.97,-279.5,24"
AORTA_TARGET = "-268.1,-46.6,42"
# The SimVascular model (its cm times 10): the aortic inlet cap's centre and
# both iliac outlets' (ModelFaceID 3, 4 and 5).
SV_INLET = [-19.55, -16.75, 129.07]
SV_ILIACS = [[81.82, 50.96, -199.38], [-57.59, 56.25, -206.58]]


def add_bench_arguments(sub):
    sub.add_argument("--json", metavar="FILE", help="also write the numbers as JSON")
    sub.add_argument("--members", type=int, default=SWEEP_MEMBERS, metavar="N",
                     help="members of the sweep timing (default %d)" % SWEEP_MEMBERS)
    sub.add_argument("--navigator-runs", type=int, default=NAVIGATOR_RUNS, metavar="N",
                     help="demo navigations (9 s each) the real-time latency is measured over "
                          "(default %d: about a minute)" % NAVIGATOR_RUNS)
    sub.add_argument("--skip-surface", action="store_true",
                     help="leave out the centerline on the SimVascular surface")
    sub.add_argument("--large-size", default="512,512,400", metavar="NX,NY,NZ",
                     help="voxels of the large synthetic angiogram timed (default 512,512,400: "
                          "420 MB, about 40 s with its making)")


def _build_dir():
    # MRNAV_PLUGIN is <build>/lib/paraview-plugins/MRNav/MRNav.so (the launcher's).
    plugin = os.environ.get("MRNAV_PLUGIN", "")
    return os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(plugin))))


def _google_benchmark(program, pattern):
    """{benchmark name: its JSON record} of one Google Benchmark program."""
    path = os.path.join(_build_dir(), "bin", program)
    if not os.path.isfile(path):
        raise MRNavError("%s is not built (install libbenchmark-dev and run 'make build')" % path)
    run = subprocess.run([path, "--benchmark_filter=" + pattern, "--benchmark_format=json"],
                         capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        raise MRNavError("%s failed: %s" % (program, run.stderr.strip()[-300:]))
    return {b["name"]: b for b in json.loads(run.stdout)["benchmarks"]}


def _in_unit(record, unit, clock="cpu_time"):
    """A benchmark's CPU time per iteration: what its rate counters (the
    real-time factor) divide by, and what another process does not inflate;
    clock="real_time" for a round trip between threads, which waits."""
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return record[clock] * scale[record["time_unit"]] / scale[unit]


def _machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    memory_gib = None
    try:
        with open("/proc/meminfo") as f:
            memory_gib = round(int(f.readline().split()[1]) / 2**20, 1)
    except (OSError, ValueError, IndexError):
        pass
    from paraview import servermanager

    return {"cpu": model, "cores": os.cpu_count(), "memory_GiB": memory_gib,
            "system": platform.platform(),
            "paraview": servermanager.vtkSMProxyManager.GetParaViewSourceVersion()}


NAVIGATOR_RUNS = 7


def _navigator_numbers(runs, scratch):
    """The real-time navigator: its compute per update, the hand-offs it
    rides on (Google Benchmark), and its own report over `runs` demo
    navigations against the scanner simulator on the wall clock."""
    say("mrnav bench: navigator pieces (Google Benchmark) ...")
    pieces = _google_benchmark("bench_navigator", "BM_")
    say("mrnav bench: %d real-time demo navigation%s (%d s) ..." % (runs, "s" if runs > 1 else "",
                                                                9 * runs))
    report_path = os.path.join(scratch, "navigate.json")
    navigator = os.path.join(_build_dir(), "bin", "mrnav-navigator")
    run = subprocess.run([navigator, "--demo", "--repeat", str(runs), "--quiet", "--json",
                          report_path], capture_output=True, text=True, timeout=120 + 30 * runs)
    if run.returncode != 0:
        raise MRNavError("the navigator timing failed: %s" % run.stderr.strip()[-300:])
    with open(report_path) as f:
        report = json.load(f)
    return {
        "navigator_update_ns": _in_unit(pieces["BM_NavigatorUpdate/0"], "ns"),
        "navigator_update_ns_kalman": _in_unit(pieces["BM_NavigatorUpdate/1"], "ns"),
        "spsc_round_trip_ns": _in_unit(pieces["BM_SpscRoundTrip/real_time"], "ns", "real_time"),
        "igtl_loopback_round_trip_us": _in_unit(pieces["BM_IgtlLoopbackRoundTrip/real_time"], "us",
                                                "real_time"),
        "navigator_control_latency_us": report["control_latency_us"],
        "navigator_compute_us": report["compute_us"],
        "navigator_deadline_misses": report["deadline_misses"],
        "navigator_updates": report["updates"],
        "navigator_seconds": report["duration_s"],
        "navigator_reached_target": report["reached_target"],
    }


def _core_numbers():
    say("mrnav bench: controller and physics (Google Benchmark) ...")
    controller = _google_benchmark("bench_controller", "BM_ControllerUpdate|BM_PhysicsStep/")
    navigation = _google_benchmark("bench_navigation",
                                   "BM_PaperScenarioRun|BM_LabSemicircleRun/100$")
    paper = navigation["BM_PaperScenarioRun"]
    # The lab's semicircle: a 3 mm steel sphere, positions every 10 ms through
    # the inertial Kalman filter, gradients every 100 ms.
    lab = navigation["BM_LabSemicircleRun/100"]
    return {
        # The physical preset's (the default): the slower of the two.
        "controller_update_ns": _in_unit(controller["BM_ControllerUpdate/1"], "ns"),
        "physics_step_ns": _in_unit(controller["BM_PhysicsStep/1"], "ns"),
        "controller_update_ns_paper_preset": _in_unit(controller["BM_ControllerUpdate/0"], "ns"),
        "physics_step_ns_paper_preset": _in_unit(controller["BM_PhysicsStep/0"], "ns"),
        "paper_run_ms": _in_unit(paper, "ms"),
        "paper_run_realtime_factor": paper["realtime_factor"],
        "lab_semicircle_ms": _in_unit(lab, "ms"),
        "lab_semicircle_realtime_factor": lab["realtime_factor"],
        "lab_semicircle_step_ns": lab["time_per_step"] * 1e9,
    }


def _aorta_plan(scratch):
    image = _shared_data("vmtk", "aorta.mha")
    if not os.path.isfile(image):
        say("mrnav bench: %s is missing: no aorta plan timing" % image)
        return None
    say("mrnav bench: plan on the VMTK aorta ...")
    from .plan import plan_parser, run_plan

    # "--option=value": the coordinates start with a minus sign. The plan's
    # stages on the model alone (--ensemble 0): what the members add is
    # timed on its own (_ensemble_numbers).
    report = run_plan(plan_parser().parse_args(
        ["--image=" + image, "--source=" + AORTA_SOURCE, "--target=" + AORTA_TARGET,
         "--ensemble=0", "--out=" + os.path.join(scratch, "aorta")]))
    return report["timing_ms"]


def _ensemble_numbers(scratch, members=32):
    """What judging the aorta plan over `members` plant members costs: the
    simulation stage with and without them (both without the suggestion
    search), and one member's CPU time over the threads that ran them."""
    image = _shared_data("vmtk", "aorta.mha")
    if not os.path.isfile(image):
        return {"ensemble_%d_aorta_s" % members: None, "ensemble_member_ms": None}
    from .plan import plan_parser, run_plan

    simulation = {}
    for count in (0, members):
        say("mrnav bench: plan on the VMTK aorta with %d ensemble members ..." % count)
        report = run_plan(plan_parser().parse_args(
            ["--image=" + image, "--source=" + AORTA_SOURCE, "--target=" + AORTA_TARGET,
             "--no-suggestions", "--ensemble=%d" % count,
             "--out=" + os.path.join(scratch, "aorta-ensemble-%d" % count)]))
        simulation[count] = report["timing_ms"]["simulation"]
    added_s = max(0.0, simulation[members] - simulation[0]) / 1000.0
    threads = os.cpu_count() or 1
    return {"ensemble_%d_aorta_s" % members: added_s,
            "ensemble_member_ms": 1000.0 * added_s * threads / members,
            "ensemble_threads": threads}


def _route_numbers(scratch):
    """The route search over 1000 branches (Google Benchmark: the k = 5
    cheapest routes of a lattice, each assessed), and the aorta's network
    traced from its image to every end (`mrnav network --image`)."""
    say("mrnav bench: route search and the traced network ...")
    search = _google_benchmark("bench_routes", "BM_RouteSearch")
    numbers = {"route_search_1000_branches_ms": _in_unit(search["BM_RouteSearch/5"], "ms"),
               "route_search_1000_branches_k1_ms": _in_unit(search["BM_RouteSearch/1"], "ms"),
               "network_aorta_image_s": None}
    image = _shared_data("vmtk", "aorta.mha")
    if os.path.isfile(image):
        from .cli import _parser
        from .network import run_network

        args = _parser().parse_args(["network", "--image=" + image, "--source=" + AORTA_SOURCE,
                                     "--flow-rate=10",
                                     "--out=" + os.path.join(scratch, "aorta-network.vtp")])
        started = time.time()
        run_network(args)
        numbers["network_aorta_image_s"] = time.time() - started
    return numbers


def _shared_data(*parts):
    data = os.environ.get("MRNAV_SHARED_DATA_DIR") or os.path.join(
        os.environ.get("MRNAV_ROOT", "."), "..", "shared", "data")
    return os.path.join(data, *parts)


def _centerline_seconds(image, source, targets, threads, repeats=3, **options):
    """The fastest of `repeats` runs of the centerline filter (its own
    TimeTotalMs, s) on `threads` threads (VTK's SMP tools and its image
    filters' thread pool), and that run's field data as {name: value}."""
    from paraview import servermanager
    from vtkmodules.vtkCommonCore import vtkMultiThreader, vtkSMPTools

    from .centerline import extract_centerline

    vtkSMPTools.Initialize(threads)
    vtkMultiThreader.SetGlobalMaximumNumberOfThreads(threads)
    best = None
    try:
        for _ in range(repeats):
            proxy = extract_centerline(image, source, targets, **options)
            field = servermanager.Fetch(proxy).GetFieldData()
            values = {field.GetArray(i).GetName(): field.GetArray(i).GetTuple1(0)
                      for i in range(field.GetNumberOfArrays())
                      if field.GetArray(i).GetNumberOfTuples() == 1}
            from paraview import simple
            simple.Delete(proxy)
            if best is None or values["TimeTotalMs"] < best["TimeTotalMs"]:
                best = values
    finally:
        vtkSMPTools.Initialize(0)
        vtkMultiThreader.SetGlobalMaximumNumberOfThreads(0)
    return best["TimeTotalMs"] / 1e3, best


def _centerline_numbers(surface=True):
    """Centerline timings: the aorta on 1 and 2 threads, in the vessel's
    region and over the whole image; the SimVascular surface unless
    `surface` is False. None where the data are missing."""
    from .centerline import open_image, open_surface, parse_point

    numbers = {}
    aorta = _shared_data("vmtk", "aorta.mha")
    if os.path.isfile(aorta):
        say("mrnav bench: centerline on the VMTK aorta (1 and 2 threads, region and whole "
            "image) ...")
        image = open_image(aorta)
        source = parse_point(AORTA_SOURCE, "source")
        targets = [parse_point(AORTA_TARGET, "target")]
        cores = os.cpu_count() or 1
        one, _ = _centerline_seconds(image, source, targets, 1)
        two, stages = _centerline_seconds(image, source, targets, min(2, cores))
        whole, _ = _centerline_seconds(image, source, targets, min(2, cores),
                                       restrict_to_vessel=False)
        numbers.update({
            "centerline_aorta_s": two,
            "centerline_aorta_threads_1_s": one,
            "centerline_aorta_threads_2_s": two,
            "centerline_aorta_whole_image_s": whole,
            "centerline_aorta_region_fraction": stages.get("RegionVoxelFraction"),
            "centerline_aorta_stages_ms": {name[4:-2].lower(): value
                                          for name, value in stages.items()
                                          if name.startswith("Time") and name.endswith("Ms")},
        })
    else:
        say("mrnav bench: %s is missing: no aorta centerline timing" % aorta)
        numbers["centerline_aorta_s"] = None
    surface_file = _shared_data("simvascular", "model_surface.vtp")
    numbers["centerline_surface_sv_s"] = None
    if surface and os.path.isfile(surface_file):
        say("mrnav bench: centerline on the SimVascular surface ...")
        seconds, fields = _centerline_seconds(open_surface(surface_file), SV_INLET, SV_ILIACS,
                                              min(2, os.cpu_count() or 1), unit_scale=10.0)
        numbers["centerline_surface_sv_s"] = seconds
        numbers["centerline_surface_sv_voxel_mm"] = fields.get("VoxelSize")
    return numbers


def _large_size(text):
    try:
        size = [int(n) for n in text.split(",")]
    except ValueError:
        size = []
    if len(size) != 3 or min(size) < 16:
        raise MRNavError("--large-size must be three numbers of voxels of at least 16 each, "
                         "such as 512,512,400 (got '%s')" % text)
    return size


def _large_run(scratch, mode, path, *extra):
    """bench_large.py in a process of its own (its peak memory is its own);
    its JSON line for measurements."""
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench_large.py")
    run = subprocess.run([os.path.join(os.environ.get("MRNAV_ROOT", "."), "mrnav"), "exec",
                          script, mode, path] + list(extra),
                         env=child_environment(for_launcher=True), capture_output=True, text=True)
    if run.returncode != 0:
        raise MRNavError("the large-volume timing (%s) failed: %s"
                         % (mode, run.stderr.strip()[-300:]))
    lines = [line for line in run.stdout.splitlines() if line.startswith("{")]
    return json.loads(lines[-1]) if lines else None


def _large_numbers(scratch, size):
    """The centerline on a large synthetic angiogram and on the aorta
    up-sampled 2x per axis: filter time and peak memory above the image."""
    numbers = {}
    path = os.path.join(scratch, "large.mha")
    say("mrnav bench: centerline on a %d x %d x %d synthetic angiogram (made first) ..."
        % tuple(size))
    _large_run(scratch, "phantom", path, ",".join(str(n) for n in size))
    large = _large_run(scratch, "measure", path)
    say("mrnav bench: the network's trace of it (every end of the lumen) ...")
    network = _large_run(scratch, "network", path)
    for suffix in (".seeds", ""):
        os.remove(path + suffix)
    numbers.update({
        "centerline_large_s": large["filter_s"],
        "centerline_large_peak_mb": large["peak_above_image_mb"],
        "centerline_large_image_mb": large["image_mb"],
        "centerline_large_voxels": large["voxels"],
        "centerline_large_region_fraction": large["region_fraction"],
        "network_large_s": network["filter_s"],
        "network_large_peak_mb": network["peak_above_image_mb"],
    })
    aorta = _shared_data("vmtk", "aorta.mha")
    numbers["centerline_aorta_upsampled_s"] = None
    if os.path.isfile(aorta):
        say("mrnav bench: centerline on the aorta up-sampled 2x per axis ...")
        finer = _large_run(scratch, "upsampled", aorta)
        numbers.update({
            "centerline_aorta_upsampled_s": finer["filter_s"],
            "centerline_aorta_upsampled_peak_mb": finer["peak_above_image_mb"],
            "centerline_aorta_upsampled_image_mb": finer["image_mb"],
            "centerline_aorta_upsampled_voxels": finer["voxels"],
        })
    return numbers


def _sweep_seconds(scratch, members):
    """Seconds for `members` members on the straight phantom, on one rank per
    core (one rank without mpirun)."""
    simple = load_plugin()
    centerline = os.path.join(scratch, "straight.vtp")
    phantom = simple.MRNavVesselPhantom(Shape=0)
    simple.SaveData(centerline, proxy=simple.OutputPort(phantom, 1), DataMode="Binary")
    ranks = (os.cpu_count() or 1) if shutil.which("mpirun") else 1
    say("mrnav bench: sweep of %d members on %d rank%s ..." % (members, ranks,
                                                              "s" if ranks > 1 else ""))
    env = child_environment(for_launcher=True)
    command = [os.path.join(os.environ.get("MRNAV_ROOT", "."), "mrnav"), "sweep",
               "--centerline", centerline, "--param", "gmax=40", "--members", str(members),
               "--tracking-noise", "0.05", "--np", str(ranks), "--ensemble", "0",
               "--out", os.path.join(scratch, "sweep")]
    started = time.time()
    run = subprocess.run(command, env=env, capture_output=True, text=True)
    seconds = time.time() - started
    if run.returncode != 0:
        raise MRNavError("the sweep timing failed: %s" % run.stderr.strip()[-300:])
    return seconds, ranks


def run_bench(args):
    if args.members < 1:
        raise MRNavError("--members must be at least 1")
    if args.navigator_runs < 1:
        raise MRNavError("--navigator-runs must be at least 1")
    large_size = _large_size(args.large_size)
    if args.json and not os.path.isdir(os.path.dirname(os.path.abspath(args.json))):
        raise MRNavError("--json: the folder of '%s' does not exist" % args.json)
    results = _core_numbers()
    scratch = tempfile.mkdtemp(prefix="mrnav-bench-")
    try:
        results.update(_navigator_numbers(args.navigator_runs, scratch))
        results.update(_centerline_numbers(surface=not args.skip_surface))
        results.update(_large_numbers(scratch, large_size))
        results["plan_aorta_ms"] = _aorta_plan(scratch)
        results.update(_ensemble_numbers(scratch))
        results.update(_route_numbers(scratch))
        # The plan's six pictures (the same on any vessel).
        results["plan_pictures_ms"] = (results["plan_aorta_ms"] or {}).get("pictures")
        seconds, ranks = _sweep_seconds(scratch, args.members)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    key = "sweep_%d_members_s" % args.members
    results[key] = seconds
    results["sweep_ranks"] = ranks
    results["machine"] = _machine()

    say("")
    say("controller update        %8.1f ns (paper preset %.1f ns)"
        % (results["controller_update_ns"], results["controller_update_ns_paper_preset"]))
    say("physics step             %8.1f ns (paper preset %.1f ns)"
        % (results["physics_step_ns"], results["physics_step_ns_paper_preset"]))
    say("paper run                %8.2f ms, %.0f x real time"
        % (results["paper_run_ms"], results["paper_run_realtime_factor"]))
    say("lab semicircle run       %8.2f ms, %.0f x real time (%.0f ns a physics step)"
        % (results["lab_semicircle_ms"], results["lab_semicircle_realtime_factor"],
           results["lab_semicircle_step_ns"]))
    if results["plan_aorta_ms"]:
        say("plan on the aorta        %8.0f ms (%s)" % (results["plan_aorta_ms"]["total"], ", ".join(
            "%s %.0f" % item for item in results["plan_aorta_ms"].items()
            if item[0] != "total" and not isinstance(item[1], dict))))
    if results["ensemble_32_aorta_s"] is not None:
        say("ensemble on the aorta    %8.3f s for 32 members on %d threads (%.0f ms a member)"
            % (results["ensemble_32_aorta_s"], results["ensemble_threads"],
               results["ensemble_member_ms"]))
    say("route search, 1000 br.   %8.1f ms for 5 routes (%.1f ms for 1); the aorta's network "
        "from its image %s" % (results["route_search_1000_branches_ms"],
                               results["route_search_1000_branches_k1_ms"],
                               "%.1f s" % results["network_aorta_image_s"]
                               if results["network_aorta_image_s"] else "(no image)"))
    if results["centerline_aorta_s"]:
        say("centerline on the aorta  %8.3f s on 2 threads, %.3f s on 1 (%.2fx); whole image "
            "%.3f s (the region is %.0f %% of it)"
            % (results["centerline_aorta_threads_2_s"], results["centerline_aorta_threads_1_s"],
               results["centerline_aorta_threads_1_s"] / results["centerline_aorta_threads_2_s"],
               results["centerline_aorta_whole_image_s"],
               100.0 * results["centerline_aorta_region_fraction"]))
    say("centerline, large volume %8.2f s for %.0f M voxels (region %.1f %%), peak %.0f MB "
        "above the %.0f MB image" % (results["centerline_large_s"],
                                     results["centerline_large_voxels"] / 1e6,
                                     100.0 * results["centerline_large_region_fraction"],
                                     results["centerline_large_peak_mb"] or float("nan"),
                                     results["centerline_large_image_mb"]))
    say("network, large volume    %8.2f s traced to every end, peak %.0f MB above the image"
        % (results["network_large_s"], results["network_large_peak_mb"] or float("nan")))
    if results["centerline_aorta_upsampled_s"]:
        say("centerline, aorta 2x     %8.2f s for %.1f M voxels, peak %.0f MB above the %.0f MB "
            "image" % (results["centerline_aorta_upsampled_s"],
                       results["centerline_aorta_upsampled_voxels"] / 1e6,
                       results["centerline_aorta_upsampled_peak_mb"] or float("nan"),
                       results["centerline_aorta_upsampled_image_mb"]))
    if results["centerline_surface_sv_s"]:
        say("centerline on the SimVascular surface %.2f s (voxels of %.2f mm)"
            % (results["centerline_surface_sv_s"], results["centerline_surface_sv_voxel_mm"]))
    say("sweep, %4d members      %8.1f s on %d rank%s" % (args.members, seconds, ranks,
                                                         "s" if ranks > 1 else ""))
    latency = results["navigator_control_latency_us"]
    say("navigator update         %8.1f ns (kalman %.1f ns); SPSC round trip %.0f ns; "
        "OpenIGTLink loopback round trip %.1f us"
        % (results["navigator_update_ns"], results["navigator_update_ns_kalman"],
           results["spsc_round_trip_ns"], results["igtl_loopback_round_trip_us"]))
    say("navigator control latency median %.0f us, p99 %.0f us, max %.0f us over %d updates "
        "(%.0f s); %d deadline misses"
        % (latency["median"], latency["p99"], latency["max"], results["navigator_updates"],
           results["navigator_seconds"], results["navigator_deadline_misses"]))
    say("machine                  %s, %s cores" % (results["machine"]["cpu"],
                                                   results["machine"]["cores"]))
    if args.json:
        partial = os.path.join(os.path.dirname(os.path.abspath(args.json)),
                               ".partial-" + os.path.basename(args.json))
        with open(partial, "w") as f:
            json.dump(results, f, indent=2)
        os.replace(partial, args.json)
        say("mrnav bench: wrote %s" % args.json)
    return results
