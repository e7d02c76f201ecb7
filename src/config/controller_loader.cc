#include "config/controller_loader.h"

#include <filesystem>
#include <map>

#include "config/yaml_reader.h"

namespace autopath::config {
namespace {

control::PathTrackerConfig ReadTracker(YamlMap m) {
  control::PathTrackerConfig c;
  c.lookahead_min_m = m.GetDouble("lookahead_min_m", Range::Closed(0.5, 30.0));
  c.lookahead_time_s = m.GetDouble("lookahead_time_s", Range::Closed(0.0, 5.0));
  c.cruise_speed_mps = m.GetDouble("cruise_speed_mps", Range{0.0, 40.0, true, false});
  c.speed_gain_1ps = m.GetDouble("speed_gain_1ps", Range{0.0, 10.0, true, false});
  c.max_accel_mps2 = m.GetDouble("max_accel_mps2", Range{0.0, 3.0, true, false});
  c.stop_decel_mps2 = m.GetDouble("stop_decel_mps2", Range{0.0, 3.0, true, false});
  c.max_decel_mps2 = m.GetDouble("max_decel_mps2", Range{0.0, 3.0, true, false});
  c.max_lat_accel_mps2 = m.GetDouble("max_lat_accel_mps2", Range{0.0, 3.0, true, false});
  c.stop_offset_m = m.GetDouble("stop_offset_m", Range::Closed(0.0, 5.0));
  if (c.stop_decel_mps2 > c.max_decel_mps2) m.Fail("stop_decel_mps2", "must not exceed max_decel_mps2");
  m.Finish();
  return c;
}

}  // namespace

control::ControllerConfig LoadControllerConfigFromString(const std::string& text, const std::string& file_label) {
  YamlMap root = YamlMap::LoadString(text, file_label);
  control::ControllerConfig c;
  c.name = std::filesystem::path(file_label).stem().string();
  c.type = root.GetEnum("type", std::map<std::string, control::ControllerConfig::Type>{
                                    {"lane_follower", control::ControllerConfig::Type::kLaneFollower}});
  c.rate_hz = root.GetDouble("rate_hz", Range::Closed(1.0, 200.0));
  switch (c.type) {
    case control::ControllerConfig::Type::kLaneFollower: {
      YamlMap lf = root.Child("lane_follower");
      c.lane_follower.tracker = ReadTracker(lf.Child("tracker"));
      c.lane_follower.max_start_offset_m = lf.GetDouble("max_start_offset_m", Range{0.0, 20.0, true, false});
      lf.Finish();
      break;
    }
  }
  root.Finish();
  return c;
}

control::ControllerConfig LoadControllerConfig(const std::string& path) {
  return LoadControllerConfigFromString(ReadTextFile(path), path);
}

}  // namespace autopath::config
