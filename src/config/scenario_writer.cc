#include "config/scenario_writer.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "config/traffic_lights_yaml.h"

namespace autopath::config {
namespace {

void Points(YAML::Emitter& out, const std::vector<Vec2>& points) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Vec2& p : points) out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
  out << YAML::EndSeq;
}

void Interval(YAML::Emitter& out, const char* key, const std::optional<scenario::Interval>& i) {
  if (!i) return;
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << i->lo << i->hi << YAML::EndSeq;
}

void Area(YAML::Emitter& out, const scenario::GoalArea& a) {
  using Shape = scenario::GoalArea::Shape;
  out << YAML::BeginMap;
  switch (a.shape) {
    case Shape::kRectangle:
      out << YAML::Key << "shape" << YAML::Value << "rectangle" << YAML::Key << "x_m" << YAML::Value << a.pose.x_m << YAML::Key
          << "y_m" << YAML::Value << a.pose.y_m << YAML::Key << "yaw_rad" << YAML::Value << a.pose.yaw_rad << YAML::Key
          << "length_m" << YAML::Value << a.length_m << YAML::Key << "width_m" << YAML::Value << a.width_m;
      break;
    case Shape::kCircle:
      out << YAML::Key << "shape" << YAML::Value << "circle" << YAML::Key << "x_m" << YAML::Value << a.pose.x_m << YAML::Key
          << "y_m" << YAML::Value << a.pose.y_m << YAML::Key << "radius_m" << YAML::Value << a.radius_m;
      break;
    case Shape::kPolygon:
      out << YAML::Key << "shape" << YAML::Value << "polygon";
      if (!a.lanelet.empty()) out << YAML::Key << "lanelet" << YAML::Value << YAML::DoubleQuoted << a.lanelet;
      out << YAML::Key << "points" << YAML::Value;
      Points(out, a.points);
      break;
  }
  out << YAML::EndMap;
}

void Item(YAML::Emitter& out, const Obstacle& o) {
  const bool polygon = ShapeOf(o.kind) == ObstacleShape::kPolygon;
  out << (polygon ? YAML::Block : YAML::Flow) << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << o.id << YAML::Key << "kind" << YAML::Value << ToString(o.kind);
  switch (ShapeOf(o.kind)) {
    case ObstacleShape::kPolygon:
      out << YAML::Key << "height_m" << YAML::Value << o.height_m << YAML::Key << "points" << YAML::Value;
      Points(out, ToWorld(o, o.outline));
      break;
    case ObstacleShape::kCylinder:
      out << YAML::Key << "x_m" << YAML::Value << o.pose.x_m << YAML::Key << "y_m" << YAML::Value << o.pose.y_m << YAML::Key
          << "radius_m" << YAML::Value << o.radius_m << YAML::Key << "height_m" << YAML::Value << o.height_m;
      break;
    case ObstacleShape::kBox:
      out << YAML::Key << "x_m" << YAML::Value << o.pose.x_m << YAML::Key << "y_m" << YAML::Value << o.pose.y_m << YAML::Key
          << "yaw_rad" << YAML::Value << o.pose.yaw_rad << YAML::Key << "length_m" << YAML::Value << o.length_m << YAML::Key
          << "width_m" << YAML::Value << o.width_m << YAML::Key << "height_m" << YAML::Value << o.height_m;
      break;
  }
  out << YAML::EndMap;
}

void MovingItem(YAML::Emitter& out, const MovingObstacle& o) {
  out << YAML::BeginMap;
  out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << o.id << YAML::Key << "kind" << YAML::Value << ToString(o.kind);
  if (ShapeOf(o.kind) == ObstacleShape::kCylinder) {
    out << YAML::Key << "radius_m" << YAML::Value << o.radius_m;
  } else {
    out << YAML::Key << "length_m" << YAML::Value << o.length_m << YAML::Key << "width_m" << YAML::Value << o.width_m;
  }
  out << YAML::Key << "height_m" << YAML::Value << o.height_m << YAML::Key << "path" << YAML::Value;
  Points(out, o.waypoints);
  if (o.speed_mps > 0.0) {
    out << YAML::Key << "speed_mps" << YAML::Value << o.speed_mps;
  } else {
    out << YAML::Key << "times_s" << YAML::Value << YAML::Flow << o.times_s;
  }
  out << YAML::Key << "trigger" << YAML::Value << YAML::Flow << YAML::BeginMap;
  if (o.trigger.kind == MovingTrigger::Kind::kTime) {
    out << YAML::Key << "at_s" << YAML::Value << o.trigger.t_s;
  } else {
    out << YAML::Key << "within_m" << YAML::Value << o.trigger.distance_m;
  }
  out << YAML::EndMap << YAML::EndMap;
}

void Strings(YAML::Emitter& out, const char* key, const std::vector<std::string>& v) {
  if (v.empty()) return;
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const std::string& s : v) out << YAML::DoubleQuoted << s;
  out << YAML::EndSeq;
}

