#include "planning/focused_sampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::planning {
namespace {

Pose2 Shifted(const Pose2& p, const Vec2& d) { return {p.x_m + d.x(), p.y_m + d.y(), p.yaw_rad}; }

}  // namespace

// The ranges controllers/*.yaml is held to (config/controller_loader.cc reads it through this).
bool FocusedSamplerConfig::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "FocusedSamplerConfig", field, value, range);
  };
  return in("sigma_long_m", sigma_long_m, Range::OpenClosed(0.0, 50.0)) &&
         in("sigma_lat_m", sigma_lat_m, Range::OpenClosed(0.0, 20.0)) &&
         in("sigma_yaw_rad", sigma_yaw_rad, Range{0.0, M_PI, true, true}) &&
         in("uniform_max_heading_rad", uniform_max_heading_rad, Range{0.0, M_PI_2, true, true}) &&
         in("probe_m", probe_m, Range::OpenClosed(0.0, 20.0)) &&
         in("retract_max_shift_m", retract_max_shift_m, Range::OpenClosed(0.0, 10.0)) &&
         in("retract_clearance_m", retract_clearance_m, Range::OpenClosed(0.0, 5.0)) &&
         in("retract_min_step_m", retract_min_step_m, Range::OpenClosed(0.0, 0.05));
}

FocusedSampler::FocusedSampler(const MapRules& rules, const collision::CollisionChecker& checker,
                               const FocusedSamplerConfig& config)
    : rules_(&rules), checker_(&checker), config_(config) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
  const map::RoadMap& map = rules.index().map();
  for (int i = 0; i < static_cast<int>(map.points.size()); ++i) {
    if (map.lanes[map.points[i].lane].car_allowed) car_points_.push_back(i);
  }
}

std::optional<Sample> FocusedSampler::DrawGaussian(const Pose2& centre, int frame_point, std::mt19937_64& rng) const {
  const double yaw = rules_->index().map().points[frame_point].pose.yaw_rad;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double ds = config_.sigma_long_m * unit(rng), dl = config_.sigma_lat_m * unit(rng);
  const double dyaw = config_.sigma_yaw_rad * unit(rng);
  const Vec2 along(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  const Vec2 p = centre.position() + ds * along + dl * left;
  Sample s{{p.x(), p.y(), WrapAngle(yaw + dyaw)}, frame_point, false, false};
  if (config_.retract) {
    const std::vector<Pose2> probe = {Shifted(s.pose, -config_.probe_m * s.pose.heading()),
                                      Shifted(s.pose, config_.probe_m * s.pose.heading())};
    if (!checker_->IsPathFree(probe)) {
      const std::optional<Pose2> r = Retract({p.x(), p.y(), yaw});
      if (!r) return std::nullopt;
      s.pose = *r;
      s.retracted = true;
    }
  }
  if (!rules_->IsPoseLegal(s.pose) || !checker_->IsPoseFree(s.pose)) return std::nullopt;
  return s;
}

std::optional<Sample> FocusedSampler::DrawUniform(std::mt19937_64& rng) const {
  if (car_points_.empty()) return std::nullopt;
  const map::RoadMap& map = rules_->index().map();
  std::uniform_int_distribution<std::size_t> pick(0, car_points_.size() - 1);
  const map::MapPoint& mp = map.points[car_points_[pick(rng)]];
  const auto [right, left] = rules_->LaneOffsets(mp.lane);
  const map::Lane& lane = map.lanes[mp.lane];
  const double spacing = lane.num_points > 1 ? lane.length_m / (lane.num_points - 1) : 1.0;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double ds = (u(rng) - 0.5) * spacing, dl = right + (left - right) * u(rng);
  const double dyaw = (2.0 * u(rng) - 1.0) * config_.uniform_max_heading_rad;
  const Vec2 p = mp.pose.Transform(ds, dl);
  Sample s{{p.x(), p.y(), WrapAngle(mp.pose.yaw_rad + dyaw)}, static_cast<int>(&mp - map.points.data()), true, false};
  if (!rules_->IsPoseLegal(s.pose) || !checker_->IsPoseFree(s.pose)) return std::nullopt;
  return s;
}

// The first shift t in [from, to] along `dir` at which `p` is free, stepping by the penetration still
// to clear (the grown footprint is free once the real one is `safety_margin_m` away).
std::optional<double> FocusedSampler::FirstFree(const Pose2& p, const Vec2& dir, double from, double to) const {
  const double margin = checker_->config().safety_margin_m;
  for (double t = from; t <= to;) {
    const Pose2 q = Shifted(p, t * dir);
    if (checker_->IsPoseFree(q)) return t;
    t += std::max(margin - checker_->Distance(q).distance_m, config_.retract_min_step_m);
  }
  return std::nullopt;
}

// The last free shift at or after `from` (free) before `p` collides again, or `to`.
double FocusedSampler::EndOfFree(const Pose2& p, const Vec2& dir, double from, double to) const {
  // The grown footprint's corners lie sqrt(2) margins out: step by the clearance beyond that.
  const double margin = std::sqrt(2.0) * checker_->config().safety_margin_m;
  double t = from;
  while (t < to) {
    const double clear = checker_->Distance(Shifted(p, t * dir)).distance_m - margin;
    const double next = std::min(to, t + std::max(clear, config_.retract_min_step_m));
    if (!checker_->IsPoseFree(Shifted(p, next * dir))) return t;
    t = next;
  }
  return to;
}

std::optional<Pose2> FocusedSampler::Retract(Pose2 pose) const {
  const Vec2 along = pose.heading(), left(-along.y(), along.x());
  const double step = checker_->config().edge_resolution_m;
  for (int attempt = 0; attempt < 3; ++attempt) {
    // The first colliding pose of the probe, from behind to ahead.
    std::optional<Pose2> hit;
    for (double a = -config_.probe_m; a <= config_.probe_m + 1e-9 && !hit; a += step) {
      const Pose2 q = Shifted(pose, a * along);
      if (!checker_->IsPoseFree(q)) hit = q;
    }
    if (!hit) return pose;
    std::optional<double> best_shift;
    double best_in = 0.0;
    for (const double sign : {1.0, -1.0}) {
      const Vec2 dir = sign * left;
      const std::optional<double> in = FirstFree(*hit, dir, 0.0, config_.retract_max_shift_m);
      if (!in || (best_shift && *in >= best_in)) continue;
      const double out = EndOfFree(*hit, dir, *in, *in + 2.0 * config_.retract_clearance_m);
      best_in = *in;
      best_shift = sign * 0.5 * (*in + out);
    }
    if (!best_shift) return std::nullopt;
    pose = Shifted(pose, *best_shift * left);
  }
  const std::vector<Pose2> probe = {Shifted(pose, -config_.probe_m * along), Shifted(pose, config_.probe_m * along)};
  if (!checker_->IsPathFree(probe)) return std::nullopt;
  return pose;
}

}  // namespace autopath::planning
