#include "control/lattice_pursuit_stack.h"

#include <stdexcept>

namespace autopath::control {

LatticePursuitStack::LatticePursuitStack(const LatticePursuitStackConfig& config, double period_s)
    : config_(config), period_s_(period_s) {
  std::string error;
  if (!config.planning.IsValid(&error) || !config.governor.IsValid(&error)) {
    throw std::invalid_argument("LatticePursuitStack: " + error);
  }
}

LatticePursuitStack::~LatticePursuitStack() = default;

void LatticePursuitStack::DoReset(const ControllerContext& context) {
  map_ = context.map;
  planning_.emplace(config_.planning, context);
  tracker_.emplace(config_.tracker, context.vehicle, period_s_);
  governor_.emplace(config_.governor, context.vehicle, config_.planning.collision, context.scenario->sensor,
                    context.sensor_mount);
}

TickOutput LatticePursuitStack::DoTick(const TickInput& input) {
  TickOutput out = Step(input);
  out.plan_latency_s = planning_->supervisor().taken_latency_s();
  return out;
}

TickOutput LatticePursuitStack::Step(const TickInput& input) {
  TickOutput out;
  PathSupervisor& supervisor = planning_->supervisor();
  const PathSupervisor::Update u = supervisor.Step(input.t_s, input.measurement, input.perceived);
  if (!u.has_path) return NoPathOutput(u, input.measurement);
  if (u.path_changed) {
    TrackedPath path;
    const std::vector<planning::PathPoint>& points = supervisor.path();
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
  tracker_->SetStop(governor_->Limit(supervisor.known_obstacles(), input.lights, out.stop_path,
                                     tracker_->Locate(m.pose.position()), m.pose, m.speed_mps,
                                     tracker_->last_command().accel_mps2));
  out.command = tracker_->Track(m);
  out.status.message = u.replanned ? u.message
                                   : "tracking the lattice path, " +
                                         std::to_string(static_cast<int>(tracker_->remaining_m())) + " m to go";
  for (const Pose2& p : tracker_->path().poses) out.visuals.path.push_back(p.position());
  return out;
}

}  // namespace autopath::control
