#include "config/traffic_lights_yaml.h"

#include <cmath>
#include <set>

namespace autopath::config {
namespace {

const Range kCoordinate = Range::Closed(-1e6, 1e6);
const Range kPhase = Range::OpenClosed(0.0, 3600.0);

}  // namespace

std::vector<scenario::TrafficLightSpec> ReadTrafficLights(std::vector<YamlMap> entries) {
  std::vector<scenario::TrafficLightSpec> lights;
  std::set<std::string> ids;
  for (YamlMap& m : entries) {
    scenario::TrafficLightSpec spec;
    spec.line = m.line();
    TrafficLight& l = spec.light;
    l.id = m.GetString("id");
    if (l.id.empty()) m.Fail("id", "must not be empty");
    if (!ids.insert(l.id).second) m.Fail("id", "duplicate traffic light id '" + l.id + "'");
    const bool has_pole = m.Has("x_m") || m.Has("y_m");
    if (has_pole != m.Has("stop_line")) {
      m.Fail(has_pole ? "stop_line" : "x_m",
             "a light of the scenario's own needs x_m, y_m and stop_line; a map light's timing needs none of them");
    }
    spec.geometry = has_pole;
    if (spec.geometry) {
      l.position = Vec2(m.GetDouble("x_m", kCoordinate), m.GetDouble("y_m", kCoordinate));
      const auto line = m.GetPairList("stop_line", kCoordinate);
      if (line.size() != 2) m.Fail("stop_line", "must be two points [[x, y], [x, y]], got " + std::to_string(line.size()));
      l.stop_line = {Vec2(line[0][0], line[0][1]), Vec2(line[1][0], line[1][1])};
      if ((l.stop_line.b - l.stop_line.a).norm() < 0.1) m.Fail("stop_line", "its two points must be at least 0.1 m apart");
    }
    if (std::optional<YamlMap> p = m.OptionalChild("phases")) {
      l.plan.red_s = p->GetDouble("red_s", kPhase);
      l.plan.yellow_s = p->GetDouble("yellow_s", kPhase);
      l.plan.green_s = p->GetDouble("green_s", kPhase);
      p->Finish();
    }
    l.offset_s = m.GetDoubleOr("offset_s", 0.0, Range{0.0, l.plan.cycle_s(), false, true});
    m.Finish();
    lights.push_back(spec);
  }
  return lights;
}

void WriteTrafficLights(YAML::Emitter& out, const std::vector<scenario::TrafficLightSpec>& lights) {
  if (lights.empty()) return;
  out << YAML::Key << "traffic_lights" << YAML::Value << YAML::BeginSeq;
  for (const scenario::TrafficLightSpec& spec : lights) {
    const TrafficLight& l = spec.light;
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << l.id;
    if (spec.geometry) {
      out << YAML::Key << "x_m" << YAML::Value << l.position.x() << YAML::Key << "y_m" << YAML::Value << l.position.y();
      out << YAML::Key << "stop_line" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const Vec2& p : {l.stop_line.a, l.stop_line.b}) out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    out << YAML::Key << "phases" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "red_s" << YAML::Value
        << l.plan.red_s << YAML::Key << "yellow_s" << YAML::Value << l.plan.yellow_s << YAML::Key << "green_s"
        << YAML::Value << l.plan.green_s << YAML::EndMap;
    out << YAML::Key << "offset_s" << YAML::Value << l.offset_s << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace autopath::config
