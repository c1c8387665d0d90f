# MRNav::Live: the navigator in ParaView. vtkMRNavNavigation flies a
# simulator's planned model through the navigator's session (navigate
# --plan); the live source vtkMRNavNavigatorMonitor watches a running
# navigation. The navigator (Navigator/) is a plain static library linked
# privately, as MRNav::Filters links the core.
vtk_module_add_module(MRNav::Live
  CLASSES vtkMRNavNavigatorMonitor vtkMRNavNavigation)
vtk_module_link(MRNav::Live PRIVATE MRNav::Navigator MRNav::Link)

paraview_add_server_manager_xmls(
  XMLS MRNavLive.xml vtkMRNavNavigation.xml)
