# Offscreen images under Xvfb (label "render"). A test exits 77, which CTest
# reports as skipped, when no display and no xvfb-run is available.
file(GLOB mrnav_render_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_script IN LISTS mrnav_render_tests)
  get_filename_component(test_name "${test_script}" NAME_WE)
  add_test(NAME render_${test_name}
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec --render "${test_script}")
  set_tests_properties(render_${test_name} PROPERTIES
    LABELS render
    SKIP_RETURN_CODE 77
    # Alone: under some concurrent loads the X connection to a fresh Xvfb
    # fails (seen with ctest -j2 beside the surface voxelisation test).
    RUN_SERIAL TRUE
    ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;MRNAV_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")
