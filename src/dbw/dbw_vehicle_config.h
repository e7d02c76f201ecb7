// Per-vehicle values of the drive-by-wire adapter and of the emulated car: what the PACMod3 protocol
// leaves to the vehicle (shared/dbw/PACMOD3-SUBSET.md) plus the limits every command is clamped to.
// Read from a vehicle YAML by config::LoadDbwVehicleConfig (src/config/dbw_vehicle_loader.h); defaults
// are the Bolt EUV's (common/vehicle_params.h) so a test can build one in code.
//
// Choices where the sheet has a [GAP]:
//  - STEERING_CMD POSITION is taken as the steering-wheel angle (its +-32.768 rad range suggests a
//    handwheel), road-wheel angle * steering_ratio, positive = left turn (the protocol's body frame);
//    `steering_sign` = -1 flips it for a car that turns the other way. Verify on the car.
//  - ROTATION_RATE is sent as the steering-wheel rate limit, max_road_wheel_rate_radps * steering_ratio.
//  - Command timeout: 3 periods (rule 13's inference), for the car and for the adapter's report watch.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/vehicle_params.h"
#include "dbw/pedal_map.h"

namespace autopath::dbw {

// Which global status messages the platform sends (section 3: the Lexus path or the legacy MKZ path).
enum class StatusPath { kGlobalRpt2, kGlobalRpt };

struct DbwVehicleConfig {
  std::string name = "bolt_euv_2022";

  // Steering.
  double steering_ratio = VehicleParams{}.steering_ratio;   // steering-wheel angle / road-wheel angle
  double steering_sign = 1.0;                               // +1 or -1, see above
  double max_road_wheel_rad = VehicleParams{}.max_steer_rad;
  double max_road_wheel_rate_radps = VehicleParams{}.max_steer_rate_radps;

  // Longitudinal: limits of the request and of the pedals, calibration, speed feedback.
  double max_accel_mps2 = VehicleParams{}.max_long_accel_mps2;
  double max_decel_mps2 = VehicleParams{}.max_long_accel_mps2;
  double max_accel_pedal = 0.8;
  double max_brake_pedal = 0.8;
  PiecewiseLinear accel_pedal_to_mps2{{0.0, 0.2, 0.5, 1.0}, {-0.3, 0.6, 2.0, 3.8}};
  PiecewiseLinear brake_pedal_to_decel_mps2{{0.0, 0.3, 0.6, 1.0}, {0.0, 1.5, 4.0, 8.0}};
  double speed_kp_per_s = 0.8;           // acceleration correction per m/s of speed error
  double speed_ki_per_s2 = 0.2;          // integral of the speed error
  double max_feedback_mps2 = 1.0;        // bound of the correction (and anti-windup)
  double standstill_speed_mps = 0.05;    // below this and asked to stop or brake, hold the brake
  double standstill_brake_pedal = 0.3;

  // Protocol and timing.
  StatusPath status_path = StatusPath::kGlobalRpt2;
  std::vector<std::uint32_t> reports;    // the RX message ids the car sends; see DefaultReports()
  bool sanity_check_required = true;     // GLOBAL_CMD SANITY_CHECK_REQUIRED
  double command_period_s = 1.0 / 30.0;
  double min_frame_gap_s = 500e-6;
  int timeout_periods = 3;
  double enable_timeout_s = 1.0;         // the handshake must finish within this

  DbwVehicleConfig();

  // Ceres-style check; on failure writes "DbwVehicleConfig::key = value. Violated constraint: ..." to
  // `error` (when not null) and returns false.
  bool IsValid(std::string* error) const;
  PedalMap pedal_map() const { return PedalMap(accel_pedal_to_mps2, brake_pedal_to_decel_mps2); }
  bool Sends(std::uint32_t message_id) const;
  double timeout_s() const { return timeout_periods * command_period_s; }
};

// The reports of a car on `path`: the system reports, both speeds, and the global/watchdog set of the path.
std::vector<std::uint32_t> DefaultReports(StatusPath path);

}  // namespace autopath::dbw
