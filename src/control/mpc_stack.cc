#include "control/mpc_stack.h"

#include <stdexcept>

#include "control/command_limits.h"
#include "control/moving_prediction.h"

namespace autopath::control {
namespace {

constexpr double kRealTimeBudgetShare = 0.6;   // of the control period, for the MPC's solve on the car
// The arrival speed, as a share of the goal's max_speed_mps. The MPC follows a falling speed reference
// from above and meets a constant one only asymptotically, so a car told to arrive at the goal's
// limit crawls a few hundredths above it through the goal region (demo_curve with seed 2 ran out its
// time 1.3 m from the goal at 1.01 m/s for a limit of 1.0): it aims a fifth below the limit.
constexpr double kArrivalSpeedShare = 0.8;
// A yield to a moving item (moving_prediction.h) that a comfort stop misses by more than this is left
// to the minimum-risk stop: the tick-to-tick error of a car already braking for it stays below it.
constexpr double kYieldTolerance_m = 0.3;

void CopyVisuals(const mpc::TrackerOutput& t, Visuals* v) {
  v->path = t.path;
  v->corridor_left = t.corridor_left;
  v->corridor_right = t.corridor_right;
  v->boundary_points_left = t.boundary_points_left;
  v->boundary_points_right = t.boundary_points_right;
}

}  // namespace

MpcStack::MpcStack(std::string name, const MpcStackConfig& config, double period_s)
    : name_(std::move(name)), config_(config), period_s_(period_s) {
  std::string error;
  if (!config.planning.IsValid(&error) || !config.mpc.IsValid(&error) || !config.corridor.IsValid(&error) ||
      !config.governor.IsValid(&error)) {
    throw std::invalid_argument("MpcStack: " + error);
  }
}

MpcStack::~MpcStack() = default;

void MpcStack::DoReset(const ControllerContext& context) {
  vehicle_ = context.vehicle;
  mpc_.reset();
  planning_.emplace(config_.planning, context);
  mpc::SpeedProfile speed = config_.speed;
  speed.arrival_mps = kArrivalSpeedShare * context.scenario->goal.max_speed_mps;
  mpc_ = std::make_unique<mpc::CorridorMpcTracker>(*context.map, config_.mpc, config_.corridor, speed);
  // On the car a tick must not hold the command past its period (see the header).
  if (context.real_time) mpc_->SetTickBudget(kRealTimeBudgetShare * period_s_);
  fallback_.emplace(config_.fallback_tracker, context.vehicle, period_s_);
  governor_.emplace(config_.governor, context.vehicle, config_.planning.collision, context.scenario->sensor,
                    context.sensor_mount);
  path_poses_.clear();
  last_command_ = {};
  last_good_mpc_t_s_ = -1.0;
  last_good_trajectory_.clear();
  fallback_active_ = false;
}

TickOutput MpcStack::Fallback(const TickInput& input, const std::string& why) {
  TickOutput out;
  const bool within_grace = last_good_mpc_t_s_ >= 0.0 && input.t_s - last_good_mpc_t_s_ <= config_.mpc_failure_grace_s;
  if (!within_grace || last_good_trajectory_.size() < 2) {
    out.status = {ControllerStatus::Code::kFailed, why};
    return out;
  }
  if (!fallback_active_) {
    TrackedPath path;
    path.poses = last_good_trajectory_;
    path.speed_limit_mps.assign(path.poses.size(), input.measurement.speed_mps);
    fallback_->SetPath(std::move(path));
    fallback_active_ = true;
  }
  out.command = fallback_->Track(input.measurement);
  if (fallback_->remaining_m() <= 0.0) {
    out.status = {ControllerStatus::Code::kFailed, why + "; the last good MPC plan is used up"};
    return out;
  }
  out.status.message = why + "; following the last good MPC plan";
  for (const Pose2& p : last_good_trajectory_) out.visuals.path.push_back(p.position());
  return out;
}

TickOutput MpcStack::DoTick(const TickInput& input) {
  TickOutput out = Step(input);
  const PathSupervisor& supervisor = planning_->supervisor();
  out.plan_latency_s = supervisor.taken_latency_s();
  if (!supervisor.path().empty()) out.stop_path = path_poses_;
  if (out.status.ok()) {
    // Whichever produced it (the MPC or the fallback), the command sent holds the limits in time.
    out.command = LimitCommand(out.command, last_command_, input.measurement.speed_mps, vehicle_, period_s_,
                               {-config_.mpc.max_accel_mps2, config_.mpc.max_accel_mps2});
    last_command_ = out.command;
  }
  return out;
}

TickOutput MpcStack::HoldAtStopLine(double t_s, const plant::Measurement& m, double to_stop_m) {
  // A hold is a good state: an MPC that fails when it takes over again has its whole grace.
  last_good_mpc_t_s_ = t_s;
  TickOutput out;
  const double v = std::max(m.speed_mps, 0.0);
  out.command = {m.stamp_s, -std::min(config_.mpc.max_accel_mps2, v * v / (2.0 * std::max(to_stop_m, 0.05))), m.steer_rad};
  out.status.message = "holding at a stop line";
  for (const Pose2& p : path_poses_) out.visuals.path.push_back(p.position());
  return out;
}

TickOutput MpcStack::Step(const TickInput& input) {
  const plant::Measurement& m = input.measurement;
  PathSupervisor& supervisor = planning_->supervisor();
  const PathSupervisor::Update u = supervisor.Step(input.t_s, m, input.perceived);
  if (!u.has_path) return NoPathOutput(u, m);
  if (u.path_changed) {
    path_poses_.clear();
    for (const planning::PathPoint& p : supervisor.path()) path_poses_.push_back(p.pose);
  }
  std::string message;
  if (!mpc_->SetPlan(supervisor.path(), supervisor.known_obstacles(), &message)) {
    return Fallback(input, "the corridor refused the path: " + message);
  }
  mpc_->SetMoving(input.moving);
  const double s_car = mpc_->corridor().ProjectS(m.pose.position());
  StopPoint stop = governor_->Limit(supervisor.known_obstacles(), input.lights, path_poses_, s_car, m.pose,
                                    m.speed_mps, last_command_.accel_mps2);
  bool at_stop_line = governor_->at_stop_line();
  if (!input.moving.empty()) {
    // Yield to the moving items' swept predictions where they come before the static limit.
    std::vector<Obstacle> with_moving = supervisor.known_obstacles();
    for (Obstacle& o : SweptPrediction(input.moving)) with_moving.push_back(std::move(o));
    const StopPoint yield = governor_->ObstacleLimit(with_moving, path_poses_, s_car, m.pose, last_command_.accel_mps2);
    if (yield.s_m < stop.s_m) {
      if (BrakingDistance(m.speed_mps, last_command_.accel_mps2, config_.governor.brake) > yield.s_m - s_car + kYieldTolerance_m) {
        TickOutput out;
        out.status = {ControllerStatus::Code::kFailed, "a moving item's predicted path is nearer than a comfort stop"};
        return out;
      }
      stop = yield;
      at_stop_line = false;
    }
  }
  if (at_stop_line && stop.s_m - s_car <= config_.mpc.step_m) return HoldAtStopLine(input.t_s, m, stop.s_m - s_car);
  const mpc::TrackerOutput t = mpc_->Tick({m.pose, m.speed_mps, m.steer_rad}, last_command_.accel_mps2, stop);
  // A failed solve took its time too; a tick that stops outside the MPC ran none.
  const std::optional<double> solve_time_s = t.mpc.iterations.empty() ? std::nullopt : std::optional(t.mpc.solve_time_s);
  if (!t.ok()) {
    TickOutput out = Fallback(input, t.message);
    out.solve_time_s = solve_time_s;
    return out;
  }

  TickOutput out;
  out.solve_time_s = solve_time_s;
  out.command = {m.stamp_s, t.accel_mps2, t.steer_rad};
  out.status.message = u.replanned ? u.message : t.message;
  CopyVisuals(t, &out.visuals);
  if (t.code == mpc::TrackerOutput::Code::kDriving) {
    last_good_mpc_t_s_ = input.t_s;
    last_good_trajectory_.clear();
    for (const mpc::MpcState& s : t.mpc.trajectory) last_good_trajectory_.push_back(s.pose);
    fallback_active_ = false;
  }
  return out;
}

}  // namespace autopath::control
