autopath_module(perception
  SOURCES perception.cc upstream_errors.cc traffic_light_perception.cc
  PUBLIC_DEPS autopath::common autopath::scenario)
