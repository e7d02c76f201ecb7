// Small procedural roads shared by the planning tests.
#pragma once

#include <vector>

#include "map/procedural_map.h"

namespace autopath::planning::testing {

inline scenario::RoadSpec Road(int lanes, double length_m, std::vector<map::LineType> lines, std::vector<bool> reversed = {}) {
  scenario::RoadSpec spec;
  spec.num_lanes = lanes;
  spec.lane_width_m = 3.5;
  spec.lines = std::move(lines);
  spec.lane_reversed = reversed.empty() ? std::vector<bool>(static_cast<std::size_t>(lanes), false) : std::move(reversed);
  spec.segments = {{scenario::RoadSegment::Kind::kStraight, length_m, 0.0}};
  return spec;
}

inline scenario::RoadSpec TwoLanes(double length_m) {
  return Road(2, length_m, {map::LineType::kRoadEdge, map::LineType::kDashed, map::LineType::kRoadEdge});
}

}  // namespace autopath::planning::testing
