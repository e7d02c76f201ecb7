autopath_module(dbw
  SOURCES signal.cc messages.cc pedal_map.cc dbw_vehicle_config.cc clock.cc in_process_bus.cc udp_socket.cc
          udp_bus.cc socketcan_bus.cc pose_stream.cc dbw_plant.cc vehicle_side.cc
  PUBLIC_DEPS autopath::common autopath::plant)
