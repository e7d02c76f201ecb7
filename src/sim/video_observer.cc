#include "sim/video_observer.h"

#include <utility>

#include "render/overlay.h"

namespace autopath::sim {

VideoObserver::VideoObserver(const plant::Plant& plant, const scenario::Scenario& scenario, const map::RoadMap& map,
                             const std::vector<TrafficLight>& lights, const perception::SensorMount& mount,
                             const render::RecorderOptions& options)
    : scenario_(scenario), mount_(mount), recorder_(plant, scenario.obstacles, lights, map, options) {}

void VideoObserver::OnTick(const TickRecord& record, const control::TickOutput& output) {
  if (!recorder_.recording()) return;
  render::TickDrawing drawing;
  drawing.speed_mps = record.measurement.speed_mps;
  drawing.steer_rad = record.measurement.steer_rad;
  drawing.status = record.status;
  render::Overlay& overlay = drawing.overlay;
  const control::Visuals& v = output.visuals;
  overlay.regions.push_back(render::SensorConeRegion(perception::SensorPose(record.measurement.pose, mount_),
                                                     scenario_.sensor.range_m, scenario_.sensor.fov_rad));
  if (v.corridor_left.size() >= 2 && v.corridor_right.size() >= 2) {
    overlay.regions.push_back(render::CorridorRegion(v.corridor_left, v.corridor_right));
  }
  if (v.path.size() >= 2) overlay.polylines.push_back(render::PlannedPath(v.path));
  if (!v.boundary_points_left.empty()) {
    overlay.points.push_back(render::BoundaryPoints(v.boundary_points_left, render::BoundarySide::kLeft));
  }
  if (!v.boundary_points_right.empty()) {
    overlay.points.push_back(render::BoundaryPoints(v.boundary_points_right, render::BoundarySide::kRight));
  }
  recorder_.Tick(record.t_s, record.measurement.pose, std::move(drawing));
}

void VideoObserver::OnFinish(const RunMetrics& metrics) { recorder_.Finish(metrics.sim_time_s); }

}  // namespace autopath::sim
