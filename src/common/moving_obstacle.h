// Moving items (issue 16, item 2): pedestrians, cyclists and cars that walk or drive a path of
// waypoints once something starts them. The position of an item is a function of the time since its
// trigger (StateAt): the runner (clearance, perception), the bicycle plant's world and the MuJoCo
// plant's kinematic (mocap) bodies all read it, so every part of a run sees the same trajectory.
//
// Choices:
// - Timing: a constant `speed_mps` along the whole path, or `times_s`, the time of each waypoint after
//   the trigger (the first 0, strictly increasing); between waypoints the item moves in a straight line
//   at constant speed, facing its direction of travel. Before its trigger it stands at its first
//   waypoint, facing the first leg; after its last waypoint it stands there, facing the last leg.
// - Triggers are latched on the control ticks (MovingWorld::Update, from the runner): at a time, or at
//   the first tick the car's front bumper centre is within `distance_m` of the first waypoint. A tick
//   grid is what a test rig's trigger has too, and it makes the trajectory one function of the tick
//   times, whichever plant steps in between.
// - Shapes: a pedestrian is an upright cylinder, a cyclist and a car boxes along their heading;
//   default sizes (scenarios/README.md): pedestrian 0.3 m radius, 1.75 m tall; cyclist 1.8 x 0.6 m,
//   1.7 m tall; car 4.5 x 1.85 m, 1.5 m tall.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"

namespace autopath {

struct MovingTrigger {
  enum class Kind { kTime, kDistance };
  Kind kind = Kind::kTime;
  double t_s = 0.0;                  // kTime: starts at this run time
  double distance_m = 0.0;           // kDistance: starts when the car's front is this close to waypoint 0
};

struct MovingObstacle {
  std::string id;                    // unique among the scenario's obstacles and moving items
  ObstacleKind kind = ObstacleKind::kPedestrian;   // kPedestrian, kCyclist or kCar
  double radius_m = 0.0;             // pedestrian
  double length_m = 0.0;             // cyclist, car
  double width_m = 0.0;
  double height_m = 0.0;
  std::vector<Vec2> waypoints;       // at least two
  double speed_mps = 0.0;            // > 0: constant speed; 0: times_s gives the timing
  std::vector<double> times_s = {};  // one per waypoint when speed_mps is 0
  MovingTrigger trigger = {};
};

// Whether `kind` is one of the moving kinds.
bool IsMovingKind(ObstacleKind kind);

// The default size of a moving kind (see the header): radius_m, length_m, width_m, height_m set.
MovingObstacle DefaultMovingSize(ObstacleKind kind);

// The size of an item of any kind when a scenario leaves it out (and of the parked cars a parking
// lot's occupied slots hold, map/road_map.h): a cylinder's radius, a box's length and width, a height.
struct ItemSize {
  double radius_m, length_m, width_m, height_m;
};
ItemSize DefaultItemSize(ObstacleKind kind);

// Where `item` is `since_trigger_s` after its trigger (negative: not started), as a body with its
// velocity (world frame, m/s; zero while it stands).
Obstacle MovingBodyAt(const MovingObstacle& item, double since_trigger_s);

// A reported moving item `item` after `dt_s` at its velocity (Obstacle::velocity): the constant-velocity
// prediction the stack makes (control/moving_prediction.h).
Obstacle PredictedAt(const Obstacle& item, double dt_s);

// The time from the trigger to the last waypoint.
double MovingDuration(const MovingObstacle& item);

// The moving items of a run and their latched triggers (see the header).
class MovingWorld {
 public:
  MovingWorld() = default;
  explicit MovingWorld(std::vector<MovingObstacle> items);

  // Clears the triggers (a new run).
  void Reset();
  // Latches the triggers due at tick time `t_s` for a car whose front bumper centre is at `car_front`.
  void Update(double t_s, const Vec2& car_front);
  // Every item's body at `t_s` (ids as the items'), in the items' order.
  std::vector<Obstacle> Bodies(double t_s) const;
  // Item `i`'s body at `t_s`.
  Obstacle Body(std::size_t i, double t_s) const;

  const std::vector<MovingObstacle>& items() const { return items_; }
  bool empty() const { return items_.empty(); }

 private:
  std::vector<MovingObstacle> items_;
  std::vector<std::optional<double>> started_s_;   // per item: its trigger's time, once latched
};

}  // namespace autopath
