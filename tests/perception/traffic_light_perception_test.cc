// Traffic lights as perception reports them (perception/traffic_light_perception.h) and their phases
// (common/traffic_light.h).
#include "perception/traffic_light_perception.h"

#include <gtest/gtest.h>

namespace autopath::perception {
namespace {

TrafficLight Light(const PhasePlan& plan, double offset_s) {
  TrafficLight l;
  l.id = "L";
  l.position = Vec2(84.0, -3.0);
  l.stop_line = {Vec2(80.0, 0.0), Vec2(80.0, 3.5)};
  l.plan = plan;
  l.offset_s = offset_s;
  return l;
}

TEST(TrafficLightPhase, RunsRedGreenYellowFromItsOffset) {
  const TrafficLight l = Light({10.0, 3.0, 20.0}, 0.0);
  EXPECT_EQ(PhaseAt(l, 0.0), LightPhase::kRed);
  EXPECT_EQ(PhaseAt(l, 9.99), LightPhase::kRed);
  EXPECT_EQ(PhaseAt(l, 10.0), LightPhase::kGreen);
  EXPECT_EQ(PhaseAt(l, 29.99), LightPhase::kGreen);
  EXPECT_EQ(PhaseAt(l, 30.0), LightPhase::kYellow);
  EXPECT_EQ(PhaseAt(l, 33.0), LightPhase::kRed);   // the next cycle
  EXPECT_EQ(PhaseAt(Light({10.0, 3.0, 20.0}, 31.0), 0.0), LightPhase::kYellow);
}

TEST(StopLineCrossing, CountsAPassageInsideTheLinesEndsOnce) {
  const StopLine line{Vec2(80.0, 0.0), Vec2(80.0, 3.5)};
  EXPECT_NEAR(*StopLineCrossing(line, Vec2(79.0, 1.75), Vec2(81.0, 1.75)), 0.5, 1e-12);
  EXPECT_FALSE(StopLineCrossing(line, Vec2(79.0, 5.0), Vec2(81.0, 5.0)));   // beside it
  EXPECT_FALSE(StopLineCrossing(line, Vec2(78.0, 1.0), Vec2(80.0, 1.0)));   // ends on it: the next step counts
  EXPECT_TRUE(StopLineCrossing(line, Vec2(80.0, 1.0), Vec2(82.0, 1.0)));
}

// A parked van between the road and the light's pole hides it from the sensor until the car is nearly
// beside the van; without the van the light is seen from the sensor's range.
TEST(PerceiveLights, ALightBehindAParkedVanIsNotSeenUntilInView) {
  const TrafficLight light = Light({100.0, 4.0, 20.0}, 0.0);
  const scenario::SensorCone cone{40.0, 2.0};
  Obstacle van;
  van.id = "van";
  van.kind = ObstacleKind::kParkedCar;
  van.pose = {70.0, -1.5, 0.0};
  van.length_m = 6.0;
  van.width_m = 2.2;
  van.height_m = 2.6;
  auto first_seen_x = [&](const std::vector<Obstacle>& occluders) {
    for (double x = 0.0; x < 84.0; x += 0.5) {
      const std::vector<LightObservation> seen = PerceiveLights({x, 1.75, 0.0}, cone, occluders, {light}, 0.0);
      if (!seen.empty()) {
        EXPECT_EQ(seen[0].id, "L");
        EXPECT_EQ(seen[0].phase, LightPhase::kRed);
        return x;
      }
    }
    return 1e9;
  };
  const double open = first_seen_x({});
  const double behind_van = first_seen_x({van});
  EXPECT_NEAR(open, 84.0 - 40.0 * std::cos(std::asin(4.75 / 40.0)), 0.6);   // at the cone's range
  // The sight line clears the van's far corner (73, -0.4) from x = 63.9.
  EXPECT_GE(behind_van, 63.5);
  EXPECT_LE(behind_van, 64.5);
  // From x = 50 the sight line to the pole passes through the van.
  EXPECT_TRUE(PerceiveLights({50.0, 1.75, 0.0}, cone, {van}, {light}, 0.0).empty());
  EXPECT_FALSE(PerceiveLights({50.0, 1.75, 0.0}, cone, {}, {light}, 0.0).empty());
}

}  // namespace
}  // namespace autopath::perception
