set(classes
  vtkMRNavFlowWaveformReader
  vtkMRNavImageReader
  vtkMRNavTubeTreeReader)

vtk_module_add_module(MRNav::Readers
  CLASSES ${classes}
  SOURCES MRNavDICOMSeries.cxx
  PRIVATE_HEADERS MRNavDICOMSeries.h)
# The header checks and the flow table come from the VTK-free core. (VTK's
# XML and legacy readers read .vti/.vtk; its zlib inflates compressed voxels
# to check them: private dependencies in vtk.module.)
vtk_module_link(MRNav::Readers PRIVATE MRNav::Core)

paraview_add_server_manager_xmls(
  XMLS MRNavReaders.xml)
