"""The plugin loads in pvbatch and exposes its documented proxies."""

import sys

from paraview import servermanager
import mrnav

simple = mrnav.load_plugin()

EXPECTED = {
    "sources": ["MRNavVesselPhantom", "MRNavImageReader", "MRNavDICOMSeriesReader",
                "MRNavFlowWaveformReader"],
    "filters": ["MRNavLumenSurface", "MRNavVesselCenterline", "MRNavCorridorTube",
                "MRNavTrajectorySimulator", "MRNavGradientWaveform"],
    "writers": ["MRNavImageWriter"],
}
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
