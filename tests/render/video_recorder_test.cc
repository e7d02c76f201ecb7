// The recorder in the closed loop (through sim::VideoObserver): short runs of the demo road (lane
// follower, MuJoCo and bicycle plants) at small frame sizes.
#include "render/video_recorder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/input_error.h"
#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "control/controller_factory.h"
#include "image_probe.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "render/recorder_args.h"
#include "sim/video_observer.h"
#include "sim/world.h"
#include "video_decode.h"

namespace autopath::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kRoot = AUTOPATH_SOURCE_DIR;

fs::path TestFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::temp_directory_path() /
                          ("autopath_recorder_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The demo road, cut to `seconds`, the car starting at 10 m/s so every frame shows motion.
struct DemoRun {
  explicit DemoRun(double seconds)
      : sc(Load(seconds)),
        controller_config(config::LoadControllerConfig(kRoot + "/controllers/lane_follower.yaml")),
        map(sim::BuildMap(sc)),
        truth(sim::GroundTruthCollision(sc, VehicleParams{})) {}

  static scenario::Scenario Load(double seconds) {
    scenario::Scenario sc = config::LoadScenario(kRoot + "/scenarios/demo_curve.yaml");
    sc.time_limit_s = seconds;
    sc.start_speed_mps = 10.0;
    return sc;
  }

  sim::RunResult Run(plant::Plant& plant, const RecorderOptions* recording, std::string* recorder_error = nullptr,
                     int* frames = nullptr) {
    auto controller = control::MakeController(controller_config);
    sim::RunSetup setup;
    setup.scenario = &sc;
    setup.map = &map;
    setup.control_period_s = 1.0 / controller_config.rate_hz;
    setup.clearance_m = [this](const Pose2& p) { return truth.Distance(p).distance_m; };
    setup.road_departure_m = [](const Pose2&) { return 0.0; };  // the video does not depend on it
    std::unique_ptr<sim::VideoObserver> recorder;
    std::vector<sim::TickObserver*> observers;
    if (recording != nullptr) {
      recorder = std::make_unique<sim::VideoObserver>(plant, sc, map, setup.traffic_lights, setup.sensor_mount, *recording);
      observers.push_back(recorder.get());
    }
    sim::RunResult result = sim::RunClosedLoop(setup, plant, *controller, observers);
    if (recorder && recorder_error != nullptr) *recorder_error = recorder->recorder().error();
    if (recorder && frames != nullptr) *frames = recorder->recorder().frames_written();
    return result;
  }

  scenario::Scenario sc;
  control::ControllerConfig controller_config;
  map::RoadMap map;
  collision::CollisionChecker truth;
};

RecorderOptions SmallVideo(const fs::path& target, const std::string& camera = "chase") {
  RecorderArgs args;
  args.video = target.string();
  args.size = "192x108";
  args.camera = camera;
  RecorderOptions options = ToRecorderOptions(args);
  options.video.progress = false;
  return options;
}

TEST(VideoRecorderTest, TheSameTrajectoryWithAndWithoutVideoOnMujoco) {
  const fs::path folder = TestFolder();
  DemoRun demo(1.5);
  plant::MujocoPlant plain(plant::MujocoPlantConfig{}, demo.sc.obstacles);
  const sim::RunResult without = demo.Run(plain, nullptr);

  plant::MujocoPlant filmed(plant::MujocoPlantConfig{}, demo.sc.obstacles);
  RecorderOptions options = SmallVideo(folder / "run.mp4");
  options.render.layout = Layout::kPictureInPicture;
  options.render.second_camera.kind = CameraSpec::Kind::kTop;
  options.snapshots.push_back({0.775, (folder / "between_ticks.png").string()});
  std::string error;
  int frames = 0;
  const sim::RunResult with = demo.Run(filmed, &options, &error, &frames);
  EXPECT_EQ(error, "");

  ASSERT_EQ(without.log.size(), with.log.size());
  ASSERT_GT(without.log.size(), 20u);
  for (size_t i = 0; i < without.log.size(); ++i) {
    const plant::Measurement& a = without.log[i].measurement;
    const plant::Measurement& b = with.log[i].measurement;
    ASSERT_EQ(a.pose.x_m, b.pose.x_m) << "tick " << i;
    ASSERT_EQ(a.pose.y_m, b.pose.y_m) << "tick " << i;
    ASSERT_EQ(a.pose.yaw_rad, b.pose.yaw_rad) << "tick " << i;
    ASSERT_EQ(a.speed_mps, b.speed_mps) << "tick " << i;
    ASSERT_EQ(with.log[i].command.steer_rad, without.log[i].command.steer_rad) << "tick " << i;
  }
  EXPECT_GT(with.log.back().measurement.pose.x_m - with.log.front().measurement.pose.x_m, 10.0);

  // Video time is simulated time: frames 0 .. floor(t_end * 30).
  const int expected = static_cast<int>(std::floor(with.metrics.sim_time_s * 30.0 + 1e-9)) + 1;
  EXPECT_EQ(frames, expected);
  const testing::DecodedVideo video = testing::DecodeVideo(folder / "run.mp4");
  EXPECT_EQ(video.width, 192);
  EXPECT_EQ(video.height, 108);
  ASSERT_EQ(static_cast<int>(video.frames.size()), expected);
  EXPECT_TRUE(fs::exists(folder / "between_ticks.png"));
  fs::remove_all(folder);
}

// A 20 Hz controller and a 30 frames/s video: without interpolation every third frame would repeat
// its predecessor's scene. The lower half of the chase view (road under a car at 10 m/s, no text)
// changes between every pair of consecutive frames.
TEST(VideoRecorderTest, FramesBetweenTicksShowInterpolatedStates) {
  const fs::path folder = TestFolder();
  DemoRun demo(1.0);
  plant::MujocoPlant plant(plant::MujocoPlantConfig{}, demo.sc.obstacles);
  const RecorderOptions options = SmallVideo(folder / "run.mp4");
  std::string error;
  demo.Run(plant, &options, &error);
  ASSERT_EQ(error, "");
  const testing::DecodedVideo video = testing::DecodeVideo(folder / "run.mp4");
  ASSERT_EQ(video.frames.size(), 31u);
  auto lower_half = [](const Image& image) {
    Image half = image;
    half.rgb.erase(half.rgb.begin(), half.rgb.begin() + static_cast<long>(image.rgb.size() / 2));
    half.height = image.height - image.height / 2;
    return half;
  };
  std::vector<double> diffs;
  for (size_t i = 1; i < video.frames.size(); ++i) {
    diffs.push_back(testing::MeanAbsDiff(lower_half(video.frames[i - 1]), lower_half(video.frames[i])));
  }
  std::vector<double> sorted = diffs;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  // Seen: 0.23 to 0.47 with interpolation; without it a repeated scene gave 0.00, the others 0.03 to 0.2.
  EXPECT_GT(median, 0.1);
  for (size_t i = 0; i < diffs.size(); ++i) EXPECT_GT(diffs[i], 0.3 * median) << "frames " << i << ", " << i + 1;
  fs::remove_all(folder);
}

TEST(VideoRecorderTest, TheBicyclePlantIsFilmedInTheBoltScene) {
  const fs::path folder = TestFolder();
  DemoRun demo(1.0);
  plant::BicyclePlant plant;
  RecorderOptions options = SmallVideo(folder / "bicycle.mp4", "overview");
  options.snapshots.push_back({0.0, (folder / "start.png").string()});
  options.snapshots.push_back({5.0, (folder / "never.png").string()});  // after the run's end
  std::string error;
  int frames = 0;
  demo.Run(plant, &options, &error, &frames);
  EXPECT_THAT(error, HasSubstr("never.png at 5.000 s not taken: the run ended at 1.000 s"));
  EXPECT_EQ(frames, 31);
  EXPECT_EQ(testing::DecodeVideo(folder / "bicycle.mp4").frames.size(), 31u);  // the video is kept
  EXPECT_TRUE(fs::exists(folder / "start.png"));
  EXPECT_FALSE(fs::exists(folder / "never.png"));
  fs::remove_all(folder);
}

// `autopath run --video` killed half-way (SIGKILL, as a CI timeout or an OOM kill would): nothing
// at the target name, only the hidden partial file.
TEST(VideoRecorderTest, AKilledRunOfTheProgramLeavesNoVideo) {
  const fs::path folder = TestFolder();
  const fs::path target = folder / "killed.mp4";
  const std::string scenario = kRoot + "/scenarios/demo_curve.yaml";
  const std::string out = (folder / "out").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl(AUTOPATH_CLI, AUTOPATH_CLI, "run", scenario.c_str(), "--plant", "bicycle", "--out", out.c_str(), "--video",
          target.c_str(), "--size", "160x96", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the video is being written, then kill.
  auto partial_exists = [&] {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().filename().string().starts_with(".killed.mp4.partial-")) return true;
    }
    return false;
  };
  bool writing = false;
  for (int i = 0; i < 600 && !writing; ++i) {
    writing = partial_exists();
    if (!writing) usleep(50 * 1000);
  }
  usleep(300 * 1000);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(writing) << "the program never started its video";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before the kill; make it longer";
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(partial_exists());
  fs::remove_all(folder);
}

