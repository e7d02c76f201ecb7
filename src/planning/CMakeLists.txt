autopath_module(planning
  SOURCES drivable_curve.cc lattice_graph.cc lattice_builder.cc reverse_tree.cc plan_result.cc lattice_planner.cc
          map_rules.cc focused_sampler.cc hybrid_planner.cc plan_diagnosis.cc
  PUBLIC_DEPS autopath::common autopath::map autopath::collision)

# The free-space baselines of Table I on OMPL (issue 5, item 2): their own target keeps OMPL out of the
# planners the stack runs.
autopath_module(planning_ompl
  SOURCES ompl_baseline.cc
  PUBLIC_DEPS autopath::planning
  PRIVATE_DEPS ompl::ompl)
