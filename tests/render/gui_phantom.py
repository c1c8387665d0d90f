"""GUI test (label render): the real ParaView client with the plugin, on its
own virtual display (./mrnav gui with DISPLAY unset), builds the phantom plan
(gui_setup_phantom.py) — or, with --state FILE [--data DIR], loads that
state (gui_setup_state.py) —, chooses a cue in the MRNav Plan panel
(gui_select_cue.xml), and the whole screen is captured with xwd and convert.
The picture must show ParaView's UI, the red path in the render view with the
chosen cue highlighted (ParaView's magenta selection), and the panel's verdict
in the colour the run's results call for (with --ensemble N, the straight
phantom at G_max 37 mT/m judged over N plant members: the amber of a
marginal plan).

Run by /usr/bin/python3 (numpy). Exits 77 (skip) without Xvfb, xwd, convert,
paraview or numpy. The picture is kept as $MRNAV_TEST_TMP/gui-phantom/gui-phantom.png;
MRNAV_DOCS_IMAGE=PATH also copies it there (docs/images/gui-phantom.png)."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCREEN = (1280, 1024)  # the launcher's Xvfb screen
START_TIMEOUT_S = 120
CAPTURE_TIMEOUT_S = 30
# The panel's verdict colours (pqMRNavPlanPanel.cxx), drawn exactly in the
# glyphs' interior; the path's shading and the selection are never exact.
NAVIGABLE = (30, 130, 50)
NOT_NAVIGABLE = (200, 30, 30)
MARGINAL = (215, 125, 10)
COLOURS = {"navigable": ("green", NAVIGABLE), "marginal": ("amber", MARGINAL),
           "not navigable": ("red", NOT_NAVIGABLE)}


def skip(why):
    print("SKIP: " + why)
    sys.exit(77)


def read_ppm(data):
    import numpy

    magic, width, height, depth, pixels = data.split(maxsplit=4)
    if magic != b"P6" or int(depth) != 255:
        raise ValueError("convert did not write an 8-bit binary PPM")
    return numpy.frombuffer(pixels, numpy.uint8, int(width) * int(height) * 3).reshape(
        int(height), int(width), 3).astype(int)


def capture(display, xauthority, png):
    """The whole screen as PNG, and its pixels. The launcher's Xvfb admits
    only clients with its cookie, which XAUTHORITY names."""
    env = dict(os.environ, XAUTHORITY=xauthority) if xauthority else None
    xwd = subprocess.run(["xwd", "-root", "-silent", "-display", display],
                         check=True, capture_output=True, timeout=30, env=env).stdout
    subprocess.run(["convert", "xwd:-", png], input=xwd, check=True, timeout=30)
    ppm = subprocess.run(["convert", png, "-strip", "-depth", "8", "ppm:-"],
                         check=True, capture_output=True, timeout=30).stdout
    return read_ppm(ppm)


def problems(image, verdict, need_highlight=True):
    """What the picture lacks; empty when it shows what it should."""
    import numpy

    found = []
    height, width, _ = image.shape
    if (width, height) != SCREEN:
        return ["the picture is %dx%d, not the %dx%d screen" % ((width, height) + SCREEN)]
    if image.std() < 10:
        return ["the picture is (nearly) uniform"]
    spread = image.max(axis=2) - image.min(axis=2)
    brightness = image.mean(axis=2)
    grey = ((spread <= 6) & (brightness >= 200) & (brightness <= 250)).mean()
    if grey < 0.2:
        found.append("only %.0f %% of ParaView's light grey UI" % (100 * grey))

    name, expected = COLOURS[verdict]
    label = (image == expected).all(axis=2)
    label[:, : int(0.6 * width)] = False  # the panel docks on the right
    if label.sum() < 300:
        found.append("no %s verdict in the panel (%d pixels of %s)"
                     % (name, label.sum(), expected))
        return found
    for other_name, other in COLOURS.values():
        if other != expected and (image == other).all(axis=2)[:, int(0.6 * width):].sum() > 20:
            found.append("the panel shows the wrong verdict colour (%s)" % other_name)

    # Left of the panel: the pipeline browser, the properties and the render view.
    view = image[:, : max(numpy.nonzero(label)[1].min() - 20, 0)]
    r, g, b = view[..., 0], view[..., 1], view[..., 2]
    red = ((r > 140) & (g < 90) & (b < 90)).sum()
    magenta = ((r > 180) & (g < 100) & (b > 180)).sum()
    if red < 500:
        found.append("the red path is missing from the render view (%d pixels)" % red)
    # The chosen cue may cover well under a millimetre (a brief corridor
    # exit): a dozen magenta pixels show its highlight; none are there without.
    if need_highlight and magenta < 12:
        found.append("the chosen cue is not highlighted on the path (%d magenta pixels)" % magenta)
    return found


def stop(process):
    """Ends the launcher's process group: the launcher, its Xvfb and ParaView."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        deadline = time.time() + 10
        try:
            os.killpg(process.pid, sig)
            while time.time() < deadline:
                process.poll()  # reaps the launcher, which would linger as a zombie
                os.killpg(process.pid, 0)
                time.sleep(0.2)
        except ProcessLookupError:
            return