TEST(RecorderArgsTest, FlagsBecomeOptionsOrNamedErrors) {
  RecorderArgs args;
  args.video = "out.mp4";
  args.camera = "top";
  args.inset = "overview";
  args.size = "640x360";
  args.fps = 25;
  args.quality = "full";
  args.snapshots = {"2.5:a.png"};
  const RecorderOptions o = ToRecorderOptions(args);
  EXPECT_EQ(o.render.width, 640);
  EXPECT_EQ(o.render.camera.kind, CameraSpec::Kind::kTop);
  EXPECT_EQ(o.render.layout, Layout::kPictureInPicture);
  EXPECT_EQ(o.render.second_camera.kind, CameraSpec::Kind::kOverview);
  EXPECT_EQ(o.render.quality, Quality::kFull);
  EXPECT_EQ(o.video.fps, 25);
  ASSERT_EQ(o.snapshots.size(), 1u);
  EXPECT_DOUBLE_EQ(o.snapshots[0].t_s, 2.5);
  EXPECT_EQ(o.snapshots[0].path, "a.png");
  EXPECT_EQ(ToRecorderOptions(RecorderArgs{}).render.quality, Quality::kReview);  // the default

  auto key_of = [](RecorderArgs a) {
    try {
      ToRecorderOptions(a);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("accepted");
  };
  RecorderArgs bad = args;
  bad.size = "641x360";
  EXPECT_EQ(key_of(bad), "--size");
  bad = args;
  bad.fps = 0;
  EXPECT_EQ(key_of(bad), "--fps");
  bad = args;
  bad.quality = "ultra";
  EXPECT_EQ(key_of(bad), "--quality");
  bad = args;
  bad.inset = "side";
  EXPECT_EQ(key_of(bad), "--inset");
  for (const char* s : {"a.png", "x:a.png", "-1:a.png", "2:", "nan:a.png"}) {
    bad = args;
    bad.snapshots = {s};
    EXPECT_EQ(key_of(bad), "--snapshot") << s;
  }
}

}  // namespace
}  // namespace autopath::render
