#include "perception/upstream_errors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "perception/perception.h"

namespace autopath::perception {
namespace {

constexpr std::uint32_t kStream = 0x75707374;   // "upst": the errors' own stream of the run's seed
constexpr double kMinGhostRange_m = 3.0;
constexpr double kGhostHeight_m = 1.0;

Obstacle GhostObstacle(std::string id, const Vec2& p, double size_m) {
  Obstacle o;
  o.id = std::move(id);
  o.kind = ObstacleKind::kBarrel;
  o.pose = {p.x(), p.y(), 0.0};
  o.radius_m = 0.5 * size_m;
  o.height_m = kGhostHeight_m;
  return o;
}

}  // namespace

UpstreamErrorModel::UpstreamErrorModel(const scenario::UpstreamErrors& errors, std::uint64_t seed, double period_s)
    : errors_(errors), period_s_(period_s), scripted_started_(errors.scripted_false_detections.size(), false) {
  if (!(period_s > 0.0)) throw std::invalid_argument("UpstreamErrorModel: the period must be > 0");
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), kStream};
  rng_.seed(seq);
}

Pose2 UpstreamErrorModel::Localise(const Pose2& truth) {
  if (!(errors_.drift_sigma_m > 0.0)) return truth;
  std::normal_distribution<double> step(0.0, errors_.drift_sigma_m * std::sqrt(period_s_));
  const double dx = step(rng_);
  const double dy = step(rng_);
  bias_ += Vec2(dx, dy);
  counts_.max_localisation_error_m = std::max(counts_.max_localisation_error_m, bias_.norm());
  return {truth.x_m + bias_.x(), truth.y_m + bias_.y(), truth.yaw_rad};
}

std::vector<Obstacle> UpstreamErrorModel::Detect(double t_s, const std::vector<Obstacle>& seen,
                                                 const Pose2& believed_sensor, const scenario::SensorCone& cone) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Obstacle> now;
  for (const Obstacle& o : seen) {
    if (errors_.miss_probability > 0.0 && unit(rng_) < errors_.miss_probability) {
      ++counts_.missed_detections;
      continue;
    }
    Obstacle d = o;
    if (errors_.drift_sigma_m > 0.0) {
      d.pose.x_m += bias_.x();
      d.pose.y_m += bias_.y();
    }
    if (errors_.detection_sigma_m > 0.0) {
      std::normal_distribution<double> noise(0.0, errors_.detection_sigma_m);
      const double nx = noise(rng_);
      const double ny = noise(rng_);
      d.pose.x_m += nx;
      d.pose.y_m += ny;
    }
    now.push_back(std::move(d));
  }
  if (errors_.false_rate_hz > 0.0) {
    const int starts = std::poisson_distribution<int>(errors_.false_rate_hz * period_s_)(rng_);
    for (int k = 0; k < starts; ++k) {
      const double r0 = std::min(kMinGhostRange_m, cone.range_m);
      const double u = unit(rng_);
      const double r = std::sqrt(r0 * r0 + u * (cone.range_m * cone.range_m - r0 * r0));
      const double a = believed_sensor.yaw_rad + (unit(rng_) - 0.5) * cone.fov_rad;
      const Vec2 p = believed_sensor.position() + r * Vec2(std::cos(a), std::sin(a));
      ghosts_.push_back({GhostObstacle("false_" + std::to_string(next_ghost_++), p, errors_.false_size_m), t_s + errors_.false_lifetime_s});
      ++counts_.false_detections;
    }
  }
  ghosts_.erase(std::remove_if(ghosts_.begin(), ghosts_.end(), [&](const Ghost& g) { return t_s >= g.end_s; }),
                ghosts_.end());
  for (const Ghost& g : ghosts_) now.push_back(g.obstacle);
  for (std::size_t i = 0; i < errors_.scripted_false_detections.size(); ++i) {
    const scenario::ScriptedFalseDetection& f = errors_.scripted_false_detections[i];
    const Vec2 p = f.position + bias_;
    if (t_s < f.t_s || t_s >= f.t_s + f.lifetime_s || !InCone(believed_sensor, cone, p)) continue;
    if (!scripted_started_[i]) {
      scripted_started_[i] = true;
      ++counts_.false_detections;
    }
    now.push_back(GhostObstacle("false_scripted_" + std::to_string(i), p, f.size_m));
  }
  if (!(errors_.detection_latency_s > 0.0)) return now;
  pending_.emplace_back(t_s, std::move(now));
  constexpr double kSlack_s = 1e-9;   // tick times are multiples of the period, up to rounding
  const double due = t_s - errors_.detection_latency_s + kSlack_s;
  while (pending_.size() >= 2 && pending_[1].first <= due) pending_.pop_front();
  if (pending_.front().first > due) return {};
  return pending_.front().second;
}

}  // namespace autopath::perception
