#include "config/scenario_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include "common/input_error.h"
#include "scenario_text.h"

namespace autopath::config {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/";

// A valid scenario to break one key at a time.
const std::string kValid = R"(road:
  origin: {x_m: 0.0, y_m: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 10.0
  segments:
    - {kind: straight, length_m: 100.0}
    - {kind: arc, length_m: 20.0, radius_m: -50.0}
  parking: {side: right, start_s_m: 50, slots: 4, occupied: [0, 1]}
start: {x_m: 5.0, y_m: 1.75, speed_mps: 2.0}
goal: {x_m: 90.0, y_m: 1.75}
obstacles:
  - {id: b1, kind: barrel, x_m: 40.0, y_m: 1.75}
  - {id: p1, kind: parked_car, x_m: 60.0, y_m: 5.25, yaw_rad: 0.1, length_m: 4.0}
sensor: {range_m: 40.0, fov_rad: 1.5}
time_limit_s: 30
seed: 7
)";

using testing::ErrorOf;
using testing::Replace;

TEST(ScenarioLoader, ReadsEveryField) {
  const scenario::Scenario s = LoadScenarioFromString(kValid, "dir/s.yaml");
  EXPECT_EQ(s.name, "s");
  ASSERT_TRUE(s.road.has_value());
  EXPECT_EQ(s.road->num_lanes, 2);
  ASSERT_EQ(s.road->segments.size(), 2u);
  EXPECT_EQ(s.road->segments[1].kind, scenario::RoadSegment::Kind::kArc);
  EXPECT_DOUBLE_EQ(s.road->segments[1].radius_m, -50.0);
  EXPECT_EQ(s.road->lines[1], scenario::LineType::kDashed);
  ASSERT_TRUE(s.road->parking.has_value());
  EXPECT_EQ(s.road->parking->occupied_slots, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(s.start_speed_mps, 2.0);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius_m, 0.30);        // barrel default
  EXPECT_DOUBLE_EQ(s.obstacles[1].length_m, 4.0);         // given
  EXPECT_DOUBLE_EQ(s.obstacles[1].width_m, 1.85);         // parked-car default
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 30.0);
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const scenario::Scenario s = LoadScenario(entry.path().string());
    EXPECT_EQ(s.name, entry.path().stem().string());
    EXPECT_FALSE(s.description.empty());
    ++count;
  }
  EXPECT_GE(count, 4);
}

TEST(ScenarioLoader, PaperScenariosHaveThePaperShape) {
  const scenario::Scenario a = LoadScenario(kScenarios + "paper_a.yaml");
  ASSERT_EQ(a.obstacles.size(), 4u);
  for (std::size_t i = 1; i < a.obstacles.size(); ++i) {
    EXPECT_NEAR(a.obstacles[i].pose.x_m - a.obstacles[i - 1].pose.x_m, 7.0, 1e-9);  // 7 m apart
  }
  EXPECT_NEAR(a.goal.pose.x_m - a.start.x_m, 188.0, 1e-9);

  const scenario::Scenario b = LoadScenario(kScenarios + "paper_b.yaml");
  ASSERT_EQ(b.obstacles.size(), 2u);
  const double right_top = b.obstacles[0].pose.y_m + 0.5 * b.obstacles[0].width_m;
  const double left_bottom = b.obstacles[1].pose.y_m - 0.5 * b.obstacles[1].width_m;
  EXPECT_NEAR(left_bottom - right_top, 2.0, 1e-9);  // the 2 m passage

  const scenario::Scenario c = LoadScenario(kScenarios + "in_car_course.yaml");
  ASSERT_EQ(c.obstacles.size(), 4u);
  for (std::size_t i = 1; i < c.obstacles.size(); ++i) {
    EXPECT_NEAR(c.obstacles[i].pose.x_m - c.obstacles[i - 1].pose.x_m, 6.0, 1e-9);  // 6 m apart
    EXPECT_NE(c.obstacles[i].pose.y_m, c.obstacles[i - 1].pose.y_m);                // alternating lanes
  }
  ASSERT_TRUE(c.goal.parking_slot.has_value());
}

