// The high-fidelity plant: models/bolt_euv.xml in MuJoCo 2.2.2, with the project's tyre model on
// MuJoCo's contact normal loads (plant/tyre_model.h), the car's own longitudinal controller
// (plant/longitudinal_controller.h), the rate-limited steering servo with Ackermann geometry, and
// rolling resistance and aero drag applied by the plant.
//
// One physics step (timestep_s, 2 ms):
//  1. the servo and the longitudinal controller run on the last measurement; they set the two
//     steering position targets, the two front drive torques and the four brake torques (each spin
//     joint's frictionloss);
//  2. mj_step1 (kinematics, contacts);
//  3. per wheel, the tyre force from the wheel's slip at its floor contact and the normal load of the
//     previous step's contact solution (a 2 ms lag), applied at the contact point; rolling
//     resistance as a torque on each spin joint; aero drag at the chassis;
//  4. mj_step2 (constraint solve, Euler integration); the wheels' normal loads are read back.
// The scene is built in memory: the template models/scene.xml (a floor plane, the sky, the light, and
// includes of the car and the items files) filled in with the obstacles' assets and one static body
// per obstacle, and the traffic lights' bodies (their lit lamps mocap bodies the plant moves to show
// each light's phase), loaded from an mjVFS.
//
// Faults: a non-finite state, MuJoCo's bad-acceleration reset, a MuJoCo error, the car rolled over,
// or a speed above 100 m/s; after that the model is frozen (the clock still runs) until Reset.
// Deterministic: the same configuration, obstacles and calls give bit-identical trajectories.
//
// model() and data() (also offered through Plant::mujoco_scene()) are for the renderer (read only);
// positions in data() are current after every AdvanceTo and Reset. The mjModel/mjData types are
// forward-declared (plant/plant.h): this header does not include mujoco.h.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "common/obstacle.h"
#include "common/traffic_light.h"
#include "plant/plant.h"
#include "plant/vehicle_model_config.h"

namespace autopath::plant {

// The project's models/ folder, as configured at build time.
std::string DefaultModelDir();

struct MujocoPlantConfig {
  VehicleModelConfig model;
  std::string model_dir = DefaultModelDir();  // holds scene_file, car_file and items_file
  std::string scene_file = "scene.xml";        // the scene's template (models/scene.xml says what it holds)
  std::string car_file = "bolt_euv.xml";
  std::string items_file = "items.xml";
  // Reset lets the car settle on its suspension (at rest, brakes held) for this long before it
  // puts the requested speed on it; the clock starts after.
  double settle_time_s = 0.3;
  double floor_half_size_m = 1000.0;

  bool IsValid(std::string* error) const;
};

// The scene's MJCF text (for inspection and tests): the template filled in, with a kinematic (mocap)
// body per moving item at its start and the traffic lights' bodies. Throws InputError for an invalid
// obstacle, and for a template that cannot be read or names a placeholder the plant does not fill.
std::string BuildSceneXml(const MujocoPlantConfig& config, const std::vector<Obstacle>& obstacles,
                          const std::vector<MovingObstacle>& moving = {}, const std::vector<TrafficLight>& lights = {});

class MujocoPlant final : public Plant {
 public:
  // Loads the scene. Throws autopath::InputError for an invalid config or obstacle, a missing or
  // malformed model file (naming the file and, where MuJoCo gives one, the line), or a model whose
  // mass, wheelbase, track, wheel radius, spin inertias or steering stiffness disagree with
  // config.model. The moving items' bodies stand at their starts until SetMovingWorld gives their
  // trajectories (the same items, in the same order); each step then puts them where the world says.
  // `lights` (issue 16, item 1) are drawn as bodies whose lit lamp shows each light's phase
  // (common/traffic_light.h's PhaseAt) at the plant's time after every AdvanceTo and Reset; they are
  // looks only, touching nothing.
  explicit MujocoPlant(const MujocoPlantConfig& config = {}, const std::vector<Obstacle>& obstacles = {},
                       const std::vector<MovingObstacle>& moving = {}, const std::vector<TrafficLight>& lights = {});
  ~MujocoPlant() override;

  const mjModel* model() const;
  const mjData* data() const;
  const MujocoPlantConfig& config() const;

  // Normal load on each tyre from the last step's contact solution [N] (0: off the ground), in
  // WheelIndex order, and the z component of the chassis' up axis (1 = level).
  std::array<double, 4> wheel_loads_n() const;
  double chassis_up_z() const;
  // The bicycle-equivalent angle of the two front wheels as they stand (servo angle plus the
  // compliance steer); Measurement::steer_rad is the servo's angle, as the car's sensor reads it.
  double road_wheel_steer_rad() const;
  // Ground truth for evaluation, not a sensor: physics steps since Reset in which any part of the car
  // touched an obstacle (a contact in MuJoCo's solution). Also offered as Plant::obstacle_contacts().
  std::int64_t obstacle_contact_steps() const;
  // The chassis pose (as Measure reports it) at the first step of the latest run of contact steps; the
  // start pose before any.
  Pose2 obstacle_contact_pose() const;
  // Shows the lights' phases at `t_s` in data() (for a display-only scene, which is not advanced).
  void ShowTrafficLights(double t_s);

 private:
  struct Impl;

  void DoReset(const VehicleState& state) override;
  void DoApply(const Command& command) override;
  void DoAdvanceTo(double t_s) override;
  Measurement DoMeasure() const override;
  PlantStatus DoStatus() const override;
  double DoTime() const override;
  ClockKind DoClock() const override { return ClockKind::kSimulated; }
  std::string DoName() const override { return "mujoco"; }
  void DoRefuse(const std::string& reason) override;
  std::optional<ObstacleContacts> DoObstacleContacts() const override {
    return ObstacleContacts{obstacle_contact_steps(), obstacle_contact_pose()};
  }
  std::optional<MujocoScene> DoMujocoScene() const override { return MujocoScene{model(), data()}; }
  void DoSetMovingWorld(const MovingWorld* world) override;

  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::plant
