autopath_module(control
  SOURCES controller.cc command_limits.cc path_tracker.cc path_clearance.cc moving_prediction.cc stop_governor.cc traffic_light_rule.cc stopping.cc lane_follower.cc
          planner_worker.cc tiered_planner.cc path_supervisor.cc supervised_planner.cc lattice_pursuit_stack.cc mpc_stack.cc controller_factory.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map autopath::plant autopath::planning autopath::planning_factory
              autopath::collision autopath::corridor autopath::mpc autopath::perception)
