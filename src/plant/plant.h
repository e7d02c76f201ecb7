// What the control stack sees of any vehicle: the MuJoCo model, the dynamic bicycle model, or the real
// car behind its drive-by-wire kit. One interface so a controller never knows which it drives.
//
// Time. Every plant has a clock (`time_s()`, seconds since Reset). A simulated plant's clock moves only
// in AdvanceTo(); a wall-clock plant's moves by itself, and AdvanceTo(t) returns once that wall time
// has come (pacing the runner in real time). The runner is written against this and never sleeps.
//
// Commands are drive-by-wire level (longitudinal acceleration request, road-wheel steering angle
// request), stamped with the plant time they were computed for; a plant latches the newest until the
// next. Measurements are stamped with the plant time they were taken at; a plant whose measurements
// come from a bus may hand back an old one, and the caller sees how old from the stamp.
//
// Faults. status() says ok or fault with a reason (a stale measurement, a fault bit on the car, a
// driver override, a diverged simulation). Once faulted a plant stays faulted until Reset; it keeps
// answering calls without throwing.
//
// Capabilities only some plants have are offered here too, each as an optional answer (nullopt from a
// plant without it), so that callers (the runner's collision count, the video) ask the interface
// instead of casting to a plant type: obstacle_contacts() (ground truth a simulator knows) and
// mujoco_scene() (the MuJoCo model and state, for a renderer to draw).
//
// The public calls are non-virtual: they check their arguments and forward to the Do...() overrides.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/geometry.h"
#include "common/moving_obstacle.h"

// MuJoCo's model and state types, forward-declared: this header does not include mujoco.h.
struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace autopath::plant {

// A full state to reset a simulated vehicle to. Pose is the rear-axle centre.
struct VehicleState {
  Pose2 pose;
  double speed_mps = 0.0;        // longitudinal speed
  double steer_rad = 0.0;        // road-wheel angle: the bicycle-equivalent angle of the two front wheels'
                                 // Ackermann pair (plant/ackermann.h), turning radius L / tan at the rear axle
};

struct Command {
  double stamp_s = 0.0;          // plant time the command was computed for
  double accel_mps2 = 0.0;       // longitudinal acceleration request (negative brakes)
  double steer_rad = 0.0;        // road-wheel steering angle request
};

// Wheel order in every array: front left, front right, rear left, rear right.
enum WheelIndex { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };

struct Measurement {
  double stamp_s = 0.0;          // plant time of the measurement
  Pose2 pose;                    // rear-axle centre, world frame
  double speed_mps = 0.0;        // longitudinal velocity, body frame
  double lateral_speed_mps = 0.0;  // lateral velocity at the centre of mass, body frame (left +)
  double yaw_rate_radps = 0.0;
  double steer_rad = 0.0;        // measured road-wheel angle (what the steering angle sensor reads: the
                                 // servo's angle, before the steering compliance)
  std::array<double, 4> wheel_speed_radps{};
  double long_accel_mps2 = 0.0;  // at the centre of mass, body frame
  double lat_accel_mps2 = 0.0;
};

struct PlantStatus {
  enum class Code { kOk, kFault };
  Code code = Code::kOk;
  std::string reason;            // empty when ok
  bool ok() const { return code == Code::kOk; }
};

enum class ClockKind { kSimulated, kWallClock };

// Ground truth for evaluation, not a sensor (no controller sees it): what touched an obstacle.
struct ObstacleContacts {
  std::int64_t steps = 0;        // physics steps since Reset in which any part of the car touched an obstacle
  Pose2 pose;                    // the car's pose (as Measure reports it) at the first step of the latest run
                                 // of contact steps; the start pose before any
};

// A simulated MuJoCo scene, read only: its positions are current after every AdvanceTo and Reset.
struct MujocoScene {
  const mjModel* model = nullptr;
  const mjData* data = nullptr;
};

class Plant {
 public:
  virtual ~Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Puts the vehicle in `state` at time 0 and clears any fault. A wall-clock plant (the car) cannot be
  // teleported: it takes `state` as its initial estimate and starts its clock.
  void Reset(const VehicleState& state);

  // Latches `command` until the next Apply. Non-finite values are refused (the plant faults and keeps
  // the last good command); out-of-range values are clamped to the vehicle's limits by the plant.
  void Apply(const Command& command);

  // Advances the plant to time `t_s`. Simulated plants integrate; wall-clock plants return once that
  // time has come. A time not after time_s() returns at once.
  void AdvanceTo(double t_s);

  Measurement Measure() const { return DoMeasure(); }
  PlantStatus status() const { return DoStatus(); }
  double time_s() const { return DoTime(); }
  ClockKind clock() const { return DoClock(); }
  // Human-readable name for logs ("mujoco", "bicycle", "dbw").
  std::string name() const { return DoName(); }
  // The obstacle contacts of a plant that simulates them (the MuJoCo plant); nullopt otherwise.
  std::optional<ObstacleContacts> obstacle_contacts() const { return DoObstacleContacts(); }
  // The MuJoCo scene a plant simulates (the MuJoCo plant); nullopt otherwise.
  std::optional<MujocoScene> mujoco_scene() const { return DoMujocoScene(); }
  // The moving items' trajectories (issue 16, item 2) for a plant that simulates their bodies (the
  // MuJoCo plant: kinematic bodies it moves every step; others ignore it). `world` (or nullptr: the
  // bodies stand still) must outlive its use; the runner sets it for a run and clears it after.
  void SetMovingWorld(const MovingWorld* world) { DoSetMovingWorld(world); }

 protected:
  Plant() = default;

 private:
  virtual void DoReset(const VehicleState& state) = 0;
  virtual void DoApply(const Command& command) = 0;
  virtual void DoAdvanceTo(double t_s) = 0;
  virtual Measurement DoMeasure() const = 0;
  virtual PlantStatus DoStatus() const = 0;
  virtual double DoTime() const = 0;
  virtual ClockKind DoClock() const = 0;
  virtual std::string DoName() const = 0;
  // Called instead of DoApply when a command is refused; the plant records the fault.
  virtual void DoRefuse(const std::string& reason) = 0;
  // The optional capabilities: none unless a plant overrides them.
  virtual std::optional<ObstacleContacts> DoObstacleContacts() const { return std::nullopt; }
  virtual std::optional<MujocoScene> DoMujocoScene() const { return std::nullopt; }
  virtual void DoSetMovingWorld(const MovingWorld* /*world*/) {}
};

}  // namespace autopath::plant
