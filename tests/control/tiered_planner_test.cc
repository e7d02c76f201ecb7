#include "control/tiered_planner.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "../support/obstacles.h"

namespace autopath::control {
namespace {

// A stand-in planner: "finds" a path when the pose it is asked about is free for its checker (so the
// margin decides), counting one collision check.
TieredPlanner::PlanFromStart PoseIsFree(const collision::CollisionChecker& checker, std::vector<double>* margins) {
  margins->push_back(checker.config().safety_margin_m);
  return [&checker](const Pose2& start) {
    planning::PlanResult r;
    r.collision_checks = 1;
    r.expansions = 10;
    r.status = checker.IsPoseFree(start) ? planning::PlanStatus::kFound : planning::PlanStatus::kNoPath;
    r.message = ToString(r.status);
    return r;
  };
}

class TieredPlannerTest : public ::testing::Test {
 protected:
  TieredPlannerTest() {
    collision_.safety_margin_m = 0.1;
  }
  // A barrel whose surface lies `gap_m` beside the car's left side at the origin.
  std::vector<Obstacle> BarrelBeside(double gap_m) const {
    return {testing::MakeBarrel(vehicle_.rear_axle_to_centre_m(), 0.5 * vehicle_.width_m + gap_m + 0.3)};
  }
  VehicleParams vehicle_;
  collision::CollisionConfig collision_;
  std::vector<double> margins_;
};

TEST_F(TieredPlannerTest, PrefersTheLargerMarginAndFallsBackToTheSafetyMargin) {
  TieredPlanner planner(vehicle_, collision_, 0.4,
                        [this](const collision::CollisionChecker& c) { return PoseIsFree(c, &margins_); });
  EXPECT_EQ(margins_, (std::vector<double>{0.4, 0.1}));   // both built at once, the preferred first
  const planning::PlanResult roomy = planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.6));
  ASSERT_TRUE(roomy.IsSolutionUsable());
  EXPECT_EQ(roomy.message, "found");
  EXPECT_EQ(roomy.collision_checks, 1);
  const planning::PlanResult tight = planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.25));
  ASSERT_TRUE(tight.IsSolutionUsable());
  EXPECT_NE(tight.message.find("with the 0.10 m safety margin: none with 0.40 m"), std::string::npos) << tight.message;
  EXPECT_EQ(tight.collision_checks, 2);   // both searches' work
  EXPECT_EQ(tight.expansions, 20);
  const planning::PlanResult blocked = planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.05));
  EXPECT_EQ(blocked.status, planning::PlanStatus::kNoPath);
}

TEST_F(TieredPlannerTest, APreferredMarginNotAboveTheSafetyMarginIsOneTier) {
  TieredPlanner planner(vehicle_, collision_, 0.1,
                        [this](const collision::CollisionChecker& c) { return PoseIsFree(c, &margins_); });
  EXPECT_EQ(margins_, (std::vector<double>{0.1}));
  EXPECT_EQ(planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.25)).message, "found");
  EXPECT_THROW(TieredPlanner(vehicle_, collision_, -0.1, [this](const collision::CollisionChecker& c) {
                 return PoseIsFree(c, &margins_);
               }),
               std::invalid_argument);
}

}  // namespace
}  // namespace autopath::control
