# Offscreen images under Xvfb (label "render"). A test exits 77, which CTest
# reports as skipped, when no display and no Xvfb is available, or when it
# needs ../shared/data and that is absent. Each test has its own private
# Xvfb (see with_display in ./mrnav), so they may run beside each other.
file(GLOB mrnav_render_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_script IN LISTS mrnav_render_tests)
  get_filename_component(test_name "${test_script}" NAME_WE)
  add_test(NAME render_${test_name}
    COMMAND "${PROJECT_SOURCE_DIR}/mrnav" exec --render "${test_script}")
  set_tests_properties(render_${test_name} PROPERTIES
    LABELS render
    SKIP_RETURN_CODE 77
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
# A plan judged over an ensemble: the panel's marginal verdict.
add_test(NAME render_gui_ensemble
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/gui_phantom.py" --ensemble 16)
# The panel's Routes page: a route chosen in its list, saved in a state.
add_test(NAME render_gui_routes
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/gui_routes.py")
set_tests_properties(render_gui_phantom render_gui_state_phantom render_gui_state_aorta
  render_gui_ensemble render_gui_routes PROPERTIES
  LABELS render
  SKIP_RETURN_CODE 77
  TIMEOUT 180
  ENVIRONMENT "MRNAV_BUILD_DIR=${PROJECT_BINARY_DIR};MRNAV_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
