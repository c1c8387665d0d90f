"""GUI test (label render) of the MRNav Plan panel's Routes page: the real
ParaView client with the plugin, on its own virtual display, builds a fork
network and its routes (gui_setup_routes.py: the small daughter's junction
cannot be steered at the G_max chosen, the large one's can), with MRNav
Vessel Routes active. A test script made here then chooses route 2 in the
panel's list and saves the state through File > Save State, as a user
would. The saved state must hold Chosen Route 2, the panel must show one
route that cannot be steered in red, the network coloured by its
branches' flow (the plugin's display default), and under the list the chosen
route's plan verdict in its colour; the saved state reloads in pvpython,
plans route 2 (its path ends at that route's end) and gives the verdict
the panel showed.

Run by /usr/bin/python3 (numpy). Exits 77 (skip) without Xvfb, xwd,
convert, paraview or numpy. The picture is kept as
$MRNAV_TEST_TMP/gui-routes/gui-routes.png."""

import json
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from gui_phantom import ROOT, START_TIMEOUT_S, capture, launch, require_tools, stop  # noqa: E402

STEERABLE = (30, 130, 50)  # pqMRNavRoutesPage.cxx
NOT_STEERABLE = (200, 30, 30)
VERDICT_COLOURS = {"navigable": (30, 130, 50), "not navigable": (200, 30, 30)}
PANEL = "pqClientMainWindow/pqMRNavPlanPanel/Pages/Routes/RouteList"


def events(state):
    """Choose route 2 (row 0 is every route), then File > Save State."""
    return """<?xml version="1.0" ?>
<pqevents>
  <pqevent object="%s" command="setCurrent" arguments="2.0" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate"
           arguments="actionFileSaveServerState" />
  <pqevent object="pqClientMainWindow/FileSaveServerStateDialog" command="filesSelected"
           arguments="%s" />
</pqevents>
""" % (PANEL, state)


def chosen_route(state):
    """The Chosen Route property of the state's MRNav Vessel Routes."""
    root = ElementTree.parse(state).getroot()
    for proxy in root.iter("Proxy"):
        if proxy.get("type") == "MRNavVesselRoutes":
            for prop in proxy.iter("Property"):
                if prop.get("name") == "ChosenRoute":
                    return int(prop.find("Element").get("value"))
    return None


def colouring(state, source_type):
    """The array colouring the state's representation of the source of that
    type (the last element of its ColorArrayName), or None."""
    root = ElementTree.parse(state).getroot()
    ids = {proxy.get("id") for proxy in root.iter("Proxy") if proxy.get("type") == source_type}
    for proxy in root.iter("Proxy"):
        if proxy.get("group") != "representations":
            continue
        properties = {prop.get("name"): prop for prop in proxy.iter("Property")}
        source = properties.get("Input")
        link = source.find("Proxy") if source is not None else None
        if link is None or link.get("value") not in ids:
            continue
        colour = properties.get("ColorArrayName")
        elements = colour.findall("Element") if colour is not None else []
        if elements:
            return elements[-1].get("value")
    return None


def colours(image):
    """Pixels of each colour in the panel (right of 60 % of the screen): the
    list's junctions, and under it (the bottom tenth of the screen) the
    chosen route's verdict."""
    panel = image[:, int(0.6 * image.shape[1]):]
    below = panel[int(0.9 * panel.shape[0]):]
    counts = {"not steerable": int((panel[: int(0.9 * panel.shape[0])] == NOT_STEERABLE)
                                   .all(axis=2).sum())}
    for verdict, colour in VERDICT_COLOURS.items():
        counts[verdict] = int((below == colour).all(axis=2).sum())
    return counts


