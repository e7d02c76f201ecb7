// A CommonRoad scenario's lanelet network as a RoadMap (issue 13, item 4). Parses text; no file I/O.
//
// What is read, and the choices where CommonRoad leaves room:
// - Lanelets: every one becomes a lane ("lanelet ID") whose centreline is the mean of its left and right
//   bounds point by point (CommonRoad requires equal point counts and computes its centre vertices so),
//   resampled at `step_m`. Successors are the <successor> references plus the lanelets that name this
//   one as their <predecessor>; neighbours are <adjacentLeft>/<adjacentRight> with their drivingDir.
// - Which lanes a car may drive: those with a userOneWay naming vehicle, car, taxi or priorityVehicle;
//   without userOneWay, those with a laneletType other than sidewalk, crosswalk, bicycleLane, busLane,
//   busStop and shoulder (or none). A lanelet cars may drive both ways (userBidirectional naming one of
//   them) is refused: its second, inverted lane is not built (an error at its line).
// - Line types: a bound with no adjacent lanelet on its side is the network's edge, a road edge; between
//   neighbours, solid and broad_solid are solid lines (no lane change), dashed and broad_dashed dashed
//   ones, unknown (a marking of unknown kind) is drawn dashed, and no_marking or no <lineMarking> is a
//   virtual line. A lane change is allowed across every line but a solid one, towards a neighbour of
//   the same direction.
// - Speed limit: a 2018b lanelet's <speedLimit> (m/s); in 2020a the lowest max-speed sign (German and
//   Zamunda 274, US R2-1, Russian 3.24; CommonRoad writes their values in m/s) among the lanelet's
//   trafficSignRefs; else, as the Lanelet2 loader, 130 km/h for highway and interstate lanelets,
//   100 km/h for country ones and 50 km/h for the rest.
// - Regulatory elements (kept for later use, as the Lanelet2 loader keeps its own): each traffic sign
//   (speed_limit when all its elements are max-speed signs, else traffic_sign; the subtype lists its
//   sign ids), each traffic light, and each stop line, which joins the sign or light it references or is
//   an element of its own; with the lanes that reference them. Intersections are checked (their
//   lanelets must exist) and not kept: the successors already carry the topology.
// Errors (InputError at the element's line): those of commonroad_file.h, a duplicate or missing
// lanelet id, a reference to a lanelet, sign or light that does not exist, bounds with fewer than two
// points or unequal point counts, a lanelet of zero length, a line marking or lanelet type the version
// does not define, a bidirectional lanelet for cars, a speed limit that is not positive.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "commonroad/commonroad_file.h"
#include "map/road_map.h"

namespace autopath::commonroad {

struct LaneletNetworkOptions {
  double step_m = 1.0;                 // spacing of the map points along each lane centreline
};

struct LaneletNetwork {
  map::RoadMap map;
  std::map<long long, int> lane_of;    // lanelet id -> index into map.lanes
};

LaneletNetwork ReadLaneletNetwork(const CommonRoadFile& file, const LaneletNetworkOptions& options = {});

// The same from the text of a file; `file_name` names it in errors.
map::RoadMap LoadLaneletNetwork(std::string_view xml, const std::string& file_name, const LaneletNetworkOptions& options = {});

// The outline of `lane` (its left bound, then its right bound backwards), as CommonRoad's
// Lanelet.convert_to_polygon.
std::vector<Vec2> LaneOutline(const map::Lane& lane);

}  // namespace autopath::commonroad
