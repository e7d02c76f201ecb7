autopath_module(map
  SOURCES road_map.cc procedural_map.cc local_projection.cc mgrs_grid.cc lanelet2_loader.cc map_index.cc drivable_area.cc
          centreline_smoothing.cc xml_text.cc map_traffic_lights.cc
  PUBLIC_DEPS autopath::common autopath::scenario pugixml::pugixml
  PRIVATE_DEPS GeographicLib::GeographicLib)
