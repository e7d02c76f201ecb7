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

PathSupervisor::Update PathSupervisor::Step(double t_s, const plant::Measurement& m,
                                            const std::vector<Obstacle>& perceived) {
  Update u;
  const bool new_obstacle = Remember(perceived);
  const bool interval_passed = t_s - last_plan_t_s_ >= config_.min_replan_interval_s;
  std::string why;
  if (path_.empty()) {
    if (plans_ == 0) why = "first plan";
    else if (interval_passed || new_obstacle) why = "no path yet";
  } else if (new_obstacle) {
    why = "new obstacle seen";
  } else if (const double distance = Nearest(m.pose.position()).first;
             distance > config_.stray_threshold_m && interval_passed) {
    why = "strayed " + std::to_string(distance) + " m from the path";
  }
  if (!why.empty()) {
    u.replanned = true;
    ++plans_;
    last_plan_t_s_ = t_s;
    u.last_plan = plan_(m.pose);
    const int nearest = path_.empty() ? 0 : Nearest(m.pose.position()).second;
    const bool keep_current = !path_.empty() && u.last_plan.IsSolutionUsable() && new_obstacle &&
                              AheadIsFree(nearest) &&
                              u.last_plan.length_m > path_.back().s_m - path_[nearest].s_m - config_.improvement_threshold_m;
    if (keep_current) {
      u.message = "kept the path (" + why + "): still clear, and no shorter one";
    } else if (u.last_plan.IsSolutionUsable()) {
      path_ = u.last_plan.path;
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
