set(classes
  vtkMRNavFlowWaveformReader
  vtkMRNavImageReader)

vtk_module_add_module(MRNav::Readers
  CLASSES ${classes})

paraview_add_server_manager_xmls(
  XMLS MRNavReaders.xml)
