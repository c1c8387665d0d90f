# mrnav_core: plain C++17 + Eigen, never VTK. Linked PRIVATE into the VTK
# modules, so it is built position independent.
file(GLOB mrnav_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(mrnav_core STATIC ${mrnav_core_sources})
add_library(MRNav::Core ALIAS mrnav_core)
target_include_directories(mrnav_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The suggestion search (Navigability.cpp) runs its searches on threads.
find_package(Threads REQUIRED)
target_link_libraries(mrnav_core PUBLIC Eigen3::Eigen Threads::Threads)
set_target_properties(mrnav_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(mrnav_core PRIVATE -Wall -Wextra -Wpedantic)
