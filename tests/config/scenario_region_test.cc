// The YAML schema's additions for CommonRoad scenarios (issue 13, item 4): polygon and pillar items, a
// CommonRoad map file, a goal region, the import's marks; and `autopath import`'s writer, whose YAML
// loads back to the scenario it came from.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/input_error.h"
#include "common/vehicle_params.h"
#include "config/scenario_loader.h"
#include "config/scenario_writer.h"
#include "scenario_text.h"

namespace autopath::config {
namespace {

using ::testing::HasSubstr;

const std::string kData = std::string(AUTOPATH_SOURCE_DIR) + "/tests/data/commonroad/";
const std::string kShared = std::string(AUTOPATH_SHARED_DIR) + "/commonroad/";

// Written as if it lay in tests/data/commonroad/: its map is the 2018b sample beside it.
const std::string kRegion = R"(description: a region goal
planning_problem: "100"
map: {commonroad: autopath_2018b.xml}
start: {x_m: 8.6, y_m: 0.0, speed_mps: 5.0}
goal:
  x_m: 94.0
  y_m: 0.0
  tolerance_m: 1.0
  region:
    - areas:
        - {shape: rectangle, x_m: 95.0, y_m: 0.0, length_m: 10.0, width_m: 3.0}
        - {shape: circle, x_m: 50.0, y_m: 3.5, radius_m: 2.0}
        - {shape: polygon, lanelet: "4", points: [[60, 5.25], [60, 1.75], [120, 1.75], [120, 5.25]]}
      orientation_rad: [-0.3, 0.3]
      speed_mps: [0.0, 2.0]
      time_s: [0.0, 40.0]
    - {time_s: [50, 60]}
obstacles:
  - {id: p, kind: pillar, x_m: 20.0, y_m: 7.5, radius_m: 0.5}
  - id: wall
    kind: polygon
    height_m: 2.0
    points: [[10, -3], [50, -3], [50, -4], [20, -4], [20, -8], [10, -8], [10, -3]]
sensor: {range_m: 150.0, fov_rad: 2.0}
time_limit_s: 40
ignored_dynamic_obstacles: ["13"]
notes: ["dynamic obstacles 13 are ignored"]
)";

std::string ErrorOf(const std::string& text) { return testing::ErrorOf(text, kData + "s.yaml"); }
using testing::Replace;

TEST(ScenarioRegion, ReadsPolygonsPillarsARegionAndTheImportsMarks) {
  const scenario::Scenario s = LoadScenarioFromString(kRegion, kData + "s.yaml");
  ASSERT_TRUE(s.map.has_value());
  EXPECT_EQ(s.map->format, scenario::MapFile::Format::kCommonRoad);
  EXPECT_EQ(s.map->path, kData + "autopath_2018b.xml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].kind, ObstacleKind::kPillar);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius_m, 0.5);
  const Obstacle& wall = s.obstacles[1];
  EXPECT_EQ(wall.kind, ObstacleKind::kPolygon);
  EXPECT_EQ(wall.outline.size(), 6u);
  EXPECT_EQ(wall.pieces.size(), 2u);
  EXPECT_DOUBLE_EQ(wall.height_m, 2.0);
  ASSERT_EQ(s.goal.region.size(), 2u);
  const scenario::GoalState& g = s.goal.region[0];
  ASSERT_EQ(g.areas.size(), 3u);
  EXPECT_EQ(g.areas[2].lanelet, "4");
  EXPECT_TRUE(g.areas[1].Contains({51.0, 4.0}));
  EXPECT_DOUBLE_EQ(g.orientation_rad->hi, 0.3);
  EXPECT_DOUBLE_EQ(g.speed_mps->hi, 2.0);
  EXPECT_FALSE(s.goal.region[1].speed_mps);
  EXPECT_EQ(s.planning_problem, "100");
  ASSERT_EQ(s.ignored_dynamic_obstacles.size(), 1u);
  EXPECT_EQ(s.notes.size(), 1u);
  // Reached as CommonRoad defines it: the car's centre in an area, its heading and speed in range.
  const double d = VehicleParams{}.rear_axle_to_centre_m();
  EXPECT_TRUE(scenario::GoalReached(s.goal, {94.0 - d, 0.5, 0.1}, 1.0, 10.0, d));
  EXPECT_FALSE(scenario::GoalReached(s.goal, {94.0 - d, 0.5, 0.4}, 1.0, 10.0, d));   // heading
  EXPECT_FALSE(scenario::GoalReached(s.goal, {94.0 - d, 0.5, 0.1}, 3.0, 10.0, d));   // speed
  EXPECT_FALSE(scenario::GoalReached(s.goal, {94.0 - d, 0.5, 0.1}, 1.0, 45.0, d));   // time
  EXPECT_TRUE(scenario::GoalReached(s.goal, {0.0, 0.0, 3.0}, 9.0, 55.0, d));          // the second state: anywhere at 50-60 s
  EXPECT_FALSE(scenario::GoalReached(s.goal, {99.5, 0.0, 0.0}, 1.0, 10.0, d));        // the rear axle in it, the centre not
}

TEST(ScenarioRegion, BadInputsNameFileLineAndKey) {
  EXPECT_THAT(ErrorOf(Replace(kRegion, "[10, -8], [10, -3]]", "[10, -8], [60, -1]]")),
              HasSubstr("s.yaml:23: obstacles[1].points: the polygon is not a simple polygon"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "height_m: 2.0\n    points", "x_m: 3.0\n    points")),
              HasSubstr("s.yaml:22: obstacles[1].x_m: unknown key"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "speed_mps: [0.0, 2.0]", "speed_mps: [2.0, 0.0]")),
              HasSubstr("s.yaml:15: goal.region[0].speed_mps: expected lo <= hi, got [2, 0]"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "shape: circle", "shape: blob")), HasSubstr("goal.region[0].areas[1].shape: must be one of"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "[[60, 5.25], [60, 1.75]", "[[60, 5.25, 1], [60, 1.75]")),
              HasSubstr("goal.region[0].areas[2].points[0]: expected a pair [a, b] of numbers"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "map: {commonroad: autopath_2018b.xml}", "map: {commonroad: autopath_2018b.xml, origin: {lat_deg: 1, lon_deg: 2}}")),
              HasSubstr("map.origin: a CommonRoad lanelet network has its own local frame"));
  EXPECT_THAT(ErrorOf(Replace(kRegion, "map: {commonroad: autopath_2018b.xml}", "map: {commonroad: a.xml, lanelet2: b.osm}")),
              HasSubstr("exactly one of 'lanelet2' and 'commonroad'"));
  try {
    ScenarioOptions options;
    options.planning_problem = "100";
    LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/paper_a.yaml", options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--planning-problem");
  }
}

