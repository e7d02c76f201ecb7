// Rendered and encoded frames per second, the cost of a video: 1280x720 and 640x360, full and fast
// quality, side by side in one run. Each iteration moves the car, renders the chase view with a
// road's worth of overlay (lane lines, path, corridor, sensor cone, boundary points, text) and
// encodes the frame with libx264 (preset veryfast). "RenderOnly" and "EncodeOnly" split the cost.
//
//   build/<dir>/tests/render/autopath_bench_render
//
// items_per_second is frames per second (wall clock: llvmpipe and libx264 use every core).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "render/renderer.h"
#include "render/video_writer.h"
#include "test_scene.h"

namespace autopath::render {
namespace {

namespace fs = std::filesystem;

// A two-lane road 200 m long with a gentle left bend, and what the stack would draw on it.
Overlay RoadOverlay(double car_x_m) {
  auto centre_y = [](double x) { return 0.0008 * x * x; };
  std::vector<Vec2> right, middle, left, path, corridor_left, corridor_right;
  for (double x = -50.0; x <= 150.0; x += 2.0) {
    right.push_back({x, centre_y(x) - 3.5});
    middle.push_back({x, centre_y(x)});
    left.push_back({x, centre_y(x) + 3.5});
    if (x >= car_x_m && x <= car_x_m + 60.0) {
      path.push_back({x, centre_y(x) - 1.75});
      corridor_left.push_back({x, centre_y(x) - 0.3});
      corridor_right.push_back({x, centre_y(x) - 3.2});
    }
  }
  Overlay overlay;
  overlay.polylines.push_back(LaneLine(right, LineStyle::kSolid, palette::kLaneWhite));
  overlay.polylines.push_back(LaneLine(middle, LineStyle::kDashed, palette::kLaneYellow));
  overlay.polylines.push_back(LaneLine(left, LineStyle::kSolid, palette::kLaneWhite));
  overlay.polylines.push_back(PlannedPath(path));
  overlay.regions.push_back(CorridorRegion(corridor_left, corridor_right));
  overlay.regions.push_back(SensorConeRegion({car_x_m, centre_y(car_x_m) - 1.75, 0.0}, 40.0, 2.0));
  overlay.points.push_back(BoundaryPoints(corridor_left, BoundarySide::kLeft));
  overlay.points.push_back(BoundaryPoints(corridor_right, BoundarySide::kRight));
  overlay.text = StatusText(car_x_m / 10.0, 10.0, 0.02, "tracking");
  return overlay;
}

RenderOptions Options(const benchmark::State& state) {
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.quality = state.range(2) == 0 ? Quality::kFull : Quality::kFast;
  options.camera.kind = CameraSpec::Kind::kChase;
  options.camera.body = "car";
  return options;
}

void Label(benchmark::State& state) {
  state.SetLabel(std::to_string(state.range(0)) + "x" + std::to_string(state.range(1)) +
                 (state.range(2) == 0 ? " full" : " fast"));
}

fs::path BenchVideo() { return fs::temp_directory_path() / ("autopath_bench_" + std::to_string(::getpid()) + ".mp4"); }

VideoOptions Encoder() {
  VideoOptions options;
  options.progress = false;
  return options;
}

void BM_RenderAndEncode(benchmark::State& state) {
  testing::TestScene scene(testing::CarOnPlaneXml());
  const RenderOptions options = Options(state);
  Renderer renderer(scene.model(), options);
  auto writer = std::make_unique<VideoWriter>(BenchVideo(), options.width, options.height, Encoder());
  double x = 0.0;
  for (auto _ : state) {
    scene.PlaceCar(x, 0.0008 * x * x - 1.75, std::atan(0.0016 * x));
    writer->Write(renderer.Render(scene.data(), RoadOverlay(x)));
    x += 0.3;
  }
  writer.reset();  // not finished: the temporary file goes
  state.SetItemsProcessed(state.iterations());
  Label(state);
}

void BM_RenderOnly(benchmark::State& state) {
  testing::TestScene scene(testing::CarOnPlaneXml());
  Renderer renderer(scene.model(), Options(state));
  double x = 0.0;
  for (auto _ : state) {
    scene.PlaceCar(x, 0.0008 * x * x - 1.75, std::atan(0.0016 * x));
    benchmark::DoNotOptimize(renderer.Render(scene.data(), RoadOverlay(x)).rgb.data());
    x += 0.3;
  }
  state.SetItemsProcessed(state.iterations());
  Label(state);
}

void BM_EncodeOnly(benchmark::State& state) {
  testing::TestScene scene(testing::CarOnPlaneXml());
  const RenderOptions options = Options(state);
  Renderer renderer(scene.model(), options);
  // Encoding a still repeatedly would flatter x264; cycle through 30 distinct rendered frames.
  std::vector<Image> frames;
  for (int i = 0; i < 30; ++i) {
    scene.PlaceCar(0.3 * i, -1.75, 0.0);
    frames.push_back(renderer.Render(scene.data(), RoadOverlay(0.3 * i)));
  }
  auto writer = std::make_unique<VideoWriter>(BenchVideo(), options.width, options.height, Encoder());
  size_t i = 0;
  for (auto _ : state) writer->Write(frames[i++ % frames.size()]);
  writer.reset();
  state.SetItemsProcessed(state.iterations());
  Label(state);
}

// Args: width, height, quality (0 full, 1 fast).
void Sizes(benchmark::internal::Benchmark* b) {
  for (int quality : {0, 1}) {
    b->Args({1280, 720, quality});
    b->Args({640, 360, quality});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
}

BENCHMARK(BM_RenderAndEncode)->Apply(Sizes);
BENCHMARK(BM_RenderOnly)->Apply(Sizes);
BENCHMARK(BM_EncodeOnly)->Apply(Sizes);

}  // namespace
}  // namespace autopath::render

BENCHMARK_MAIN();
