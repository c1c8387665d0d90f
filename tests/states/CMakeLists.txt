# The states/ files loaded and rendered by pvbatch under Xvfb (label
# "states"), one process per state; exit 77 (skipped) without a display or
# the real data.
foreach(state IN ITEMS plan-phantom plan-aorta)
  add_test(NAME states_${state}
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec --render
            "${CMAKE_CURRENT_SOURCE_DIR}/test_plan_states.py" ${state})
  set_tests_properties(states_${state} PROPERTIES
    LABELS states
    SKIP_RETURN_CODE 77
    RUN_SERIAL TRUE
    ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;MRNAV_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")
