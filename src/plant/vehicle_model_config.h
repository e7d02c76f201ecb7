// What both simulated plants share: the vehicle's figures, the tyres, the road load, the drive-by-wire
// actuators (steering servo, longitudinal controller) and the time step. MujocoPlantConfig and
// BicyclePlantConfig each hold one, so the two plants run on the same parameters by construction.
#pragma once

#include <cstdint>
#include <string>

#include "common/vehicle_params.h"
#include "plant/longitudinal_controller.h"
#include "plant/steering_servo.h"
#include "plant/tyre_model.h"

namespace autopath::plant {

struct VehicleModelConfig {
  VehicleParams vehicle;
  TyreParams tyre;
  RoadLoadParams road_load;
  LongitudinalControllerConfig longitudinal;
  SteeringServoConfig steering;
  // Spin inertia of one wheel with its tyre (17-inch alloy + 215/50R17, ~20 kg) and of the motor's
  // rotor (seen through the reduction by the front axle); models/bolt_euv.xml holds the same values.
  double wheel_spin_inertia_kgm2 = 0.9;
  double motor_rotor_inertia_kgm2 = 0.03;
  // Steering compliance at each front wheel: the aligning moment turns the wheel by Mz / stiffness
  // (tie rods, bushings, the EPS torsion bar).
  double steering_stiffness_nmprad = 7500.0;
  double timestep_s = 0.002;

  // Mass seen by the longitudinal motion: body plus wheels' and rotor's spin inertia over R^2.
  double equivalent_mass_kg() const;
  // Static normal load of one front / rear tyre on level ground.
  double static_front_wheel_load_n() const;
  double static_rear_wheel_load_n() const;
  // Index of the first time step at or after t_s (a time a hair past a step, from rounding, counts as it).
  std::int64_t StepAtOrAfter(double t_s) const;

  // Ceres-style validation (common/invalid_config.h): false and "Invalid configuration.
  // VehicleModelConfig::<field> = v. Violated constraint: ...".
  bool IsValid(std::string* error) const;
  // Throws autopath::InputError (key = the field) if IsValid fails.
  void Validate() const;
};

}  // namespace autopath::plant
