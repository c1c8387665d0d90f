# libFuzzer targets on the core's input parsing and checking (MRNAV_FUZZ,
# build-fuzz: clang, core only). Each target <name> has its seed corpus in
# corpus/<name>/ (and crashes found are added there, so they stay fixed),
# run once as a ctest test (label fuzz); `make test-fuzz` then fuzzes each
# for a bounded time.
set(mrnav_fuzz_targets fuzz_flow_table fuzz_centerline fuzz_pulseq)
# The image header checks' implementation arrives separately from their
# interface; fuzz them once it is there.
if(EXISTS "${PROJECT_SOURCE_DIR}/Filters/Core/ImageFileChecks.cpp")
  list(APPEND mrnav_fuzz_targets fuzz_image_header)
endif()

foreach(target IN LISTS mrnav_fuzz_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE MRNav::Core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  # -runs=0: execute every corpus input once, no fuzzing.
  add_test(NAME ${target}_corpus COMMAND ${target} -runs=0 "${corpus}")
  set_tests_properties(${target}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# For the Makefile's bounded runs.
string(REPLACE ";" " " mrnav_fuzz_targets_text "${mrnav_fuzz_targets}")
file(WRITE "${CMAKE_BINARY_DIR}/fuzz-targets.txt" "${mrnav_fuzz_targets_text}\n")
add_custom_target(mrnav_fuzz_targets DEPENDS ${mrnav_fuzz_targets})
