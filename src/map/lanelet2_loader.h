// Lanelet2 maps in their OSM XML format as a RoadMap (issue 4). The caller reads the file; this
// parses its text (pugixml), so the map module does no file I/O.
//
// What is read, and the choices where Lanelet2 leaves room:
// - nodes and the frame (Lanelet2Options::projection; Autoware gives it beside the map, in
//   map_projector_info.yaml). A node may carry lat/lon (attributes; empty or absent counts as none, as
//   in Autoware's test maps), `local_x` / `local_y` tags (metres in Autoware's frame) and an
//   `mgrs_code` tag (the MGRS square its local_x / local_y are in).
//   - tangent (the default): x east, y north on the local tangent plane (LocalProjection) about the
//     given origin, or about the first node. A node without lat/lon is placed from its local_x /
//     local_y in the MGRS square (MgrsGrid: the given mgrs_grid, else the map's first mgrs_code tag).
//   - mgrs: Autoware's MGRS frame, the square mgrs_grid (else the first mgrs_code tag, else the square
//     of the first node with lat/lon): local_x / local_y as they are, lat/lon projected into the square.
//   - local: Autoware's local frame: local_x / local_y as they are, lat/lon ignored (that frame has no
//     known place on the globe); every node needs them.
//   Where a node has both and a square is known (mgrs, or tangent with a square), they must agree:
//   lat/lon projected into the square within 0.05 m of local_x / local_y, and the node's mgrs_code in
//   that square (a map across 100 km squares is refused). Without a square (tangent, no mgrs_grid, no
//   mgrs_code) lat/lon count and local_x / local_y are unchecked.
//   RoadMap::frame records which frame it is.
// - `ele` (metres; 0 where absent, as in Lanelet2) is kept per bound point (Boundary::elevation_m).
//   The map is 2-D: the centrelines, the lattice, collision, road departure, the plant and the
//   renderer ignore it (the MuJoCo road is flat), so a map with slopes is driven as its plan view;
//   slopes' longitudinal effect and the 3-D length of a lane are not modelled.
// - lanelets (relations type=lanelet with left and right bound ways): every lanelet becomes a lane;
//   one_way=no adds a second, inverted lane (for cars the default is one-way, as in Lanelet2's German
//   traffic rules). The left/right bounds are oriented as Lanelet2 does: the right bound is turned to run
//   the same way as the left, and both are turned if the left bound then lies on the right. The
//   centreline is the mean of the two bounds resampled at equal arc-length fractions, then resampled at
//   `step_m` (a `centerline` member, which Lanelet2 can store, is not read). Cars may drive subtype
//   road and highway (participant:vehicle overrides);
// - line types: line_thin/line_thick solid -> solid, dashed -> dashed, solid_dashed/dashed_solid ->
//   dashed with a lane change only from the dashed side; curbstone -> curb; road_border, fence, wall,
//   guard_rail, keepout -> road edge; everything else (virtual, pedestrian markings, ...) and a way
//   without a `type` tag (most bounds of Autoware's maps) -> virtual: a line nobody painted, which
//   never allows a lane change; the road's extent is still its lanes (the lanes' union is the
//   drivable area, drivable_area.h), so an untyped outer bound bounds the road as an edge would;
// - turn_direction (Autoware: left, right, straight) -> Lane::turn_direction; the inverted lane of a
//   two-way lanelet gets the mirror (left <-> right). Nothing reads the side a country drives on:
//   neighbours come from shared ways and their orientation, so left-hand traffic maps load as they are;
// - successors: lane B follows lane A when A's bounds end at the nodes where B's bounds start
//   (Lanelet2's "follows"); neighbours: lanes sharing a bound way, preferring one of the same direction;
// - speed limit: the lanelet's speed_limit tag (km/h) if any, else 50 km/h urban, 100 km/h nonurban,
//   130 km/h highway (Lanelet2's German defaults);
// - multipolygons: subtype parking -> parking lots (no slots: Lanelet2 does not map them), others ->
//   areas; regulatory elements: kind from subtype, ref_line ways (stop lines), refers ways, and the
//   lanes that reference them.
// - other elements (Autoware's <MetaInfo>, OSM's <bounds>) are ignored.
// Errors (InputError naming file, line and element): broken XML, a node without a position in the
// chosen frame, half a lat/lon or local_x/local_y pair, a coordinate or ele that is not a number,
// lat/lon out of range, lat/lon and local_x/local_y that disagree, an MGRS grid or mgrs_code
// GeographicLib cannot read, an origin with a projection other than tangent or an mgrs_grid with
// local, a turn_direction other than left/right/straight, a way that references a missing node, a
// relation that references a missing way or relation, a lanelet without a left or right bound, a
// bound with fewer than two nodes, half an origin (lat without lon or the reverse), no origin and no
// nodes, a speed_limit tag that is not a positive number. Errors about the options (origin,
// mgrs_grid) have line 0 and name the map file.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "map/road_map.h"

namespace autopath::map {

struct Lanelet2Options {
  std::optional<double> origin_lat_deg;     // tangent only
  std::optional<double> origin_lon_deg;
  double step_m = 1.0;       // spacing of the map points along each lane centreline
  MapProjection projection = MapProjection::kTangent;
  std::optional<std::string> mgrs_grid = std::nullopt;   // tangent and mgrs, e.g. "54SUE"
};

// `file_name` is used in error messages only.
RoadMap LoadLanelet2Map(std::string_view osm_xml, const std::string& file_name, const Lanelet2Options& options = {});

}  // namespace autopath::map
