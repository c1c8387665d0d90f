paraview_add_plugin(MRNav
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES
    MRNav::Filters
    MRNav::Readers
    MRNav::Writers
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Readers/vtk.module"
    "${PROJECT_SOURCE_DIR}/Writers/vtk.module")

# Platform fix preloaded by the ./mrnav launcher (see ExpatReparseFix.c).
add_library(mrnav_expat_fix SHARED ExpatReparseFix.c)
target_link_libraries(mrnav_expat_fix PRIVATE ${CMAKE_DL_LIBS})
