autopath_module(common
  SOURCES braking.cc format.cc input_error.cc invalid_config.cc moving_obstacle.cc obstacle.cc output_file.cc traffic_light.cc polygon.cc range.cc text_file.cc
  PUBLIC_DEPS Eigen3::Eigen)
