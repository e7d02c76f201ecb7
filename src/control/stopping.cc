#include "control/stopping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/invalid_config.h"
#include "control/command_limits.h"

namespace autopath::control {
namespace {

const StopConfig& Checked(const StopConfig& config, double period_s) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument("ControlledStop: " + error);
  if (!(period_s > 0.0)) throw std::invalid_argument("ControlledStop: period must be > 0");
  return config;
}

}  // namespace

bool StopConfig::IsValid(std::string* error) const {
  const auto fail = [error](const char* field, double value, const char* rule) {
    return InvalidConfig(error, "StopConfig", field, value, rule);
  };
  if (!comfort.IsValid(error) || !emergency.IsValid(error) || !collision.IsValid(error)) return false;
  if (emergency.decel_mps2 < comfort.decel_mps2) return fail("emergency.decel_mps2", emergency.decel_mps2, ">= comfort.decel_mps2");
  if (emergency.jerk_mps3 < comfort.jerk_mps3) return fail("emergency.jerk_mps3", emergency.jerk_mps3, ">= comfort.jerk_mps3");
  if (!InRange(error, "StopConfig", "min_decel_mps2", min_decel_mps2, Range::OpenClosed(0.0, comfort.decel_mps2))) return false;
  return InRange(error, "StopConfig", "margin_m", margin_m, Range::NonNegative());
}

ControlledStop::ControlledStop(const StopConfig& config, const VehicleParams& vehicle, double period_s,
                               const scenario::SensorCone& cone, const perception::SensorMount& mount)
    : config_(Checked(config, period_s)),
      vehicle_(vehicle),
      period_s_(period_s),
      cone_(cone),
      clearance_(vehicle, config.collision, cone, mount),
      tracker_(config.steering, vehicle, period_s) {}

void ControlledStop::Begin(std::vector<Pose2> path, const plant::Command& last, const plant::Measurement& m) {
  if (path.size() < 2) {
    // Straight ahead, past what the sensor can see (the unseen ground limits the stop first).
    path.clear();
    for (double s = 0.0; s <= cone_.range_m + 10.0; s += 1.0) {
      const Vec2 p = m.pose.Transform(s, 0.0);
      path.push_back({p.x(), p.y(), m.pose.yaw_rad});
    }
  } else {
    // Start where the car is: the path tracker searches for the car near its path's start.
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      if ((path[i].position() - m.pose.position()).squaredNorm() <
          (path[nearest].position() - m.pose.position()).squaredNorm()) {
        nearest = i;
      }
    }
    path.erase(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(std::min(nearest, path.size() - 2)));
  }
  path_ = std::move(path);
  tracker_.SetPath({path_, std::vector<double>(path_.size(), 0.0)});
  last_ = last;
  s_m_ = std::numeric_limits<double>::lowest();
  limit_s_m_ = std::numeric_limits<double>::infinity();
  limit_ = Clearance::Limit::kEnd;
  emergency_ = false;
}

double ControlledStop::Decel(double v, double a, const BrakeLimits& brake, double room_m) const {
  const auto stops = [&](double decel) { return BrakingDistance(v, a, {decel, brake.jerk_mps3}) <= room_m; };
  double lo = std::min(config_.min_decel_mps2, brake.decel_mps2), hi = brake.decel_mps2;
  if (stops(lo)) return lo;
  if (!stops(hi)) return hi;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stops(mid) ? hi : lo) = mid;
  }
  return hi;
}

plant::Command ControlledStop::Next(const plant::Measurement& m, const std::vector<Obstacle>& known) {
  const double v = std::max(0.0, m.speed_mps);
  s_m_ = std::max(tracker_.Locate(m.pose.position()), s_m_ + v * period_s_);
  clearance_.SetObstacles(known);
  const Clearance c = clearance_.Along(path_, s_m_, m.pose);
  if (c.s_m < limit_s_m_) {
    limit_s_m_ = c.s_m;
    limit_ = c.limit;
  }
  room_m_ = limit_s_m_ - s_m_;
  const double to_stop = room_m_ - (limit_ == Clearance::Limit::kEnd ? 0.0 : config_.margin_m);

  const double a = last_.accel_mps2;
  double accel = a;   // held at standstill
  if (!Stopped(m) || a > 0.0) {
    const bool comfort = BrakingDistance(v, a, config_.comfort) <= to_stop;
    emergency_ = emergency_ || !comfort;
    const BrakeLimits& brake = comfort ? config_.comfort : config_.emergency;
    const double da = brake.jerk_mps3 * period_s_;
    const double decel = Decel(v, a, brake, to_stop - kPlanAhead_m);
    // A throttle ramps straight down (no jerk back up); a brake ramps to the deceleration either way.
    accel = a > 0.0 ? std::max(-decel, a - da) : std::clamp(-decel, a - da, std::min(0.0, a + da));
  }

  plant::Command wanted{m.stamp_s, last_.accel_mps2, tracker_.PursuitSteer(m)};
  const double unbounded = std::numeric_limits<double>::infinity();
  last_ = LimitCommand(wanted, last_, v, vehicle_, period_s_, {-unbounded, unbounded});
  last_.accel_mps2 = accel;
  return last_;
}

}  // namespace autopath::control
