autopath_test(dbw_protocol_test
  SOURCES protocol_test.cc vehicle_config_test.cc
  DEPS autopath::dbw autopath::dbw_config)
autopath_test(dbw_bus_test
  SOURCES bus_test.cc
  DEPS autopath::dbw)
autopath_test(dbw_plant_test
  SOURCES dbw_plant_test.cc
  DEPS autopath::dbw)
