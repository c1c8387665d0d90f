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
# The longest tests start first (ctest runs higher COST first), so that none
# of them starts last and holds the run up alone: about their seconds on a
# 2-core machine.
set_tests_properties(pvpython_test_plan_fidelity pvpython_test_bad_input_matrix PROPERTIES COST 120)
set_tests_properties(pvpython_test_plan_safety PROPERTIES COST 90)
set_tests_properties(pvpython_test_frames_units_targets pvpython_test_tracking_filter_cli
  PROPERTIES COST 70)
set_tests_properties(pvpython_test_foreign_centerlines pvpython_test_navigate_plan PROPERTIES COST 60)
