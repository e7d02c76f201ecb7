autopath_test(sim_test SOURCES runner_test.cc run_output_test.cc DEPS autopath::sim autopath::config)
