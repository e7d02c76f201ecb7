autopath_module(collision
  SOURCES collision_checker.cc planar_shapes.cc
  PUBLIC_DEPS autopath::common)
