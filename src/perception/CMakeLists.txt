autopath_module(perception
  SOURCES perception.cc
  PUBLIC_DEPS autopath::common autopath::scenario)
