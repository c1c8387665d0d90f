"""The plugin loads in pvbatch and exposes its documented proxies: every proxy
and every property a user sees has documentation (the panel's "?" help), the
filters with many properties group them, and every menu item has an icon."""

import sys

from paraview import servermanager
import mrnav

simple = mrnav.load_plugin()

EXPECTED = {
    "sources": ["MRNavVesselPhantom", "MRNavImageReader", "MRNavDICOMSeriesReader",
                "MRNavFlowWaveformReader"],
    "filters": ["MRNavLumenSurface", "MRNavVesselCenterline", "MRNavCenterlinePath",
                "MRNavCorridorTube",
                "MRNavTrajectorySimulator", "MRNavGradientWaveform"],
    "writers": ["MRNavImageWriter", "MRNavGradientWaveformWriter", "MRNavReportWriter"],
}
# Filters whose panels would be a long flat list without groups.
# (The waveform writer has one setting left, the override: its limits are
# the waveform filter's.)
GROUPED = ["MRNavTrajectorySimulator", "MRNavVesselCenterline", "MRNavGradientWaveform",
           "MRNavVesselPhantom"]


def check_properties(group, name, prototype):
    """Every property shown in the panel explains itself."""
    iterator = prototype.NewPropertyIterator()
    iterator.Begin()
    while not iterator.IsAtEnd():
        prop = iterator.GetProperty()
        key = iterator.GetKey()
        visible = prop.GetPanelVisibility() != "never" and not prop.GetInformationOnly()
        doc = prop.GetDocumentation()
        if visible and (doc is None or not (doc.GetDescription() or "").strip()):
            failures.append("%s/%s: property %s has no documentation" % (group, name, key))
        iterator.Next()


def menu_icon(prototype):
    hints = prototype.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    return menu.GetAttribute("icon") if menu else None



failures = []
for group, names in EXPECTED.items():
    for name in names:
        prototype = servermanager.ProxyManager().GetPrototypeProxy(group, name)
        if prototype is None:
            failures.append("%s/%s is not registered" % (group, name))
            continue
        doc = prototype.GetDocumentation()
        if doc is None or not (doc.GetLongHelp() or "").strip():
            failures.append("%s/%s has no documentation" % (group, name))
        check_properties(group, name, prototype)
        if name in GROUPED and prototype.GetNumberOfPropertyGroups() < 2:
            failures.append("%s/%s does not group its properties" % (group, name))
        if group == "filters" or name == "MRNavVesselPhantom":
            icon = menu_icon(prototype)
            if not icon or not icon.startswith(":/MRNav/Icons/"):
                failures.append("%s/%s has no MRNav menu icon (%s)" % (group, name, icon))
# What does not apply is hidden: the heart rate only for pulsatile flow.
simulator = servermanager.ProxyManager().GetPrototypeProxy("filters", "MRNavTrajectorySimulator")
hints = simulator.GetProperty("HeartRate").GetHints() if simulator else None
decorator = hints.FindNestedElementByName("PropertyWidgetDecorator") if hints else None
if decorator is None or decorator.GetAttribute("property") != "FlowProfile":
    failures.append("the simulator's HeartRate is not hidden for constant flow")

for name in ("MRNavVesselPhantom", "MRNavLumenSurface", "MRNavImageReader",
             "MRNavVesselCenterline"):
    if not hasattr(simple, name):
        failures.append("paraview.simple has no %s()" % name)

phantom = simple.MRNavVesselPhantom()
if phantom.RadiusArrayName != "MaximumInscribedSphereRadius":
    failures.append("the centerline radius array is not VMTK's MaximumInscribedSphereRadius")
phantom.UpdatePipeline()
info = phantom.GetDataInformation(1)
if info.GetNumberOfPoints() < 10:
    failures.append("the phantom centerline is empty")
if phantom.GetDataInformation(0).GetNumberOfPoints() != 64 * 64 * 40:
    failures.append("the phantom image does not have the default 64 x 64 x 40 voxels")

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
