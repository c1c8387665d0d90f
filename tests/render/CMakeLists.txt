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

# The ParaView GUI itself with the MRNav Plan panel, captured from its own
# virtual screen: gui_phantom.py drives ./mrnav gui (numpy: Debian's python).
add_test(NAME render_gui_phantom
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/gui_phantom.py")
# The same with the states of states/, as a user opens them.
add_test(NAME render_gui_state_phantom
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/gui_phantom.py"
          --state "${PROJECT_SOURCE_DIR}/states/plan-phantom.pvsm")
add_test(NAME render_gui_state_aorta
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/gui_phantom.py"
          --state "${PROJECT_SOURCE_DIR}/states/plan-aorta.pvsm"
          --data "${PROJECT_SOURCE_DIR}/../shared/data/vmtk")
set_tests_properties(render_gui_phantom render_gui_state_phantom render_gui_state_aorta PROPERTIES
  LABELS render
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  TIMEOUT 180
  ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
