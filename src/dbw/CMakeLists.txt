autopath_module(dbw
  SOURCES signal.cc messages.cc pedal_map.cc dbw_vehicle_config.cc
  PUBLIC_DEPS autopath::common)
