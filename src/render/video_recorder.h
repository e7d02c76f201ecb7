// The runner's video observer: `autopath run ... --video FILE --snapshot T:FILE.png`. Each control
// tick it takes the car's state, and for every video frame that has fallen due since the last tick
// it renders the scene at the frame's own time with the road (asphalt, lane lines), the stack's
// drawing (the reference or planned path black, corridor green, boundary points magenta and blue),
// the sensor cone (cyan) and the status text, and encodes it.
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
// With the MuJoCo plant it draws the plant's own scene and state. With any other plant (the
// bicycle model, the car) it loads the same scene for display only and puts the Bolt at the
// measured pose each tick (no suspension or wheel motion).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "map/road_map.h"
#include "perception/perception.h"
#include "plant/plant.h"
#include "render/render_options.h"
#include "render/video_writer.h"
#include "scenario/scenario.h"
#include "sim/runner.h"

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

class VideoRecorder final : public sim::TickObserver {
 public:
  // Opens the video file. Throws InputError for bad options or paths, std::runtime_error if the
  // renderer or encoder cannot start. `plant`, `scenario` and `map` must outlive the recorder.
  VideoRecorder(const plant::Plant& plant, const scenario::Scenario& scenario, const map::RoadMap& map,
                const perception::SensorMount& mount, const RecorderOptions& options);
  ~VideoRecorder() override;

  void OnTick(const sim::TickRecord& record, const control::TickOutput& output) override;
  // Writes the pending frames, closes the video and renames it onto its target.
  void OnFinish(const sim::RunMetrics& metrics) override;

  // Empty while all is well; otherwise what went wrong (a failed frame, a snapshot time the run
  // never reached).
  const std::string& error() const;
  int frames_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::render
