#include "dbw/dbw_vehicle_config.h"

#include <algorithm>
#include <cmath>

#include "common/invalid_config.h"
#include "dbw/messages.h"

namespace autopath::dbw {
namespace {

bool Fail(std::string* error, const std::string& key, double value, const std::string& rule) {
  return InvalidConfig(error, "DbwVehicleConfig", key, value, rule);
}

bool In(std::string* error, const std::string& key, double value, const Range& range) {
  return InRange(error, "DbwVehicleConfig", key, value, range);
}

bool StrictlyIncreasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) return false;
  }
  return true;
}

bool CurveValid(const PiecewiseLinear& c, const std::string& key, std::string* error) {
  if (c.x.size() < 2 || c.x.size() != c.y.size()) {
    return Fail(error, key + ".size", static_cast<double>(c.x.size()), "at least 2 points, as many pedals as values");
  }
  if (c.x.front() != 0.0) return Fail(error, key + ".pedal[0]", c.x.front(), "first pedal point is 0");
  if (c.x.back() > 1.0) return Fail(error, key + ".pedal[last]", c.x.back(), "pedal points lie in [0, 1]");
  if (!StrictlyIncreasing(c.x)) return Fail(error, key + ".pedal", 0, "pedal points strictly increasing");
  if (!StrictlyIncreasing(c.y)) return Fail(error, key + ".values", 0, "values strictly increasing");
  for (const double y : c.y) {
    if (!In(error, key + ".values", y, Range::Closed(-20.0, 20.0))) return false;
  }
  return true;
}

}  // namespace

DbwVehicleConfig::DbwVehicleConfig() : reports(DefaultReports(StatusPath::kGlobalRpt2)) {}

std::vector<std::uint32_t> DefaultReports(StatusPath path) {
  std::vector<std::uint32_t> r = {id::kAccelRpt, id::kBrakeRpt, id::kSteeringRpt, id::kVehicleSpeedRpt,
                                  id::kWheelSpeedRpt};
  if (path == StatusPath::kGlobalRpt2) {
    r.insert(r.end(), {id::kGlobalRpt2, id::kComponentRpt00, id::kWatchdogRpt2, id::kEstopRpt});
  } else {
    r.push_back(id::kGlobalRpt);
  }
  return r;
}

bool DbwVehicleConfig::Sends(std::uint32_t message_id) const {
  return std::find(reports.begin(), reports.end(), message_id) != reports.end();
}

// The ranges of models/vehicles/*_dbw.yaml (config/dbw_vehicle_loader.cc reads it through this).
bool DbwVehicleConfig::IsValid(std::string* error) const {
  if (!In(error, "steering_ratio", steering_ratio, Range::Closed(1.0, 40.0))) return false;
  if (steering_sign != 1.0 && steering_sign != -1.0) return Fail(error, "steering_sign", steering_sign, "+1 or -1");
  if (!In(error, "max_road_wheel_rad", max_road_wheel_rad, Range::OpenClosed(0.0, 1.2))) return false;
  if (!(max_road_wheel_rad * steering_ratio <= 32.767)) {
    return Fail(error, "max_road_wheel_rad", max_road_wheel_rad, "* steering_ratio fits POSITION (<= 32.767 rad)");
  }
  const Range pedal = Range::OpenClosed(0.0, 1.0), accel = Range::OpenClosed(0.0, 10.0), gain = Range::Closed(0.0, 10.0);
  if (!In(error, "max_road_wheel_rate_radps", max_road_wheel_rate_radps, Range::OpenClosed(0.0, 5.0)) ||
      !In(error, "max_accel_mps2", max_accel_mps2, accel) || !In(error, "max_decel_mps2", max_decel_mps2, accel) ||
      !In(error, "max_accel_pedal", max_accel_pedal, pedal) || !In(error, "max_brake_pedal", max_brake_pedal, pedal)) {
    return false;
  }
  if (!CurveValid(accel_pedal_to_mps2, "accel_pedal_to_mps2", error)) return false;
  if (!CurveValid(brake_pedal_to_decel_mps2, "brake_pedal_to_decel_mps2", error)) return false;
  if (accel_pedal_to_mps2.y.front() > 0.0) {
    return Fail(error, "accel_pedal_to_mps2.values[0]", accel_pedal_to_mps2.y.front(), "coast acceleration <= 0");
  }
  if (brake_pedal_to_decel_mps2.y.front() != 0.0) {
    return Fail(error, "brake_pedal_to_decel_mps2.values[0]", brake_pedal_to_decel_mps2.y.front(), "== 0");
  }
  if (!In(error, "speed_kp_per_s", speed_kp_per_s, gain) || !In(error, "speed_ki_per_s2", speed_ki_per_s2, gain) ||
      !In(error, "max_feedback_mps2", max_feedback_mps2, Range::Closed(0.0, 5.0)) ||
      !In(error, "standstill_speed_mps", standstill_speed_mps, Range::Closed(0.0, 1.0)) ||
      !In(error, "standstill_brake_pedal", standstill_brake_pedal, Range::Closed(0.0, max_brake_pedal))) {
    return false;
  }
  for (const std::uint32_t needed : {id::kAccelRpt, id::kBrakeRpt, id::kSteeringRpt, id::kVehicleSpeedRpt}) {
    if (!Sends(needed)) return Fail(error, "reports", needed, "must include ACCEL_RPT, BRAKE_RPT, STEERING_RPT, VEHICLE_SPEED_RPT");
  }
  const std::uint32_t global = status_path == StatusPath::kGlobalRpt2 ? id::kGlobalRpt2 : id::kGlobalRpt;
  if (!Sends(global)) return Fail(error, "reports", global, "must include the status path's global report");
  for (const std::uint32_t r : reports) {
    const MessageSpec* m = FindMessage(r);
    if (m == nullptr || m->direction != Direction::kFromPacmod) return Fail(error, "reports", r, "a report of the subset");
  }
  if (!In(error, "command_period_s", command_period_s, Range::OpenClosed(0.0, 0.1)) ||
      !In(error, "min_frame_gap_s", min_frame_gap_s, Range::Closed(0.0, 0.005))) {
    return false;
  }
  if (!(4.0 * min_frame_gap_s < command_period_s)) {
    return Fail(error, "min_frame_gap_s", min_frame_gap_s, "4 frames fit in one period");
  }
  if (!In(error, "timeout_periods", timeout_periods, Range::Closed(2, 10)) ||
      !In(error, "enable_timeout_s", enable_timeout_s, Range::OpenClosed(0.0, 10.0))) {
    return false;
  }
  if (!(enable_timeout_s > 2.0 * command_period_s)) return Fail(error, "enable_timeout_s", enable_timeout_s, "> 2 periods");
  return true;
}

}  // namespace autopath::dbw
