cmake_minimum_required(VERSION 3.16)
project(MRNav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ParaView needs these before find_package(ParaView); a static build would
# turn the plugin into an archive that LoadPlugin cannot open.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

option(MRNAV_BUILD_PLUGIN "Build the ParaView plugin suite (needs ParaView)" ON)
option(MRNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MRNAV_SANITIZE "Instrument MRNav's C++ with AddressSanitizer and UBSan (build-asan)" OFF)
option(MRNAV_TSAN "Instrument MRNav's C++ with ThreadSanitizer (build-tsan)" OFF)
option(MRNAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, core only)" OFF)
include(CTest)

# UBSan's "undefined" group leaves out float-cast-overflow, and an
# out-of-range double to int conversion is the likeliest UB in code that
# turns times into raster counts.
set(mrnav_sanitizers "address,undefined,float-cast-overflow")
if(MRNAV_SANITIZE AND MRNAV_FUZZ)
  message(FATAL_ERROR "MRNAV_SANITIZE and MRNAV_FUZZ are separate builds: choose one")
endif()
if(MRNAV_SANITIZE)
  # C++ only: the one C target is the expat shim, which is preloaded into
  # processes before any sanitizer runtime and must stay uninstrumented.
  # $<COMMA> because a literal comma would end the generator expression.
  string(REPLACE "," "$<COMMA>" mrnav_sanitizer_list "${mrnav_sanitizers}")
  foreach(flag IN ITEMS "-fsanitize=${mrnav_sanitizer_list}" -fno-omit-frame-pointer
                        "-fno-sanitize-recover=all")
    add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${flag}>")
    add_link_options("$<$<LINK_LANGUAGE:CXX>:${flag}>")
  endforeach()
endif()
if(MRNAV_TSAN)
  # TSan's shadow memory and runtime cannot share a process with ASan's, and
  # the fuzz build carries ASan: a third build folder, not a flag on those.
  if(MRNAV_SANITIZE OR MRNAV_FUZZ)
    message(FATAL_ERROR "MRNAV_TSAN is a build of its own (build-tsan): not with MRNAV_SANITIZE or MRNAV_FUZZ")
  endif()
  # C++ only, as above. Uninstrumented libraries (libstdc++, gtest) are fine
  # as long as they synchronize through pthreads, which TSan intercepts.
  foreach(flag IN ITEMS -fsanitize=thread -fno-omit-frame-pointer)
    add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${flag}>")
    add_link_options("$<$<LINK_LANGUAGE:CXX>:${flag}>")
  endforeach()
endif()
if(MRNAV_FUZZ)
  if(MRNAV_BUILD_PLUGIN OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MRNAV_FUZZ needs clang (CXX=clang++) and -DMRNAV_BUILD_PLUGIN=OFF")
  endif()
  # The core is instrumented for coverage-guided fuzzing; only the fuzz
  # targets link libFuzzer's main (tests/fuzz).
  add_compile_options("-fsanitize=fuzzer-no-link,${mrnav_sanitizers}" -fno-omit-frame-pointer
                      "-fno-sanitize-recover=all")
  add_link_options("-fsanitize=${mrnav_sanitizers}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The VTK-free core: physics and geometry, unit-tested without ParaView.
add_subdirectory(Filters/Core)
option(MRNAV_BUILD_NAVIGATOR "Build the real-time navigator's OpenIGTLink link" ON)
if(MRNAV_BUILD_PLUGIN AND NOT MRNAV_BUILD_NAVIGATOR)
  message(FATAL_ERROR "the plugin needs MRNAV_BUILD_NAVIGATOR=ON: its MRNav Navigation proxy "
                      "flies a plan through the navigator (navigate --plan)")
endif()
if(MRNAV_BUILD_NAVIGATOR AND NOT MRNAV_FUZZ)
  add_subdirectory(Navigator)
endif()

if(MRNAV_BUILD_PLUGIN)
  find_package(ParaView REQUIRED)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugins/MRNav/paraview.plugin"
    PROVIDES_PLUGINS mrnav_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${mrnav_plugins}
    LIBRARY_SUBDIRECTORY "paraview-plugins"
    AUTOLOAD ${mrnav_plugins})
endif()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
