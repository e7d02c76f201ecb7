// The aUToPath stack in closed loop (issue 6, item 3): a planner (the hybrid planner of section III-A,
// or the lattice planner alone for the paper's baseline) against the obstacles perception has
// reported, a PathSupervisor keeping the path valid (replanning when an obstacle appears or the car
// strays, reusing the planner's reverse tree, built once per destination), and the corridor MPC
// (sections III-B and III-C) turning the path into a trajectory and its commands. The planning half
// (planner, supervisor) is the SupervisedPlanner both planning stacks share (supervised_planner.h); the
// hybrid planner is seeded with the scenario's seed, so a run is reproducible for a seed.
//
// Real time (issue 12, item 1): the planner runs beside the tick (path_supervisor.h, planner_worker.h);
// on a real-time stack (the car) the MPC's solve gets 60 % of the control period as its wall-clock
// budget (CorridorMpc::SetTickBudget), the rest left for the corridor, the limits and the link; a tick
// whose solve cannot finish in it falls back as a failed solve does. In simulation there is no budget:
// the tick's cost is charged as the command's latency instead, so runs stay reproducible.
//
// Fallbacks, as the brief asks: when the MPC fails on a tick, the car follows the last good MPC
// trajectory with the path tracker while that trajectory lasts and at most `mpc_failure_grace_s`; when
// the planner has no path (or the grace runs out), the stack reports kFailed with the reason and the
// runner brings the car to a controlled stop. The speed reference is capped by the stop governor
// (control/stop_governor.h) along the path; every tick with a path reports it as the stop path.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "control/controller.h"
#include "control/path_tracker.h"
#include "control/stop_governor.h"
#include "control/supervised_planner.h"
#include "corridor/corridor.h"
#include "mpc/corridor_mpc_tracker.h"
#include "mpc/mpc_config.h"
#include "mpc/reference.h"

namespace autopath::control {

struct MpcStackConfig {
  PlanningConfig planning;              // the planner (lattice or hybrid), its lattice, collision model, supervisor
  mpc::MpcConfig mpc;
  corridor::CorridorConfig corridor;
  mpc::SpeedProfile speed;
  StopGovernorConfig governor;          // caps the speed reference: the car can always stop
  PathTrackerConfig fallback_tracker;   // follows the last good MPC trajectory when the MPC fails
  double mpc_failure_grace_s = 1.0;
};

class MpcStack final : public Controller {
 public:
  // `name` is the stack's name in logs and metrics. Throws std::invalid_argument for an invalid config.
  MpcStack(std::string name, const MpcStackConfig& config, double period_s);
  ~MpcStack() override;

 private:
  void DoReset(const ControllerContext& context) override;
  TickOutput DoTick(const TickInput& input) override;
  std::string DoName() const override { return name_; }

  // The tick before the time-domain command limits: plan, corridor, MPC or fallback.
  TickOutput Step(const TickInput& input);
  // Within one MPC step of a traffic light's stop (StopGovernor::at_stop_line), `to_stop_m` ahead: brakes
  // to stand still there outside the MPC (as the tracker does at the path's end: the spatial MPC needs
  // v > 0 and meets a falling speed reference only asymptotically, so it would creep over the line),
  // holding the steering; the time-domain limits still apply. The MPC takes over again on green.
  TickOutput HoldAtStopLine(double t_s, const plant::Measurement& m, double to_stop_m);
  // Follows the last good MPC trajectory; kFailed once it is used up or the grace has passed.
  TickOutput Fallback(const TickInput& input, const std::string& why);

  std::string name_;
  MpcStackConfig config_;
  double period_s_;
  VehicleParams vehicle_;
  // Built at Reset.
  std::optional<SupervisedPlanner> planning_;
  std::unique_ptr<mpc::CorridorMpcTracker> mpc_;
  std::optional<StopGovernor> governor_;
  std::vector<Pose2> path_poses_;      // the supervisor's path, as poses
  std::optional<PathTracker> fallback_;
  plant::Command last_command_;        // the last command sent, for the time-domain limits
  double last_good_mpc_t_s_ = -1.0;
  std::vector<Pose2> last_good_trajectory_;
  bool fallback_active_ = false;
};

}  // namespace autopath::control
