# MRNav::OpenIGTLink: Debian's OpenIGTLink 1.11 as an imported target, for
# Navigator/ and for the fuzz build (tests/fuzz), which does not add Navigator/.
#
# Debian's OpenIGTLinkConfig.cmake (1.11) is old-style: variables, no
# imported target. Its USE_FILE is not included: it appends
# -ftemplate-depth-50 to the global CMAKE_CXX_FLAGS, which Eigen does not
# survive. The library is imported as MRNav::OpenIGTLink (GLOBAL, so that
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
