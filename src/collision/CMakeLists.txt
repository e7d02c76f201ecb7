autopath_module(collision
  SOURCES collision_checker.cc
  PUBLIC_DEPS autopath::common
  PRIVATE_DEPS fcl)
