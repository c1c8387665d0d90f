# The VTK-free core (plain C++17 + Eigen, never VTK), in layers. Each layer
# is a static library that names the layers it builds on; a layer's sources
# include headers of their own layer and of the layers it links, never of a
# layer above (scripts/check-core-layers.py runs in every build and fails it
# on such an include). Linked PRIVATE into the VTK modules, so every layer is
# position independent.
#
#   base      units, constants, named enumerations, the model parameters, pchip
#   geometry  the path, its curvature and frames, corridors, surface topology,
#             vessel networks as graphs
#   imaging   voxel grids, vesselness, the lumen, minimal paths, centre lines
#   io        checks of the files users give (images, flow tables)
#   physics   blood flow, drag, magnetic force, the sphere's dynamics, the flow
#             split over a vessel network
#   safety    the scanner's limits, nerve stimulation, the verdict, Pulseq
#   control   PID, tracking filters, the velocity setpoint, gain design, coils
#   loop      the navigation model, its components and the offline run
find_package(Threads REQUIRED)

set(mrnav_core_layers)
set(mrnav_core_layer_arguments)
function(mrnav_core_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 layer "" "" "LINKS")
  set(target mrnav_core_${name})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/${name}")
    target_link_libraries(${target} PUBLIC Eigen3::Eigen)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/${name}")
    target_link_libraries(${target} INTERFACE Eigen3::Eigen)
  endif()
  foreach(below IN LISTS layer_LINKS)
    if(sources)
      target_link_libraries(${target} PUBLIC mrnav_core_${below})
    else()
      target_link_libraries(${target} INTERFACE mrnav_core_${below})
    endif()
  endforeach()
  string(REPLACE ";" "," links "${layer_LINKS}")
  set(mrnav_core_layers ${mrnav_core_layers} ${target} PARENT_SCOPE)
  set(mrnav_core_layer_arguments ${mrnav_core_layer_arguments} "--layer=${name}:${links}"
      PARENT_SCOPE)
endfunction()

mrnav_core_layer(base)
mrnav_core_layer(geometry LINKS base)
mrnav_core_layer(imaging LINKS geometry base)
mrnav_core_layer(io LINKS base)
mrnav_core_layer(physics LINKS geometry base)
mrnav_core_layer(safety LINKS physics base)
mrnav_core_layer(control LINKS safety physics geometry base)
mrnav_core_layer(loop LINKS control safety physics geometry base)
# The suggestion search (loop/Navigability.cpp) runs its searches on threads.
target_link_libraries(mrnav_core_loop PUBLIC Threads::Threads)

# MRNav::Core: every layer, for the filters and the tests.
add_library(mrnav_core INTERFACE)
add_library(MRNav::Core ALIAS mrnav_core)
target_link_libraries(mrnav_core INTERFACE mrnav_core_loop mrnav_core_imaging mrnav_core_io)

# The layering check: runs whenever a core source changes, fails the build
# on an include that runs up the stack (or sideways into an unlinked layer).
# The system's interpreter, as the tests use: find_package(Python3) here
# would pick the first python3 on PATH (a pyenv shim, say) before ParaView
# looks for its own, whose mpi4py that one lacks.
find_program(MRNAV_LAYER_CHECK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MRNAV_LAYER_CHECK_PYTHON)
  find_program(MRNAV_LAYER_CHECK_PYTHON NAMES python3 REQUIRED)
endif()
file(GLOB_RECURSE mrnav_core_files CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.h" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
set(mrnav_layer_stamp "${CMAKE_CURRENT_BINARY_DIR}/core-layers.checked")
add_custom_command(
  OUTPUT "${mrnav_layer_stamp}"
  COMMAND "${MRNAV_LAYER_CHECK_PYTHON}" "${PROJECT_SOURCE_DIR}/scripts/check-core-layers.py"
          "--root=${CMAKE_CURRENT_SOURCE_DIR}" ${mrnav_core_layer_arguments}
  COMMAND "${CMAKE_COMMAND}" -E touch "${mrnav_layer_stamp}"
  DEPENDS ${mrnav_core_files} "${PROJECT_SOURCE_DIR}/scripts/check-core-layers.py"
  COMMENT "Checking that the core's includes follow its layers"
  VERBATIM)
add_custom_target(mrnav_core_layer_check ALL DEPENDS "${mrnav_layer_stamp}")
foreach(layer IN LISTS mrnav_core_layers)
  add_dependencies(${layer} mrnav_core_layer_check)
endforeach()
