autopath_module(commonroad
  SOURCES commonroad_file.cc lanelet_network.cc commonroad_scenario.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map
  PRIVATE_DEPS autopath::collision)
