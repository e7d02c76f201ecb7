autopath_module(control
  SOURCES controller.cc command_limits.cc path_tracker.cc path_clearance.cc stop_governor.cc stopping.cc lane_follower.cc
          planner_worker.cc tiered_planner.cc path_supervisor.cc lattice_tracker.cc mpc_stack.cc controller_factory.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map autopath::plant autopath::planning
              autopath::collision autopath::corridor autopath::mpc autopath::perception)
