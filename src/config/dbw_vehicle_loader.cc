#include "config/dbw_vehicle_loader.h"

#include <map>

#include "config/yaml_reader.h"
#include "dbw/messages.h"

namespace autopath::config {
namespace {

dbw::PiecewiseLinear ReadCurve(YamlMap& m, const std::string& value_key) {
  dbw::PiecewiseLinear c;
  c.x = m.GetDoubleList("pedal", Range::Closed(0.0, 1.0));
  c.y = m.GetDoubleList(value_key, Range::Closed(-20.0, 20.0));
  m.Finish();
  if (c.x.size() != c.y.size()) m.Fail(value_key, "must have as many values as 'pedal' has points");
  if (c.x.size() < 2) m.Fail("pedal", "needs at least 2 points");
  return c;
}

const std::map<std::string, std::uint32_t>& ReportNames() {
  static const std::map<std::string, std::uint32_t> names = [] {
    std::map<std::string, std::uint32_t> n;
    for (const dbw::MessageSpec& s : dbw::Messages()) {
      if (s.direction == dbw::Direction::kFromPacmod) n[s.name] = s.id;
    }
    return n;
  }();
  return names;
}

dbw::DbwVehicleConfig Read(YamlMap root) {
  dbw::DbwVehicleConfig c;
  c.name = root.GetString("name");

  YamlMap steering = root.Child("steering");
  c.steering_ratio = steering.GetDouble("ratio", Range::Closed(1.0, 40.0));
  c.steering_sign = steering.GetInt("sign", Range::Closed(-1, 1));
  if (c.steering_sign == 0.0) steering.Fail("sign", "must be +1 or -1, got 0");
  c.max_road_wheel_rad = steering.GetDouble("max_road_wheel_rad", {0.0, 1.2, true, false});
  c.max_road_wheel_rate_radps = steering.GetDouble("max_road_wheel_rate_radps", {0.0, 5.0, true, false});
  steering.Finish();

  YamlMap lon = root.Child("longitudinal");
  c.max_accel_mps2 = lon.GetDouble("max_accel_mps2", {0.0, 10.0, true, false});
  c.max_decel_mps2 = lon.GetDouble("max_decel_mps2", {0.0, 10.0, true, false});
  c.max_accel_pedal = lon.GetDouble("max_accel_pedal", {0.0, 1.0, true, false});
  c.max_brake_pedal = lon.GetDouble("max_brake_pedal", {0.0, 1.0, true, false});
  YamlMap accel = lon.Child("accel_pedal");
  c.accel_pedal_to_mps2 = ReadCurve(accel, "accel_mps2");
  YamlMap brake = lon.Child("brake_pedal");
  c.brake_pedal_to_decel_mps2 = ReadCurve(brake, "decel_mps2");
  YamlMap fb = lon.Child("speed_feedback");
  c.speed_kp_per_s = fb.GetDouble("kp_per_s", Range::Closed(0.0, 10.0));
  c.speed_ki_per_s2 = fb.GetDouble("ki_per_s2", Range::Closed(0.0, 10.0));
  c.max_feedback_mps2 = fb.GetDouble("max_correction_mps2", Range::Closed(0.0, 5.0));
  fb.Finish();
  YamlMap still = lon.Child("standstill");
  c.standstill_speed_mps = still.GetDouble("speed_mps", Range::Closed(0.0, 1.0));
  c.standstill_brake_pedal = still.GetDouble("brake_pedal", Range::Closed(0.0, 1.0));
  still.Finish();
  lon.Finish();

  YamlMap proto = root.Child("protocol");
  c.status_path = proto.GetEnum<dbw::StatusPath>(
      "status_path", {{"global_rpt_2", dbw::StatusPath::kGlobalRpt2}, {"global_rpt", dbw::StatusPath::kGlobalRpt}});
  c.reports = proto.GetEnumList<std::uint32_t>("reports", ReportNames());
  c.sanity_check_required = proto.GetBool("sanity_check_required");
  c.command_period_s = proto.GetDouble("command_period_s", {0.0, 0.1, true, false});
  c.min_frame_gap_s = proto.GetDouble("min_frame_gap_s", Range::Closed(0.0, 0.005));
  c.timeout_periods = proto.GetInt("timeout_periods", Range::Closed(2, 10));
  c.enable_timeout_s = proto.GetDouble("enable_timeout_s", {0.0, 10.0, true, false});
  proto.Finish();
  root.Finish();

  // Cross-field rules: report each at the mapping its first key path names.
  std::string error;
  if (!c.IsValid(&error)) {
    const std::string key = error.substr(error.find("::") + 2, error.find(" = ") - error.find("::") - 2);
    YamlMap& at = key.rfind("accel_pedal", 0) == 0 ? accel
                  : key.rfind("brake_pedal", 0) == 0 ? brake
                  : key == "reports" || key == "min_frame_gap_s" || key == "enable_timeout_s" ? proto
                  : key.rfind("standstill", 0) == 0 ? still
                  : key.rfind("max_road_wheel", 0) == 0 ? steering
                  : lon;
    at.Fail(key, error);
  }
  return c;
}

}  // namespace

dbw::DbwVehicleConfig LoadDbwVehicleConfig(const std::string& path) { return Read(YamlMap::LoadFile(path)); }

dbw::DbwVehicleConfig LoadDbwVehicleConfigFromString(const std::string& text, const std::string& file_label) {
  return Read(YamlMap::LoadString(text, file_label));
}

}  // namespace autopath::config
