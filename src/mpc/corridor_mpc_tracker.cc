#include "mpc/corridor_mpc_tracker.h"

#include <algorithm>
#include <cmath>

namespace autopath::mpc {
namespace {

bool SamePath(const std::vector<planning::PathPoint>& a, const std::vector<planning::PathPoint>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const planning::PathPoint& p, const planning::PathPoint& q) {
    return p.pose.x_m == q.pose.x_m && p.pose.y_m == q.pose.y_m && p.pose.yaw_rad == q.pose.yaw_rad && p.lane == q.lane;
  });
}

bool SameObstacles(const std::vector<Obstacle>& a, const std::vector<Obstacle>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Obstacle& p, const Obstacle& q) {
    return p.id == q.id && p.kind == q.kind && p.pose.x_m == q.pose.x_m && p.pose.y_m == q.pose.y_m &&
           p.pose.yaw_rad == q.pose.yaw_rad && p.radius_m == q.radius_m && p.length_m == q.length_m &&
           p.width_m == q.width_m;
  });
}

// The foot of `q` on the line of `h`.
Vec2 Foot(const corridor::HalfPlane& h, const Vec2& q) { return q - h.Excess(q) * Vec2(h.alpha, h.beta); }

}  // namespace

CorridorMpcTracker::CorridorMpcTracker(const map::RoadMap& map, const MpcConfig& mpc,
                                       const corridor::CorridorConfig& corridor, const SpeedProfile& speed)
    : index_(std::make_unique<map::MapIndex>(map)),
      corridor_(std::make_unique<corridor::Corridor>(
          map, *index_, corridor,
          corridor::CarShape{{mpc.half_length_m, mpc.half_width_m}, mpc.centre_offset_m})),
      mpc_(std::make_unique<CorridorMpc>(mpc)),
      speed_(speed) {}

CorridorMpcTracker::~CorridorMpcTracker() = default;

bool CorridorMpcTracker::SetPlan(const std::vector<planning::PathPoint>& path, const std::vector<Obstacle>& obstacles,
                                 std::string* message) {
  const bool same_path = has_plan() && SamePath(path, path_);
  if (same_path && SameObstacles(obstacles, obstacles_)) return true;
  if (!same_path) mpc_->ResetWarmStart();
  path_ = path;
  obstacles_ = obstacles;
  if (!corridor_->SetPath(path, obstacles, message)) {
    path_.clear();
    return false;
  }
  return true;
}

TrackerOutput CorridorMpcTracker::Tick(const MpcState& measured, double previous_accel_mps2, const StopPoint& stop) {
  TrackerOutput out;
  out.steer_rad = measured.steer_rad;
  if (!has_plan()) {
    out.code = TrackerOutput::Code::kNoPlan;
    out.message = "no plan";
    out.accel_mps2 = measured.speed_mps > 0.0 ? -speed_.stop_decel_mps2 : 0.0;
    return out;
  }
  for (const planning::PathPoint& p : path_) out.path.push_back(p.pose.position());
  const MpcConfig& config = mpc_->config();
  const double remaining = corridor_->length_m() - corridor_->ProjectS(measured.pose.position());
  if (remaining <= config.step_m) {
    out.code = TrackerOutput::Code::kStopping;
    out.message = "stopping at the end of the path";
    const double v = std::max(measured.speed_mps, 0.0);
    out.accel_mps2 = -std::min(config.max_accel_mps2, v * v / (2.0 * std::max(remaining, 0.05)));
    mpc_->ResetWarmStart();
    return out;
  }
  const std::vector<ReferencePoint> ref = BuildReference(*corridor_, measured.pose.position(), speed_, config, stop);
  out.mpc = mpc_->Solve(measured, previous_accel_mps2, ref, *corridor_);
  if (!out.mpc.IsSolutionUsable()) {
    out.code = TrackerOutput::Code::kMpcFailed;
    out.message = std::string("MPC ") + ToString(out.mpc.status) + ": " + out.mpc.message;
    return out;
  }
  out.code = TrackerOutput::Code::kDriving;
  out.message = out.mpc.message;
  out.accel_mps2 = out.mpc.accel_command_mps2();
  out.steer_rad = out.mpc.steer_command_rad();
  for (const MpcState& s : out.mpc.trajectory) out.trajectory.push_back(s.pose.position());
  const std::vector<corridor::BoundaryPoint>& points = corridor_->points();
  const auto add_point = [&](std::vector<Vec2>* list, int index) {
    if (index < 0) return;
    const Vec2 p = points[index].position;
    if (list->empty() || (list->back() - p).norm() > 1e-9) list->push_back(p);
  };
  for (std::size_t k = 0; k < out.mpc.corridor.size(); ++k) {
    const corridor::CorridorStep& step = out.mpc.corridor[k];
    const Vec2 c = out.mpc.centres[k].position();
    if (step.left.active) out.corridor_left.push_back(Foot(step.left, c));
    if (step.right.active) out.corridor_right.push_back(Foot(step.right, c));
    add_point(&out.boundary_points_left, step.left.point);
    add_point(&out.boundary_points_right, step.right.point);
  }
  return out;
}

}  // namespace autopath::mpc
