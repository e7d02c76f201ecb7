// The road map every planner reads: lanes as centreline poses about one map step apart, their
// boundaries with line types, neighbours and successors, parking areas with slots, other areas, and
// regulatory elements (traffic lights, stop lines, right of way) kept for later use. One model for both
// sources: the procedural roads of the scenario files (procedural_map.h) and Lanelet2 OSM maps
// (lanelet2_loader.h). Plain data, world frame, SI units; the map points are the lattice's nodes
// (paper section III-A: "precomputed map points, which lie along lane centrelines").
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/vehicle_params.h"
#include "scenario/scenario.h"

namespace autopath::map {

using LineType = scenario::LineType;

// A lane's left or right boundary, stored in the lane's driving direction.
struct Boundary {
  std::string source_id;               // e.g. "way 44574" or "line 1"
  LineType type = LineType::kSolid;
  // Whether the rules let a car in this lane cross this line into the neighbour (dashed lines; for
  // Lanelet2's solid_dashed / dashed_solid only from the dashed side).
  bool lane_change_allowed = false;
  std::vector<Vec2> points;
  // Height of each point [m] (Lanelet2's `ele` tag, 0 where a node has none; procedural roads: empty).
  // Kept as the map gives it; the testbed's world is flat and nothing else reads it (see
  // lanelet2_loader.h).
  std::vector<double> elevation_m;
};

// Autoware's `turn_direction` tag of a lanelet at a junction (kNone: untagged).
enum class TurnDirection { kNone, kStraight, kLeft, kRight };
const char* ToString(TurnDirection turn);

// One map point: a lattice node on a lane centreline.
struct MapPoint {
  Pose2 pose;                          // yaw along the driving direction
  double s_m = 0.0;                    // arc length from the lane's start
  double curvature_1pm = 0.0;          // signed, positive turning left
  int lane = -1;                       // index into RoadMap::lanes
  int index_in_lane = 0;
};

// The lane beside this one on one side (in the driving direction of this lane), or none.
struct Neighbour {
  int lane = -1;                       // -1: no lane shares this boundary
  bool same_direction = false;
};

struct Lane {
  std::string source_id;               // e.g. "lanelet 42440", "lanelet 42973 (inverted)", "lane 1"
  std::string subtype = "road";        // Lanelet2 subtype (road, highway, bicycle_lane, crosswalk, ...)
  bool inverted = false;               // the second direction of a two-way Lanelet2 lanelet
  bool car_allowed = true;             // whether a car may drive it (the lattice uses only these)
  double speed_limit_mps = 13.9;
  TurnDirection turn_direction = TurnDirection::kNone;
  double length_m = 0.0;
  int first_point = 0;                 // this lane's points are RoadMap::points[first_point, + num_points)
  int num_points = 0;                  // the first is at s = 0, the last at s = length_m
  Boundary left;
  Boundary right;
  Neighbour left_neighbour;
  Neighbour right_neighbour;
  std::vector<int> successors;         // lanes whose start is this lane's end
  std::vector<int> predecessors;
  std::vector<int> regulatory_elements;  // indices into RoadMap::regulatory_elements