void UpstreamErrors(YAML::Emitter& out, const scenario::UpstreamErrors& e) {
  out << YAML::Key << "upstream_errors" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "detection_sigma_m" << YAML::Value << e.detection_sigma_m;
  out << YAML::Key << "miss_probability" << YAML::Value << e.miss_probability;
  out << YAML::Key << "false_detections" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "rate_hz"
      << YAML::Value << e.false_rate_hz << YAML::Key << "size_m" << YAML::Value << e.false_size_m << YAML::Key
      << "lifetime_s" << YAML::Value << e.false_lifetime_s << YAML::EndMap;
  if (!e.scripted_false_detections.empty()) {
    out << YAML::Key << "scripted_false_detections" << YAML::Value << YAML::BeginSeq;
    for (const scenario::ScriptedFalseDetection& f : e.scripted_false_detections) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "x_m" << YAML::Value << f.position.x() << YAML::Key << "y_m"
          << YAML::Value << f.position.y() << YAML::Key << "t_s" << YAML::Value << f.t_s << YAML::Key << "lifetime_s"
          << YAML::Value << f.lifetime_s << YAML::Key << "size_m" << YAML::Value << f.size_m << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::Key << "detection_latency_s" << YAML::Value << e.detection_latency_s;
  out << YAML::Key << "drift_sigma_m" << YAML::Value << e.drift_sigma_m;
  out << YAML::EndMap;
}

}  // namespace

std::string ScenarioToYaml(const scenario::Scenario& s, const std::string& yaml_path, const std::string& header) {
  if (!s.map) throw std::invalid_argument("ScenarioToYaml: only scenarios with a map file are written");
  YAML::Emitter out;
  out.SetDoublePrecision(15);
  out.SetIndent(2);
  if (!header.empty()) out << YAML::Comment(header) << YAML::Newline;
  out << YAML::BeginMap;
  if (!s.description.empty()) out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << s.description;
  if (!s.planning_problem.empty()) out << YAML::Key << "planning_problem" << YAML::Value << YAML::DoubleQuoted << s.planning_problem;

  // Relative to the YAML's folder, so the two can move together; absolute when they share no folder but the root.
  const std::filesystem::path folder = std::filesystem::absolute(yaml_path).lexically_normal().parent_path();
  const std::filesystem::path target = std::filesystem::absolute(s.map->path).lexically_normal();
  const bool share = std::distance(folder.begin(), folder.end()) > 1 && std::distance(target.begin(), target.end()) > 1 &&
                     *std::next(folder.begin()) == *std::next(target.begin());
  const std::string map_path = share ? target.lexically_relative(folder).generic_string() : target.generic_string();
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap;
  const bool commonroad = s.map->format == scenario::MapFile::Format::kCommonRoad;
  out << YAML::Key << (commonroad ? "commonroad" : "lanelet2") << YAML::Value << map_path;
  if (s.map->origin_lat_deg && s.map->origin_lon_deg) {
    out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "lat_deg" << YAML::Value
        << *s.map->origin_lat_deg << YAML::Key << "lon_deg" << YAML::Value << *s.map->origin_lon_deg << YAML::EndMap;
  }
  out << YAML::EndMap;

  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x_m" << YAML::Value << s.start.x_m
      << YAML::Key << "y_m" << YAML::Value << s.start.y_m << YAML::Key << "yaw_rad" << YAML::Value << s.start.yaw_rad << YAML::Key
      << "speed_mps" << YAML::Value << s.start_speed_mps << YAML::EndMap;

  const scenario::Goal& g = s.goal;
  out << YAML::Key << "goal" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "x_m" << YAML::Value << g.pose.x_m << YAML::Key << "y_m" << YAML::Value << g.pose.y_m << YAML::Key << "yaw_rad"
      << YAML::Value << g.pose.yaw_rad << YAML::Key << "tolerance_m" << YAML::Value << g.tolerance_m << YAML::Key
      << "yaw_tolerance_rad" << YAML::Value << g.yaw_tolerance_rad << YAML::Key << "max_speed_mps" << YAML::Value << g.max_speed_mps;
  if (g.parking_slot) out << YAML::Key << "parking_slot" << YAML::Value << *g.parking_slot;
  if (!g.region.empty()) {
    out << YAML::Key << "region" << YAML::Value << YAML::BeginSeq;
    for (const scenario::GoalState& st : g.region) {
      out << YAML::BeginMap;
      if (!st.areas.empty()) {
        out << YAML::Key << "areas" << YAML::Value << YAML::BeginSeq;
        for (const scenario::GoalArea& a : st.areas) Area(out, a);
        out << YAML::EndSeq;
      }
      Interval(out, "orientation_rad", st.orientation_rad);
      Interval(out, "speed_mps", st.speed_mps);
      Interval(out, "time_s", st.time_s);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;

  if (!s.obstacles.empty()) {
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const Obstacle& o : s.obstacles) Item(out, o);
    out << YAML::EndSeq;
  }
  if (!s.moving_obstacles.empty()) {
    out << YAML::Key << "moving_obstacles" << YAML::Value << YAML::BeginSeq;
    for (const MovingObstacle& o : s.moving_obstacles) MovingItem(out, o);
    out << YAML::EndSeq;
  }
  WriteTrafficLights(out, s.traffic_lights);
  out << YAML::Key << "sensor" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "range_m" << YAML::Value
      << s.sensor.range_m << YAML::Key << "fov_rad" << YAML::Value << s.sensor.fov_rad << YAML::EndMap;
  if (s.upstream_errors.any()) UpstreamErrors(out, s.upstream_errors);
  out << YAML::Key << "time_limit_s" << YAML::Value << s.time_limit_s;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  Strings(out, "ignored_dynamic_obstacles", s.ignored_dynamic_obstacles);
  Strings(out, "notes", s.notes);
  out << YAML::EndMap;
  if (!out.good()) throw std::invalid_argument("ScenarioToYaml: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace autopath::config
