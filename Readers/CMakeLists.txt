set(classes
  vtkMRNavFlowWaveformReader
  vtkMRNavImageReader)

vtk_module_add_module(MRNav::Readers
  CLASSES ${classes}
  SOURCES MRNavDICOMSeries.cxx
  PRIVATE_HEADERS MRNavDICOMSeries.h)
# The header checks come from the VTK-free core. VTK's XML and legacy image
# readers read .vti/.vtk, and its zlib inflates compressed voxels to check
# them; linked here as the module's private dependencies.
vtk_module_link(MRNav::Readers PRIVATE MRNav::Core VTK::IOXML VTK::IOLegacy VTK::zlib)

paraview_add_server_manager_xmls(
  XMLS MRNavReaders.xml)
