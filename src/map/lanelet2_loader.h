// Lanelet2 maps in their OSM XML format as a RoadMap (issue 4). The caller reads the file; this
// parses its text (pugixml), so the map module does no file I/O.
//
// What is read, and the choices where Lanelet2 leaves room:
// - nodes: lat/lon projected to the local frame (LocalProjection) about the given origin, or about the
//   first node of the file when none is given;
// - lanelets (relations type=lanelet with left and right bound ways): every lanelet becomes a lane;
//   one_way=no adds a second, inverted lane (for cars the default is one-way, as in Lanelet2's German
//   traffic rules). The left/right bounds are oriented as Lanelet2 does: the right bound is turned to run
//   the same way as the left, and both are turned if the left bound then lies on the right. The
//   centreline is the mean of the two bounds resampled at equal arc-length fractions, then resampled at
//   `step_m`. Cars may drive subtype road and highway (participant:vehicle overrides);
// - line types: line_thin/line_thick solid -> solid, dashed -> dashed, solid_dashed/dashed_solid ->
//   dashed with a lane change only from the dashed side; curbstone -> curb; road_border, fence, wall,
//   guard_rail, keepout -> road edge; everything else (virtual, pedestrian markings, ...) -> virtual;
// - successors: lane B follows lane A when A's bounds end at the nodes where B's bounds start
//   (Lanelet2's "follows"); neighbours: lanes sharing a bound way, preferring one of the same direction;
// - speed limit: the lanelet's speed_limit tag (km/h) if any, else 50 km/h urban, 100 km/h nonurban,
//   130 km/h highway (Lanelet2's German defaults);
// - multipolygons: subtype parking -> parking lots (no slots: Lanelet2 does not map them), others ->
//   areas; regulatory elements: kind from subtype, ref_line ways (stop lines), refers ways, and the
//   lanes that reference them.
// Errors (InputError naming file, line and element): broken XML, a node without lat/lon, a way that
// references a missing node, a relation that references a missing way or relation, a lanelet without a
// left or right bound, a bound with fewer than two nodes, half an origin (lat without lon or the
// reverse), no origin and no nodes, a speed_limit tag that is not a positive number.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "map/road_map.h"

namespace autopath::map {

struct Lanelet2Options {
  std::optional<double> origin_lat_deg;
  std::optional<double> origin_lon_deg;
  double step_m = 1.0;       // spacing of the map points along each lane centreline
};

// `file_name` is used in error messages only.
RoadMap LoadLanelet2Map(std::string_view osm_xml, const std::string& file_name, const Lanelet2Options& options = {});

}  // namespace autopath::map
