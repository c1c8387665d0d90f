# Google Benchmark programs, one per bench_*.cpp: timings are printed, never
# asserted in tests.
find_package(benchmark REQUIRED)
file(GLOB mrnav_benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(bench_source IN LISTS mrnav_benches)
  get_filename_component(bench_name "${bench_source}" NAME_WE)
  add_executable(${bench_name} "${bench_source}")
  target_link_libraries(${bench_name} PRIVATE MRNav::Core benchmark::benchmark benchmark::benchmark_main)
  # The scenarios the core tests share (tests/core/LabSemicircle.h).
  target_include_directories(${bench_name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/core")
endforeach()
# The navigator's: the OpenIGTLink link too (without it, no such benchmark).
if(TARGET MRNav::Navigator)
  target_link_libraries(bench_navigator PRIVATE MRNav::Navigator)
else()
  set_target_properties(bench_navigator PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
