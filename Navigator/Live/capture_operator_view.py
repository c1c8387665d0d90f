"""Takes the README figure of the operator view (docs/images/operator-view.png):
the real ParaView GUI on a private Xvfb screen runs operator_view.py, then
`mrnav navigate --demo --monitor-port P` runs, and the screen is captured
(xwd, convert) part-way through the navigation. The MRNav Plan dock, empty
here, is closed first (capture_operator_view.xml) to give the views its room.

    /usr/bin/python3 Navigator/Live/capture_operator_view.py [OUT.png] [--at S]

--at S: seconds after the navigator starts steering (default 6.5; the demo
steers for about 9 s). Keeps the GUI's log beside the picture. Needs Xvfb,
xwininfo, xwd, convert and a built tree (./mrnav)."""

import argparse
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCREEN = (1600, 1000)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_xvfb(workdir):
    read, write = os.pipe()
    log = open(os.path.join(workdir, "xvfb.log"), "w")
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-noreset", "-nolisten", "tcp",
                             "-screen", "0", "%dx%dx24" % SCREEN],
                            pass_fds=(write,), stdout=log, stderr=subprocess.STDOUT)
    os.close(write)
    number = b""
    deadline = time.time() + 60
    while time.time() < deadline:
        chunk = os.read(read, 16)
        if not chunk:
            break
        number += chunk
        if number.endswith(b"\n"):
            break
    os.close(read)
    if not number.strip().isdigit():
        raise RuntimeError("Xvfb did not start; see %s" % log.name)
    return xvfb, ":" + number.decode().strip()


def window_up(display):
    out = subprocess.run(["xwininfo", "-root", "-tree", "-display", display],
                         capture_output=True, text=True, timeout=10).stdout
    return re.search(r'"ParaView [^"]*"', out) is not None


def stop(process):
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(10)
            return
        except subprocess.TimeoutExpired:
            continue


def main(argv):
    parser = argparse.ArgumentParser()
    parser.add_argument("out", nargs="?",
                        default=os.path.join(ROOT, "docs", "images", "operator-view.png"))
    parser.add_argument("--at", type=float, default=6.5)
    args = parser.parse_args(argv)

    workdir = tempfile.mkdtemp(prefix="mrnav-operator-view.")
    xvfb, display = start_xvfb(workdir)
    port = free_port()
    env = dict(os.environ, DISPLAY=display, MRNAV_MONITOR_PORT=str(port))
    env.pop("XAUTHORITY", None)
    gui = navigator = None
    try:
        with open(os.path.join(workdir, "paraview.log"), "w") as log:
            gui = subprocess.Popen([os.path.join(ROOT, "mrnav"), "gui", "--dr",
                                    "-geometry", "%dx%d+0+0" % SCREEN,
                                    "--script=" + os.path.join(HERE, "operator_view.py"),
                                    "--test-script=" + os.path.join(HERE,
                                                                    "capture_operator_view.xml")],
                                   env=env, stdout=log, stderr=subprocess.STDOUT,
                                   start_new_session=True)
        deadline = time.time() + 120
        while not window_up(display):
            if gui.poll() is not None or time.time() > deadline:
                raise RuntimeError("the GUI did not come up; see %s/paraview.log" % workdir)
            time.sleep(0.5)
        time.sleep(8)  # the script builds the layout

        nav_log = open(os.path.join(workdir, "navigate.log"), "w")
        navigator = subprocess.Popen([os.path.join(ROOT, "mrnav"), "navigate", "--demo",
                                      "--monitor-port", str(port)],
                                     env=env, stdout=nav_log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        # The navigator says where its operator view is once it serves it.
        deadline = time.time() + 60
        while "operator view on" not in open(nav_log.name).read():
            if navigator.poll() is not None or time.time() > deadline:
                raise RuntimeError("the navigator did not start; see %s" % nav_log.name)
            time.sleep(0.05)
        time.sleep(args.at)
        xwd = subprocess.run(["xwd", "-root", "-silent", "-display", display],
                             check=True, capture_output=True, timeout=30).stdout
        raw = os.path.join(workdir, "screen.png")
        subprocess.run(["convert", "xwd:-", raw], input=xwd, check=True, timeout=30)
        # The README size budget: a palette PNG of the screen.
        subprocess.run(["convert", raw, "-strip", "-colors", "256", "PNG8:" + args.out],
                       check=True, timeout=60)
        navigator.wait(60)
    finally:
        for process in (navigator, gui):
            if process is not None:
                stop(process)
        xvfb.terminate()
        xvfb.wait(10)
    print("picture:", args.out, "(%d bytes); logs in %s" % (os.path.getsize(args.out), workdir))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
