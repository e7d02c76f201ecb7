autopath_test(dbw_protocol_test
  SOURCES protocol_test.cc vehicle_config_test.cc
  DEPS autopath::dbw autopath::dbw_config)
autopath_test(dbw_bus_test
  SOURCES bus_test.cc
  DEPS autopath::dbw)
autopath_test(dbw_plant_test
  SOURCES dbw_plant_test.cc
  DEPS autopath::dbw)
autopath_test(dbw_udp_link_test
  SOURCES udp_link_test.cc
  DEPS autopath::dbw)
# Not a test: prints the latency and jitter figures (`build/.../tests/dbw/dbw_udp_latency 20`).
add_executable(dbw_udp_latency dbw_udp_latency.cc)
target_link_libraries(dbw_udp_latency PRIVATE autopath::dbw autopath::warnings)
autopath_test(dbw_swap_test
  SOURCES swap_test.cc
  DEPS autopath::dbw autopath::dbw_config autopath::controller_config autopath::sim autopath::control autopath::plant
  LABELS closed_loop SERIAL)
