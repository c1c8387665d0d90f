# mrnav_link: the navigator's OpenIGTLink (protocol v2) scanner link. Plain
# C++17, never VTK; position independent so that a shared module may link it.
#
# Debian's OpenIGTLinkConfig.cmake (1.11) is old-style: variables, no
# imported target. Its USE_FILE is not included: it appends
# -ftemplate-depth-50 to the global CMAKE_CXX_FLAGS, which Eigen does not
# survive. The library is imported here as MRNav::OpenIGTLink (GLOBAL, so that
# the tests, which craft raw messages, can use it too).
find_package(OpenIGTLink REQUIRED)
find_package(pugixml REQUIRED)
find_package(Threads REQUIRED)

if(NOT TARGET MRNav::OpenIGTLink)
  find_library(MRNAV_OPENIGTLINK_LIBRARY
    NAMES ${OpenIGTLink_LIBRARIES} OpenIGTLink
    HINTS ${OpenIGTLink_LIBRARY_DIRS}
    REQUIRED)
  add_library(MRNav::OpenIGTLink UNKNOWN IMPORTED GLOBAL)
  set_target_properties(MRNav::OpenIGTLink PROPERTIES
    IMPORTED_LOCATION "${MRNAV_OPENIGTLINK_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
    # Its headers do not build warning-free; consumers see them as system headers.
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES Threads::Threads)
endif()

add_library(mrnav_link STATIC IgtlLink.cpp IgtlStreamParser.cpp)
add_library(MRNav::Link ALIAS mrnav_link)
target_include_directories(mrnav_link PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mrnav_link
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE MRNav::OpenIGTLink pugixml::pugixml)
set_target_properties(mrnav_link PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(mrnav_link PRIVATE -Wall -Wextra -Wpedantic)

# mrnav_navigator: the navigator's side of the scanner link (the core's
# ScannerLink over OpenIGTLink) and the scanner simulator (the core's plant
# behind a loopback OpenIGTLink server).
find_package(jsoncpp REQUIRED)
add_library(mrnav_navigator STATIC
  IgtlMonitorServer.cpp IgtlScannerLink.cpp NavigatorReport.cpp ScannerSimulator.cpp)
add_library(MRNav::Navigator ALIAS mrnav_navigator)
target_include_directories(mrnav_navigator PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mrnav_navigator PUBLIC mrnav_link MRNav::Core PRIVATE JsonCpp::JsonCpp)
set_target_properties(mrnav_navigator PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(mrnav_navigator PRIVATE -Wall -Wextra -Wpedantic)

# mrnav-navigator: `./mrnav navigate` (the loop against the scanner simulator).
add_executable(mrnav-navigator mrnav_navigator_main.cpp)
target_link_libraries(mrnav-navigator PRIVATE mrnav_navigator)
target_compile_options(mrnav-navigator PRIVATE -Wall -Wextra)
