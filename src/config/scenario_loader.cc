#include "config/scenario_loader.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>

#include "common/moving_obstacle.h"
#include "common/polygon.h"
#include "common/text_file.h"
#include "commonroad/commonroad_scenario.h"
#include "config/traffic_lights_yaml.h"
#include "config/yaml_reader.h"

namespace autopath::config {
namespace {

using scenario::LineType;

const std::map<std::string, LineType> kLineTypes = {
    {"solid", LineType::kSolid},       {"dashed", LineType::kDashed}, {"road_edge", LineType::kRoadEdge},
    {"curb", LineType::kCurb},         {"virtual", LineType::kVirtual}};

const std::map<std::string, ObstacleKind> kObstacleKinds = {
    {"barrel", ObstacleKind::kBarrel},       {"cone", ObstacleKind::kCone},
    {"barricade", ObstacleKind::kBarricade}, {"sign", ObstacleKind::kSign},
    {"parked_car", ObstacleKind::kParkedCar}, {"pillar", ObstacleKind::kPillar},
    {"polygon", ObstacleKind::kPolygon}};

const Range kCoordinate = Range::Closed(-1e6, 1e6);
const Range kYaw = Range::Closed(-4.0 * M_PI, 4.0 * M_PI);

Pose2 ReadPose(YamlMap& m) {
  return {m.GetDouble("x_m", kCoordinate), m.GetDouble("y_m", kCoordinate), m.GetDoubleOr("yaw_rad", 0.0, kYaw)};
}

scenario::RoadSpec ReadRoad(YamlMap m) {
  scenario::RoadSpec road;
  YamlMap origin = m.Child("origin");
  road.origin = ReadPose(origin);
  origin.Finish();
  road.num_lanes = m.GetInt("lanes", Range::Closed(1, 8));
  road.lane_width_m = m.GetDouble("lane_width_m", Range::Closed(2.5, 6.0));
  road.lines = m.GetEnumList("lines", kLineTypes);
  if (static_cast<int>(road.lines.size()) != road.num_lanes + 1) {
    m.Fail("lines", "must list lanes + 1 = " + std::to_string(road.num_lanes + 1) +
                        " boundary lines from the right edge to the left edge, got " +
                        std::to_string(road.lines.size()));
  }
  road.lane_reversed.assign(road.num_lanes, false);
  if (m.Has("reversed_lanes")) {
    for (int lane : m.GetIntList("reversed_lanes", Range::Closed(0, road.num_lanes - 1))) {
      road.lane_reversed[lane] = true;
    }
  }
  road.speed_limit_mps = m.GetDouble("speed_limit_mps", Range{0.0, 40.0, true, false});
  std::vector<YamlMap> segments = m.ChildList("segments");
  if (segments.empty()) m.Fail("segments", "must hold at least one segment");
  for (YamlMap& s : segments) {
    scenario::RoadSegment seg;
    seg.kind = s.GetEnum("kind", std::map<std::string, scenario::RoadSegment::Kind>{
                                     {"straight", scenario::RoadSegment::Kind::kStraight},
                                     {"arc", scenario::RoadSegment::Kind::kArc}});
    seg.length_m = s.GetDouble("length_m", Range{0.0, 10000.0, true, false});
    if (seg.kind == scenario::RoadSegment::Kind::kArc) {
      seg.radius_m = s.GetDouble("radius_m", Range::Closed(-1e5, 1e5));
      // The innermost lane boundary must keep a radius the car can drive.
      const double width = road.num_lanes * road.lane_width_m;
      if (std::abs(seg.radius_m) < width + 5.0) {
        s.Fail("radius_m", "|radius| must be at least the road width + 5 m = " + std::to_string(width + 5.0));
      }
    }
    s.Finish();
    road.segments.push_back(seg);
  }
  if (std::optional<YamlMap> p = m.OptionalChild("parking")) {
    scenario::ParkingArea area;
    area.side = p->GetEnum("side", std::map<std::string, scenario::ParkingArea::Side>{
                                       {"right", scenario::ParkingArea::Side::kRight},
                                       {"left", scenario::ParkingArea::Side::kLeft}});
    area.start_s_m = p->GetDouble("start_s_m", Range::NonNegative());
    area.slot_width_m = p->GetDoubleOr("slot_width_m", area.slot_width_m, Range::Closed(2.2, 5.0));
    area.slot_length_m = p->GetDoubleOr("slot_length_m", area.slot_length_m, Range::Closed(4.5, 8.0));
    area.num_slots = p->GetInt("slots", Range::Closed(1, 100));
    if (p->Has("occupied")) {
      area.occupied_slots = p->GetIntList("occupied", Range::Closed(0, area.num_slots - 1));
    }
    p->Finish();
    road.parking = area;
  }
  m.Finish();
  return road;
}

scenario::MapFile ReadMapFile(YamlMap m, const std::filesystem::path& folder) {
  scenario::MapFile map;
  if (m.Has("lanelet2") == m.Has("commonroad")) m.Fail("lanelet2", "exactly one of 'lanelet2' and 'commonroad' must be given");
  const char* key = m.Has("lanelet2") ? "lanelet2" : "commonroad";
  if (m.Has("commonroad")) map.format = scenario::MapFile::Format::kCommonRoad;
  const std::string rel = m.GetString(key);
  map.path = (folder / rel).lexically_normal().string();
  if (!std::filesystem::exists(map.path)) m.Fail(key, "map file not found: " + map.path);
  using P = scenario::MapProjection;
  if (map.format == scenario::MapFile::Format::kCommonRoad) {
    for (const char* lanelet2_only : {"origin", "projection", "mgrs_grid"}) {
      if (m.Has(lanelet2_only)) {
        m.Fail(lanelet2_only, std::string("a CommonRoad lanelet network has its own local frame: '") + lanelet2_only +
                                  "' is for Lanelet2 maps");
      }
    }
  }
  map.projection = m.GetEnumOr("projection", P::kTangent, scenario::MapProjectionNames());
  if (std::optional<YamlMap> o = m.OptionalChild("origin")) {
    if (map.projection != P::kTangent) m.Fail("origin", "an origin applies to projection tangent only");
    map.origin_lat_deg = o->GetDouble("lat_deg", Range::Closed(-90.0, 90.0));
    map.origin_lon_deg = o->GetDouble("lon_deg", Range::Closed(-180.0, 180.0));
    o->Finish();
  }
  if (m.Has("mgrs_grid")) {
    if (map.projection == P::kLocal) m.Fail("mgrs_grid", "an MGRS grid does not apply to projection local");
    map.mgrs_grid = m.GetString("mgrs_grid");
    // The shape only (zone, band, square; MGRS has no I or O); GeographicLib checks the rest when the
    // map loads.
    static const std::regex kGrid("[0-9]{1,2}[C-HJ-NP-X][A-HJ-NP-Z]{2}");
    if (!std::regex_match(*map.mgrs_grid, kGrid)) {
      m.Fail("mgrs_grid", "'" + *map.mgrs_grid + "' is not an MGRS 100 km square (zone, latitude band, two letters: e.g. 54SUE)");
    }
  }
  m.Finish();
  return map;
}

std::vector<Vec2> ReadPoints(YamlMap& m, const std::string& key) {
  std::vector<Vec2> points;
  for (const auto& [x, y] : m.GetPairList(key, kCoordinate)) points.emplace_back(x, y);
  return points;
}

const Range kItemSize = Range::Closed(0.02, 30.0);

// An item's size keys into `item` (an Obstacle or a MovingObstacle, its kind set): height_m, and
// radius_m for a cylinder or length_m and width_m for a box, each defaulting to the kind's size.
template <typename Item>
void ReadItemSize(YamlMap& m, Item* item) {
  const ItemSize size = DefaultItemSize(item->kind);
  item->height_m = m.GetDoubleOr("height_m", size.height_m, kItemSize);
  if (ShapeOf(item->kind) == ObstacleShape::kCylinder) {
    item->radius_m = m.GetDoubleOr("radius_m", size.radius_m, kItemSize);
  } else {
    item->length_m = m.GetDoubleOr("length_m", size.length_m, kItemSize);
    item->width_m = m.GetDoubleOr("width_m", size.width_m, kItemSize);
  }
}

Obstacle ReadObstacle(YamlMap& m) {
  const std::string id = m.GetString("id");
  const ObstacleKind kind = m.GetEnum("kind", kObstacleKinds);
  if (kind == ObstacleKind::kPolygon) {
    const std::vector<Vec2> points = ReadPoints(m, "points");
    const double height = m.GetDoubleOr("height_m", DefaultItemSize(kind).height_m, kItemSize);
    m.Finish();   // a pose or a size on a polygon is an unknown key: its points say where it is
    try {
      return MakePolygonObstacle(id, points, height);
    } catch (const std::invalid_argument& e) {
      m.Fail("points", std::string("the polygon ") + e.what());
    }
  }
  Obstacle o;
  o.id = id;
  o.kind = kind;
  o.pose = ReadPose(m);
  ReadItemSize(m, &o);
  m.Finish();  // a radius on a box (or a length on a cylinder) is an unknown key here
  return o;
}

const std::map<std::string, ObstacleKind> kMovingKinds = {
    {"pedestrian", ObstacleKind::kPedestrian}, {"cyclist", ObstacleKind::kCyclist}, {"car", ObstacleKind::kCar}};

// One of `moving_obstacles` (common/moving_obstacle.h; scenarios/README.md has the keys).
MovingObstacle ReadMovingObstacle(YamlMap& m) {
  MovingObstacle o;
  o.id = m.GetString("id");
  o.kind = m.GetEnum("kind", kMovingKinds);
  ReadItemSize(m, &o);
  o.waypoints = ReadPoints(m, "path");
  if (o.waypoints.size() < 2) m.Fail("path", "needs at least two waypoints");
  for (std::size_t i = 1; i < o.waypoints.size(); ++i) {
    if ((o.waypoints[i] - o.waypoints[i - 1]).norm() < 1e-6) m.Fail("path", "waypoint " + std::to_string(i) + " repeats the one before");
  }
  if (m.Has("speed_mps") == m.Has("times_s")) m.Fail("speed_mps", "exactly one of 'speed_mps' and 'times_s' must be given");
  if (m.Has("speed_mps")) {
    o.speed_mps = m.GetDouble("speed_mps", Range{0.0, 40.0, true, false});
  } else {
    o.times_s = m.GetDoubleList("times_s", Range::Closed(0.0, 3600.0));
    if (o.times_s.size() != o.waypoints.size()) {
      m.Fail("times_s", "needs one time per waypoint (" + std::to_string(o.waypoints.size()) + "), got " +
                            std::to_string(o.times_s.size()));
    }
    if (o.times_s[0] != 0.0) m.Fail("times_s", "the first waypoint's time must be 0 (times count from the trigger)");
    for (std::size_t i = 1; i < o.times_s.size(); ++i) {
      if (!(o.times_s[i] > o.times_s[i - 1])) m.Fail("times_s", "must increase strictly");
    }
  }
  if (std::optional<YamlMap> t = m.OptionalChild("trigger")) {
    if (t->Has("at_s") == t->Has("within_m")) t->Fail("at_s", "exactly one of 'at_s' and 'within_m' must be given");
    if (t->Has("at_s")) {
      o.trigger.t_s = t->GetDouble("at_s", Range::Closed(0.0, 3600.0));
    } else {
      o.trigger.kind = MovingTrigger::Kind::kDistance;
      o.trigger.distance_m = t->GetDouble("within_m", Range{0.0, 1000.0, true, true});
    }
    t->Finish();
  }
  m.Finish();
  return o;
}

scenario::GoalArea ReadArea(YamlMap& m) {
  scenario::GoalArea a;
  a.shape = m.GetEnum("shape", std::map<std::string, scenario::GoalArea::Shape>{{"rectangle", scenario::GoalArea::Shape::kRectangle},
                                                                               {"circle", scenario::GoalArea::Shape::kCircle},
                                                                               {"polygon", scenario::GoalArea::Shape::kPolygon}});
  const Range kSize = Range{0.0, 1e4, true, false};
  switch (a.shape) {
    case scenario::GoalArea::Shape::kRectangle:
      a.pose = ReadPose(m);
      a.length_m = m.GetDouble("length_m", kSize);
      a.width_m = m.GetDouble("width_m", kSize);
      break;
    case scenario::GoalArea::Shape::kCircle:
      a.pose = {m.GetDouble("x_m", kCoordinate), m.GetDouble("y_m", kCoordinate), 0.0};
      a.radius_m = m.GetDouble("radius_m", kSize);
      break;
    case scenario::GoalArea::Shape::kPolygon: {
      const std::vector<Vec2> points = ReadPoints(m, "points");
      a.lanelet = m.GetStringOr("lanelet", "");
      try {
        a.points = NormalizedPolygon(points);
      } catch (const std::invalid_argument& e) {
        m.Fail("points", std::string("the polygon ") + e.what());
      }
      break;
    }
  }
  m.Finish();
  return a;
}

scenario::GoalState ReadGoalState(YamlMap& m) {
  scenario::GoalState s;
  if (m.Has("areas")) {
    for (YamlMap& a : m.ChildList("areas")) s.areas.push_back(ReadArea(a));
    if (s.areas.empty()) m.Fail("areas", "must hold at least one area (leave the key out for anywhere)");
  }
  auto interval = [&](const char* key, const Range& range) -> std::optional<scenario::Interval> {
    if (!m.Has(key)) return std::nullopt;
    const auto [lo, hi] = m.GetInterval(key, range);
    return scenario::Interval{lo, hi};
  };
  s.orientation_rad = interval("orientation_rad", kYaw);
  if (s.orientation_rad && s.orientation_rad->hi - s.orientation_rad->lo >= 2.0 * M_PI) {
    m.Fail("orientation_rad", "must span less than a whole turn");
  }
  s.speed_mps = interval("speed_mps", Range::Closed(0.0, 40.0));
  s.time_s = interval("time_s", Range::Closed(0.0, 3600.0));
  m.Finish();
  return s;
}

scenario::UpstreamErrors ReadUpstreamErrors(YamlMap m) {
  scenario::UpstreamErrors e;
  e.detection_sigma_m = m.GetDoubleOr("detection_sigma_m", 0.0);
  e.miss_probability = m.GetDoubleOr("miss_probability", 0.0);
  if (std::optional<YamlMap> f = m.OptionalChild("false_detections")) {
    e.false_rate_hz = f->GetDouble("rate_hz");
    e.false_size_m = f->GetDoubleOr("size_m", e.false_size_m);
    e.false_lifetime_s = f->GetDoubleOr("lifetime_s", e.false_lifetime_s);
    f->Finish();
  }
  if (m.Has("scripted_false_detections")) {
    for (YamlMap& f : m.ChildList("scripted_false_detections")) {
      scenario::ScriptedFalseDetection d;
      d.position = Vec2(f.GetDouble("x_m"), f.GetDouble("y_m"));
      d.t_s = f.GetDouble("t_s", Range::Closed(0.0, 3600.0));
      d.lifetime_s = f.GetDoubleOr("lifetime_s", d.lifetime_s, Range{0.0, 3600.0, true, false});
      d.size_m = f.GetDoubleOr("size_m", d.size_m, Range{0.0, 10.0, true, false});
      f.Finish();
      e.scripted_false_detections.push_back(d);
    }
  }
  e.detection_latency_s = m.GetDoubleOr("detection_latency_s", 0.0);
  e.drift_sigma_m = m.GetDoubleOr("drift_sigma_m", 0.0);
  m.Finish();
  CheckValid(e, m);
  return e;
}

}  // namespace

bool IsCommonRoadFile(const std::string& path) { return std::filesystem::path(path).extension() == ".xml"; }

scenario::Scenario LoadScenarioFromString(const std::string& text, const std::string& file_label) {
  YamlMap root = YamlMap::LoadString(text, file_label);
  const std::filesystem::path file(file_label);
  scenario::Scenario s;
  s.name = file.stem().string();
  s.source_path = file_label;
  s.description = root.GetStringOr("description", "");

  if (root.Has("road") == root.Has("map")) root.Fail("road", "exactly one of 'road' and 'map' must be given");
  if (root.Has("road")) s.road = ReadRoad(root.Child("road"));
  if (root.Has("map")) s.map = ReadMapFile(root.Child("map"), file.parent_path());

  YamlMap start = root.Child("start");
  s.start = ReadPose(start);
  s.start_speed_mps = start.GetDoubleOr("speed_mps", 0.0, Range::Closed(0.0, 40.0));
  start.Finish();

  YamlMap goal = root.Child("goal");
  s.goal.pose = ReadPose(goal);
  s.goal.tolerance_m = goal.GetDoubleOr("tolerance_m", s.goal.tolerance_m, Range{0.0, 50.0, true, false});
  s.goal.yaw_tolerance_rad = goal.GetDoubleOr("yaw_tolerance_rad", s.goal.yaw_tolerance_rad, Range{0.0, M_PI, true, false});
  s.goal.max_speed_mps = goal.GetDoubleOr("max_speed_mps", s.goal.max_speed_mps, Range{0.0, 40.0, true, false});
  if (goal.Has("parking_slot")) {
    const int slot = goal.GetInt("parking_slot", Range::NonNegative());
    if (!s.road || !s.road->parking) goal.Fail("parking_slot", "the road has no parking area");
    const scenario::ParkingArea& area = *s.road->parking;
    if (slot >= area.num_slots) {
      goal.Fail("parking_slot", "must be < slots = " + std::to_string(area.num_slots));
    }
    for (int occupied : area.occupied_slots) {
      if (occupied == slot) goal.Fail("parking_slot", "slot " + std::to_string(slot) + " is occupied");
    }
    s.goal.parking_slot = slot;
  }
  if (goal.Has("region")) {
    if (s.goal.parking_slot) goal.Fail("region", "a goal is a parking slot or a region, not both");
    for (YamlMap& state : goal.ChildList("region")) s.goal.region.push_back(ReadGoalState(state));
    if (s.goal.region.empty()) goal.Fail("region", "must hold at least one goal state");
  }
  goal.Finish();

  std::set<std::string> ids;
  if (root.Has("obstacles")) {
    for (YamlMap& m : root.ChildList("obstacles")) {
      Obstacle o = ReadObstacle(m);
      if (!ids.insert(o.id).second) m.Fail("id", "duplicate obstacle id '" + o.id + "'");
      s.obstacles.push_back(o);
    }
  }
  if (root.Has("moving_obstacles")) {
    for (YamlMap& m : root.ChildList("moving_obstacles")) {
      MovingObstacle o = ReadMovingObstacle(m);
      if (!ids.insert(o.id).second) m.Fail("id", "duplicate obstacle id '" + o.id + "'");
      s.moving_obstacles.push_back(o);
    }
  }

  if (root.Has("traffic_lights")) s.traffic_lights = ReadTrafficLights(root.ChildList("traffic_lights"));

  YamlMap sensor = root.Child("sensor");
  s.sensor.range_m = sensor.GetDouble("range_m", Range{0.0, 300.0, true, false});
  s.sensor.fov_rad = sensor.GetDouble("fov_rad", Range{0.0, 2.0 * M_PI, true, false});
  sensor.Finish();
  if (root.Has("upstream_errors")) s.upstream_errors = ReadUpstreamErrors(root.Child("upstream_errors"));

  s.time_limit_s = root.GetDouble("time_limit_s", Range{0.0, 3600.0, true, false});
  s.seed = root.GetUint64Or("seed", 0);
  if (root.Has("ignored_dynamic_obstacles")) s.ignored_dynamic_obstacles = root.GetStringList("ignored_dynamic_obstacles");
  if (root.Has("notes")) s.notes = root.GetStringList("notes");
  s.planning_problem = root.GetStringOr("planning_problem", "");
  root.Finish();
  return s;
}

scenario::Scenario LoadScenario(const std::string& path, const ScenarioOptions& options) {
  if (IsCommonRoadFile(path)) {
    commonroad::ScenarioOptions cr;
    cr.planning_problem = options.planning_problem;
    return commonroad::LoadCommonRoadScenario(ReadTextFile(path), path, cr);
  }
  if (options.planning_problem) {
    throw InputError(path, 0, "--planning-problem", "applies to CommonRoad scenario files (.xml) only");
  }
  return LoadScenarioFromString(ReadTextFile(path), path);
}

}  // namespace autopath::config
