// A scenario as the testbed runs it: the road (procedural segments, or a Lanelet2 or CommonRoad map
// file), the start and the goal, the obstacles, the sensor cone, the time limit and the seed. Plain
// data; the strict YAML loader in src/config fills it (and reads CommonRoad files through
// src/commonroad), and the schema is documented in scenarios/README.md.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/moving_obstacle.h"
#include "common/obstacle.h"
#include "common/traffic_light.h"
#include "scenario/goal_region.h"

namespace autopath::scenario {

enum class LineType { kSolid, kDashed, kRoadEdge, kCurb, kVirtual };
const char* ToString(LineType type);

// One piece of the road's reference line: a straight of `length_m`, or an arc of `length_m` along
// the reference line with signed `radius_m` (positive turns left).
struct RoadSegment {
  enum class Kind { kStraight, kArc };
  Kind kind = Kind::kStraight;
  double length_m = 0.0;
  double radius_m = 0.0;
};

// A parking area beside the road: `num_slots` slots side by side, perpendicular to the road,
// starting at `start_s_m` along the reference line on the road's `side`.
struct ParkingArea {
  enum class Side { kRight, kLeft };
  Side side = Side::kRight;
  double start_s_m = 0.0;
  double slot_width_m = 2.7;
  double slot_length_m = 5.5;
  int num_slots = 0;
  std::vector<int> occupied_slots;         // 0-based slot indices with a parked car in them
};

// Procedural road. The reference line starts at `origin` and is the road's right edge; lanes are
// numbered from the right (0) to the left, each `lane_width_m` wide. `lines` holds the
// num_lanes + 1 boundary lines from the right edge to the left edge.
struct RoadSpec {
  Pose2 origin;
  int num_lanes = 2;
  double lane_width_m = 3.5;
  std::vector<LineType> lines;
  std::vector<bool> lane_reversed;          // per lane: true if it is driven against the reference line
  double speed_limit_mps = 13.9;
  std::vector<RoadSegment> segments;
  std::optional<ParkingArea> parking;
};

// How a Lanelet2 map's nodes become the world frame (map/lanelet2_loader.h has the rules): a local
// east-north tangent plane (lat/lon), Autoware's MGRS grid square, or Autoware's local frame (the
// nodes' local_x / local_y as they are).
enum class MapProjection { kTangent, kMgrs, kLocal };
const char* ToString(MapProjection projection);
// Name -> projection, as scenario files and the command line spell them.
const std::map<std::string, MapProjection>& MapProjectionNames();

// A map file: a Lanelet2 OSM map and the frame it is read in (the tangent plane about `origin_lat_deg`,
// `origin_lon_deg` (when absent, the map's first node), or the MGRS square `mgrs_grid` (when absent,
// the map's own), or the local frame), or a CommonRoad scenario's lanelet network (its own local frame;
// commonroad/lanelet_network.h).
struct MapFile {
  enum class Format { kLanelet2, kCommonRoad };
  Format format = Format::kLanelet2;
  std::string path;                         // resolved against the scenario file's folder
  MapProjection projection = MapProjection::kTangent;   // Lanelet2 only, as the three below
  std::optional<double> origin_lat_deg;
  std::optional<double> origin_lon_deg;
  std::optional<std::string> mgrs_grid;
};

// Where the car must get to. The pose and its tolerances are the planners' destination
// (planning::DestinationOf); without a region they are also the test: reached when the rear-axle centre
// is within tolerance_m of the pose, the heading within yaw_tolerance_rad and the speed below
// max_speed_mps. With a region (a CommonRoad goal), the region is the test (goal_region.h) and the pose
// is where the planners aim, a point of it they can reach (commonroad/commonroad_scenario.h says which).
struct Goal {
  Pose2 pose;
  double tolerance_m = 2.0;                 // reached when the rear-axle centre is this close
  double yaw_tolerance_rad = 0.5;
  double max_speed_mps = 1.0;               // and the car is slower than this; the stacks' arrival speed
  std::optional<int> parking_slot;          // the goal is that slot of the parking area
  std::vector<GoalState> region;            // CommonRoad's goal states; empty: the pose test above
};

// Whether a car at rear-axle pose `pose` with forward speed `speed_mps` at `t_s` has reached `goal`
// (see Goal). `rear_axle_to_centre_m` is VehicleParams::rear_axle_to_centre_m().
bool GoalReached(const Goal& goal, const Pose2& pose, double speed_mps, double t_s, double rear_axle_to_centre_m);

struct SensorCone {
  double range_m = 40.0;
  double fov_rad = 2.0;                     // full opening angle
};

// A false detection the scenario scripts (world frame): reported while the sensor cone holds it, from
// `t_s` for `lifetime_s`, as a barrel-like cylinder `size_m` across.
struct ScriptedFalseDetection {
  Vec2 position = Vec2::Zero();
  double t_s = 0.0;
  double lifetime_s = 1.0;
  double size_m = 0.6;
};

// Errors between the world and what the stack is told (issue 16, item 3; perception/upstream_errors.h
// says how each is drawn). All zero: perfect perception and localisation, the paper's simulator.
struct UpstreamErrors {
  double detection_sigma_m = 0.0;           // Gaussian noise on each detection's position, x and y, per tick
  double miss_probability = 0.0;            // per seen obstacle per tick
  double false_rate_hz = 0.0;               // random false detections started per second (Poisson)
  double false_size_m = 0.6;                // their diameter
  double false_lifetime_s = 1.0;
  std::vector<ScriptedFalseDetection> scripted_false_detections;
  double detection_latency_s = 0.0;         // detections reach the stack this late
  double drift_sigma_m = 0.0;               // localisation bias: a random walk, this std after 1 s (per sqrt(s)), x and y

