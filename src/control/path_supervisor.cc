#include "control/path_supervisor.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "common/invalid_config.h"
#include "control/stopping.h"

namespace autopath::control {

bool PathSupervisorConfig::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "PathSupervisorConfig", field, value, range);
  };
  return in("stray_threshold_m", stray_threshold_m, Range::OpenClosed(0.0, 20.0)) &&
         in("moved_threshold_m", moved_threshold_m, Range::OpenClosed(0.0, 10.0)) &&
         in("min_replan_interval_s", min_replan_interval_s, Range::Closed(0.0, 60.0)) &&
         in("check_horizon_m", check_horizon_m, Range::OpenClosed(0.0, 1000.0)) &&
         in("improvement_threshold_m", improvement_threshold_m, Range::Closed(0.0, 1000.0)) &&
         in("replan_lead_m", replan_lead_m, Range::Closed(0.0, 100.0)) &&
         in("forget_after_s", forget_after_s, Range::OpenClosed(0.0, 60.0)) && planner_latency.IsValid(error);
}

PathSupervisor::PathSupervisor(const PathSupervisorConfig& config, collision::CollisionChecker* checker,
                               PlannerWorker::PlanFn plan, bool real_time)
    : config_(config), checker_(checker), worker_(std::move(plan), config.planner_latency, real_time) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument("PathSupervisor: " + error);
}

void PathSupervisor::SetSensor(const scenario::SensorCone& cone, const perception::SensorMount& mount) {
  sensor_.emplace(cone, mount);
}

std::string PathSupervisor::Remember(double t_s, const Pose2& car, const std::vector<Obstacle>& perceived) {
  constexpr int kMeanWindow = 20;
  std::string why;
  std::set<std::string> reported;
  for (const Obstacle& o : perceived) {
    reported.insert(o.id);
    Track& track = tracks_[o.id];
    track.expected_unseen_since_s = -1.0;
    track.reports = std::min(track.reports + 1, kMeanWindow);
    track.mean += (o.pose.position() - track.mean) / track.reports;   // the report itself when it is the first
    auto it = known_.find(o.id);
    if (it == known_.end() || (it->second.pose.position() - track.mean).norm() > config_.moved_threshold_m) {
      Obstacle remembered = o;
      remembered.pose.x_m = track.mean.x();
      remembered.pose.y_m = track.mean.y();
      known_[o.id] = remembered;
      if (why.empty()) why = "new obstacle seen";
    }
  }
  auto publish = [&] {
    known_list_.clear();
    for (const auto& [id, o] : known_) known_list_.push_back(o);
    checker_->SetObstacles(known_list_);
  };
  if (!why.empty()) publish();
  if (sensor_) {
    bool forgot = false;
    const Pose2 sensor = perception::SensorPose(car, sensor_->second);
    for (const Obstacle& o : perception::Perceive(sensor, sensor_->first, known_list_)) {
      if (reported.count(o.id) != 0) continue;
      Track& track = tracks_[o.id];
      if (track.expected_unseen_since_s < 0.0) track.expected_unseen_since_s = t_s;
      if (t_s - track.expected_unseen_since_s >= config_.forget_after_s) {
        known_.erase(o.id);
        tracks_.erase(o.id);
        forgot = true;
        if (why.empty()) why = "obstacle " + o.id + " no longer seen";
      }
    }
    if (forgot) publish();
  }
  return why;
}

std::pair<double, int> PathSupervisor::Nearest(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  int index = 0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    const double d = (path_[i].pose.position() - p).squaredNorm();
    if (d < best) {
      best = d;
      index = static_cast<int>(i);
    }
  }
  return {std::sqrt(best), index};
}

bool PathSupervisor::AheadIsFree(int from_index) const {
  std::vector<Pose2> ahead;
  const double s0 = path_[from_index].s_m;
  for (std::size_t i = from_index; i < path_.size() && path_[i].s_m - s0 <= config_.check_horizon_m; ++i) {
    ahead.push_back(path_[i].pose);
  }
  return checker_->IsPathFree(ahead);
}

PathSupervisor::Start PathSupervisor::ReplanStart(const plant::Measurement& m, int nearest, bool strayed) const {
  Start start{m.pose, {}};
  if (path_.empty() || strayed || config_.replan_lead_m <= 0.0) return start;
  const double lead_m = config_.replan_lead_m + std::max(0.0, m.speed_mps) * worker_.max_latency_s();
  const double s_start = path_[nearest].s_m + lead_m;
  std::size_t last = nearest;
  while (last + 1 < path_.size() && path_[last].s_m < s_start) ++last;
  if (path_[last].s_m < s_start) return start;   // the path ends within the lead: plan from the car
  std::vector<Pose2> stretch;
  for (std::size_t i = nearest; i <= last; ++i) stretch.push_back(path_[i].pose);
  if (!checker_->IsPathFree(stretch)) return start;
  for (std::size_t i = nearest; i < last; ++i) {
    planning::PathPoint p = path_[i];
    p.s_m -= path_[nearest].s_m;
    start.kept.push_back(p);
  }
  start.pose = path_[last].pose;
  start.s_m = path_[last].s_m - path_[nearest].s_m;
  return start;
}

