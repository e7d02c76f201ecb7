autopath_module(mpc
  SOURCES mpc_config.cc corridor_nlp.cc corridor_mpc.cc reference.cc corridor_mpc_tracker.cc
  PUBLIC_DEPS autopath::common autopath::corridor
  PRIVATE_DEPS PkgConfig::IPOPT)
