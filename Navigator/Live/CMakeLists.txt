# MRNav::Live: ParaView live sources that watch a running navigation. The
# OpenIGTLink client is the navigator's own link library (Navigator/), a plain
# static library linked privately, as MRNav::Filters links the core.
vtk_module_add_module(MRNav::Live
  CLASSES vtkMRNavNavigatorMonitor)
vtk_module_link(MRNav::Live PRIVATE MRNav::Link)

paraview_add_server_manager_xmls(
  XMLS MRNavLive.xml)
