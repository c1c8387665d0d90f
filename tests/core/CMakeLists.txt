# GoogleTest on Filters/Core: no ParaView, label "core". One executable per
# test_*.cpp, so that each model's tests build and run on their own;
# gtest_discover_tests registers every test case with CTest.
#
# Executables whose tests run threads of their own also carry the label
# "threads": make test-tsan runs those under ThreadSanitizer (build-tsan).
# To add one, append core_<source name without .cpp>.
set(mrnav_threaded_core_tests
  core_test_recursive_gaussian
  core_test_centerline_extraction
  core_test_wall_distance_band)

find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB mrnav_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(test_source IN LISTS mrnav_core_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  if(MRNAV_TSAN AND NOT core_${test_name} IN_LIST mrnav_threaded_core_tests)
    continue() # build-tsan runs only the threads tests: it builds no others
  endif()
  add_executable(core_${test_name} "${test_source}")
  target_link_libraries(core_${test_name} PRIVATE MRNav::Core GTest::gtest GTest::gtest_main)
  target_compile_definitions(core_${test_name} PRIVATE
    MRNAV_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    MRNAV_SYSTEM_PYTHON="/usr/bin/python3")
  gtest_discover_tests(core_${test_name} PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
  if(core_${test_name} IN_LIST mrnav_threaded_core_tests)
    # Not LABELS "core;threads" above: gtest_discover_tests splits a list
    # value (it arrives as LABELS core threads, and ctest drops "threads").
    # This file, read by ctest after the discovered tests, relabels the
    # cases by the names discovery left in <target>_TESTS.
    set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/core_${test_name}_labels.cmake")
    file(WRITE "${labels_file}"
      "if(core_${test_name}_TESTS)\n"
      "  set_tests_properties(\${core_${test_name}_TESTS} PROPERTIES LABELS \"core;threads\")\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
  endif()
endforeach()
