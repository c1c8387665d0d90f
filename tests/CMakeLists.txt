if(MRNAV_FUZZ)
  # build-fuzz: the libFuzzer targets and their corpus runs, nothing else.
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(core)
if(NOT MRNAV_SANITIZE AND NOT MRNAV_TSAN)
  # The layering check of Filters/Core refuses what it must (tests/scripts).
  add_test(NAME core_layer_check
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_check_core_layers.py")
  set_tests_properties(core_layer_check PROPERTIES LABELS core)
endif()
if(MRNAV_BUILD_NAVIGATOR)
  add_subdirectory(navigator)
endif()
if(MRNAV_BUILD_BENCHMARKS AND NOT MRNAV_SANITIZE)
  add_subdirectory(bench)
endif()
if(MRNAV_BUILD_PLUGIN)
  add_subdirectory(vtk)
  if(TARGET MRNav::Link)
    add_subdirectory(live)
  endif()
  if(NOT MRNAV_SANITIZE)
    add_subdirectory(pvpython)
    add_subdirectory(render)
    add_subdirectory(states)
  endif()
endif()

if(MRNAV_SANITIZE)
  # build-asan builds only what its tests run: the core and VTK-level test
  # executables and the libraries they link (not the GUI plugin). Python
  # and rendering tests run uninstrumented in build/.
  set(mrnav_sanitized_dirs core)
  if(MRNAV_BUILD_NAVIGATOR)
    list(APPEND mrnav_sanitized_dirs navigator)
  endif()
  if(MRNAV_BUILD_PLUGIN)
    list(APPEND mrnav_sanitized_dirs vtk)
    if(TARGET MRNav::Link)
      list(APPEND mrnav_sanitized_dirs live)
    endif()
  endif()
  set(mrnav_sanitized_tests)
  foreach(dir IN LISTS mrnav_sanitized_dirs)
    get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
    list(APPEND mrnav_sanitized_tests ${targets})
  endforeach()
  add_custom_target(mrnav_sanitized_tests DEPENDS ${mrnav_sanitized_tests})
endif()

if(MRNAV_TSAN)
  # build-tsan builds the test executables of the directories whose tests may
  # carry the label "threads" (and what they link); make test-tsan runs
  # ctest -L threads there. navigator only when it was added (it has its own
  # option), hence the look at SUBDIRECTORIES before asking for its targets.
  get_property(mrnav_test_subdirs DIRECTORY PROPERTY SUBDIRECTORIES)
  set(mrnav_tsan_tests)
  foreach(dir IN ITEMS core navigator)
    if("${CMAKE_CURRENT_SOURCE_DIR}/${dir}" IN_LIST mrnav_test_subdirs)
      get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
      list(APPEND mrnav_tsan_tests ${targets})
    endif()
  endforeach()
  add_custom_target(mrnav_tsan_tests DEPENDS ${mrnav_tsan_tests})
endif()
