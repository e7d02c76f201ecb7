// The corridor MPC as one piece a controller stack can wrap (issue 6, item 5): given the planner's
// path, the map, the perceived obstacles and a measurement, it builds the corridor (section III-B),
// runs the SCP corridor MPC (section III-C) and returns the command with what the video draws. It
// knows nothing of the planner or the plant; the stack decides when to replan and what to do when
// the status is not usable (keep the last plan, then a controlled stop).
//
// Choices:
// - SetPlan with the same path and obstacles as before is a no-op; a new path drops the MPC's warm
//   start, new obstacles alone keep it (the corridor is rebuilt either way).
// - Stopping is outside the spatial MPC (its model needs v > 0): within one step d of the path's end
//   the tracker brakes with the deceleration that stops the car at the end, at most max_accel_mps2,
//   and holds the steering; the status says so.
// - Visuals: `path` is the planner's path, `trajectory` the MPC's plan; corridor_left/right are the
//   feet of the footprint centres on the half-planes (the boundary moved in by margin and buffer:
//   the line the car's side keeps to), boundary_points_left/right the boundary points the half-planes
//   pass through.
// Never throws after construction. Not thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/obstacle.h"
#include "corridor/corridor.h"
#include "map/map_index.h"
#include "map/road_map.h"
#include "mpc/corridor_mpc.h"
#include "mpc/reference.h"
#include "planning/plan_result.h"

namespace autopath::mpc {

struct TrackerOutput {
  enum class Code { kDriving, kStopping, kNoPlan, kMpcFailed };
  Code code = Code::kNoPlan;
  std::string message;
  bool ok() const { return code == Code::kDriving || code == Code::kStopping; }
  double accel_mps2 = 0.0;          // command: longitudinal acceleration
  double steer_rad = 0.0;           // command: road-wheel angle
  MpcResult mpc;                    // the solve of this tick (empty when stopping or without a plan)
  // What the video draws (world frame), as control::Visuals wants them.
  std::vector<Vec2> path;
  std::vector<Vec2> trajectory;
  std::vector<Vec2> corridor_left;
  std::vector<Vec2> corridor_right;
  std::vector<Vec2> boundary_points_left;
  std::vector<Vec2> boundary_points_right;
};

class CorridorMpcTracker {
 public:
  // `map` must outlive the tracker. Throws std::invalid_argument when a config is not valid.
  CorridorMpcTracker(const map::RoadMap& map, const MpcConfig& mpc, const corridor::CorridorConfig& corridor,
                     const SpeedProfile& speed);
  ~CorridorMpcTracker();

  // A new plan or a new obstacle set. False with a message (and no plan) when the path is unusable.
  bool SetPlan(const std::vector<planning::PathPoint>& path, const std::vector<Obstacle>& obstacles,
               std::string* message);
  bool has_plan() const { return corridor_->has_path(); }
  // The moving items perceived now, for the corridor's per-step predictions (Corridor::SetMoving).
  void SetMoving(std::vector<Obstacle> moving) { corridor_->SetMoving(std::move(moving)); }

  // One control tick from the measured state; `previous_accel_mps2` is the acceleration commanded
  // last tick; `stop` caps the speed reference (BuildReference), its arc length along the plan's path.
  // Without a plan it brakes at SpeedProfile::stop_decel_mps2 (code kNoPlan).
  TrackerOutput Tick(const MpcState& measured, double previous_accel_mps2, const StopPoint& stop = {});

  const CorridorMpc& mpc() const { return *mpc_; }
  void SetTickBudget(double seconds) { mpc_->SetTickBudget(seconds); }   // CorridorMpc::SetTickBudget
  const corridor::Corridor& corridor() const { return *corridor_; }

 private:
  std::unique_ptr<map::MapIndex> index_;
  std::unique_ptr<corridor::Corridor> corridor_;
  std::unique_ptr<CorridorMpc> mpc_;
  SpeedProfile speed_;
  std::vector<planning::PathPoint> path_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace autopath::mpc
