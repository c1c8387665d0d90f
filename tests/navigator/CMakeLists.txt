# GoogleTest on Navigator/ (the OpenIGTLink link), labels "navigator" and
# "threads" (make test-tsan runs them under ThreadSanitizer): loopback sockets
# on 127.0.0.1, ephemeral ports, bounded waits. One executable per test_*.cpp,
# as in tests/core.
find_package(GTest REQUIRED)
find_package(jsoncpp REQUIRED)
include(GoogleTest)
file(GLOB mrnav_navigator_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(test_source IN LISTS mrnav_navigator_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  set(target navigator_${test_name})
  add_executable(${target} "${test_source}")
  # MRNav::OpenIGTLink directly too: the tests craft raw (and broken) messages.
  target_link_libraries(${target} PRIVATE
    MRNav::Navigator MRNav::Link MRNav::OpenIGTLink JsonCpp::JsonCpp GTest::gtest GTest::gtest_main)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  gtest_discover_tests(${target} PROPERTIES LABELS navigator DISCOVERY_TIMEOUT 60)
  # As in tests/core: PROPERTIES LABELS "navigator;threads" would arrive split
  # (LABELS navigator threads), so a file read by ctest after the discovered
  # tests relabels the cases listed in <target>_TESTS. Every case here runs
  # threads (sockets with a peer, close from another thread), and none waits
  # longer than a few seconds: 60 s means a hang.
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${labels_file}"
    "if(${target}_TESTS)\n"
    "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"navigator;threads\" TIMEOUT 60)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
endforeach()

# ./mrnav navigate as a user runs it (the launcher needs the plugin build).
if(MRNAV_BUILD_PLUGIN AND NOT MRNAV_TSAN AND NOT MRNAV_SANITIZE)
  add_test(NAME navigator_cli
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_navigate_cli.py"
            "${PROJECT_SOURCE_DIR}/mrnav")
  set_tests_properties(navigator_cli PROPERTIES
    LABELS "navigator" TIMEOUT 300
    ENVIRONMENT "MRNAV_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()
