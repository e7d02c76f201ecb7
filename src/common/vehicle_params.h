// Figures of the 2022 Chevrolet Bolt EUV (shared/vehicle/bolt_euv_2022.md) and the limits the stack
// must hold (the paper's Table II). One struct so the bicycle plant, the MuJoCo plant's low-level
// controller, the planners' footprint and the MPC all read the same numbers; tests check the MJCF
// model against it.
#pragma once

namespace autopath {

struct VehicleParams {
  // Body.
  double mass_kg = 1669.0;                 // curb mass
  double yaw_inertia_kgm2 = 2500.0;        // shared/vehicle/TYRES.md
  double wheelbase_m = 2.675;
  double cg_to_front_m = 0.4 * 2.675;      // centre of mass 0.4 L behind the front axle
  double cg_to_rear_m = 0.6 * 2.675;       // the paper's l in eq. (3)
  double track_m = 1.51;
  double length_m = 4.306;
  double width_m = 1.770;
  double height_m = 1.616;
  double front_overhang_m = 0.86;          // bumper ahead of the front axle (4.306 - 2.675 split ~ 53/47)
  double wheel_radius_m = 0.3235;          // 215/50R17
  double cg_height_m = 0.55;
  // The planar footprint is the length_m x width_m rectangle (common/footprint.h); the model has no
  // mirrors (a real Bolt's reach about 0.1 m further out each side at about 1 m height). The MJCF
  // collision body fills that rectangle when level; rolled and pitched by up to these angles (what the
  // MuJoCo car shows at the Table II limits, 3 m/s^2 either way), its outline reaches at most
  // body_sway_m beyond it. tests/plant/mujoco_model_test.cc measures the angles and proves the bound
  // from the compiled model; the runner's clearance subtracts body_sway_m, so a MuJoCo contact can
  // never coincide with a positive clearance.
  double max_body_roll_rad = 0.045;        // measured 0.042 (2.4 deg) at 3 m/s^2 lateral
  double max_body_pitch_rad = 0.02;        // measured 0.017 (0.95 deg) in +-3 m/s^2 steps
  double body_sway_m = 0.03;               // the bound proven: 0.027 m (the body box's top edge, rolled)

  // Drive line.
  double motor_torque_max_nm = 360.0;
  double reduction = 7.05;
  double motor_power_max_w = 150e3;
  double steering_ratio = 16.8;            // steering wheel to road wheel

  // Limits the stack commands within (paper Table II).
  double max_steer_rad = 0.52;
  double max_steer_rate_radps = 0.6;       // road-wheel rate of the steering servo
  double max_long_accel_mps2 = 3.0;
  double max_long_jerk_mps3 = 0.9;
  double max_lat_accel_mps2 = 3.0;
  double max_axle_torque_nm = 2000.0;

  // Rear overhang behind the rear axle, derived from length and front overhang.
  double rear_overhang_m() const { return length_m - wheelbase_m - front_overhang_m; }
  // Distance from the rear axle to the centre of the footprint rectangle.
  double rear_axle_to_centre_m() const { return 0.5 * length_m - rear_overhang_m(); }
  // Distance from the rear axle to the front bumper.
  double rear_axle_to_front_m() const { return rear_axle_to_centre_m() + 0.5 * length_m; }
};

}  // namespace autopath
