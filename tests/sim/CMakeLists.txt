autopath_test(sim_test SOURCES runner_test.cc run_output_test.cc world_traffic_lights_test.cc DEPS autopath::sim autopath::config)

# Closed-loop speed: real-time factor of whole runs per plant (Google Benchmark; not a test).
add_executable(autopath_bench_closed_loop closed_loop_bench.cc)
target_link_libraries(autopath_bench_closed_loop PRIVATE autopath::sim autopath::controller_config benchmark::benchmark
  autopath::warnings)
target_compile_definitions(autopath_bench_closed_loop PRIVATE AUTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

autopath_test(closed_loop_test SOURCES closed_loop_test.cc DEPS autopath::sim autopath::controller_config LABELS closed_loop)

autopath_test(tracking_error_test SOURCES tracking_error_test.cc DEPS autopath::sim autopath::controller_config LABELS closed_loop)

autopath_test(map_routes_closed_loop_test SOURCES map_routes_closed_loop_test.cc DEPS autopath::sim autopath::controller_config
  LABELS closed_loop)

autopath_test(kashiwanoha_test SOURCES kashiwanoha_test.cc DEPS autopath::sim autopath::controller_config LABELS closed_loop)

autopath_test(commonroad_closed_loop_test SOURCES commonroad_closed_loop_test.cc DEPS autopath::sim autopath::controller_config
  LABELS closed_loop)

autopath_test(upstream_errors_closed_loop_test SOURCES upstream_errors_closed_loop_test.cc DEPS autopath::sim
  autopath::controller_config LABELS closed_loop)

autopath_test(moving_obstacles_closed_loop_test SOURCES moving_obstacles_closed_loop_test.cc DEPS autopath::sim mujoco::mujoco
  autopath::controller_config LABELS closed_loop)
autopath_test(traffic_lights_closed_loop_test SOURCES traffic_lights_closed_loop_test.cc DEPS autopath::sim
  autopath::controller_config LABELS closed_loop)
