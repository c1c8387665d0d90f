# mrnav_link: the navigator's OpenIGTLink (protocol v2) scanner link. Plain
# C++17, never VTK; position independent so that a shared module may link it.
# (MRNav::OpenIGTLink: OpenIGTLinkImport.cmake.)
include("${CMAKE_CURRENT_SOURCE_DIR}/OpenIGTLinkImport.cmake")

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
  IgtlMonitorServer.cpp IgtlScannerLink.cpp NavigationSession.cpp NavigatorReport.cpp
  RealtimeNavigator.cpp ScannerSimulator.cpp)
add_library(MRNav::Navigator ALIAS mrnav_navigator)
target_include_directories(mrnav_navigator PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mrnav_navigator PUBLIC mrnav_link MRNav::Core PRIVATE JsonCpp::JsonCpp)
set_target_properties(mrnav_navigator PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(mrnav_navigator PRIVATE -Wall -Wextra -Wpedantic)

# mrnav-navigator: `./mrnav navigate` (the loop against the scanner simulator).
add_executable(mrnav-navigator mrnav_navigator_main.cpp)
target_link_libraries(mrnav-navigator PRIVATE mrnav_navigator)
target_compile_options(mrnav-navigator PRIVATE -Wall -Wextra)
