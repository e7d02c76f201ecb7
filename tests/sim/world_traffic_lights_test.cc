// The run's traffic lights (sim::World): a Lanelet2 map's, with the timing a scenario gives them by id,
// and the scenario's own; an id the map does not have is refused with the file, line and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "common/input_error.h"
#include "config/scenario_loader.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

scenario::Scenario Karlsruhe(const std::string& lights) {
  return config::LoadScenarioFromString("map:\n  lanelet2: " + std::string(AUTOPATH_SHARED_DIR) +
                                            "/maps/lanelet2_mapping_example.osm\n  origin: {lat_deg: 49.0, lon_deg: 8.4}\n"
                                            "start: {x_m: 1217.7, y_m: 562.1, yaw_rad: 2.78}\n"
                                            "goal: {x_m: 1104.5, y_m: 604.2, yaw_rad: 2.81}\n"
                                            "traffic_lights:\n" + lights +
                                            "sensor: {range_m: 40.0, fov_rad: 1.75}\ntime_limit_s: 60.0\n",
                                        "k.yaml");
}

TEST(WorldTrafficLights, TheScenarioSetsAMapLightsTimingAndAddsItsOwn) {
  const World world(Karlsruhe("  - {id: \"45234\", phases: {red_s: 15.0, yellow_s: 3.0, green_s: 30.0}, offset_s: 2.0}\n"
                              "  - {id: own, x_m: 1.0, y_m: 2.0, stop_line: [[0.0, 0.0], [0.0, 3.0]]}\n"));
  const std::vector<TrafficLight>& lights = world.traffic_lights();
  const auto find = [&](const std::string& id) {
    return std::find_if(lights.begin(), lights.end(), [&](const TrafficLight& l) { return l.id == id; });
  };
  ASSERT_NE(find("45234"), lights.end());
  EXPECT_EQ(find("45234")->plan.red_s, 15.0);
  EXPECT_EQ(find("45234")->offset_s, 2.0);
  ASSERT_NE(find("45232"), lights.end());
  EXPECT_EQ(find("45232")->plan.red_s, kDefaultPlan.red_s);   // untouched: the default plan
  ASSERT_NE(find("own"), lights.end());
  EXPECT_EQ(find("own")->position, Vec2(1.0, 2.0));
  EXPECT_EQ(world.Setup(0.05).traffic_lights.size(), lights.size());
}

TEST(WorldTrafficLights, RefusesAnIdTheMapDoesNotHaveAndAMapIdWithGeometry) {
  const auto error_of = [](const std::string& lights) -> std::string {
    try {
      const World world(Karlsruhe(lights));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_THAT(error_of("  - {id: \"45234\"}\n  - {id: nope, phases: {red_s: 1.0, yellow_s: 1.0, green_s: 1.0}}\n"),
              ::testing::HasSubstr("k.yaml:8: traffic_lights[1].id: the map has no traffic light 'nope'"));
  EXPECT_THAT(error_of("  - {id: \"45234\", x_m: 1.0, y_m: 2.0, stop_line: [[0.0, 0.0], [0.0, 3.0]]}\n"),
              ::testing::HasSubstr("k.yaml:7: traffic_lights[0].id: '45234' is a light of the map"));
}

}  // namespace
}  // namespace autopath::sim
