// The lattice pursuit stack of the testbed (issue 4, item 6; named LatticeTracker and
// controllers/lattice_tracker.yaml until issue 14, item 7: a whole stack, where "tracker" elsewhere
// means what turns a given path into commands, PathTracker's pure pursuit or mpc::CorridorMpcTracker):
// the lattice planner (or any planner its file names) plans over the map against the
// obstacles perception has reported, a PathSupervisor keeps the path valid (replanning when an obstacle
// appears or the car strays; both are the SupervisedPlanner the planning stacks share,
// supervised_planner.h), and the PathTracker drives it. It is the paper's "Lattice" baseline with
// a plain path tracker in place of the corridor MPC. The tracker's speed reference is capped by the
// stop governor (control/stop_governor.h); every tick with a path reports it as the stop path.
#pragma once

#include <optional>

#include "control/controller.h"
#include "control/path_tracker.h"
#include "control/stop_governor.h"
#include "control/supervised_planner.h"

namespace autopath::control {

struct LatticePursuitStackConfig {
  PathTrackerConfig tracker;
  PlanningConfig planning;              // the planner (the lattice planner in the shipped file), collision, supervisor
  StopGovernorConfig governor;
};

class LatticePursuitStack final : public Controller {
 public:
  // Throws std::invalid_argument for an invalid config.
  LatticePursuitStack(const LatticePursuitStackConfig& config, double period_s);
  ~LatticePursuitStack() override;

 private:
  void DoReset(const ControllerContext& context) override;
  TickOutput DoTick(const TickInput& input) override;
  std::string DoName() const override { return "lattice_pursuit"; }
  TickOutput Step(const TickInput& input);   // the tick before its plan latency is recorded

  LatticePursuitStackConfig config_;
  double period_s_;
  const map::RoadMap* map_ = nullptr;
  // Built at Reset.
  std::optional<SupervisedPlanner> planning_;
  std::optional<PathTracker> tracker_;
  std::optional<StopGovernor> governor_;
};

}  // namespace autopath::control
