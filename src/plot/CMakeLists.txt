autopath_module(plot
  SOURCES chart.cc
  PRIVATE_DEPS autopath::common PkgConfig::PLPLOT)
