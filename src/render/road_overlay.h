// The road as the video draws it, from the road map: asphalt under every car lane and the lane lines
// with their types (solid and dashed white, a yellow line between opposing lanes, road edges white,
// curbs grey, virtual lines not at all), and the parking lots with their slot lines, so a run looks like
// a drive on a road.
#pragma once

#include <vector>

#include "map/road_map.h"
#include "render/overlay.h"
#include "render/render_options.h"

namespace autopath::render {

// One dark region per car lane, between its two boundaries, and one per parking lot, its outline.
std::vector<Region> RoadSurface(const map::RoadMap& map);

// Every lane boundary once: a line two lanes share is drawn by one of them.
std::vector<Polyline> LaneMarkings(const map::RoadMap& map);

// The lines of every parking slot, solid white: its two sides and its far end, open towards the road
// (each slot draws its own sides, so a line two slots share is drawn twice in the same place).
std::vector<Polyline> SlotLines(const map::RoadMap& map);

// The ground rectangle holding every lane boundary, parking lot and area of `map` (empty map: a
// rectangle of 20 m about the origin).
WorldRect MapBounds(const map::RoadMap& map);

}  // namespace autopath::render
