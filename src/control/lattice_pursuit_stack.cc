#include "control/lattice_tracker.h"

#include <stdexcept>


namespace autopath::control {

LatticeTracker::LatticeTracker(const LatticeTrackerConfig& config, double period_s)
    : config_(config), period_s_(period_s) {
  std::string error;
  if (!config.lattice.IsValid(&error) || !config.planner.IsValid(&error) || !config.collision.IsValid(&error) ||
      !config.governor.IsValid(&error)) {
    throw std::invalid_argument("LatticeTracker: " + error);
  }
}

LatticeTracker::~LatticeTracker() = default;

void LatticeTracker::DoReset(const ControllerContext& context) {
  map_ = context.map;
  supervisor_.reset();
  planner_.reset();
  checker_.reset();
  index_.reset();
  graph_.emplace(planning::BuildLattice(*context.map, context.vehicle, config_.lattice));
  index_.emplace(*context.map);
  checker_.emplace(context.vehicle, config_.collision);
  const scenario::Goal& goal = context.scenario->goal;
  destination_error_.clear();
  planner_.emplace(context.vehicle, config_.collision, config_.preferred_margin_m,
                   [this, &context, &goal](const collision::CollisionChecker& checker) -> TieredPlanner::PlanFromStart {
                     auto planner = std::make_shared<planning::LatticePlanner>(*graph_, *index_, checker, context.vehicle,
                                                                               config_.lattice, config_.planner);
                     planner->SetDestination(planning::DestinationOf(goal), &destination_error_);
                     return [planner](const Pose2& start) { return planner->Plan(start); };
                   });
  supervisor_.emplace(
      config_.supervisor, &*checker_,
      [this](const Pose2& start, const std::vector<Obstacle>& obstacles) { return planner_->Plan(start, obstacles); },
      context.real_time);
  tracker_.emplace(config_.tracker, context.vehicle, period_s_);
  governor_.emplace(config_.governor, context.vehicle, config_.collision, context.scenario->sensor, context.sensor_mount);
}

TickOutput LatticeTracker::DoTick(const TickInput& input) {
  TickOutput out = Step(input);
  out.plan_latency_s = supervisor_->taken_latency_s();
  return out;
}

TickOutput LatticeTracker::Step(const TickInput& input) {
  TickOutput out;
  const PathSupervisor::Update u = supervisor_->Step(input.t_s, input.measurement, input.perceived);
  if (!u.has_path) return NoPathOutput(u, input.measurement);
  if (u.path_changed) {
    TrackedPath path;
    const std::vector<planning::PathPoint>& points = supervisor_->path();
    for (const planning::PathPoint& p : points) {
      path.poses.push_back(p.pose);
      // The connection from the start pose has no lane: it takes the limit of the lane it joins.
      int lane = p.lane;
      for (std::size_t j = 0; lane < 0 && j < points.size(); ++j) lane = points[j].lane;
      path.speed_limit_mps.push_back(lane >= 0 ? map_->lanes[lane].speed_limit_mps : config_.tracker.cruise_speed_mps);
    }
    tracker_->SetPath(std::move(path));
  }
  const plant::Measurement& m = input.measurement;
  out.stop_path = tracker_->path().poses;
  tracker_->SetStop(governor_->Limit(supervisor_->known_obstacles(), out.stop_path, tracker_->Locate(m.pose.position()),
                                     m.pose, tracker_->last_command().accel_mps2));
  out.command = tracker_->Track(m);
  out.status.message = u.replanned ? u.message
                                   : "tracking the lattice path, " +
                                         std::to_string(static_cast<int>(tracker_->remaining_m())) + " m to go";
  for (const Pose2& p : tracker_->path().poses) out.visuals.path.push_back(p.position());
  return out;
}

}  // namespace autopath::control
