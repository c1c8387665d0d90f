# The states/ files loaded and rendered by pvbatch under Xvfb (label
# "states"), one process per state, each on its own private Xvfb; exit 77
# (skipped) without a display or the real data.
foreach(state IN ITEMS plan-phantom plan-aorta)
  add_test(NAME states_${state}
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec --render
            "${CMAKE_CURRENT_SOURCE_DIR}/test_plan_states.py" ${state})
  set_tests_properties(states_${state} PROPERTIES
    LABELS states
    SKIP_RETURN_CODE 77
    ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;MRNAV_SHARED_DATA_DIR=${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp")

# The same state in MPI pvbatch on 2 ranks: the composited picture must match
# the serial baseline (each MRNav output drawn once, not once per rank); it
# is never a baseline itself.
find_program(MRNAV_MPIRUN mpirun)
if(MRNAV_MPIRUN)
  add_test(NAME states_plan-phantom_2_ranks
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec --render --np 2
            "${CMAKE_CURRENT_SOURCE_DIR}/test_plan_states.py" plan-phantom)
  set_tests_properties(states_plan-phantom_2_ranks PROPERTIES
    LABELS states
    SKIP_RETURN_CODE 77
    TIMEOUT 300
    ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp-mpi;MRNAV_UPDATE_BASELINES=0")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tmp-mpi")
endif()
