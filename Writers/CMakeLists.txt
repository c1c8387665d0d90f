set(classes
  vtkMRNavGradientWaveformWriter
  vtkMRNavImageWriter
  vtkMRNavReportWriter)

vtk_module_add_module(MRNav::Writers
  CLASSES ${classes}
  PRIVATE_HEADERS MRNavAtomicFile.h)
# The interlock and the Pulseq text come from the VTK-free core.
vtk_module_link(MRNav::Writers PRIVATE MRNav::Core)
vtk_module_definitions(MRNav::Writers PRIVATE "MRNAV_VERSION=\"${PROJECT_VERSION}\"")

paraview_add_server_manager_xmls(
  XMLS MRNavWriters.xml)
