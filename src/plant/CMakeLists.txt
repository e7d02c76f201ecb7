autopath_module(plant
  SOURCES plant.cc
  PUBLIC_DEPS autopath::common)
