// The video of a run: `autopath run ... --video FILE --snapshot T:FILE.png`. At each control tick it
// is given the time, the car's state and the tick's drawing (the reference or planned path black,
// corridor green, boundary points magenta and blue, the sensor cone cyan, and the status text's
// values), and for every video frame that has fallen due since the previous tick it renders the scene
// at the frame's own time with the road (asphalt, lane lines) and that drawing, and encodes it.
// sim::VideoObserver (sim/video_observer.h) feeds it from the closed loop; this class knows nothing of
// the runner or the controller, so render stays below them.
//
// Smooth video at any controller rate: frames between two ticks show the state interpolated
// between them (mj_differentiatePos / mj_integratePos on the recorder's own mjData), so a 20 Hz
// controller still gives 30 distinct frames a second, each at its exact simulated time. Frames are
// therefore one tick late, and the last tick's time closes the video.
//
// Never changes the run: the recorder copies the state into its own mjData and draws that; the
// simulation's mjData is only read. A render or encode failure stops the recording (error() says
// why, once on stderr) and the run goes on.
//
// With a plant that simulates a MuJoCo scene (plant::Plant::mujoco_scene(): the MuJoCo plant) it draws
// the plant's own scene and state. With any other plant (the bicycle model, the car) it loads the same
// scene for display only and puts the Bolt at the measured pose each tick (no suspension or wheel
// motion), and the traffic lights' lamps at their phase then (plant::MujocoPlant::ShowTrafficLights).
// Either way the lamps (mocap bodies) show the tick's phase until the next tick.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/traffic_light.h"
#include "map/road_map.h"
#include "plant/plant.h"
#include "render/overlay.h"
#include "render/render_options.h"
#include "render/video_writer.h"

namespace autopath::render {

struct Snapshot {
  double t_s = 0.0;
  std::string path;
};

// "T:FILE.png" (T in seconds, >= 0) -> Snapshot. Throws InputError(key `flag`) otherwise.
Snapshot ParseSnapshot(const std::string& text, const std::string& flag);

struct RecorderOptions {
  std::string video_path;                 // empty: no video (snapshots only)
  VideoOptions video;
  // Size, quality and layout; the cameras' body and the overview rectangle are filled in by the
  // recorder (the car's chassis, the map's extent) when left empty.
  RenderOptions render;
  std::vector<Snapshot> snapshots;
};

// What one control tick adds to the frames besides the scene's state: the stack's drawing and the
// values the status text shows (the status: the controller's message, or the stop's reason).
struct TickDrawing {
  Overlay overlay;
  double speed_mps = 0.0;
  double steer_rad = 0.0;
  std::string status;
};

class VideoRecorder {
 public:
  // Opens the video file. Throws InputError for bad options or paths, std::runtime_error if the
  // renderer or encoder cannot start. `plant` and `map` must outlive the recorder; `obstacles` and
  // `lights` are the run's, for a display-only scene.
  VideoRecorder(const plant::Plant& plant, const std::vector<Obstacle>& obstacles,
                const std::vector<TrafficLight>& lights, const map::RoadMap& map, const RecorderOptions& options);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // The tick at `t_s` (after the previous one): the plant's state now (a display-only scene puts the
  // car at `pose`, the measured rear-axle pose) and the tick's drawing. Renders and encodes the frames
  // and snapshots due since the previous tick.
  void Tick(double t_s, const Pose2& pose, TickDrawing drawing);
  // Writes the pending frames, closes the video and renames it onto its target; reports a snapshot
  // that a run ending at `end_time_s` never reached.
  void Finish(double end_time_s);

  // Empty while all is well; otherwise what went wrong (a failed frame, a snapshot time the run
  // never reached).
  const std::string& error() const;
  int frames_written() const;
  // False once a failure has stopped the recording: further ticks are ignored.
  bool recording() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::render
