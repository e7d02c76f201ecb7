#include "map/map_traffic_lights.h"

#include <string_view>

namespace autopath::map {

std::vector<TrafficLight> MapTrafficLights(const RoadMap& map) {
  std::vector<TrafficLight> lights;
  for (const RegulatoryElement& reg : map.regulatory_elements) {
    if (reg.kind != RegulatoryElement::Kind::kTrafficLight || reg.ref_lines.empty() || reg.ref_lines[0].size() < 2) continue;
    TrafficLight l;
    // source_id reads "relation 45222".
    std::string_view id = reg.source_id;
    if (const auto space = id.rfind(' '); space != std::string_view::npos) id.remove_prefix(space + 1);
    l.id = std::string(id);
    l.stop_line = {reg.ref_lines[0].front(), reg.ref_lines[0].back()};
    l.position = 0.5 * (l.stop_line.a + l.stop_line.b);
    for (const std::vector<Vec2>& way : reg.refers) {
      if (way.empty()) continue;
      l.position = 0.5 * (way.front() + way.back());
      break;
    }
    l.plan = kDefaultPlan;
    lights.push_back(l);
  }
  return lights;
}

}  // namespace autopath::map
