#include "config/dbw_vehicle_loader.h"

#include <map>

#include "common/invalid_config.h"
#include "config/yaml_reader.h"
#include "dbw/messages.h"

namespace autopath::config {
namespace {

dbw::PiecewiseLinear ReadCurve(YamlMap& m, const std::string& value_key) {
  dbw::PiecewiseLinear c;
  c.x = m.GetDoubleList("pedal");
  c.y = m.GetDoubleList(value_key);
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

// Where each field of DbwVehicleConfig is in the file (its keys are grouped, the struct's fields are
// flat): the key path of the longest field name that begins the field an IsValid message names.
std::string KeyPathOf(const std::string& field) {
  static const std::map<std::string, std::string> kKeys = {
      {"steering_ratio", "steering.ratio"},
      {"steering_sign", "steering.sign"},
      {"max_road_wheel_rad", "steering.max_road_wheel_rad"},
      {"max_road_wheel_rate_radps", "steering.max_road_wheel_rate_radps"},
      {"max_accel_mps2", "longitudinal.max_accel_mps2"},
      {"max_decel_mps2", "longitudinal.max_decel_mps2"},
      {"max_accel_pedal", "longitudinal.max_accel_pedal"},
      {"max_brake_pedal", "longitudinal.max_brake_pedal"},
      {"accel_pedal_to_mps2", "longitudinal.accel_pedal"},
      {"accel_pedal_to_mps2.pedal", "longitudinal.accel_pedal.pedal"},
      {"accel_pedal_to_mps2.values", "longitudinal.accel_pedal.accel_mps2"},
      {"brake_pedal_to_decel_mps2", "longitudinal.brake_pedal"},
      {"brake_pedal_to_decel_mps2.pedal", "longitudinal.brake_pedal.pedal"},
      {"brake_pedal_to_decel_mps2.values", "longitudinal.brake_pedal.decel_mps2"},
      {"speed_kp_per_s", "longitudinal.speed_feedback.kp_per_s"},
      {"speed_ki_per_s2", "longitudinal.speed_feedback.ki_per_s2"},
      {"max_feedback_mps2", "longitudinal.speed_feedback.max_correction_mps2"},
      {"standstill_speed_mps", "longitudinal.standstill.speed_mps"},
      {"standstill_brake_pedal", "longitudinal.standstill.brake_pedal"},
      {"reports", "protocol.reports"},
      {"command_period_s", "protocol.command_period_s"},
      {"min_frame_gap_s", "protocol.min_frame_gap_s"},
      {"timeout_periods", "protocol.timeout_periods"},
      {"enable_timeout_s", "protocol.enable_timeout_s"}};
  std::string best;
  for (const auto& [name, key] : kKeys) {
    if (field.rfind(name, 0) == 0 && name.size() > best.size()) best = name;
  }
  return best.empty() ? "" : kKeys.at(best);
}

dbw::DbwVehicleConfig Read(YamlMap root) {
  dbw::DbwVehicleConfig c;
  c.name = root.GetString("name");

  YamlMap steering = root.Child("steering");
  c.steering_ratio = steering.GetDouble("ratio");
  c.steering_sign = steering.GetInt("sign");
  c.max_road_wheel_rad = steering.GetDouble("max_road_wheel_rad");
  c.max_road_wheel_rate_radps = steering.GetDouble("max_road_wheel_rate_radps");
  steering.Finish();

  YamlMap lon = root.Child("longitudinal");
  c.max_accel_mps2 = lon.GetDouble("max_accel_mps2");
  c.max_decel_mps2 = lon.GetDouble("max_decel_mps2");
  c.max_accel_pedal = lon.GetDouble("max_accel_pedal");
  c.max_brake_pedal = lon.GetDouble("max_brake_pedal");
  YamlMap accel = lon.Child("accel_pedal");
  c.accel_pedal_to_mps2 = ReadCurve(accel, "accel_mps2");
  YamlMap brake = lon.Child("brake_pedal");
  c.brake_pedal_to_decel_mps2 = ReadCurve(brake, "decel_mps2");
  YamlMap fb = lon.Child("speed_feedback");
  c.speed_kp_per_s = fb.GetDouble("kp_per_s");
  c.speed_ki_per_s2 = fb.GetDouble("ki_per_s2");
  c.max_feedback_mps2 = fb.GetDouble("max_correction_mps2");
  fb.Finish();
  YamlMap still = lon.Child("standstill");
  c.standstill_speed_mps = still.GetDouble("speed_mps");
  c.standstill_brake_pedal = still.GetDouble("brake_pedal");
  still.Finish();
  lon.Finish();

  YamlMap proto = root.Child("protocol");
  c.status_path = proto.GetEnum<dbw::StatusPath>(
      "status_path", {{"global_rpt_2", dbw::StatusPath::kGlobalRpt2}, {"global_rpt", dbw::StatusPath::kGlobalRpt}});
  c.reports = proto.GetEnumList<std::uint32_t>("reports", ReportNames());
  c.sanity_check_required = proto.GetBool("sanity_check_required");
  c.command_period_s = proto.GetDouble("command_period_s");
  c.min_frame_gap_s = proto.GetDouble("min_frame_gap_s");
  c.timeout_periods = proto.GetInt("timeout_periods");
  c.enable_timeout_s = proto.GetDouble("enable_timeout_s");
  proto.Finish();
  root.Finish();

  // The config's own rules (its ranges among them), reported at the key of the field that broke one.
  std::string error;
  if (!c.IsValid(&error)) root.FailAtPath(KeyPathOf(InvalidField(error)), error);
  return c;
}

}  // namespace

dbw::DbwVehicleConfig LoadDbwVehicleConfig(const std::string& path) { return Read(YamlMap::LoadFile(path)); }

dbw::DbwVehicleConfig LoadDbwVehicleConfigFromString(const std::string& text, const std::string& file_label) {
  return Read(YamlMap::LoadString(text, file_label));
}

}  // namespace autopath::config
