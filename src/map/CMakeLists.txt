autopath_module(map
  SOURCES road_map.cc procedural_map.cc local_projection.cc mgrs_grid.cc lanelet2_loader.cc map_index.cc drivable_area.cc
          centreline_smoothing.cc
  PUBLIC_DEPS autopath::common autopath::scenario
  PRIVATE_DEPS pugixml::pugixml GeographicLib::GeographicLib)
