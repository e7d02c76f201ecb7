autopath_module(perception
  SOURCES perception.cc upstream_errors.cc
  PUBLIC_DEPS autopath::common autopath::scenario)
