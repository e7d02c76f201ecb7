// The road as the video draws it, from the road map: asphalt under every car lane and the lane lines
// with their types (solid and dashed white, a yellow line between opposing lanes, road edges white,
// curbs grey, virtual lines not at all), so a run looks like a drive on a road.
#pragma once

#include <vector>

#include "map/road_map.h"
#include "render/overlay.h"
#include "render/render_options.h"

namespace autopath::render {

// One dark region per car lane, between its two boundaries.
std::vector<Region> RoadSurface(const map::RoadMap& map);

// Every lane boundary once: a line two lanes share is drawn by one of them.
std::vector<Polyline> LaneMarkings(const map::RoadMap& map);

// The ground rectangle holding every lane boundary, parking lot and area of `map` (empty map: a
// rectangle of 20 m about the origin).
WorldRect MapBounds(const map::RoadMap& map);

}  // namespace autopath::render
