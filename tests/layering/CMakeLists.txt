# The README's module order over the include lines of src/ (check_layering.cmake says the rules), and
# the check itself on a tree that breaks each rule (violations/), so that a check which finds nothing
# cannot pass unnoticed.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
add_test(NAME layering_catches
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/violations -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit TIMEOUT 60)
# Passes only when the run reports every violation of the tree (the exit code alone would pass on a
# script that fails for any reason).
set_tests_properties(layering_catches PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION "module plant is in the order twice.*src/extra is not in the module order.*src/common/upward.h: #include \"sim/runner.h\": common \\(layer 0\\) may include only lower layers.*src/sim/world.cc: #include <yaml-cpp/yaml.h>: only src/config reads YAML.*src/sim/world.cc: #include <mujoco/mujoco.h>: only the MuJoCo plant.*src/sim/world.cc: casts to MujocoPlant")
