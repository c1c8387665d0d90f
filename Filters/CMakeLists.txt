set(classes
  vtkMRNavCenterlinePath
  vtkMRNavCorridorTube
  vtkMRNavGradientWaveform
  vtkMRNavLumenSurface
  vtkMRNavTrajectorySimulator
  vtkMRNavVesselCenterline
  vtkMRNavVesselNetwork
  vtkMRNavVesselPhantom
  vtkMRNavVesselRoutes)

vtk_module_add_module(MRNav::Filters
  CLASSES ${classes}
  SOURCES MRNavEnsembleOutcomes.cxx MRNavSurfaceVoxels.cxx
  PRIVATE_HEADERS MRNavCenterlineFile.h MRNavEnsembleOutcomes.h MRNavSurfaceVoxels.h MRNavFailure.h
    MRNavNetworkArrays.h MRNavPieces.h)
# The VTK-free core is a plain static library linked privately, as
# ParaView's GeodesicMeasurement plugin does with its base code.
vtk_module_link(MRNav::Filters PRIVATE MRNav::Core)

# One server-manager XML per proxy, next to its class.
paraview_add_server_manager_xmls(
  XMLS
    vtkMRNavCenterlinePath.xml
    vtkMRNavCorridorTube.xml
    vtkMRNavGradientWaveform.xml
    vtkMRNavLumenSurface.xml
    vtkMRNavTrajectorySimulator.xml
    vtkMRNavVesselCenterline.xml
    vtkMRNavVesselNetwork.xml
    vtkMRNavVesselPhantom.xml
    vtkMRNavVesselRoutes.xml)
