set(classes
  vtkMRNavImageWriter)

vtk_module_add_module(MRNav::Writers
  CLASSES ${classes})

paraview_add_server_manager_xmls(
  XMLS MRNavWriters.xml)