def main():
    require_tools()
    out = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), "gui-routes")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    marker = os.path.join(out, "ready.json")
    state = os.path.join(out, "routes.pvsm")
    png = os.path.join(out, "gui-routes.png")
    script = os.path.join(out, "choose_route.xml")
    with open(script, "w") as stream:
        stream.write(events(state))
    gui, log_path, script_failed = launch(out, os.path.join(HERE, "gui_setup_routes.py"),
                                          script, {"MRNAV_GUI_MARKER": marker})

    failures = []
    try:
        deadline = time.time() + START_TIMEOUT_S
        while (not (os.path.exists(marker) and os.path.exists(state)) and gui.poll() is None
               and not script_failed() and time.time() < deadline):
            time.sleep(0.5)
        if not os.path.exists(marker):
            failures.append("the GUI did not build the pipeline (launcher status %s); see %s"
                            % (gui.poll(), log_path))
        elif not os.path.exists(state):
            failures.append("the test script saved no state (%s); see %s" % (state, log_path))
        else:
            ready = json.load(open(marker))
            steerable = [r["steerable"] for r in ready["routes"]]
            if sorted(steerable) != [False, True]:
                failures.append("the setup's routes are not one steerable and one not: %s"
                                % ready["routes"])
            time.sleep(1)  # the state file is written whole before it is closed
            chosen = chosen_route(state)
            if chosen != 2:
                failures.append("the saved state's Chosen Route is %s, not the 2 chosen in the "
                                "panel" % chosen)
            # The network as the plugin shows it: each branch by its flow.
            network_colour = colouring(state, "MRNavVesselNetwork")
            if network_colour != "FlowRate":
                failures.append("the network is coloured by %r, not by FlowRate"
                                % network_colour)
            deadline = time.time() + 30
            while True:
                time.sleep(2)
                counts = colours(capture(ready["display"], ready.get("xauthority"), png))
                if (counts["not steerable"] >= 8 and max(counts[v] for v in VERDICT_COLOURS)
                        >= 8) or time.time() > deadline:
                    break
            # The chosen (steerable) row is drawn in the selection's colours.
            if counts["not steerable"] < 8:
                failures.append("the panel shows no route that cannot be steered (%d pixels "
                                "of its red)" % counts["not steerable"])
    finally:
        stop(gui)
    if script_failed():
        failures.append("the setup script raised an exception; see %s" % log_path)
    if not failures:
        problems, verdict = reloaded(state, out)
        failures += problems
        if verdict and counts[verdict] < 8:
            failures.append("the panel does not show route 2's verdict (%s) under the list: "
                            "%s" % (verdict, counts))
    for failure in failures:
        print("FAIL:", failure)
    print("picture:", png)
    return 1 if failures else 0


def reloaded(state, out):
    """The saved state in pvpython: its path is route 2's (the routes' RouteRank)."""
    check = os.path.join(out, "reload.py")
    with open(check, "w") as stream:
        stream.write("""import sys
from paraview import servermanager, simple
simple.LoadState(%r)
routes = servermanager.Fetch(simple.FindSource("Routes"))
path = servermanager.Fetch(simple.FindSource("Path"))
rank = routes.GetCellData().GetArray("RouteRank").GetValue(0)
length = routes.GetCellData().GetArray("Length").GetValue(0)
ends = path.GetPoint(path.GetNumberOfPoints() - 1)
target = routes.GetCellData().GetArray("RouteTarget").GetTuple3(0)
gap = sum((a - b) ** 2 for a, b in zip(ends, target)) ** 0.5
waveform = servermanager.Fetch(simple.FindSource("Waveform")).GetFieldData()
reached = servermanager.Fetch(simple.FindSource("Simulator")).GetFieldData().GetArray(
    "ReachedTarget").GetValue(0)
safe = int(reached and waveform.GetArray("Feasible").GetValue(0))
sys.__stdout__.write("RELOADED %%d %%d %%.6f %%d\\n" %% (routes.GetNumberOfCells(), rank, gap,
                                                        safe))
""" % state)
    run = subprocess.run([os.path.join(ROOT, "mrnav"), "exec", check], capture_output=True,
                         text=True, timeout=300)
    words = [line.split() for line in run.stdout.splitlines() if line.startswith("RELOADED")]
    if run.returncode != 0 or not words:
        return ["the saved state does not reload in pvpython: %s" % run.stderr[-1500:]], None
    cells, rank, gap = int(words[0][1]), int(words[0][2]), float(words[0][3])
    verdict = "navigable" if int(words[0][4]) else "not navigable"
    if (cells, rank) != (1, 2) or gap > 1e-3:
        return ["the reloaded state plans %d route(s), rank %d, its path ending %.3f mm from "
                "the route's end" % (cells, rank, gap)], verdict
    return [], verdict


if __name__ == "__main__":
    sys.exit(main())
