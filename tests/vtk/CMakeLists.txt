# Filter-level C++ tests (label "vtk"): the VTK modules without the GUI.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB mrnav_vtk_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cxx")
foreach(test_source IN LISTS mrnav_vtk_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(vtk_${test_name} "${test_source}")
  target_link_libraries(vtk_${test_name} PRIVATE
    MRNav::Filters MRNav::Readers MRNav::Writers MRNav::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::IOXML
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(vtk_${test_name} PRIVATE
    MRNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(vtk_${test_name}
    PROPERTIES LABELS vtk ENVIRONMENT "MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp"
    DISCOVERY_TIMEOUT 60)
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")
