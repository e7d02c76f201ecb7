// Keeps a planned path valid as the car drives (issue 6, item 3; used first by the lattice pursuit stack):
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
// Planning off the control tick (issue 12, item 1): plans run on a PlannerWorker (planner_worker.h)
// and arrive after their latency; Step never waits for one on a real-time stack. Until a replan's
// result arrives the car keeps the path it has (the speed governor holds it to a speed it can stop
// from before anything now seen on it); a reason to replan that comes up while a plan is in flight
// (an obstacle seen meanwhile) is kept and submitted the tick the worker is free. The lead of a replan
// grows by the distance the car covers in the largest planner latency seen so far, so the new path
// still starts ahead of the car when it arrives.
//
// Choices: obstacles are static once seen (the scenarios' items do not move), so memory is keyed by id and
// a report more than `moved_threshold_m` from the remembered pose counts as new; a stray replan waits
// `min_replan_interval_s` after the last replan so a car that cannot follow a path does not replan
// every tick.
// Imperfect perception (issue 16, item 3; perception/upstream_errors.h): the remembered position of an
// obstacle is the running mean of its reports (the last `kMeanWindow` weigh most), so position noise
// does not read as a moved obstacle every tick; with exact reports the mean is the report, bit for bit.
// And an obstacle is forgotten once the sensor (SetSensor) should have seen it for `forget_after_s`
// (inside the cone at the car's pose, not hidden by another remembered obstacle: perception.h's
// rules) and nothing reported it: a false detection, or an item that was never where it was reported,
// stops blocking the road shortly after it is gone, while a detection missed for a tick or two, or an
// item out of view, stays remembered.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/obstacle.h"
#include "control/controller.h"
#include "control/planner_worker.h"
#include "perception/perception.h"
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
  double forget_after_s = 0.5;       // see the header; only with a sensor (SetSensor)
  PlannerLatency planner_latency;    // when a plan's result arrives in simulated time (planner_worker.h)

  // Ceres style (common/invalid_config.h): every rule on the fields, the ranges of controllers/*.yaml.
  bool IsValid(std::string* error) const;
};

class PathSupervisor {
 public:
  // `checker` is the supervisor's own (the control thread's): it holds the remembered obstacles for
  // the checks of the path ahead, and must outlive the supervisor. `plan` runs on the worker with the
  // remembered obstacles at submit time (planner_worker.h); `real_time`: the stack runs on the wall
  // clock. Throws std::invalid_argument for an invalid config.
  PathSupervisor(const PathSupervisorConfig& config, collision::CollisionChecker* checker, PlannerWorker::PlanFn plan,
                 bool real_time = false);

  struct Update {
    bool replanned = false;          // a plan's result arrived this step (it may have failed)
    bool path_changed = false;       // path() is a new path
    bool has_path = false;
    bool planning = false;           // a plan is in flight
    std::string message;             // why it replanned, or why there is no path
    planning::PlanResult last_plan;  // the figures of the plan that arrived this step, if any
    double plan_latency_s = 0.0;     // that plan's latency (PlannerWorker::Result::latency_s)
  };

  // The sensor the reports come from (the car's cone and mount): with it, obstacles the sensor should
  // see and does not are forgotten (see the header); without it, none is.
  void SetSensor(const scenario::SensorCone& cone, const perception::SensorMount& mount);

  // One control tick: takes in `perceived`, hands over a plan that is due, asks for one if needed.
  Update Step(double t_s, const plant::Measurement& m, const std::vector<Obstacle>& perceived);

  const std::vector<planning::PathPoint>& path() const { return path_; }
  const std::vector<Obstacle>& known_obstacles() const { return known_list_; }
  int plans() const { return plans_; }
  // The latency of the plan whose result the last Step took in, if it took one.
  std::optional<double> taken_latency_s() const { return taken_latency_s_; }

 private:
  // Takes in this tick's reports at the car's pose `car`: why the remembered obstacles changed ("" if
  // they did not).
  std::string Remember(double t_s, const Pose2& car, const std::vector<Obstacle>& perceived);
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
  // Takes in a plan's result: the new path, or the current one kept, or none (see the header).
  void TakeResult(PlannerWorker::Result result, const Vec2& car, Update* u);
  void TakeDueResult(double t_s, const Vec2& car, Update* u);

  // What a plan in flight was asked for, to take its result in.
  struct Request {
    std::string why;
    bool new_obstacle = false;
    int nearest = 0;                 // the car's nearest path point then
    Start start;
  };

  PathSupervisorConfig config_;
  collision::CollisionChecker* checker_;
  struct Track {
    Vec2 mean = Vec2::Zero();        // of the reports
    int reports = 0;
    double expected_unseen_since_s = -1.0;   // since when the sensor should see it and nothing reports it
  };
  std::map<std::string, Obstacle> known_;
  std::map<std::string, Track> tracks_;
  std::vector<Obstacle> known_list_;
  std::optional<std::pair<scenario::SensorCone, perception::SensorMount>> sensor_;
  std::vector<planning::PathPoint> path_;
  double last_plan_t_s_ = -1e9;
  int plans_ = 0;
  std::optional<double> taken_latency_s_;
  Request request_;                  // the plan in flight, if worker_.busy()
  // Why the remembered obstacles changed since the last plan was asked for ("" if they did not): a
  // plan in flight did not know of it, so it is replanned for once the worker is free.
  std::string pending_obstacle_change_;
  PlannerWorker worker_;             // last: its thread stops before the state above goes
};

// What a stack answers on a tick its supervisor has no path: at standstill with the first plan (or a
// replan) in flight, held (a zero request) with the steering where it is, status ok; otherwise kFailed with the
// supervisor's reason, and the runner's stop takes the car.
TickOutput NoPathOutput(const PathSupervisor::Update& u, const plant::Measurement& m);

}  // namespace autopath::control
