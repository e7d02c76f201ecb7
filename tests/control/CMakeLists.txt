autopath_test(control_test SOURCES path_tracker_test.cc lane_follower_test.cc stopping_test.cc path_supervisor_test.cc planner_worker_test.cc command_limits_test.cc path_clearance_test.cc tiered_planner_test.cc traffic_light_rule_test.cc
  DEPS autopath::control)
autopath_test(mpc_stack_test SOURCES mpc_stack_test.cc DEPS autopath::controller_config autopath::map)
