autopath_module(control
  SOURCES controller.cc path_tracker.cc stopping.cc lane_follower.cc controller_factory.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map autopath::plant)
