# The live monitor (MRNav::Live, label "vtk") against a fake navigator monitor
# server on an ephemeral loopback port; every wait is bounded (60 s: a hang).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(live_test_navigator_monitor test_navigator_monitor.cxx)
target_link_libraries(live_test_navigator_monitor PRIVATE
  MRNav::Live MRNav::Link
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  GTest::gtest GTest::gtest_main)
target_compile_options(live_test_navigator_monitor PRIVATE -Wall -Wextra)
add_dependencies(live_test_navigator_monitor mrnav_expat_fix)
gtest_discover_tests(live_test_navigator_monitor
  PROPERTIES LABELS vtk TIMEOUT 60
  # As tests/vtk: the launcher's expat fix (one variable only).
  ENVIRONMENT "LD_PRELOAD=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libmrnav_expat_fix.so"
  DISCOVERY_TIMEOUT 60)
