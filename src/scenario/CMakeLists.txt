autopath_module(scenario
  SOURCES scenario.cc goal_region.cc
  PUBLIC_DEPS autopath::common)
