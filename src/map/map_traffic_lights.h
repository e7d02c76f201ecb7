// The traffic lights of a Lanelet2 map (issue 16, item 1): one per traffic_light regulatory element
// with a ref_line (the lanelet2 loader keeps both, lanelet2_loader.h).
//
// Choices, where the map leaves room:
// - id: the regulatory element's relation id ("45222"), what a scenario's `traffic_lights` entry names
//   to set its timing;
// - the stop line: the ref_line's first and last points (Lanelet2's stop lines are straight; a
//   bent one is taken as its chord); an element with several ref_lines uses the first;
// - the position (what the sensor must see): the middle of the first `refers` way (the light's own
//   linestring, mapped where the lamp hangs); without one, the stop line's middle;
// - the timing: none is in the map: common/traffic_light.h's kDefaultPlan, offset 0.
// A light governs every crossing of its stop line (common/traffic_light.h), not only the lanes that
// reference the element: two elements sharing a ref_line (a turn signal beside a straight-on one)
// both hold a car that crosses it.
#pragma once

#include <vector>

#include "common/traffic_light.h"
#include "map/road_map.h"

namespace autopath::map {

std::vector<TrafficLight> MapTrafficLights(const RoadMap& map);

}  // namespace autopath::map
