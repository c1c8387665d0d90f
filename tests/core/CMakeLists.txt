# GoogleTest on Filters/Core: no ParaView, label "core". One executable per
# test_*.cpp, so that each model's tests build and run on their own;
# gtest_discover_tests registers every test case with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB mrnav_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(test_source IN LISTS mrnav_core_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(core_${test_name} "${test_source}")
  target_link_libraries(core_${test_name} PRIVATE MRNav::Core GTest::gtest GTest::gtest_main)
  target_compile_definitions(core_${test_name} PRIVATE
    MRNAV_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    MRNAV_SYSTEM_PYTHON="/usr/bin/python3")
  gtest_discover_tests(core_${test_name} PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endforeach()
