// Reads a drive-by-wire vehicle file (e.g. models/vehicles/bolt_euv_2022_dbw.yaml) into
// dbw::DbwVehicleConfig with the strict reader: an unknown, missing or duplicate key, a wrong type or an
// out-of-range value throws autopath::InputError naming the file, the line and the key path. Every rule
// on the values (the ranges, monotone calibration curves, reports the status path needs) is
// DbwVehicleConfig::IsValid's; the loader reports a broken one at the key of the field it names.
//
// Schema (every key required; units in the names):
//   name: string
//   steering: {ratio, sign (+1|-1), max_road_wheel_rad, max_road_wheel_rate_radps}
//   longitudinal: {max_accel_mps2, max_decel_mps2, max_accel_pedal, max_brake_pedal,
//                  accel_pedal: {pedal: [..], accel_mps2: [..]}, brake_pedal: {pedal: [..], decel_mps2: [..]},
//                  speed_feedback: {kp_per_s, ki_per_s2, max_correction_mps2},
//                  standstill: {speed_mps, brake_pedal}}
//   protocol: {status_path (global_rpt_2|global_rpt), reports: [names], sanity_check_required,
//              command_period_s, min_frame_gap_s, timeout_periods, enable_timeout_s}
#pragma once

#include <string>

#include "dbw/dbw_vehicle_config.h"

namespace autopath::config {

dbw::DbwVehicleConfig LoadDbwVehicleConfig(const std::string& path);
// The same from text, `file_label` standing in for the file name in errors.
dbw::DbwVehicleConfig LoadDbwVehicleConfigFromString(const std::string& text, const std::string& file_label);

}  // namespace autopath::config
