#include "control/tiered_planner.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "common/invalid_config.h"

namespace autopath::control {

TieredPlanner::TieredPlanner(const VehicleParams& vehicle, const collision::CollisionConfig& collision,
                             double preferred_margin_m, const Build& build, planning::TerminationCondition condition)
    : condition_(std::move(condition)) {
  std::string error;
  if (!condition_.IsValid(&error)) throw std::invalid_argument("TieredPlanner: " + error);
  if (!InRange(&error, "TieredPlanner", "preferred_margin_m", preferred_margin_m, Range::NonNegative())) {
    throw std::invalid_argument(error);
  }
  std::vector<double> margins;
  if (preferred_margin_m > collision.safety_margin_m) margins.push_back(preferred_margin_m);
  margins.push_back(collision.safety_margin_m);
  for (double margin : margins) {
    collision::CollisionConfig c = collision;
    c.safety_margin_m = margin;
    Tier tier;
    tier.margin_m = margin;
    tier.checker = std::make_unique<collision::CollisionChecker>(vehicle, c);
    tier.planner = build(*tier.checker);
    tiers_.push_back(std::move(tier));
  }
}

planning::PlanResult TieredPlanner::Plan(const Pose2& start, const std::vector<Obstacle>& obstacles) {
  planning::PlanResult result;
  std::int64_t checks = 0, expansions = 0;
  double time_s = 0.0;
  for (std::size_t i = 0; i < tiers_.size(); ++i) {
    Tier& tier = tiers_[i];
    tier.checker->SetObstacles(obstacles);
    result = tier.planner->Plan(start, condition_);
    checks += result.collision_checks;
    expansions += result.expansions;
    time_s += result.time_s;
    if (result.IsSolutionUsable()) {
      if (i > 0) {
        result.message += " (with the " + std::to_string(tier.margin_m).substr(0, 4) + " m safety margin: none with " +
                          std::to_string(tiers_.front().margin_m).substr(0, 4) + " m)";
      }
      break;
    }
  }
  result.collision_checks = checks;
  result.expansions = expansions;
  result.time_s = time_s;
  return result;
}

}  // namespace autopath::control
