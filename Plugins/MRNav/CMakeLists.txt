# The GUI part: the plan dock panel and the display defaults of MRNav
# outputs. pvbatch and pvpython load the same plugin and never ask for its
# interfaces.
set(mrnav_ui_interfaces)
set(mrnav_ui_sources)
set(mrnav_ui_resources)
if(PARAVIEW_USE_QT)
  # The menu and toolbar icons of the proxies (ShowInMenu icon=":/MRNav/...").
  set(mrnav_ui_resources MRNavIcons.qrc)
  paraview_plugin_add_dock_window(
    CLASS_NAME pqMRNavPlanPanel
    DOCK_AREA Right
    INTERFACES mrnav_dock_interfaces
    SOURCES mrnav_dock_sources)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqMRNavDisplayDefaults
    INTERFACES mrnav_defaults_interfaces
    SOURCES mrnav_defaults_sources)
  set(mrnav_ui_interfaces ${mrnav_dock_interfaces} ${mrnav_defaults_interfaces})
  set(mrnav_ui_sources
    ${mrnav_dock_sources}
    ${mrnav_defaults_sources}
    pqMRNavDisplayDefaults.cxx
    pqMRNavDisplayDefaults.h
    pqMRNavCueHighlighter.cxx
    pqMRNavCueHighlighter.h
    pqMRNavPlanLocator.cxx
    pqMRNavPlanLocator.h
    pqMRNavPlanPanel.cxx
    pqMRNavPlanPanel.h
    pqMRNavPlanResults.cxx
    pqMRNavPlanResults.h
    pqMRNavRoutesPage.cxx
    pqMRNavRoutesPage.h)
endif()

# The live monitor of a running navigation needs the navigator's link
# (Navigator/, built unless MRNAV_BUILD_NAVIGATOR is off).
set(mrnav_live_modules)
set(mrnav_live_module_files)
if(TARGET MRNav::Link)
  set(mrnav_live_modules MRNav::Live)
  set(mrnav_live_module_files "${PROJECT_SOURCE_DIR}/Navigator/Live/vtk.module")
endif()

paraview_add_plugin(MRNav
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  UI_INTERFACES ${mrnav_ui_interfaces}
  UI_RESOURCES ${mrnav_ui_resources}
  SOURCES ${mrnav_ui_sources}
  MODULES
    MRNav::Filters
    MRNav::Readers
    MRNav::Writers
    ${mrnav_live_modules}
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Readers/vtk.module"
    "${PROJECT_SOURCE_DIR}/Writers/vtk.module"
    ${mrnav_live_module_files})
if(PARAVIEW_USE_QT)
  # vtkSMSelectionHelper, for selections the GUI's selection tools understand.
  target_link_libraries(MRNav PRIVATE ParaView::RemotingViews)
endif()

# Platform fix preloaded by the ./mrnav launcher (see ExpatReparseFix.c).
add_library(mrnav_expat_fix SHARED ExpatReparseFix.c)
target_link_libraries(mrnav_expat_fix PRIVATE ${CMAKE_DL_LIBS})
