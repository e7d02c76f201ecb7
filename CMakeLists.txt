cmake_minimum_required(VERSION 3.25)
project(autopath VERSION 0.1.0 LANGUAGES C CXX)

# C++20 throughout; OMPL's CMake config is used instead of its pkg-config flags, which carry
# -std=c++14 (shared/DEPENDENCIES.md, trap 10).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AUTOPATH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTOPATH_WERROR "Treat warnings as errors" OFF)
option(AUTOPATH_BUILD_TESTS "Build the tests and benchmarks" ON)

# Where the project's data lives at run time (models, scenarios, controllers); the binaries also
# accept paths, this is only the default search root.
set(AUTOPATH_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

include(cmake/AutopathDependencies.cmake)
include(cmake/AutopathWarnings.cmake)

add_subdirectory(src/common)
add_subdirectory(src/scenario)
add_subdirectory(src/config)
add_subdirectory(src/plant)
add_subdirectory(src/dbw)
add_subdirectory(src/map)
add_subdirectory(src/collision)
add_subdirectory(src/commonroad)
add_subdirectory(src/render)
add_subdirectory(src/plot)
add_subdirectory(src/perception)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/study)
add_subdirectory(src/studies)
add_subdirectory(src/suite)
add_subdirectory(src/cli)
add_subdirectory(src/planning)
add_subdirectory(src/corridor)
add_subdirectory(src/mpc)

if(AUTOPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
