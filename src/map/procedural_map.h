// The procedural roads of the scenario files as a RoadMap. The reference line starts at the spec's
// origin and is the road's right edge; it is a chain of straights and arcs (signed radius, positive
// left). Lane i (from the right, 0-based) has its centre (i + 0.5) lane widths left of the reference
// line; line j of `lines` is j lane widths left of it. A reversed lane is driven against the reference
// line, so its points, its left/right boundaries and its neighbours are mirrored. Lane changes are
// allowed across a dashed line between two lanes of the same direction. The parking area's slots are
// perpendicular to the road, beside its right or left edge, starting at `start_s_m` along the
// reference line.
#pragma once

#include "map/road_map.h"
#include "scenario/scenario.h"

namespace autopath::map {

struct ProceduralMapOptions {
  double step_m = 1.0;   // spacing of the map points along each lane centreline
};

// Throws InputError (no file; key "road.<field>") when the spec is inconsistent: lines or
// lane_reversed of the wrong size, no segments, a non-positive length, an arc radius inside the road,
// a parking area that runs past the road's end.
RoadMap BuildProceduralMap(const scenario::RoadSpec& spec, const ProceduralMapOptions& options = {});

}  // namespace autopath::map
