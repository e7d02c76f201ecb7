autopath_test(map_test
  SOURCES procedural_map_test.cc lanelet2_loader_test.cc map_index_test.cc drivable_area_test.cc
          centreline_smoothing_test.cc map_traffic_lights_test.cc
  DEPS autopath::map)