  int last_point() const { return first_point + num_points - 1; }
};

struct ParkingSlot {
  Pose2 pose;                          // slot centre; yaw points into the slot, away from the road
  double length_m = 5.5;
  double width_m = 2.7;
  bool occupied = false;
};

// The rear-axle pose of `vehicle` parked nose in, aligned with `slot`, its footprint centred along the
// slot and `left_m` to the left of the slot's centre line (looking into the slot).
inline Pose2 ParkedPose(const ParkingSlot& slot, const VehicleParams& vehicle, double left_m = 0.0) {
  const Vec2 p = slot.pose.Transform(-vehicle.rear_axle_to_centre_m(), left_m);
  return {p.x(), p.y(), slot.pose.yaw_rad};
}

// Whether `p` lies in `slot`'s rectangle (its lines included).
inline bool InSlot(const ParkingSlot& slot, const Vec2& p) {
  const Vec2 d = p - slot.pose.position();
  const Vec2 h = slot.pose.heading();
  return std::abs(d.dot(h)) <= 0.5 * slot.length_m && std::abs(h.x() * d.y() - h.y() * d.x()) <= 0.5 * slot.width_m;
}

// A parking goal (scenario::Goal::parking_slot) is reached only with the car parked in its slot:
// the footprint (common/footprint.h) inside the slot's lines and the heading within
// kParkedHeadingToleranceRad of the slot's, nose in (the runner adds this to the goal's own test).
// Choice where the paper is silent: 5 degrees. What a driver checks is that the car is inside its
// lines with room to open the doors beside its neighbours; a Bolt centred in a 2.7 m slot at 5 degrees
// still keeps 0.28 m to each line at its corners (0.7 m to a 1.85 m neighbour's body, a door's opening
// to step out), and a car parked a few degrees askew is not one a driver straightens up. Tighter
// would judge the corridor MPC rather than the parking: it ends the in-car course's turn-in 3 to 4
// degrees askew (corridor/corridor.h, the park band).
constexpr double kParkedHeadingToleranceRad = 5.0 * M_PI / 180.0;

// Whether `vehicle` at rear-axle pose `pose` is parked in `slot` (see above).
bool ParkedIn(const ParkingSlot& slot, const VehicleParams& vehicle, const Pose2& pose);

struct ParkingLot {
  std::string source_id;
  std::vector<Vec2> outline;           // closed polygon, counter-clockwise, last point != first
  std::vector<ParkingSlot> slots;
};

// Any other area of a Lanelet2 map (walkway, keepout, vegetation, ...).
struct Area {
  std::string source_id;
  std::string subtype;
  std::vector<Vec2> outline;
};

struct RegulatoryElement {
  enum class Kind { kTrafficLight, kRightOfWay, kTrafficSign, kSpeedLimit, kAllWayStop, kOther };
  std::string source_id;
  Kind kind = Kind::kOther;
  std::string subtype;
  std::vector<std::vector<Vec2>> ref_lines;   // the stop lines (Lanelet2 keeps them as ref_line members)
  std::vector<std::vector<Vec2>> refers;      // the lights or signs
  std::vector<int> lanes;                     // lanes that reference it
};

// A WGS84 position.
struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

using MapProjection = scenario::MapProjection;

// Where a Lanelet2 map's frame lies on the globe (lanelet2_loader.h).
struct MapFrame {
  MapProjection projection = MapProjection::kTangent;
  GeoOrigin tangent_origin;            // kTangent: x east, y north, metres, about this point
  // kMgrs: the square the frame is (e.g. "54SUE"); kTangent: the square the nodes' local_x / local_y
  // were read in, if the map has any; kLocal: empty (the frame has no known place on the globe).
  std::string mgrs_grid;
};

struct RoadMap {
  std::optional<MapFrame> frame;         // none for procedural maps
  std::vector<Lane> lanes;
  std::vector<MapPoint> points;
  std::vector<ParkingLot> parking_lots;
  std::vector<Area> areas;
  std::vector<RegulatoryElement> regulatory_elements;

  const MapPoint& point(int lane, int index_in_lane) const {
    return points[lanes[lane].first_point + index_in_lane];
  }
};

// Appends a lane whose centreline is `centre` (in driving direction, at least two distinct points) to
// `map`: resamples it at about `step_m` and fills the lane's points, s, yaw and curvature. `lane`
// carries everything else (ids, boundaries, limits); its point range and length are set here.
// Returns the new lane's index.
int AddLane(RoadMap& map, Lane lane, const std::vector<Vec2>& centre, double step_m);

// As AddLane, with the centreline already sampled: poses and curvatures given per point.
int AddSampledLane(RoadMap& map, Lane lane, const std::vector<Pose2>& poses,
                   const std::vector<double>& curvature_1pm);

// Poses along `points` (yaw from central differences, one-sided at the ends) and their curvatures (the
// change of yaw per metre of the points' mean spacing `spacing_m`), as AddLane computes them.
void HeadingsAndCurvatures(const std::vector<Vec2>& points, double spacing_m, std::vector<Pose2>* poses,
                           std::vector<double>* curvature_1pm);

// Fills predecessors from successors (each lane's successors must be set).
void LinkPredecessors(RoadMap& map);

// The parked cars of the map's occupied slots (issue 16, item 0): one parked_car box of the default
// size (4.5 x 1.85 m, common/moving_obstacle.h) per occupied slot, centred in it and aligned with it,
// with the id "<lot source_id>_slot_<index>". The world adds them to a scenario's obstacles
// (sim/world.h), so the MuJoCo scene, perception, the collision checks and the video all hold them.
std::vector<Obstacle> ParkedCars(const RoadMap& map);

}  // namespace autopath::map
