include(GoogleTest)

# autopath_test(NAME SOURCES ... DEPS ... [LABELS unit|closed_loop|safety|render|bench] [SERIAL])
# SERIAL: the test paces itself on the wall clock and must have the CPU to itself (ctest RUN_SERIAL).
# Every test has a ctest TIMEOUT, so a hang fails the run instead of eating CI's time limit: 1200 s for
# the safety suite (a group of ten barrel fields takes 80-120 s on a free core), 600 s for the rest
# (the longest, the drive-by-wire swap, 43 s).
# Tests find the project's files through AUTOPATH_SOURCE_DIR and shared/ through AUTOPATH_SHARED_DIR
# (the read-only folder beside the clone).
function(autopath_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock autopath::warnings)
  target_compile_definitions(${name} PRIVATE
    AUTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUTOPATH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  set(timeout 600)
  if("safety" IN_LIST ARG_LABELS)
    set(timeout 1200)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" RUN_SERIAL ${serial} TIMEOUT ${timeout}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# scripts/setup-debian.sh's package list against the packages CMake found in this build.
add_test(NAME package_list COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-package-list.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package_list PROPERTIES LABELS unit TIMEOUT 600)

add_subdirectory(common)
add_subdirectory(plant)
add_subdirectory(config)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(dbw)
add_subdirectory(map)
add_subdirectory(commonroad)
add_subdirectory(collision)
add_subdirectory(render)
add_subdirectory(bench)
add_subdirectory(planning)
add_subdirectory(corridor)
add_subdirectory(mpc)
add_subdirectory(plot)
add_subdirectory(study)
add_subdirectory(suite)
add_subdirectory(safety)
add_subdirectory(layering)
