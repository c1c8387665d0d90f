"""`mrnav bench --json`: every key of CLI.md, each a measured positive number
(no limit is asserted: timings are measured, not tested), and the relations
that hold between measurements whatever the machine: the real-time factor
agrees with the paper run's own duration; the navigator's compute per update
is part of its control latency (so each of its median, p99 and max is no
larger), its deadline misses are a count of its updates; the sweep ran on the
ranks it says; stages add up to no more than their total. A small sweep keeps
this test short. Without ../shared/data the aorta's keys must be null, and the
test ends as a skip (77) that says so, not as a pass."""

import json
import os
import shutil
import subprocess
import sys

from mrnav.plugin import child_environment

ROOT = os.environ["MRNAV_ROOT"]
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
failures = []
skipped = []


def check(condition, message):
    if not condition:
        failures.append(message)


env = child_environment(for_launcher=True)
path = os.path.join(tmp, "bench.json")
if os.path.exists(path):
    os.remove(path)
run = subprocess.run([os.path.join(ROOT, "mrnav"), "bench", "--members", "20",
                      "--navigator-runs", "1", "--skip-surface", "--large-size", "48,48,40",
                      "--json", path],
                     env=env, capture_output=True, text=True, timeout=600)
check(run.returncode == 0, "bench failed (%s): %s" % (run.returncode, run.stderr.strip()[-500:]))
if run.returncode == 0:
    with open(path) as f:
        bench = json.load(f)
    for key in ("controller_update_ns", "physics_step_ns", "paper_run_ms",
                "paper_run_realtime_factor", "sweep_20_members_s", "lab_semicircle_ms",
                "lab_semicircle_realtime_factor", "lab_semicircle_step_ns"):
        value = bench.get(key)
        check(isinstance(value, float) and value > 0.0, "%s = %r" % (key, value))
    for key in ("navigator_update_ns", "navigator_update_ns_kalman", "spsc_round_trip_ns",
                "igtl_loopback_round_trip_us", "navigator_seconds"):
        value = bench.get(key)
        check(isinstance(value, float) and value > 0.0, "%s = %r" % (key, value))
    latency = bench.get("navigator_control_latency_us", {})
    check(0 < latency.get("median", 0) <= latency.get("p99", 0) <= latency.get("max", 0),
          "navigator_control_latency_us %r" % latency)
    # Compute (tracker, controller) is one stage of each update's latency
    # (position received -> command written): every quantile is below.
    compute = bench.get("navigator_compute_us", {})
    for quantile in ("median", "p99", "max"):
        check(0 < compute.get(quantile, 0) <= latency.get(quantile, 0),
              "navigator compute %s %r us is not within the control latency's %r us"
              % (quantile, compute.get(quantile), latency.get(quantile)))
    updates = bench.get("navigator_updates")
    check(isinstance(updates, int) and updates > 0, "navigator_updates %r" % updates)
    misses = bench.get("navigator_deadline_misses")
    check(isinstance(misses, int) and isinstance(updates, int) and 0 <= misses <= updates,
          "navigator_deadline_misses %r of %r updates" % (misses, updates))
    check(bench.get("navigator_reached_target") is True, "the navigator's demo did not reach "
          "the target")
    check(isinstance(bench.get("navigator_deadline_misses"), int), "navigator_deadline_misses %r"
          % bench.get("navigator_deadline_misses"))
    check(set(bench.get("machine", {})) >= {"cpu", "cores"}, "machine %r" % bench.get("machine"))
    check(bench.get("machine", {}).get("cores") == os.cpu_count(),
          "machine cores %r, this machine has %r" % (bench.get("machine", {}).get("cores"),
                                                     os.cpu_count()))
    # One rank per core with mpirun, one without.
    expected_ranks = (os.cpu_count() or 1) if shutil.which("mpirun") else 1
    check(bench.get("sweep_ranks") == expected_ranks,
          "sweep_ranks %r, expected %d" % (bench.get("sweep_ranks"), expected_ranks))
    check("plan_aorta_ms" in bench, "no plan_aorta_ms key")
    # The route search over a 1000-branch lattice: five routes cost more than one.
    search = [bench.get(k) for k in ("route_search_1000_branches_k1_ms",
                                     "route_search_1000_branches_ms")]
    check(all(isinstance(v, float) and v > 0.0 for v in search) and search[1] > search[0],
          "route search timings %r" % search)
    # The large volume as asked (48 x 48 x 40 here), timed with its peak memory.
    check(bench.get("centerline_large_voxels") == 48 * 48 * 40,
          "centerline_large_voxels %r" % bench.get("centerline_large_voxels"))
    check(abs(bench.get("centerline_large_image_mb", 0) - 48 * 48 * 40 * 4 / 2.0 ** 20) < 1e-9,
          "centerline_large_image_mb %r (float voxels)" % bench.get("centerline_large_image_mb"))
    for key in ("centerline_large_s", "centerline_large_peak_mb", "network_large_s",
                "network_large_peak_mb"):
        value = bench.get(key)
        check(isinstance(value, float) and value > 0.0, "%s = %r" % (key, value))
    check(0.0 < bench.get("centerline_large_region_fraction", 0) <= 1.0,
          "centerline_large_region_fraction %r" % bench.get("centerline_large_region_fraction"))
    check(bench.get("centerline_surface_sv_s", 0) is None, "--skip-surface still timed the surface")
    if os.path.isfile(os.path.join(os.environ.get("MRNAV_SHARED_DATA_DIR", ""), "vmtk",
                                   "aorta.mha")):
        for key in ("centerline_aorta_s", "centerline_aorta_threads_1_s",
                    "centerline_aorta_threads_2_s", "centerline_aorta_whole_image_s",
                    "plan_pictures_ms", "centerline_aorta_upsampled_s", "ensemble_32_aorta_s",
                    "ensemble_member_ms", "network_aorta_image_s",
                    "centerline_aorta_upsampled_peak_mb"):
            value = bench.get(key)
            check(isinstance(value, float) and value > 0.0, "%s = %r" % (key, value))
        check(0.0 < bench.get("centerline_aorta_region_fraction", 0) <= 1.0,
              "centerline_aorta_region_fraction %r" % bench.get("centerline_aorta_region_fraction"))
        stages = bench.get("centerline_aorta_stages_ms", {})
        check(sum(v for k, v in stages.items() if k != "total") <= stages.get("total", 0) + 1e-6,
              "the centerline's stages %r do not fit in its total" % stages)
    else:
        skipped.append("the aorta's timings: %s is missing" % os.path.join(
            os.environ.get("MRNAV_SHARED_DATA_DIR", ""), "vmtk", "aorta.mha"))
        check(bench.get("centerline_aorta_s", 0) is None, "an aorta timing without the aorta")
        check(bench.get("centerline_aorta_upsampled_s", 0) is None,
              "an up-sampled aorta timing without the aorta")
    stages = bench.get("plan_aorta_ms")
    data = os.path.join(os.environ.get("MRNAV_SHARED_DATA_DIR", ""), "vmtk", "aorta.mha")
    if os.path.isfile(data):
        check(isinstance(stages, dict) and
              # The stages (not their breakdowns, e.g. pictures_by_name) fit in the total.
              sum(v for k, v in stages.items() if k != "total" and not isinstance(v, dict))
              <= stages.get("total", 0) + 1e-6,
              "aorta stages %r do not fit in the total" % stages)
        check(bench.get("plan_pictures_ms") == stages.get("pictures"),
              "plan_pictures_ms %r is not the aorta plan's pictures stage %r"
              % (bench.get("plan_pictures_ms"), stages.get("pictures")))
    else:
        check(stages is None, "plan_aorta_ms without the aorta: %r" % stages)
    # The paper scenario simulates 0.819 s (8190 steps of 0.1 ms).
    if bench.get("paper_run_ms"):
        factor = 819.0 / bench["paper_run_ms"]
        check(abs(bench["paper_run_realtime_factor"] / factor - 1.0) < 0.2,
              "real-time factor %.0f for a %.2f ms run of 0.819 s"
              % (bench["paper_run_realtime_factor"], bench["paper_run_ms"]))

# A folder that does not exist: refused before anything runs.
run = subprocess.run([os.path.join(ROOT, "mrnav"), "bench", "--json",
                      os.path.join(tmp, "no-such-folder", "bench.json")],
                     env=env, capture_output=True, text=True, timeout=120)
check(run.returncode == 2 and "no-such-folder" in run.stderr, "bad --json: %s" % run.stderr)

for failure in failures:
    print("FAIL:", failure, file=sys.__stderr__)
if skipped and not failures:
    print("SKIPPED: %s" % "; ".join(skipped), file=sys.__stdout__)
sys.exit(1 if failures else 77 if skipped else 0)
