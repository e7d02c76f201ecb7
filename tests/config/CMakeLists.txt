autopath_test(config_test SOURCES yaml_reader_test.cc scenario_loader_test.cc scenario_region_test.cc moving_obstacles_loader_test.cc
  traffic_lights_yaml_test.cc DEPS autopath::config)
autopath_test(controller_loader_test SOURCES controller_loader_test.cc DEPS autopath::controller_config)
