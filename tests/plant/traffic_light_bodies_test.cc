// The MuJoCo scene's traffic lights (plant/mujoco_plant.h, models/items.xml class light_*): each light's
// lit lamp shows its phase (common/traffic_light.h's PhaseAt) at the plant's time, the others stay below
// the floor, and the light touches nothing.
#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include "plant/mujoco_plant.h"

namespace autopath::plant {
namespace {

double LampZ(const MujocoPlant& plant, const std::string& lamp) {
  const int body = mj_name2id(plant.model(), mjOBJ_BODY, ("traffic_light/main/" + lamp).c_str());
  EXPECT_GE(body, 0) << lamp;
  return plant.data()->xpos[3 * body + 2];
}

TEST(TrafficLightBodies, TheLitLampFollowsThePhase) {
  TrafficLight light;
  light.id = "main";
  light.position = Vec2(14.0, -3.0);
  light.stop_line = {Vec2(10.0, 0.0), Vec2(10.0, 3.5)};
  light.plan = {1.0, 0.5, 1.0};   // red [0, 1), green [1, 2), yellow [2, 2.5)
  MujocoPlant plant(MujocoPlantConfig{}, {}, {}, {light});
  plant.Reset({{0.0, 1.75, 0.0}, 0.0, 0.0});
  EXPECT_GT(LampZ(plant, "red"), 2.0);
  EXPECT_LT(LampZ(plant, "green"), 0.0);
  EXPECT_LT(LampZ(plant, "yellow"), 0.0);
  plant.AdvanceTo(1.5);
  EXPECT_LT(LampZ(plant, "red"), 0.0);
  EXPECT_GT(LampZ(plant, "green"), 2.0);
  plant.AdvanceTo(2.2);
  EXPECT_GT(LampZ(plant, "yellow"), 2.0);
  EXPECT_LT(LampZ(plant, "green"), 0.0);
  // Looks only: no geom of the light collides with anything.
  for (int g = 0; g < plant.model()->ngeom; ++g) {
    const char* name = mj_id2name(plant.model(), mjOBJ_BODY, plant.model()->geom_bodyid[g]);
    if (name != nullptr && std::string(name).rfind("traffic_light/", 0) == 0) {
      EXPECT_EQ(plant.model()->geom_contype[g], 0);
      EXPECT_EQ(plant.model()->geom_conaffinity[g], 0);
    }
  }
  // A display-only scene shows any time asked.
  plant.ShowTrafficLights(0.2);
  EXPECT_GT(LampZ(plant, "red"), 2.0);
}

}  // namespace
}  // namespace autopath::plant
