"""VTK XML files with raw appended data (VTK's default, VMTK's and
SimVascular's output) load in this ParaView: the launcher's expat fix."""

import os
import sys

from paraview import simple
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
failures = []

# A surface large enough (hundreds of kB) for expat's reparse deferral to bite.
sphere = vtkSphereSource()
sphere.SetThetaResolution(300)
sphere.SetPhiResolution(300)
sphere.Update()
path = os.path.join(tmp, "raw-appended.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetInputData(sphere.GetOutput())
writer.SetDataModeToAppended()
writer.EncodeAppendedDataOff()
writer.SetFileName(path)
writer.Write()
with open(path, "rb") as f:
    if b'encoding="raw"' not in f.read(4096):
        failures.append("the writer did not produce raw appended data")

reader = vtkXMLPolyDataReader()
reader.SetFileName(path)
reader.Update()
if reader.GetOutput().GetNumberOfPoints() != sphere.GetOutput().GetNumberOfPoints():
    failures.append("raw appended .vtp read back %d of %d points"
                    % (reader.GetOutput().GetNumberOfPoints(), sphere.GetOutput().GetNumberOfPoints()))

real = os.path.join(os.environ.get("MRNAV_SHARED_DATA_DIR", ""), "simvascular", "model_surface.vtp")
skipped = False
if os.path.isfile(real):
    surface = simple.OpenDataFile(real)
    surface.UpdatePipeline()
    if surface.GetDataInformation().GetNumberOfPoints() < 1000:
        failures.append("SimVascular model_surface.vtp did not load")
else:
    print("SKIP: the SimVascular surface: %s not available" % real)
    skipped = True

for failure in failures:
    print("FAIL:", failure)
# A run without the real file did not check what users' files need: CTest
# reports it as skipped (77), not passed.
sys.exit(1 if failures else 77 if skipped else 0)