void PathSupervisor::TakeResult(PlannerWorker::Result result, const Vec2& car, Update* u) {
  u->replanned = true;
  u->plan_latency_s = result.latency_s;
  u->last_plan = std::move(result.plan);
  const planning::PlanResult& plan = u->last_plan;
  const Request& rq = request_;
  std::vector<planning::PathPoint> candidate = rq.start.kept;
  if (plan.IsSolutionUsable()) {
    for (planning::PathPoint p : plan.path) {
      p.s_m += rq.start.s_m;
      candidate.push_back(p);
    }
  }
  const int nearest = path_.empty() ? 0 : Nearest(car).second;
  const bool keep_current = !path_.empty() && plan.IsSolutionUsable() && rq.new_obstacle && AheadIsFree(nearest) &&
                            candidate.back().s_m > path_.back().s_m - path_[rq.nearest].s_m - config_.improvement_threshold_m;
  if (keep_current) {
    u->message = "kept the path (" + rq.why + "): still clear, and no shorter one";
  } else if (plan.IsSolutionUsable()) {
    path_ = std::move(candidate);
    u->path_changed = true;
    u->message = "replanned (" + rq.why + ")";
  } else {
    u->message = "plan failed (" + rq.why + "): " + plan.message;
    // Keep the last good path while it is clear of everything known.
    if (!path_.empty() && !AheadIsFree(nearest)) {
      path_.clear();
      u->message += "; the last path is blocked";
    }
  }
}

void PathSupervisor::TakeDueResult(double t_s, const Vec2& car, Update* u) {
  if (std::optional<PlannerWorker::Result> result = worker_.Poll(t_s)) {
    taken_latency_s_ = result->latency_s;
    TakeResult(std::move(*result), car, u);
  }
}

PathSupervisor::Update PathSupervisor::Step(double t_s, const plant::Measurement& m,
                                            const std::vector<Obstacle>& perceived) {
  Update u;
  taken_latency_s_.reset();
  // A plan in flight did not know of an obstacle seen now: it is replanned for once the worker is free.
  if (std::string change = Remember(t_s, m.pose, perceived); !change.empty()) pending_obstacle_change_ = std::move(change);
  TakeDueResult(t_s, m.pose.position(), &u);
  const bool interval_passed = t_s - last_plan_t_s_ >= config_.min_replan_interval_s;
  const auto [distance, nearest] = path_.empty() ? std::pair<double, int>{0.0, 0} : Nearest(m.pose.position());
  const bool strayed = !path_.empty() && distance > config_.stray_threshold_m;
  std::string why;
  if (path_.empty()) {
    if (plans_ == 0) why = "first plan";
    else if (interval_passed || !pending_obstacle_change_.empty()) why = "no path yet";
  } else if (!pending_obstacle_change_.empty()) {
    why = pending_obstacle_change_;
  } else if (strayed && interval_passed) {
    why = "strayed " + std::to_string(distance) + " m from the path";
  }
  if (!why.empty() && !worker_.busy()) {
    request_ = {why, !pending_obstacle_change_.empty(), nearest, ReplanStart(m, nearest, strayed)};
    worker_.Submit(t_s, request_.start.pose, known_list_);
    pending_obstacle_change_.clear();
    ++plans_;
    last_plan_t_s_ = t_s;
    TakeDueResult(t_s, m.pose.position(), &u);   // due at once with no latency
  }
  u.planning = worker_.busy();
  u.has_path = !path_.empty();
  if (!u.has_path && u.message.empty()) u.message = u.planning ? "waiting for the planner (" + request_.why + ")" : "no path";
  return u;
}

TickOutput NoPathOutput(const PathSupervisor::Update& u, const plant::Measurement& m) {
  TickOutput out;
  if (u.planning && ControlledStop::Stopped(m)) {
    // A request of 0 at standstill holds the car (the plants' low-level controllers and the
    // drive-by-wire adapter brake-hold it), and it leaves no step for the jerk limit when driving starts.
    out.command = {m.stamp_s, 0.0, m.steer_rad};
    out.status.message = u.message;
  } else {
    out.status = {ControllerStatus::Code::kFailed, u.message};
  }
  return out;
}

}  // namespace autopath::control
