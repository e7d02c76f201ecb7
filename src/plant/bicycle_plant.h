// The paper's own simulator (section IV): a dynamic bicycle model with linear tyres on the Bolt EUV's
// figures. It shares everything with the MuJoCo plant that is not the multibody: VehicleModelConfig
// (tyre parameters, road load, steering servo, the car's longitudinal controller, time step).
//
// Model. Planar rigid body (mass m, yaw inertia Iz) with states at the centre of mass (x, y, yaw,
// vx, vy, r). Each axle's lateral force is linear in its transient lateral slip:
//   F_y = C_axle * s_y (+ the tyre model's low-speed damping), C_axle = 2 Ky(Fz_static),
// with s_y the relaxation-length state of TyreModel (the same sigma_y as the MuJoCo tyres), so the
// model is well-posed at standstill. The front axle steers by the servo angle plus the steering
// compliance (pneumatic trail x F_y / steering stiffness, the same as the MuJoCo car's), and the
// aligning moments (-trail x F_y of both axles) act on the yaw, as they do on the MuJoCo car. Longitudinal:
// drive torque / R on the front axle, brakes as Coulomb forces, rolling resistance and aero drag, and
// the rotating parts' inertia in the longitudinal mass. No longitudinal tyre slip, no saturation, no
// load transfer: that is the point of the comparison with the MuJoCo plant. The car does not reverse.
// Integration: semi-implicit Euler at timestep_s.
#pragma once

#include <cstdint>

#include "plant/longitudinal_controller.h"
#include "plant/plant.h"
#include "plant/steering_servo.h"
#include "plant/tyre_model.h"
#include "plant/vehicle_model_config.h"

namespace autopath::plant {

struct BicyclePlantConfig {
  VehicleModelConfig model;
  // Ceres-style validation (see VehicleModelConfig::IsValid).
  bool IsValid(std::string* error) const { return model.IsValid(error); }
};

class BicyclePlant final : public Plant {
 public:
  // Throws autopath::InputError naming the bad field if `config` is invalid.
  explicit BicyclePlant(const BicyclePlantConfig& config = {});

  // Linear axle cornering stiffnesses [N/rad] the model runs with.
  double front_axle_stiffness_npr() const { return front_stiffness_; }
  double rear_axle_stiffness_npr() const { return rear_stiffness_; }
  const BicyclePlantConfig& config() const { return config_; }

 private:
  void DoReset(const VehicleState& state) override;
  void DoApply(const Command& command) override;
  void DoAdvanceTo(double t_s) override;
  Measurement DoMeasure() const override;
  PlantStatus DoStatus() const override { return status_; }
  double DoTime() const override { return static_cast<double>(steps_) * config_.model.timestep_s; }
  ClockKind DoClock() const override { return ClockKind::kSimulated; }
  std::string DoName() const override { return "bicycle"; }
  void DoRefuse(const std::string& reason) override;

  void StepOnce();

  BicyclePlantConfig config_;
  TyreModel tyre_;
  SteeringServo servo_;
  LongitudinalController longitudinal_;
  double front_stiffness_ = 0.0, rear_stiffness_ = 0.0;
  double front_damping_ = 0.0, rear_damping_ = 0.0;  // low-speed damping of each axle [N s/m]

  Command command_;
  PlantStatus status_;
  bool diverged_ = false;  // a diverged model is not integrated further (a refused command is)
  std::int64_t steps_ = 0;
  // State at the centre of mass.
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0, vx_ = 0.0, vy_ = 0.0, r_ = 0.0;
  double sy_front_ = 0.0, sy_rear_ = 0.0;
  double fy_front_ = 0.0;      // last front axle lateral force (for the compliance steer)
  double steer_effective_ = 0.0;
  double ax_ = 0.0, ay_ = 0.0;  // body-frame acceleration of the centre of mass over the last step
};

}  // namespace autopath::plant
