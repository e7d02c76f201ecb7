autopath_module(planning
  SOURCES drivable_curve.cc lattice_graph.cc lattice_builder.cc reverse_tree.cc plan_result.cc lattice_planner.cc
          map_rules.cc focused_sampler.cc hybrid_planner.cc
  PUBLIC_DEPS autopath::common autopath::map autopath::collision)
