# pvbatch scripts that load the plugin through the ./mrnav launcher's
# environment (label "pvpython"). Each test_*.py is one test.
file(GLOB mrnav_pv_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_script IN LISTS mrnav_pv_tests)
  get_filename_component(test_name "${test_script}" NAME_WE)
  add_test(NAME pvpython_${test_name}
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec "${test_script}")
  set_tests_properties(pvpython_${test_name} PROPERTIES
    LABELS pvpython
    SKIP_RETURN_CODE 77
    ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;MRNAV_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")
# These start ./mrnav commands that draw pictures on their own virtual display
# (and time themselves): alone, not beside other tests.
set_tests_properties(pvpython_test_bench_cli pvpython_test_sweep_cli PROPERTIES RUN_SERIAL TRUE)
