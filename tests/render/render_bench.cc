// Rendered and encoded frames per second, the cost of a video: 1280x720 and 640x360, the full, review
// and fast qualities side by side in one run, on the scene a run films: the MuJoCo Bolt on the demo road
// (scenarios/demo_curve.yaml: asphalt, lane lines, the parked car) with the lane follower's path,
// the sensor cone and the status text, the car driving along its lane. RenderAndEncode is what
// `autopath run --video` pays per frame; RenderOnly and EncodeOnly (libx264, preset veryfast)
// split it.
//
//   build/<dir>/tests/render/autopath_bench_render
//
// On a loaded machine, interleave repeated runs so that every variant sees the same load, and
// compare medians:
//
//   autopath_bench_render --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//                         --benchmark_report_aggregates_only=true
//
// items_per_second is frames per second of wall-clock time. CPU is the whole process's CPU time
// per frame (llvmpipe and libx264 run threads on every core), so on a shared machine
// 2 cores / CPU time is what the frame rate would be with both cores free.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "config/scenario_loader.h"
#include "perception/perception.h"
#include "plant/mujoco_plant.h"
#include "render/renderer.h"
#include "render/road_overlay.h"
#include "render/video_writer.h"
#include "sim/world.h"

namespace autopath::render {
namespace {

namespace fs = std::filesystem;

// The demo road, the Bolt placed along lane 0's centreline, and what a run draws.
class DemoScene {
 public:
  DemoScene()
      : sc_(config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/demo_curve.yaml")),
        map_(sim::BuildMap(sc_)),
        plant_(plant::MujocoPlantConfig{}, sc_.obstacles),
        data_(mj_makeData(plant_.model())) {
    mju_copy(data_->qpos, plant_.data()->qpos, plant_.model()->nq);
    chassis_qpos_ = plant_.model()->jnt_qposadr[mj_name2id(plant_.model(), mjOBJ_JOINT, "chassis_free")];
    road_.regions = RoadSurface(map_);
    road_.polylines = LaneMarkings(map_);
  }
  ~DemoScene() { mj_deleteData(data_); }

  const mjModel* model() const { return plant_.model(); }
  mjData* data() { return data_; }

  // Puts the car at map point `i` of lane 0 (wrapping round) and returns the overlay of that tick.
  Overlay Place(int i) {
    const map::Lane& lane = map_.lanes[0];
    const int k = i % (lane.num_points - 40);
    const Pose2 pose = map_.point(0, k).pose;
    data_->qpos[chassis_qpos_] = pose.x_m;
    data_->qpos[chassis_qpos_ + 1] = pose.y_m;
    data_->qpos[chassis_qpos_ + 3] = std::cos(0.5 * pose.yaw_rad);
    data_->qpos[chassis_qpos_ + 6] = std::sin(0.5 * pose.yaw_rad);
    data_->qpos[chassis_qpos_ + 4] = data_->qpos[chassis_qpos_ + 5] = 0.0;
    mj_kinematics(model(), data_);
    mj_comPos(model(), data_);
    mj_camlight(model(), data_);
    Overlay overlay = road_;
    std::vector<Vec2> path;
    for (int j = k; j < k + 40; ++j) path.push_back(map_.point(0, j).pose.position());
    overlay.polylines.push_back(PlannedPath(path));
    overlay.regions.push_back(SensorConeRegion(perception::SensorPose(pose, {}), sc_.sensor.range_m, sc_.sensor.fov_rad));
    overlay.text = StatusText(0.05 * i, 10.0, 0.02, "following the lane");
    return overlay;
  }

 private:
  scenario::Scenario sc_;
  map::RoadMap map_;
  plant::MujocoPlant plant_;
  mjData* data_;
  int chassis_qpos_ = 0;
  Overlay road_;
};

constexpr Quality kQualities[] = {Quality::kFull, Quality::kReview, Quality::kFast};

RenderOptions Options(const benchmark::State& state) {
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.quality = kQualities[state.range(2)];
  options.camera.kind = CameraSpec::Kind::kChase;
  options.camera.body = "chassis";
  return options;
}

void Label(benchmark::State& state) {
  state.SetLabel(std::to_string(state.range(0)) + "x" + std::to_string(state.range(1)) + " " +
                 ToString(kQualities[state.range(2)]));
  state.SetItemsProcessed(state.iterations());
}

fs::path BenchVideo() { return fs::temp_directory_path() / ("autopath_bench_" + std::to_string(::getpid()) + ".mp4"); }

VideoOptions Encoder() {
  VideoOptions options;
  options.progress = false;
  return options;
}

void BM_RenderAndEncode(benchmark::State& state) {
  DemoScene scene;
  const RenderOptions options = Options(state);
  Renderer renderer(scene.model(), options);
  auto writer = std::make_unique<VideoWriter>(BenchVideo(), options.width, options.height, Encoder());
  int i = 0;
  for (auto _ : state) {
    const Overlay overlay = scene.Place(i++);
    writer->Write(renderer.Render(scene.data(), overlay));
  }
  writer.reset();  // not finished: the temporary file goes
  Label(state);
}

void BM_RenderOnly(benchmark::State& state) {
  DemoScene scene;
  Renderer renderer(scene.model(), Options(state));
  int i = 0;
  for (auto _ : state) {
    const Overlay overlay = scene.Place(i++);
    benchmark::DoNotOptimize(renderer.Render(scene.data(), overlay).rgb.data());
  }
  Label(state);
}

void BM_EncodeOnly(benchmark::State& state) {
  DemoScene scene;
  const RenderOptions options = Options(state);
  Renderer renderer(scene.model(), options);
  // Encoding one still over and over would flatter x264: cycle through 30 distinct frames.
  std::vector<Image> frames;
  for (int i = 0; i < 30; ++i) {
    const Overlay overlay = scene.Place(i);
    frames.push_back(renderer.Render(scene.data(), overlay));
  }
  auto writer = std::make_unique<VideoWriter>(BenchVideo(), options.width, options.height, Encoder());
  size_t i = 0;
  for (auto _ : state) writer->Write(frames[i++ % frames.size()]);
  writer.reset();
  Label(state);
}

// Args: width, height, quality (an index into kQualities).
void Sizes(benchmark::internal::Benchmark* b) {
  for (int quality : {0, 1, 2}) {
    b->Args({1280, 720, quality});
    b->Args({640, 360, quality});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);
}

BENCHMARK(BM_RenderAndEncode)->Apply(Sizes);
BENCHMARK(BM_RenderOnly)->Apply(Sizes);
BENCHMARK(BM_EncodeOnly)->Apply(Sizes);

}  // namespace
}  // namespace autopath::render

BENCHMARK_MAIN();
