// The traffic lights of a Lanelet2 map (map/map_traffic_lights.h), on the Karlsruhe example map.
#include "map/map_traffic_lights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "map/lanelet2_loader.h"

namespace autopath::map {
namespace {

RoadMap Karlsruhe() {
  const std::string path = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  Lanelet2Options options;   // the frame of the loader's test and of scenarios/karlsruhe_traffic_light.yaml
  options.origin_lat_deg = 49.0;
  options.origin_lon_deg = 8.4;
  return LoadLanelet2Map(text.str(), path, options);
}

// Each traffic_light element with a ref_line is a light; its stop line meets the centreline of every lane
// that references it, and its pole is at most 25 m from the line.
TEST(MapTrafficLights, EveryTrafficLightElementOfTheKarlsruheMapIsALightAcrossItsLanes) {
  const RoadMap map = Karlsruhe();
  const std::vector<TrafficLight> lights = MapTrafficLights(map);
  int elements = 0;
  for (const RegulatoryElement& reg : map.regulatory_elements) {
    elements += reg.kind == RegulatoryElement::Kind::kTrafficLight && !reg.ref_lines.empty();
  }
  ASSERT_GT(elements, 0);
  ASSERT_EQ(static_cast<int>(lights.size()), elements);
  std::size_t k = 0;
  for (const RegulatoryElement& reg : map.regulatory_elements) {
    if (reg.kind != RegulatoryElement::Kind::kTrafficLight || reg.ref_lines.empty()) continue;
    const TrafficLight& l = lights[k++];
    EXPECT_EQ("relation " + l.id, reg.source_id);
    EXPECT_EQ(l.plan.cycle_s(), kDefaultPlan.cycle_s());
    const double length = (l.stop_line.b - l.stop_line.a).norm();
    EXPECT_GT(length, 1.0) << l.id;
    EXPECT_LT((l.position - 0.5 * (l.stop_line.a + l.stop_line.b)).norm(), 25.0) << l.id;
    for (const int lane : reg.lanes) {
      const Lane& ln = map.lanes[lane];
      // Lanelet2 puts the stop line across its lanelet, most often at its end: the centreline meets it.
      double nearest = 1e9;
      for (int i = 0; i < ln.num_points; ++i) {
        const Vec2 p = map.point(lane, i).pose.position(), d = l.stop_line.b - l.stop_line.a;
        const double t = std::clamp((p - l.stop_line.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (l.stop_line.a + t * d - p).norm());
      }
      EXPECT_LT(nearest, 1.0) << l.id << " " << ln.source_id;
      std::printf("light %s pole (%.1f, %.1f) line (%.1f, %.1f)-(%.1f, %.1f), %s from (%.1f, %.1f) to (%.1f, %.1f)\n", l.id.c_str(),
                  l.position.x(), l.position.y(), l.stop_line.a.x(), l.stop_line.a.y(), l.stop_line.b.x(), l.stop_line.b.y(),
                  ln.source_id.c_str(), map.point(lane, 0).pose.x_m, map.point(lane, 0).pose.y_m,
                  map.point(lane, ln.num_points - 1).pose.x_m, map.point(lane, ln.num_points - 1).pose.y_m);
    }
  }
}

}  // namespace
}  // namespace autopath::map
