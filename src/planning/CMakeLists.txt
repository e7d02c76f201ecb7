autopath_module(planning
  SOURCES drivable_curve.cc lattice_graph.cc lattice_builder.cc reverse_tree.cc plan_result.cc planner.cc
          lattice_planner.cc map_rules.cc focused_sampler.cc hybrid_planner.cc plan_diagnosis.cc
  PUBLIC_DEPS autopath::common autopath::map autopath::collision autopath::scenario)

# The free-space baselines of Table I on OMPL (issue 5, item 2): their own target keeps OMPL out of the
# planners the stack runs.
autopath_module(planning_ompl
  SOURCES ompl_baseline.cc
  PUBLIC_DEPS autopath::planning
  PRIVATE_DEPS ompl::ompl)

# Every planner from a PlannerSpec (issue 14, item 1), for the stacks and the bench: links the OMPL
# baselines privately (no OMPL header reaches its users).
autopath_module(planning_factory
  SOURCES planner_factory.cc
  PUBLIC_DEPS autopath::planning
  PRIVATE_DEPS autopath::planning_ompl)
