#include "control/tiered_planner.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/obstacles.h"

namespace autopath::control {
namespace {

// A stand-in planner: "finds" a path when the pose it is asked about is free for its checker (so the
// margin decides), counting one collision check; it records the budget it was given.
class PoseIsFree final : public planning::Planner {
 public:
  PoseIsFree(const collision::CollisionChecker& checker, std::vector<double>* budgets)
      : checker_(&checker), budgets_(budgets) {}

 private:
  bool DoSetDestination(const planning::Destination&, std::string*) override { return true; }
  planning::PlanResult DoPlan(const Pose2& start, const planning::TerminationCondition& condition) override {
    budgets_->push_back(condition.budget_s);
    planning::PlanResult r;
    r.collision_checks = 1;
    r.expansions = 10;
    r.status = checker_->IsPoseFree(start) ? planning::PlanStatus::kFound : planning::PlanStatus::kNoPath;
    r.message = ToString(r.status);
    return r;
  }
  const collision::CollisionChecker* checker_;
  std::vector<double>* budgets_;
};

class TieredPlannerTest : public ::testing::Test {
 protected:
  TieredPlannerTest() {
    collision_.safety_margin_m = 0.1;
  }
  // A barrel whose surface lies `gap_m` beside the car's left side at the origin.
  std::vector<Obstacle> BarrelBeside(double gap_m) const {
    return {testing::MakeBarrel(vehicle_.rear_axle_to_centre_m(), 0.5 * vehicle_.width_m + gap_m + 0.3)};
  }
  TieredPlanner::Build Build() {
    return [this](const collision::CollisionChecker& c) {
      margins_.push_back(c.config().safety_margin_m);
      return std::make_unique<PoseIsFree>(c, &budgets_);
    };
  }
  VehicleParams vehicle_;
  collision::CollisionConfig collision_;
  std::vector<double> margins_;
  std::vector<double> budgets_;   // of each plan a tier ran
};

TEST_F(TieredPlannerTest, PrefersTheLargerMarginAndFallsBackToTheSafetyMargin) {
  TieredPlanner planner(vehicle_, collision_, 0.4, Build(), {0.7});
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
  EXPECT_EQ(budgets_, (std::vector<double>{0.7, 0.7, 0.7}));   // each tier's plan gets the whole budget
  const planning::PlanResult blocked = planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.05));
  EXPECT_EQ(blocked.status, planning::PlanStatus::kNoPath);
}

TEST_F(TieredPlannerTest, APreferredMarginNotAboveTheSafetyMarginIsOneTier) {
  TieredPlanner planner(vehicle_, collision_, 0.1, Build(), {0.7});
  EXPECT_EQ(margins_, (std::vector<double>{0.1}));
  EXPECT_EQ(planner.Plan({0.0, 0.0, 0.0}, BarrelBeside(0.25)).message, "found");
  EXPECT_THROW(TieredPlanner(vehicle_, collision_, -0.1, Build(), {0.7}), std::invalid_argument);
  EXPECT_THROW(TieredPlanner(vehicle_, collision_, 0.1, Build(), {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::control