def require_tools():
    """Skips (exit 77) without the virtual screen's tools, ParaView or numpy."""
    for tool in ("Xvfb", "xdpyinfo", "xwd", "convert", "paraview"):
        if shutil.which(tool) is None:
            skip("%s is missing (apt-get install xvfb x11-utils x11-apps imagemagick paraview)"
                 % tool)
    try:
        import numpy  # noqa: F401
    except ImportError:
        skip("numpy is missing (apt-get install python3-numpy)")


def launch(out, setup, test_script, extra_env):
    """./mrnav gui on its own virtual screen, running `setup` (--script)
    and then `test_script` (--test-script, ParaView's recorded events),
    its output in OUT/paraview.log: the process, the log's path, and a
    test of whether the setup script raised."""
    env = dict(os.environ, **extra_env)
    # Always a private virtual screen of known size, never the user's desktop.
    env.pop("DISPLAY", None)
    command = [os.path.join(ROOT, "mrnav"), "gui", "--dr", "-geometry", "%dx%d+0+0" % SCREEN,
               "--script=" + setup, "--test-script=" + test_script]
    log_path = os.path.join(out, "paraview.log")
    with open(log_path, "w") as log:
        gui = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                               start_new_session=True)

    def script_failed():
        with open(log_path) as log:
            return "Traceback" in log.read()

    return gui, log_path, script_failed


def main(argv):
    import argparse

    parser = argparse.ArgumentParser()
    parser.add_argument("--state", help="a .pvsm to load instead of building the pipeline")
    parser.add_argument("--data", help="where the state's data files are")
    parser.add_argument("--ensemble", type=int, default=0,
                        help="the straight phantom at G_max 37 mT/m judged over this many "
                             "plant members: a marginal plan")
    args = parser.parse_args(argv)
    name = "gui-phantom"
    setup = os.path.join(HERE, "gui_setup_phantom.py")
    extra_env = {}
    if args.ensemble:
        name = "gui-ensemble"
        extra_env["MRNAV_GUI_ENSEMBLE"] = str(args.ensemble)
    if args.state:
        name = "gui-state-" + os.path.splitext(os.path.basename(args.state))[0]
        setup = os.path.join(HERE, "gui_setup_state.py")
        extra_env["MRNAV_GUI_STATE"] = os.path.abspath(args.state)
        if args.data:
            if not os.path.isdir(args.data):
                skip("the state's data folder %s is not available" % args.data)
            extra_env["MRNAV_GUI_DATA"] = os.path.abspath(args.data)
    require_tools()

    out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), name)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    marker = os.path.join(out, "ready.json")
    png = os.path.join(out, name + ".png")
    gui, log_path, script_failed = launch(
        out, setup, os.path.join(HERE, "gui_select_cue.xml"),
        dict(extra_env, MRNAV_GUI_MARKER=marker))

    failures = []
    try:
        deadline = time.time() + START_TIMEOUT_S
        while (not os.path.exists(marker) and gui.poll() is None and not script_failed()
               and time.time() < deadline):
            time.sleep(0.5)
        if not os.path.exists(marker):
            failures.append("the GUI did not build the pipeline (launcher status %s); see %s"
                            % (gui.poll(), log_path))
        else:
            ready = json.load(open(marker))
            for name in ready.get("missing_defaults", []):
                failures.append("the plugin's display default is not applied: %s" % name)
            # The panel updates, the cue is chosen and the view re-renders
            # after the script: retake the picture until it is all there.
            deadline = time.time() + CAPTURE_TIMEOUT_S
            while True:
                time.sleep(2)
                # A state's cue may cover a millimetre of a long path: there
                # the highlight is not asked for (the phantom test checks it).
                shot = capture(ready["display"], ready.get("xauthority"), png)
                verdict = ready.get("verdict") or (
                    "navigable" if ready["navigable"] else "not navigable")
                found = problems(shot, verdict, need_highlight=not (args.state or args.ensemble))
                if not found or time.time() > deadline:
                    break
            failures += found
    finally:
        stop(gui)
    if script_failed():
        failures.append("the setup script raised an exception; see %s" % log_path)

    docs_image = os.environ.get("MRNAV_DOCS_IMAGE")
    if docs_image and os.path.exists(png) and not failures:
        shutil.copyfile(png, docs_image)
    for failure in failures:
        print("FAIL:", failure)
    print("picture:", png)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
