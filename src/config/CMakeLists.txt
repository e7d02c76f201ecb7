autopath_module(config
  SOURCES yaml_reader.cc scenario_loader.cc controller_loader.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::control yaml-cpp)
# The drive-by-wire vehicle loader (owned with src/dbw): its own target so config does not pull in dbw.
autopath_module(dbw_config
  SOURCES dbw_vehicle_loader.cc
  PUBLIC_DEPS autopath::config autopath::dbw)
# The corridor and MPC section readers (owned with src/mpc): their own target so config does not pull in Ipopt.
autopath_module(mpc_config
  SOURCES mpc_config_loader.cc
  PUBLIC_DEPS autopath::config autopath::mpc)
