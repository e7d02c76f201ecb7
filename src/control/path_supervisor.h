// Keeps a planned path valid as the car drives (issue 6, item 3; used first by the lattice tracker):
// remembers every obstacle perception has reported, and replans from the car's pose when a new obstacle
// appears (or a known one moves) or when the car strays from the path by more than
// `stray_threshold_m`. The world is static once seen, so a path can only become blocked when an
// obstacle appears: that replan covers it. When a replan fails the last good path is kept while it is
// still clear of every known obstacle (checked up to `check_horizon_m` ahead); once it is not, the
// supervisor has no path and says why. A replan for a new obstacle whose current path is still clear
// replaces it only if the new path is shorter than what remains of the current one by
// `improvement_threshold_m`: a car mid-manoeuvre keeps a path it can still drive rather than swerving to a
// marginally better one.
//
// Where a replan starts: while the car is on its path (within stray_threshold_m), from the path point
// `replan_lead_m` ahead of the car, and the new path keeps the current one up to that point. The
// planner then plans from a pose on the old path rather than from the measured one, so a replan a tick
// earlier or later (a real-time run through the drive-by-wire plant against a simulated one) gives the
// same path where the old path still leads to it, instead of a new connection from wherever the car
// happened to be. A stray replan, a first plan, or one whose lead stretch is no longer clear starts from
// the car's pose; replan_lead_m = 0 always does.
//
// Choices: obstacles are static once seen (the scenarios' items do not move), so memory is keyed by id and
// a report more than `moved_threshold_m` from the remembered pose counts as new; a stray replan waits
// `min_replan_interval_s` after the last replan so a car that cannot follow a path does not replan
// every tick.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/obstacle.h"
#include "planning/plan_result.h"
#include "plant/plant.h"

namespace autopath::control {

struct PathSupervisorConfig {
  double stray_threshold_m = 1.5;
  double moved_threshold_m = 0.2;
  double min_replan_interval_s = 1.0;
  double check_horizon_m = 80.0;
  double improvement_threshold_m = 1.0;
  double replan_lead_m = 3.0;
};

class PathSupervisor {
 public:
  using PlanFn = std::function<planning::PlanResult(const Pose2& start)>;

  // `checker` holds the obstacles the planner plans against; the supervisor replaces them with the
  // remembered ones. Both must outlive the supervisor.
  PathSupervisor(const PathSupervisorConfig& config, collision::CollisionChecker* checker, PlanFn plan);

  struct Update {
    bool replanned = false;          // a new plan was made this step (it may have failed)
    bool path_changed = false;       // path() is a new path
    bool has_path = false;
    std::string message;             // why it replanned, or why there is no path
    planning::PlanResult last_plan;  // the figures of the plan made this step, if any
  };

  // One control tick: takes in `perceived`, replans if needed.
  Update Step(double t_s, const plant::Measurement& m, const std::vector<Obstacle>& perceived);

  const std::vector<planning::PathPoint>& path() const { return path_; }
  const std::vector<Obstacle>& known_obstacles() const { return known_list_; }
  int plans() const { return plans_; }

 private:
  bool Remember(const std::vector<Obstacle>& perceived);
  // The car's distance from the path and the index of the path point nearest it.
  std::pair<double, int> Nearest(const Vec2& p) const;
  bool AheadIsFree(int from_index) const;
  // The start of a replan and the stretch of the current path kept before it (see above); `nearest`
  // is the index of the path point nearest the car.
  struct Start {
    Pose2 pose;
    std::vector<planning::PathPoint> kept;   // from the car's nearest point up to the start, s from 0
    double s_m = 0.0;                        // the start's arc length after the kept stretch
  };
  Start ReplanStart(const plant::Measurement& m, int nearest, bool strayed) const;

  PathSupervisorConfig config_;
  collision::CollisionChecker* checker_;
  PlanFn plan_;
  std::map<std::string, Obstacle> known_;
  std::vector<Obstacle> known_list_;
  std::vector<planning::PathPoint> path_;
  double last_plan_t_s_ = -1e9;
  int plans_ = 0;
};

}  // namespace autopath::control