  bool any() const {
    return detection_sigma_m > 0.0 || miss_probability > 0.0 || false_rate_hz > 0.0 ||
           !scripted_false_detections.empty() || detection_latency_s > 0.0 || drift_sigma_m > 0.0;
  }
  // The ranges of the scenario file's keys (scenarios/README.md), each named by its key path below
  // `upstream_errors` ("false_detections.rate_hz"); the scripted detections' are checked where they are read.
  bool IsValid(std::string* error) const;
};

// A traffic light of the scenario (issue 16, item 1; common/traffic_light.h): with `geometry`, a light
// of its own (its pole and stop line in `light`); without, the phase plan and offset of the map's
// light with the same id (sim::World joins them, and refuses an id the map does not have).
struct TrafficLightSpec {
  TrafficLight light;
  bool geometry = true;                     // false: timing only, for the map's light `light.id`
  int line = 0;                             // its line in the scenario file, for that refusal
};

struct Scenario {
  std::string name;                         // the file's stem, e.g. "paper_a"
  std::string source_path;                  // the file it was loaded from
  std::string description;
  std::optional<RoadSpec> road;             // exactly one of road and map is set
  std::optional<MapFile> map;
  Pose2 start;                              // rear-axle pose
  double start_speed_mps = 0.0;
  Goal goal;
  std::vector<Obstacle> obstacles;
  std::vector<MovingObstacle> moving_obstacles;   // pedestrians, cyclists, cars (issue 16, item 2)
  std::vector<TrafficLightSpec> traffic_lights;
  SensorCone sensor;
  UpstreamErrors upstream_errors;
  double time_limit_s = 60.0;
  std::uint64_t seed = 0;
  // What a CommonRoad import could not honour (issue 13, item 4). Moving items are not modelled yet: the
  // dynamic obstacles' ids are kept here so the run says it ran without them (metrics.json
  // `ignored_dynamic_obstacles`, and a line on stderr).
  std::vector<std::string> ignored_dynamic_obstacles;
  std::vector<std::string> notes;           // one line each: printed on stderr, listed in metrics.json
  std::string planning_problem;             // the CommonRoad planning problem's id; "" for others
};

}  // namespace autopath::scenario
