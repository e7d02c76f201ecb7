autopath_module(sim
  SOURCES runner.cc run_output.cc world.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map autopath::plant autopath::control
              autopath::perception autopath::collision autopath::study nlohmann_json::nlohmann_json
  PRIVATE_DEPS autopath::config autopath::commonroad)
