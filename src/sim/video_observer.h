// The runner's video observer: feeds render::VideoRecorder (render/video_recorder.h, which says what
// the video shows and how) from the closed loop. Each tick it turns the runner's TickRecord and the
// controller's drawing (control::Visuals) into the recorder's TickDrawing: the sensor cone at the
// measured pose, the corridor, the path, the boundary points, and the speed, steering angle and status
// the text shows.
//
// Here in sim, with the runner it observes, so that render knows nothing of the runner or the
// controller. Its own target (autopath::sim_video) so that the runner does not link the renderer.
#pragma once

#include "map/road_map.h"
#include "perception/perception.h"
#include "plant/plant.h"
#include "render/video_recorder.h"
#include "scenario/scenario.h"
#include "sim/runner.h"

namespace autopath::sim {

class VideoObserver final : public TickObserver {
 public:
  // Opens the video (render::VideoRecorder's constructor, and what it throws). `plant`, `scenario` and
  // `map` must outlive the observer; `lights` are the run's (RunSetup::traffic_lights).
  VideoObserver(const plant::Plant& plant, const scenario::Scenario& scenario, const map::RoadMap& map,
                const std::vector<TrafficLight>& lights, const perception::SensorMount& mount,
                const render::RecorderOptions& options);

  void OnTick(const TickRecord& record, const control::TickOutput& output) override;
  // Writes the pending frames, closes the video and renames it onto its target.
  void OnFinish(const RunMetrics& metrics) override;

  const render::VideoRecorder& recorder() const { return recorder_; }

 private:
  const scenario::Scenario& scenario_;
  perception::SensorMount mount_;
  render::VideoRecorder recorder_;
};

}  // namespace autopath::sim
