// The lattice stack of the testbed (issue 4, item 6): the lattice planner plans over the map against the
// obstacles perception has reported, a PathSupervisor keeps the path valid (replanning when an obstacle
// appears or the car strays), and the PathTracker drives it. It is the paper's "Lattice" baseline with
// a plain path tracker in place of the corridor MPC. The tracker's speed reference is capped by the
// stop governor (control/stop_governor.h); every tick with a path reports it as the stop path.
#pragma once

#include <memory>
#include <optional>

#include "collision/collision_checker.h"
#include "control/controller.h"
#include "control/path_supervisor.h"
#include "control/path_tracker.h"
#include "control/stop_governor.h"
#include "control/tiered_planner.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_planner.h"

namespace autopath::control {

struct LatticeTrackerConfig {
  PathTrackerConfig tracker;
  planning::LatticeConfig lattice;
  planning::LatticePlannerConfig planner;
  collision::CollisionConfig collision;
  PathSupervisorConfig supervisor;
  StopGovernorConfig governor;
  double preferred_margin_m = 0.0;      // the planner tries this margin first (tiered_planner.h)
};

class LatticeTracker final : public Controller {
 public:
  // Throws std::invalid_argument for an invalid config.
  LatticeTracker(const LatticeTrackerConfig& config, double period_s);
  ~LatticeTracker() override;

 private:
  void DoReset(const ControllerContext& context) override;
  TickOutput DoTick(const TickInput& input) override;
  std::string DoName() const override { return "lattice_tracker"; }
  TickOutput Step(const TickInput& input);   // the tick before its plan latency is recorded

  LatticeTrackerConfig config_;
  double period_s_;
  const map::RoadMap* map_ = nullptr;
  // Built at Reset, in this order (each refers to the ones before).
  std::optional<planning::LatticeGraph> graph_;
  std::optional<map::MapIndex> index_;
  std::optional<collision::CollisionChecker> checker_;        // the supervisor's (control thread)
  std::optional<TieredPlanner> planner_;                      // the planner thread's
  std::optional<PathSupervisor> supervisor_;
  std::optional<PathTracker> tracker_;
  std::optional<StopGovernor> governor_;
  std::string destination_error_;
};

}  // namespace autopath::control
