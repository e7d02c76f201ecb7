autopath_module(scenario
  SOURCES scenario.cc
  PUBLIC_DEPS autopath::common)
