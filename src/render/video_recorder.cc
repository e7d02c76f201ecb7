#include "render/video_recorder.h"

#include <mujoco/mujoco.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <utility>

#include "common/input_error.h"
#include "common/output_file.h"
#include "plant/mujoco_plant.h"
#include "render/frame_clock.h"
#include "render/png_writer.h"
#include "render/renderer.h"
#include "render/road_overlay.h"

namespace autopath::render {
namespace {

// Names in models/bolt_euv.xml.
constexpr const char* kChassisBody = "chassis";
constexpr const char* kChassisJoint = "chassis_free";
constexpr double kTimeTolerance_s = 1e-9;
constexpr double kOverviewPad_m = 10.0;  // around the map's extent

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

void FillCameraDefaults(CameraSpec& camera, const WorldRect& bounds) {
  if (camera.body.empty()) camera.body = kChassisBody;
  const Vec2 span = camera.overview.max_m - camera.overview.min_m;
  if (!(span.x() > 0.0 && span.y() > 0.0)) {
    camera.overview = {bounds.min_m - Vec2::Constant(kOverviewPad_m), bounds.max_m + Vec2::Constant(kOverviewPad_m)};
  }
}

}  // namespace

Snapshot ParseSnapshot(const std::string& text, const std::string& flag) {
  const auto colon = text.find(':');
  Snapshot snapshot;
  if (colon == std::string::npos || colon + 1 >= text.size()) {
    throw InputError("", 0, flag, "'" + text + "' is not T:FILE.png (T in seconds)");
  }
  const char* begin = text.data();
  const auto [end, ec] = std::from_chars(begin, begin + colon, snapshot.t_s);
  if (ec != std::errc() || end != begin + colon || !std::isfinite(snapshot.t_s) || snapshot.t_s < 0.0) {
    throw InputError("", 0, flag, "'" + text.substr(0, colon) + "' is not a time in seconds >= 0");
  }
  snapshot.path = text.substr(colon + 1);
  return snapshot;
}

struct VideoRecorder::Impl {
  RecorderOptions options;

  // The scene drawn: the MuJoCo plant's own, or one loaded for display only.
  std::unique_ptr<plant::MujocoPlant> display_scene;
  const mjModel* model = nullptr;
  const mjData* sim_data = nullptr;   // the MuJoCo plant's state (read only), or none
  int chassis_qpos = -1;              // display-only scenes: where the chassis pose goes

  std::unique_ptr<mjData, DataDeleter> draw;  // the recorder's own state, what the renderer sees
  std::vector<mjtNum> prev_qpos, cur_qpos, velocity;
  std::vector<mjtNum> cur_mocap_pos;  // the traffic lights' lamps at the current tick
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<VideoWriter> writer;
  std::optional<FrameClock> clock;
  Overlay road;                       // asphalt and lane lines, the same every frame
  TickDrawing prev_drawing, cur_drawing;
  double prev_t = 0.0;
  bool have_prev = false;
  std::vector<bool> snapshot_taken;
  std::string error;
  bool warned_dropped = false;

  void Report(const std::string& what) {
    std::fprintf(stderr, "video: %s\n", what.c_str());
    error.append(error.empty() ? "" : "; ").append(what);
  }
  // A frame failed: no video rather than a broken one; the run goes on.
  void Stop(const std::string& what) {
    Report("recording stopped: " + what);
    writer.reset();  // removes the partial file
    renderer.reset();
  }

  // The state at the current tick, into cur_qpos.
  void TakeState(double t_s, const Pose2& pose) {
    if (sim_data != nullptr) {
      cur_qpos.assign(sim_data->qpos, sim_data->qpos + model->nq);
      cur_mocap_pos.assign(sim_data->mocap_pos, sim_data->mocap_pos + 3 * model->nmocap);
      return;
    }
    display_scene->ShowTrafficLights(t_s);
    cur_mocap_pos.assign(display_scene->data()->mocap_pos, display_scene->data()->mocap_pos + 3 * model->nmocap);
    // Display only: the settled car at rest, moved to the measured pose.
    cur_qpos.assign(display_scene->data()->qpos, display_scene->data()->qpos + model->nq);
    cur_qpos[chassis_qpos] = pose.x_m;
    cur_qpos[chassis_qpos + 1] = pose.y_m;
    cur_qpos[chassis_qpos + 3] = std::cos(0.5 * pose.yaw_rad);
    cur_qpos[chassis_qpos + 4] = 0.0;
    cur_qpos[chassis_qpos + 5] = 0.0;
    cur_qpos[chassis_qpos + 6] = std::sin(0.5 * pose.yaw_rad);
  }

