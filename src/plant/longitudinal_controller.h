// The car's own low-level longitudinal controller, as both plants model it: it turns the stack's
// acceleration request into a front-axle drive torque and a brake torque, the way the Bolt's
// adaptive-cruise interface does (an acceleration request in, torque out).
//
//   F = m_eff a_req + F_roll(v) + F_aero(v) + m_eff * I,   I' = ki (a_expected - a_filtered)
// (feed-forward on the known road load plus an integral on the measured acceleration). The integral
// compares the measurement with what the request should give through the actuator lag and the
// measurement filter (a reference model), so it does not wind up during transients; it is also
// clamped. F goes through a first-order actuator lag (motor and brake build-up); F > 0 is drive,
// F < 0 is brake. Drive torque is limited by the motor (torque x reduction), its power at the axle's
// speed, and the paper's axle-torque limit on what the stack may command (Table II, 2.0 kN m). At
// standstill with a request <= 0 the brakes hold the car. No reverse gear (the stack drives forwards).
#pragma once

#include "common/vehicle_params.h"

namespace autopath::plant {

struct RoadLoadParams {
  double rolling_resistance_coeff = 0.010;  // low-rolling-resistance EV tyres (0.008-0.012 typical)
  double drag_area_m2 = 0.76;              // Cd ~0.31 x frontal area ~2.45 m^2 (assumed, Bolt EV's Cd 0.308)
  double air_density_kgpm3 = 1.225;
  // Rolling resistance acts against the rolling direction, smoothed as tanh(v / this) near standstill.
  double rolling_sign_speed_mps = 0.1;
};

struct LongitudinalControllerConfig {
  double accel_request_min_mps2 = -8.0;    // the request is clamped to this range
  double accel_request_max_mps2 = 5.0;
  // Drive torque the stack may command at the axle; VehicleParams::max_axle_torque_nm by default.
  // Raising it to the motor's 2538 N m models a driver's full accelerator.
  double axle_torque_limit_nm = VehicleParams{}.max_axle_torque_nm;
  double max_brake_torque_nm = 8000.0;     // all four wheels together
  double brake_front_share = 0.75;        // rear wheels stay below their grip down to -8 m/s^2
  double hold_brake_torque_nm = 3000.0;    // at standstill
  double standstill_speed_mps = 0.05;
  double actuator_time_constant_s = 0.08;
  double integral_gain_per_s = 2.0;
  double integral_limit_mps2 = 1.0;
  double accel_filter_time_constant_s = 0.05;
};

struct LongitudinalInput {
  double accel_request_mps2 = 0.0;
  double speed_mps = 0.0;                  // longitudinal speed
  double measured_accel_mps2 = 0.0;        // longitudinal acceleration at the centre of mass
  double axle_speed_radps = 0.0;           // drive-axle (front wheels') mean spin speed
};

struct LongitudinalOutput {
  double drive_axle_torque_nm = 0.0;       // front axle, >= 0, split evenly (open differential)
  double brake_torque_front_nm = 0.0;      // per front wheel, >= 0
  double brake_torque_rear_nm = 0.0;       // per rear wheel, >= 0
};

class LongitudinalController {
 public:
  // `equivalent_mass_kg` includes the rotating parts (wheels, motor rotor) seen at the road.
  LongitudinalController(const LongitudinalControllerConfig& config, const VehicleParams& vehicle,
                         const RoadLoadParams& road_load, double equivalent_mass_kg);

  void Reset();
  LongitudinalOutput Step(const LongitudinalInput& in, double dt_s);

  // Road load at speed v (0 when stopped): rolling resistance + aero drag [N].
  double RoadLoadForce(double speed_mps) const;
  double filtered_accel_mps2() const { return accel_filtered_; }

 private:
  LongitudinalControllerConfig config_;
  VehicleParams vehicle_;
  RoadLoadParams road_load_;
  double equivalent_mass_kg_;
  double integral_ = 0.0;
  double accel_filtered_ = 0.0;
  double reference_lagged_ = 0.0;    // the request through the actuator lag ...
  double reference_filtered_ = 0.0;  // ... and through the measurement filter
  double force_lagged_ = 0.0;
  bool first_step_ = true;
};

}  // namespace autopath::plant
