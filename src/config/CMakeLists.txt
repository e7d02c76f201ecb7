autopath_module(config
  SOURCES yaml_reader.cc scenario_loader.cc
  PUBLIC_DEPS autopath::common autopath::scenario yaml-cpp)
