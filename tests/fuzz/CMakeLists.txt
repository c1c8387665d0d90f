# libFuzzer targets on the core's input parsing and checking (MRNAV_FUZZ,
# build-fuzz: clang, core only). Each target <name> has its seed corpus in
# corpus/<name>/ (and crashes found are added there, so they stay fixed),
# run once as a ctest test (label fuzz); `make test-fuzz` then fuzzes each
# for a bounded time.
set(mrnav_fuzz_targets fuzz_flow_table fuzz_centerline fuzz_pulseq fuzz_image_header)

# The navigator's OpenIGTLink stream parser (Navigator/IgtlStreamParser.cpp),
# compiled here with the fuzz build's instrumentation: build-fuzz does not
# add Navigator/. OpenIGTLink (Debian's 1.11) is imported as there
# (Navigator/OpenIGTLinkImport.cmake), and is not instrumented itself.
set(mrnav_fuzz_extra)
if(MRNAV_BUILD_NAVIGATOR)
  include("${PROJECT_SOURCE_DIR}/Navigator/OpenIGTLinkImport.cmake")
  add_library(mrnav_fuzz_igtl_parser STATIC "${PROJECT_SOURCE_DIR}/Navigator/IgtlStreamParser.cpp")
  target_include_directories(mrnav_fuzz_igtl_parser PUBLIC "${PROJECT_SOURCE_DIR}/Navigator")
  target_link_libraries(mrnav_fuzz_igtl_parser
    PUBLIC Eigen3::Eigen MRNav::OpenIGTLink PRIVATE pugixml::pugixml)
  list(APPEND mrnav_fuzz_targets fuzz_igtl_stream)
  set(fuzz_igtl_stream_libraries mrnav_fuzz_igtl_parser)

  # The seed generator: corpus/fuzz_igtl_stream/ is what it writes (rerun
  # build-fuzz/bin/make_igtl_corpus tests/fuzz/corpus/fuzz_igtl_stream after
  # changing it); the test checks the committed seeds against it.
  add_executable(make_igtl_corpus make_igtl_corpus.cpp)
  target_include_directories(make_igtl_corpus PRIVATE "${PROJECT_SOURCE_DIR}/Navigator")
  target_link_libraries(make_igtl_corpus PRIVATE Eigen3::Eigen MRNav::OpenIGTLink)
  add_test(NAME fuzz_igtl_stream_seeds
    COMMAND make_igtl_corpus --check "${CMAKE_CURRENT_SOURCE_DIR}/corpus/fuzz_igtl_stream")
  set_tests_properties(fuzz_igtl_stream_seeds PROPERTIES LABELS fuzz TIMEOUT 60)
  list(APPEND mrnav_fuzz_extra make_igtl_corpus)
endif()

# Every target is built: a source or corpus that is missing (renamed,
# moved) stops the configuration, rather than dropping the target silently.
foreach(target IN LISTS mrnav_fuzz_targets)
  foreach(needed IN ITEMS "${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp"
                          "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    if(NOT EXISTS "${needed}")
      message(FATAL_ERROR "fuzz target ${target}: ${needed} is missing")
    endif()
  endforeach()
endforeach()

foreach(target IN LISTS mrnav_fuzz_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE MRNav::Core ${${target}_libraries})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  # -runs=0: execute every corpus input once, no fuzzing.
  add_test(NAME ${target}_corpus COMMAND ${target} -runs=0 "${corpus}")
  set_tests_properties(${target}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# For the Makefile's bounded runs.
string(REPLACE ";" " " mrnav_fuzz_targets_text "${mrnav_fuzz_targets}")
file(WRITE "${CMAKE_BINARY_DIR}/fuzz-targets.txt" "${mrnav_fuzz_targets_text}\n")
add_custom_target(mrnav_fuzz_targets DEPENDS ${mrnav_fuzz_targets} ${mrnav_fuzz_extra})
