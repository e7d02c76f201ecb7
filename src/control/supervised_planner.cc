#include "control/supervised_planner.h"

namespace autopath::control {
namespace {

// The planner of one tier: the spec's kind on `checker`, seeded with the scenario's seed, its
// destination the goal.
TieredPlanner::Build PlannerBuild(const PlanningConfig& config, const ControllerContext& context,
                                  const planning::LatticeGraph& graph, const map::MapIndex& index) {
  planning::PlannerSpec spec = config.planner;
  spec.hybrid.seed = context.scenario->seed;
  const planning::Destination destination = planning::DestinationOf(context.scenario->goal);
  return [spec, destination, vehicle = context.vehicle, lattice = config.lattice, &graph,
          &index](const collision::CollisionChecker& checker) {
    std::unique_ptr<planning::Planner> planner = planning::MakePlanner(spec, {&graph, &index, &checker, vehicle, lattice});
    planner->SetDestination(destination);
    return planner;
  };
}

}  // namespace

bool PlanningConfig::IsValid(std::string* error) const {
  return lattice.IsValid(error) && planner.IsValid(error) && collision.IsValid(error);
}

SupervisedPlanner::SupervisedPlanner(const PlanningConfig& config, const ControllerContext& context)
    : graph_(planning::BuildLattice(*context.map, context.vehicle, config.lattice)),
      index_(*context.map),
      checker_(context.vehicle, config.collision),
      planner_(context.vehicle, config.collision, config.preferred_margin_m, PlannerBuild(config, context, graph_, index_),
               config.planner.Budget()),
      supervisor_(
          config.supervisor, &checker_,
          [this](const Pose2& start, const std::vector<Obstacle>& obstacles) { return planner_.Plan(start, obstacles); },
          context.real_time) {
  supervisor_.SetSensor(context.scenario->sensor, context.sensor_mount);
}

}  // namespace autopath::control
