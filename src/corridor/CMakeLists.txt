autopath_module(corridor
  SOURCES corridor.cc
  PUBLIC_DEPS autopath::common autopath::map autopath::planning)
