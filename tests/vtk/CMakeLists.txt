# Filter-level C++ tests (label "vtk"): the VTK modules without the GUI.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB mrnav_vtk_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cxx")
foreach(test_source IN LISTS mrnav_vtk_tests)
  get_filename_component(test_name "${test_source}" NAME_WE)
  add_executable(vtk_${test_name} "${test_source}")
  target_link_libraries(vtk_${test_name} PRIVATE
    MRNav::Filters MRNav::Readers MRNav::Writers MRNav::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
    VTK::FiltersCore VTK::FiltersSources VTK::IOImage VTK::IOXML
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(vtk_${test_name} PRIVATE
    MRNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    MRNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(vtk_${test_name} mrnav_expat_fix)
  gtest_discover_tests(vtk_${test_name}
    PROPERTIES LABELS vtk
    # The expat fix of the ./mrnav launcher, for raw appended VTK XML files
    # (one variable only: gtest_discover_tests splits lists).
    ENVIRONMENT "LD_PRELOAD=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libmrnav_expat_fix.so"
    DISCOVERY_TIMEOUT 60)
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")

# The DICOM series the tests write (DICOMTestSeries.h) as files, for the
# command-line tests in a fresh clone: bin/mrnav_test_dicom_series FOLDER
# [--skip K]...
add_executable(mrnav_test_dicom_series write_test_dicom_series.cxx)
