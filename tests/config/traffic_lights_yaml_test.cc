// The scenario key `traffic_lights` (config/traffic_lights_yaml.h): what it reads, what it refuses (file,
// line and key), and what the writer gives back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "config/scenario_writer.h"
#include "scenario_text.h"

namespace autopath::config {
namespace {

using ::testing::HasSubstr;
using testing::ErrorOf;
using testing::Replace;

const std::string kText = R"(road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 1
  lane_width_m: 3.5
  lines: [road_edge, road_edge]
  speed_limit_mps: 10.0
  segments: [{kind: straight, length_m: 100.0}]
start: {x_m: 5.0, y_m: 1.75}
goal: {x_m: 90.0, y_m: 1.75}
traffic_lights:
  - {id: a, x_m: 54.0, y_m: -2.0, stop_line: [[50.0, 0.0], [50.0, 3.5]], phases: {red_s: 10.0, yellow_s: 3.0, green_s: 15.0}, offset_s: 2.5}
  - {id: "45222", phases: {red_s: 5.0, yellow_s: 4.0, green_s: 5.0}}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 30.0
)";

TEST(TrafficLightsYaml, ReadsALightOfItsOwnAndAMapLightsTiming) {
  const scenario::Scenario s = LoadScenarioFromString(kText, "s.yaml");
  ASSERT_EQ(s.traffic_lights.size(), 2u);
  const scenario::TrafficLightSpec& a = s.traffic_lights[0];
  EXPECT_TRUE(a.geometry);
  EXPECT_EQ(a.line, 11);
  EXPECT_EQ(a.light.position, Vec2(54.0, -2.0));
  EXPECT_EQ(a.light.stop_line.a, Vec2(50.0, 0.0));
  EXPECT_EQ(a.light.stop_line.b, Vec2(50.0, 3.5));
  EXPECT_EQ(a.light.plan.red_s, 10.0);
  EXPECT_EQ(a.light.plan.yellow_s, 3.0);
  EXPECT_EQ(a.light.plan.green_s, 15.0);
  EXPECT_EQ(a.light.offset_s, 2.5);
  const scenario::TrafficLightSpec& m = s.traffic_lights[1];
  EXPECT_FALSE(m.geometry);
  EXPECT_EQ(m.light.id, "45222");
  EXPECT_EQ(m.light.offset_s, 0.0);
}

TEST(TrafficLightsYaml, DefaultsToTheDefaultPlan) {
  const scenario::Scenario s = LoadScenarioFromString(
      Replace(kText, ", phases: {red_s: 10.0, yellow_s: 3.0, green_s: 15.0}, offset_s: 2.5", ""), "s.yaml");
  EXPECT_EQ(s.traffic_lights[0].light.plan.cycle_s(), kDefaultPlan.cycle_s());
  EXPECT_EQ(s.traffic_lights[0].light.plan.yellow_s, 4.0);
}

TEST(TrafficLightsYaml, BadEntriesNameFileLineAndKey) {
  EXPECT_THAT(ErrorOf(Replace(kText, "[[50.0, 0.0], [50.0, 3.5]]", "[[50.0, 0.0], [50.0, 3.5], [50.0, 7.0]]")),
              HasSubstr("s.yaml:11: traffic_lights[0].stop_line: must be two points"));
  EXPECT_THAT(ErrorOf(Replace(kText, "[[50.0, 0.0], [50.0, 3.5]]", "[[50.0, 0.0], [50.0, 0.05]]")),
              HasSubstr("s.yaml:11: traffic_lights[0].stop_line: its two points must be at least 0.1 m apart"));
  EXPECT_THAT(ErrorOf(Replace(kText, ", stop_line: [[50.0, 0.0], [50.0, 3.5]]", "")),
              HasSubstr("s.yaml:11: traffic_lights[0].stop_line: a light of the scenario's own needs x_m, y_m and stop_line"));
  EXPECT_THAT(ErrorOf(Replace(kText, "{id: \"45222\",", "{id: \"45222\", stop_line: [[1, 2], [3, 4]],")),
              HasSubstr("s.yaml:12: traffic_lights[1].x_m:"));
  EXPECT_THAT(ErrorOf(Replace(kText, "red_s: 10.0", "red_s: 0.0")), HasSubstr("s.yaml:11: traffic_lights[0].phases.red_s: must be in (0, 3600]"));
  EXPECT_THAT(ErrorOf(Replace(kText, "offset_s: 2.5", "offset_s: 28.0")), HasSubstr("s.yaml:11: traffic_lights[0].offset_s: must be in [0, 28)"));
  EXPECT_THAT(ErrorOf(Replace(kText, "{id: \"45222\"", "{id: a")), HasSubstr("s.yaml:12: traffic_lights[1].id: duplicate traffic light id 'a'"));
  EXPECT_THAT(ErrorOf(Replace(kText, "offset_s: 2.5}", "offset_s: 2.5, colour: red}")), HasSubstr("s.yaml:11: traffic_lights[0].colour"));
  EXPECT_THAT(ErrorOf(Replace(kText, "{id: a, ", "{")), HasSubstr("s.yaml:11: traffic_lights[0].id"));
}

TEST(TrafficLightsYaml, TheWriterGivesTheSameLightsBack) {
  const std::string map = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  const std::string road = kText.substr(0, kText.find("start:"));
  const scenario::Scenario a = LoadScenarioFromString(Replace(kText, road, "map: {lanelet2: " + map + "}\n"), "s.yaml");
  const scenario::Scenario b = LoadScenarioFromString(ScenarioToYaml(a, "/tmp/written.yaml"), "/tmp/written.yaml");
  ASSERT_EQ(b.traffic_lights.size(), a.traffic_lights.size());
  for (std::size_t i = 0; i < a.traffic_lights.size(); ++i) {
    const TrafficLight &la = a.traffic_lights[i].light, &lb = b.traffic_lights[i].light;
    EXPECT_EQ(b.traffic_lights[i].geometry, a.traffic_lights[i].geometry);
    EXPECT_EQ(lb.id, la.id);
    EXPECT_EQ(lb.position, la.position);
    EXPECT_EQ(lb.stop_line.a, la.stop_line.a);
    EXPECT_EQ(lb.stop_line.b, la.stop_line.b);
    EXPECT_EQ(lb.plan.red_s, la.plan.red_s);
    EXPECT_EQ(lb.plan.yellow_s, la.plan.yellow_s);
    EXPECT_EQ(lb.plan.green_s, la.plan.green_s);
    EXPECT_EQ(lb.offset_s, la.offset_s);
  }
}

}  // namespace
}  // namespace autopath::config
