# Every dependency is a Debian 12 package; scripts/setup-debian.sh installs them.
# The traps of each are in shared/DEPENDENCIES.md.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)          # 0.7.0: target `yaml-cpp`, no namespace
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)            # needs libqhull-dev (trap 1)
find_package(fcl REQUIRED)               # target `fcl`
find_package(ompl REQUIRED)              # no target: OMPL_INCLUDE_DIRS / OMPL_LIBRARIES (trap 2)
find_package(pugixml REQUIRED)
find_package(GeographicLib REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(AUTOPATH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