// Import's round trip: the CommonRoad file's scenario, written as YAML and read back, is the same scenario.
void ExpectRoundTrip(const std::string& xml, const std::string& problem) {
  ScenarioOptions options;
  options.planning_problem = problem;
  const scenario::Scenario a = LoadScenario(xml, options);
  const std::string yaml_path = kData + "roundtrip.yaml";   // never written: it names the folder paths are relative to
  const std::string text = ScenarioToYaml(a, yaml_path, "imported");
  const scenario::Scenario b = LoadScenarioFromString(text, yaml_path);
  EXPECT_EQ(b.description, a.description);
  EXPECT_EQ(b.planning_problem, a.planning_problem);
  ASSERT_TRUE(b.map && a.map);
  EXPECT_EQ(std::filesystem::weakly_canonical(b.map->path), std::filesystem::weakly_canonical(a.map->path));
  EXPECT_EQ(b.map->format, scenario::MapFile::Format::kCommonRoad);
  EXPECT_NEAR(b.start.x_m, a.start.x_m, 1e-12);
  EXPECT_NEAR(b.start.yaw_rad, a.start.yaw_rad, 1e-12);
  EXPECT_EQ(b.start_speed_mps, a.start_speed_mps);
  EXPECT_NEAR(b.goal.pose.x_m, a.goal.pose.x_m, 1e-12);
  EXPECT_EQ(b.goal.tolerance_m, a.goal.tolerance_m);
  EXPECT_EQ(b.goal.max_speed_mps, a.goal.max_speed_mps);
  ASSERT_EQ(b.goal.region.size(), a.goal.region.size());
  for (std::size_t i = 0; i < a.goal.region.size(); ++i) {
    const scenario::GoalState &ga = a.goal.region[i], &gb = b.goal.region[i];
    ASSERT_EQ(gb.areas.size(), ga.areas.size());
    for (std::size_t k = 0; k < ga.areas.size(); ++k) {
      EXPECT_EQ(gb.areas[k].shape, ga.areas[k].shape);
      EXPECT_EQ(gb.areas[k].lanelet, ga.areas[k].lanelet);
      EXPECT_EQ(gb.areas[k].points.size(), ga.areas[k].points.size());
      EXPECT_NEAR(gb.areas[k].Reach(), ga.areas[k].Reach(), 1e-9);
      EXPECT_NEAR((gb.areas[k].Centre() - ga.areas[k].Centre()).norm(), 0.0, 1e-9);
    }
    EXPECT_EQ(gb.time_s.has_value(), ga.time_s.has_value());
    if (ga.time_s) {
      EXPECT_NEAR(gb.time_s->hi, ga.time_s->hi, 1e-12);
    }
    EXPECT_EQ(gb.orientation_rad.has_value(), ga.orientation_rad.has_value());
    EXPECT_EQ(gb.speed_mps.has_value(), ga.speed_mps.has_value());
  }
  ASSERT_EQ(b.obstacles.size(), a.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle &oa = a.obstacles[i], &ob = b.obstacles[i];
    EXPECT_EQ(ob.id, oa.id);
    EXPECT_EQ(ob.kind, oa.kind);
    EXPECT_NEAR(ob.pose.x_m, oa.pose.x_m, 1e-9);
    EXPECT_NEAR(ob.pose.y_m, oa.pose.y_m, 1e-9);
    EXPECT_NEAR(ob.length_m, oa.length_m, 1e-9);
    EXPECT_EQ(ob.outline.size(), oa.outline.size());
    EXPECT_EQ(ob.pieces.size(), oa.pieces.size());
    EXPECT_EQ(ob.height_m, oa.height_m);
  }
  EXPECT_EQ(b.sensor.range_m, a.sensor.range_m);
  EXPECT_EQ(b.time_limit_s, a.time_limit_s);
  EXPECT_EQ(b.ignored_dynamic_obstacles, a.ignored_dynamic_obstacles);
  EXPECT_EQ(b.notes, a.notes);
}

TEST(ScenarioRegion, ImportedScenariosReadBackTheSame) {
  ExpectRoundTrip(kShared + "ZAM_Tutorial-1_2_T-1.xml", "100");
  ExpectRoundTrip(kShared + "ZAM_Loading_Bay-1_1_T.xml", "105");
  ExpectRoundTrip(kData + "autopath_2018b.xml", "100");
  ExpectRoundTrip(kData + "autopath_2020a.xml", "102");
}

}  // namespace
}  // namespace autopath::config
