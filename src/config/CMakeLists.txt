autopath_module(config
  SOURCES yaml_reader.cc scenario_loader.cc scenario_writer.cc traffic_lights_yaml.cc
  PUBLIC_DEPS autopath::common autopath::scenario yaml-cpp
  PRIVATE_DEPS autopath::commonroad)
# The drive-by-wire vehicle loader (owned with src/dbw): its own target so config does not pull in dbw.
autopath_module(dbw_config
  SOURCES dbw_vehicle_loader.cc
  PUBLIC_DEPS autopath::config autopath::dbw)
# The corridor and MPC section readers (owned with src/mpc): their own target so config does not pull in Ipopt.
autopath_module(mpc_config
  SOURCES mpc_config_loader.cc
  PUBLIC_DEPS autopath::config autopath::mpc)
# The controller stack loader: above the control module and every section reader it uses.
autopath_module(controller_config
  SOURCES controller_loader.cc
  PUBLIC_DEPS autopath::config autopath::mpc_config autopath::control)
# The regression suite reader (owned with src/suite): its own target so config does not pull in the suite module.
autopath_module(suite_config
  SOURCES suite_loader.cc
  PUBLIC_DEPS autopath::config autopath::suite)
