autopath_test(planning_test
  SOURCES drivable_curve_test.cc lattice_builder_test.cc reverse_tree_test.cc lattice_planner_test.cc
          paper_scenarios_test.cc
  DEPS autopath::planning autopath::config)