  // Renders the state at time t_s (prev_t < t_s <= the current tick's time, or the current state).
  const Image& RenderAt(double t_s, double now_s) {
    const bool at_now = !have_prev || t_s >= now_s - kTimeTolerance_s;
    if (at_now) {
      mju_copy(draw->qpos, cur_qpos.data(), model->nq);
    } else {
      const double alpha = (t_s - prev_t) / (now_s - prev_t);
      mju_copy(draw->qpos, prev_qpos.data(), model->nq);
      mj_differentiatePos(model, velocity.data(), 1.0, prev_qpos.data(), cur_qpos.data());
      mj_integratePos(model, draw->qpos, velocity.data(), alpha);
    }
    mju_copy(draw->mocap_pos, cur_mocap_pos.data(), 3 * model->nmocap);
    mj_kinematics(model, draw.get());
    mj_comPos(model, draw.get());
    mj_camlight(model, draw.get());
    // Between two ticks the earlier tick's command and drawing hold.
    const TickDrawing& tick = at_now ? cur_drawing : prev_drawing;
    Overlay overlay = road;
    overlay.regions.insert(overlay.regions.end(), tick.overlay.regions.begin(), tick.overlay.regions.end());
    overlay.polylines.insert(overlay.polylines.end(), tick.overlay.polylines.begin(), tick.overlay.polylines.end());
    overlay.points.insert(overlay.points.end(), tick.overlay.points.begin(), tick.overlay.points.end());
    overlay.text = StatusText(t_s, tick.speed_mps, tick.steer_rad, tick.status);
    const Image& image = renderer->Render(draw.get(), overlay);
    if (renderer->dropped_geoms() > 0 && !warned_dropped) {
      std::fprintf(stderr, "video: %d overlay items left out of a frame at %.2f s (scene full)\n",
                   renderer->dropped_geoms(), t_s);
      warned_dropped = true;
    }
    return image;
  }

  // Frames and snapshots due in (prev_t, now_s].
  void Emit(double now_s) {
    if (writer) {
      const int due = clock->FramesDue(now_s);
      const int first = clock->frames_due_so_far() - due;
      for (int k = first; k < first + due; ++k) {
        writer->Write(RenderAt(static_cast<double>(k) / options.video.fps, now_s));
      }
    }
    for (size_t i = 0; i < options.snapshots.size(); ++i) {
      const Snapshot& s = options.snapshots[i];
      if (snapshot_taken[i] || s.t_s > now_s + kTimeTolerance_s) continue;
      WritePng(RenderAt(s.t_s, now_s), s.path);
      snapshot_taken[i] = true;
    }
  }
};

VideoRecorder::VideoRecorder(const plant::Plant& plant, const std::vector<Obstacle>& obstacles,
                             const std::vector<TrafficLight>& lights, const map::RoadMap& map,
                             const RecorderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  std::string error;
  if (!options.video_path.empty() && !options.video.IsValid(&error)) throw InputError("", 0, "--fps", error);

  if (const std::optional<plant::MujocoScene> scene = plant.mujoco_scene()) {
    m.model = scene->model;
    m.sim_data = scene->data;
  } else {
    m.display_scene = std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, obstacles, std::vector<MovingObstacle>{}, lights);
    m.model = m.display_scene->model();
    const int joint = mj_name2id(m.model, mjOBJ_JOINT, kChassisJoint);
    if (joint < 0) throw std::runtime_error(std::string("video: the car model has no joint '") + kChassisJoint + "'");
    m.chassis_qpos = m.model->jnt_qposadr[joint];
  }
  m.draw.reset(mj_makeData(m.model));
  m.velocity.assign(m.model->nv, 0.0);

  const WorldRect bounds = MapBounds(map);
  FillCameraDefaults(m.options.render.camera, bounds);
  FillCameraDefaults(m.options.render.second_camera, bounds);
  m.renderer = std::make_unique<Renderer>(m.model, m.options.render);
  m.road.regions = RoadSurface(map);
  m.road.polylines = LaneMarkings(map);
  for (Polyline& line : SlotLines(map)) m.road.polylines.push_back(std::move(line));
  m.snapshot_taken.assign(options.snapshots.size(), false);
  for (const Snapshot& s : options.snapshots) OutputFile check(s.path, "--snapshot");  // the folder exists
  if (!options.video_path.empty()) {
    m.writer = std::make_unique<VideoWriter>(options.video_path, m.options.render.width, m.options.render.height,
                                             options.video);
    m.clock.emplace(options.video.fps);
  }
}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::Tick(double t_s, const Pose2& pose, TickDrawing drawing) {
  Impl& m = *impl_;
  if (!m.renderer) return;
  try {
    m.TakeState(t_s, pose);
    m.cur_drawing = std::move(drawing);
    m.Emit(t_s);
  } catch (const std::exception& e) {
    m.Stop(e.what());
    return;
  }
  m.prev_qpos = m.cur_qpos;
  m.prev_drawing = m.cur_drawing;
  m.prev_t = t_s;
  m.have_prev = true;
}

void VideoRecorder::Finish(double end_time_s) {
  Impl& m = *impl_;
  if (!m.renderer) return;
  if (m.writer) {
    try {
      m.writer->Finish();
    } catch (const std::exception& e) {
      m.Stop(e.what());
    }
  }
  for (size_t i = 0; i < m.options.snapshots.size(); ++i) {
    if (m.snapshot_taken[i]) continue;
    char text[200];
    std::snprintf(text, sizeof text, "snapshot %s at %.3f s not taken: the run ended at %.3f s",
                  m.options.snapshots[i].path.c_str(), m.options.snapshots[i].t_s, end_time_s);
    m.Report(text);
  }
}

const std::string& VideoRecorder::error() const { return impl_->error; }
bool VideoRecorder::recording() const { return impl_->renderer != nullptr; }
int VideoRecorder::frames_written() const { return impl_->writer ? impl_->writer->frames_written() : 0; }

}  // namespace autopath::render
