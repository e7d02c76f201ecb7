# Every dependency is a Debian 12 package; scripts/setup-debian.sh installs them.
# The traps of each are in shared/DEPENDENCIES.md.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)          # 0.7.0: target `yaml-cpp`, no namespace
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)            # needs libqhull-dev (trap 1)
find_package(ompl REQUIRED)              # no target: OMPL_INCLUDE_DIRS / OMPL_LIBRARIES (trap 2)
find_package(pugixml REQUIRED)
# Debian ships only a find module, with variables and no target: wrap it in one.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
if(NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  target_include_directories(GeographicLib::GeographicLib INTERFACE ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
endif()
# OMPL has no target either (and names Boost libraries by path, trap 2): wrap it the same way.
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  target_include_directories(ompl::ompl INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl::ompl INTERFACE ${OMPL_LIBRARIES})
endif()
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# PLplot's CMake config names files of bindings Debian packages apart (Tcl, Qt, Ada...) and fails on
# them: take its pkg-config files (C++ binding and the C library under it).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
if(AUTOPATH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
