autopath_test(planning_test
  SOURCES drivable_curve_test.cc lattice_builder_test.cc reverse_tree_test.cc lattice_planner_test.cc
          paper_scenarios_test.cc
  DEPS autopath::planning autopath::config)
autopath_test(hybrid_planner_test SOURCES hybrid_planner_test.cc DEPS autopath::planning autopath::config)
autopath_test(park_test SOURCES park_test.cc DEPS autopath::planning autopath::config)
autopath_test(focused_sampler_test SOURCES focused_sampler_test.cc DEPS autopath::planning)

# The bench command as a user runs it (needs the autopath program).
autopath_test(bench_planners_test SOURCES bench_planners_test.cc DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(bench_planners_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(bench_planners_test autopath)
autopath_test(plot_plan_test SOURCES plot_plan_test.cc DEPS PkgConfig::CAIRO)
target_compile_definitions(plot_plan_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(plot_plan_test autopath)

autopath_test(ompl_baseline_test SOURCES ompl_baseline_test.cc DEPS autopath::planning_ompl autopath::config)
autopath_test(map_routes_test SOURCES map_routes_test.cc DEPS autopath::planning autopath::controller_config)
