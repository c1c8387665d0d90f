cmake_minimum_required(VERSION 3.16)
project(MRNav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ParaView needs these before find_package(ParaView); a static build would
# turn the plugin into an archive that LoadPlugin cannot open.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

option(MRNAV_BUILD_PLUGIN "Build the ParaView plugin suite (needs ParaView)" ON)
option(MRNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
include(CTest)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The VTK-free core: physics and geometry, unit-tested without ParaView.
add_subdirectory(Filters/Core)

if(MRNAV_BUILD_PLUGIN)
  find_package(ParaView REQUIRED)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugins/MRNav/paraview.plugin"
    PROVIDES_PLUGINS mrnav_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${mrnav_plugins}
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    AUTOLOAD ${mrnav_plugins})
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
