#include "control/path_supervisor.h"

#include <limits>

namespace autopath::control {

PathSupervisor::PathSupervisor(const PathSupervisorConfig& config, collision::CollisionChecker* checker, PlanFn plan)
    : config_(config), checker_(checker), plan_(std::move(plan)) {}

bool PathSupervisor::Remember(const std::vector<Obstacle>& perceived) {
  bool changed = false;
  for (const Obstacle& o : perceived) {
    auto it = known_.find(o.id);
    if (it == known_.end() || (it->second.pose.position() - o.pose.position()).norm() > config_.moved_threshold_m) {
      known_[o.id] = o;
      changed = true;
    }
  }
  if (changed) {
    known_list_.clear();
    for (const auto& [id, o] : known_) known_list_.push_back(o);
    checker_->SetObstacles(known_list_);
  }
  return changed;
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
  const double s_start = path_[nearest].s_m + config_.replan_lead_m;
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

PathSupervisor::Update PathSupervisor::Step(double t_s, const plant::Measurement& m,
                                            const std::vector<Obstacle>& perceived) {
  Update u;
  const bool new_obstacle = Remember(perceived);
  const bool interval_passed = t_s - last_plan_t_s_ >= config_.min_replan_interval_s;
  const auto [distance, nearest] = path_.empty() ? std::pair<double, int>{0.0, 0} : Nearest(m.pose.position());
  const bool strayed = !path_.empty() && distance > config_.stray_threshold_m;
  std::string why;
  if (path_.empty()) {
    if (plans_ == 0) why = "first plan";
    else if (interval_passed || new_obstacle) why = "no path yet";
  } else if (new_obstacle) {
    why = "new obstacle seen";
  } else if (strayed && interval_passed) {
    why = "strayed " + std::to_string(distance) + " m from the path";
  }
  if (!why.empty()) {
    u.replanned = true;
    ++plans_;
    last_plan_t_s_ = t_s;
    const Start start = ReplanStart(m, nearest, strayed);
    u.last_plan = plan_(start.pose);
    std::vector<planning::PathPoint> candidate = start.kept;
    if (u.last_plan.IsSolutionUsable()) {
      for (planning::PathPoint p : u.last_plan.path) {
        p.s_m += start.s_m;
        candidate.push_back(p);
      }
    }
    const bool keep_current = !path_.empty() && u.last_plan.IsSolutionUsable() && new_obstacle &&
                              AheadIsFree(nearest) &&
                              candidate.back().s_m > path_.back().s_m - path_[nearest].s_m - config_.improvement_threshold_m;
    if (keep_current) {
      u.message = "kept the path (" + why + "): still clear, and no shorter one";
    } else if (u.last_plan.IsSolutionUsable()) {
      path_ = std::move(candidate);
      u.path_changed = true;
      u.message = "replanned (" + why + ")";
    } else {
      u.message = "plan failed (" + why + "): " + u.last_plan.message;
      // Keep the last good path while it is clear of everything known.
      if (!path_.empty() && !AheadIsFree(nearest)) {
        path_.clear();
        u.message += "; the last path is blocked";
      }
    }
  }
  u.has_path = !path_.empty();
  if (!u.has_path && u.message.empty()) u.message = "no path";
  return u;
}

}  // namespace autopath::control
