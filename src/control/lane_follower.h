// The testbed's lane follower: drives the lane the car starts in, through the lanes' successors, to
// the map point nearest the goal, with a PathTracker (pure pursuit and a speed profile). It ignores
// obstacles: it is the simplest real end-to-end controller, for the testbed before a planner drives.
// So it has no stop governor either (it knows no obstacle to stop before); its lane route is its stop
// path.
#pragma once

#include <memory>
#include <optional>

#include "control/controller.h"
#include "control/path_tracker.h"

namespace autopath::control {

struct LaneFollowerConfig {
  PathTrackerConfig tracker;
  double max_start_offset_m = 3.0;     // the start must be this close to a lane of its heading
};

// The lane route from the lane point nearest `from` (heading within 90 degrees) along successors to the
// point nearest `to` on any lane reachable that way; empty when there is none. Breadth-first over
// successors, so the route with the fewest lanes is taken.
std::vector<int> LaneRoute(const map::RoadMap& map, const Pose2& from, const Vec2& to, double max_offset_m);

class LaneFollower final : public Controller {
 public:
  LaneFollower(const LaneFollowerConfig& config, double period_s);

 private:
  void DoReset(const ControllerContext& context) override;
  TickOutput DoTick(const TickInput& input) override;
  std::string DoName() const override { return "lane_follower"; }

  LaneFollowerConfig config_;
  double period_s_;
  std::optional<PathTracker> tracker_;
  std::string failure_;                // why the reset found no route, if it did not
};

}  // namespace autopath::control
