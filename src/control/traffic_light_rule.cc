#include "control/traffic_light_rule.h"

#include <cmath>
#include <limits>
#include <optional>

namespace autopath::control {
namespace {

// The rear-axle arc length at which the bumper trace of `path` first crosses `line` at or
// after `from_s_m`; none if it does not.
std::optional<double> CrossingS(const StopLine& line, const std::vector<Pose2>& path, double bumper_m,
                                double from_s_m) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1].position() - path[i].position()).norm();
    const Vec2 p = path[i].Transform(bumper_m, 0.0), q = path[i + 1].Transform(bumper_m, 0.0);
    if (s + len >= from_s_m) {
      if (const std::optional<double> t = StopLineCrossing(line, p, q); t && s + *t * len >= from_s_m) return s + *t * len;
    }
    s += len;
  }
  return std::nullopt;
}

}  // namespace

TrafficLightRule::TrafficLightRule(const VehicleParams& vehicle, const BrakeLimits& comfort, double margin_m)
    : vehicle_(vehicle),
      comfort_(comfort),
      table_ii_{vehicle.max_long_accel_mps2, vehicle.max_long_jerk_mps3},
      margin_m_(margin_m) {}

StopPoint TrafficLightRule::Limit(const std::vector<perception::LightObservation>& seen, const std::vector<Pose2>& path,
                                  double s_car_m, double speed_mps, double accel_mps2) {
  for (const perception::LightObservation& o : seen) {
    known_[o.id] = o;
    if (o.phase == LightPhase::kGreen) {
      committed_.erase(o.id);
      holding_.erase(o.id);
    }
  }
  StopPoint nearest;
  nearest.accel_mps2 = accel_mps2;
  nearest.brake = comfort_;
  double nearest_cap = std::numeric_limits<double>::infinity();
  for (auto it = known_.begin(); it != known_.end();) {
    const perception::LightObservation& o = it->second;
    const std::optional<double> cross = CrossingS(o.stop_line, path, vehicle_.rear_axle_to_front_m(), s_car_m);
    if (!cross) {   // the bumper is past its line (or the path does not cross it): forget it
      committed_.erase(o.id);
      holding_.erase(o.id);
      it = known_.erase(it);
      continue;
    }
    const std::string& id = it->first;
    ++it;
    if (o.phase == LightPhase::kGreen || committed_.count(id)) continue;
    const double to_line_m = *cross - s_car_m;
    if (o.phase == LightPhase::kYellow && !holding_.count(id)) {
      if (BrakingDistance(speed_mps, accel_mps2, table_ii_) > to_line_m) {
        committed_.insert(id);
        continue;
      }
      holding_.insert(id);
    }
    StopPoint stop;
    stop.s_m = *cross - margin_m_;
    stop.accel_mps2 = accel_mps2;
    stop.brake = BrakingDistance(speed_mps, accel_mps2, comfort_) <= stop.s_m - s_car_m ? comfort_ : table_ii_;
    const double cap = stop.SpeedCap(s_car_m);
    if (cap < nearest_cap || (cap == nearest_cap && stop.s_m < nearest.s_m)) {
      nearest = stop;
      nearest_cap = cap;
    }
  }
  return nearest;
}

}  // namespace autopath::control