TEST(ScenarioLoader, BadInputsNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf(Replace(kValid, "seed: 7", "seed: 7\nspeed: 3")), "s.yaml:19: speed: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kValid, "time_limit_s: 30\n", "")), "s.yaml:1: time_limit_s: missing required key");
  EXPECT_EQ(ErrorOf(Replace(kValid, "lanes: 2", "lanes: two")), "s.yaml:3: road.lanes: expected an integer, got 'two'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "lane_width_m: 3.5", "lane_width_m: -3.5")),
            "s.yaml:4: road.lane_width_m: must be in [2.5, 6], got -3.5");
  EXPECT_EQ(ErrorOf(Replace(kValid, "kind: barrel", "kind: piano")),
            "s.yaml:14: obstacles[0].kind: must be one of {barrel, barricade, cone, parked_car, pillar, polygon, sign}, got 'piano'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "y_m: 1.75}\n  - {id: p1", "y_m: 1.75, width_m: 1.0}\n  - {id: p1")),
            "s.yaml:14: obstacles[0].width_m: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kValid, "id: p1", "id: b1")), "s.yaml:15: obstacles[1].id: duplicate obstacle id 'b1'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "[road_edge, dashed, road_edge]", "[road_edge, dashed]")),
            "s.yaml:5: road.lines: must list lanes + 1 = 3 boundary lines from the right edge to the left edge, got 2");
  EXPECT_EQ(ErrorOf(Replace(kValid, "radius_m: -50.0", "radius_m: 9.0")),
            "s.yaml:9: road.segments[1].radius_m: |radius| must be at least the road width + 5 m = 12.000000");
  EXPECT_EQ(ErrorOf(Replace(kValid, "goal: {x_m: 90.0, y_m: 1.75}", "goal: {x_m: 90.0, y_m: 1.75, parking_slot: 1}")),
            "s.yaml:12: goal.parking_slot: slot 1 is occupied");
  EXPECT_EQ(ErrorOf(Replace(kValid, "occupied: [0, 1]", "occupied: [0, 9]")),
            "s.yaml:10: road.parking.occupied[1]: must be in [0, 3], got 9");
  EXPECT_EQ(ErrorOf(Replace(kValid, "seed: 7", "seed: -7")), "s.yaml:18: seed: expected a non-negative integer, got '-7'");
  EXPECT_EQ(ErrorOf("road: {}\nmap: {}\n"), "s.yaml:1: road: exactly one of 'road' and 'map' must be given");
}

TEST(ScenarioLoader, MapFileMustExist) {
  const std::string text = Replace(kValid, "road:\n", "map:\n  lanelet2: nowhere.osm\nroad_unused:\n");
  EXPECT_THAT(ErrorOf(text), HasSubstr("map.lanelet2: map file not found"));
}

// The map's frame keys, on a scenario beside ../shared/maps (the label's folder resolves the map).
TEST(ScenarioLoader, MapProjectionKeys) {
  const std::string label = std::string(AUTOPATH_SHARED_DIR) + "/maps/s.yaml";
  const std::string road = "road:\n" + kValid.substr(kValid.find("  origin"), kValid.find("start:") - kValid.find("  origin"));
  auto with_map = [&](const std::string& map) { return Replace(kValid, road, "map:\n  lanelet2: kashiwanoha_lanelet2_map.osm\n" + map); };
  auto error_of = [&](const std::string& text) {
    try {
      LoadScenarioFromString(text, label);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(label.size());
    }
    return std::string("no error");
  };
  const scenario::Scenario plain = LoadScenarioFromString(with_map(""), label);
  EXPECT_EQ(plain.map->projection, scenario::MapProjection::kTangent);
  EXPECT_FALSE(plain.map->mgrs_grid.has_value());
  const scenario::Scenario mgrs = LoadScenarioFromString(with_map("  projection: mgrs\n  mgrs_grid: 54SVE\n"), label);
  EXPECT_EQ(mgrs.map->projection, scenario::MapProjection::kMgrs);
  EXPECT_EQ(mgrs.map->mgrs_grid, "54SVE");
  const scenario::Scenario local = LoadScenarioFromString(with_map("  projection: local\n"), label);
  EXPECT_EQ(local.map->projection, scenario::MapProjection::kLocal);
  EXPECT_EQ(error_of(with_map("  projection: utm\n")), ":3: map.projection: must be one of {local, mgrs, tangent}, got 'utm'");
  EXPECT_EQ(error_of(with_map("  projection: mgrs\n  origin: {lat_deg: 35.9, lon_deg: 139.9}\n")),
            ":4: map.origin: an origin applies to projection tangent only");
  EXPECT_EQ(error_of(with_map("  projection: local\n  mgrs_grid: 54SVE\n")),
            ":4: map.mgrs_grid: an MGRS grid does not apply to projection local");
  EXPECT_THAT(error_of(with_map("  mgrs_grid: 54SIE\n")), HasSubstr(":3: map.mgrs_grid: '54SIE' is not an MGRS 100 km square"));
}

TEST(ScenarioLoader, MissingFile) {
  try {
    LoadScenario("/nonexistent/none.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/none.yaml: cannot open file");
  }
}

}  // namespace
}  // namespace autopath::config
