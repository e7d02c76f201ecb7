#include "render/video_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.h"
#include "image_probe.h"
#include "render/frame_clock.h"
#include "render/renderer.h"
#include "test_scene.h"
#include "video_decode.h"

namespace autopath::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fresh folder per test (ctest runs tests in parallel processes).
fs::path TestFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::temp_directory_path() /
                          ("autopath_render_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// Files in `folder` whose names start with a dot (the writer's temporary files).
int HiddenFiles(const fs::path& folder) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(folder)) n += entry.path().filename().string().starts_with(".");
  return n;
}

VideoOptions Quiet() {
  VideoOptions options;
  options.progress = false;
  return options;
}

Image Gradient(int width, int height, int shift) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>((i / 3 + shift) % 256);
  return image;
}

// The run a recorder makes: a 100 Hz simulation of a car driving east at 8 m/s for 0.5 s, a frame
// whenever FrameClock says one is due. 0.5 s at 30 frames/s is frames 0..15.
TEST(VideoWriterTest, TheMp4DecodesToTheFramesOfSimulatedTimeAtTheSize) {
  const fs::path folder = TestFolder();
  const fs::path target = folder / "run.mp4";
  testing::TestScene scene(testing::CarOnPlaneXml());
  RenderOptions render;
  render.width = 160;
  render.height = 96;
  render.quality = Quality::kFast;
  render.camera.kind = CameraSpec::Kind::kOverview;
  render.camera.overview = {{-10.0, -6.0}, {10.0, 6.0}};
  Renderer renderer(scene.model(), render);
  {
    VideoWriter writer(target, render.width, render.height, Quiet());
    FrameClock clock(30);
    for (int tick = 0; tick <= 50; ++tick) {
      const double t = 0.01 * tick;
      scene.PlaceCar(-4.0 + 8.0 * t, 0.0, 0.0);
      const int due = clock.FramesDue(t);
      if (due == 0) continue;
      const Image& frame = renderer.Render(scene.data(), {});
      for (int k = 0; k < due; ++k) writer.Write(frame);
    }
    EXPECT_EQ(writer.frames_written(), 16);
    EXPECT_FALSE(fs::exists(target));  // not before Finish
    writer.Finish();
  }
  ASSERT_TRUE(fs::exists(target));
  EXPECT_EQ(HiddenFiles(folder), 0);

  const testing::DecodedVideo video = testing::DecodeVideo(target);
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 96);
  EXPECT_DOUBLE_EQ(video.fps, 30.0);
  ASSERT_EQ(video.frames.size(), 16u);
  EXPECT_NEAR(video.duration_s, 16.0 / 30.0, 0.04);
  for (const Image& frame : video.frames) EXPECT_GT(testing::GreyStdDev(frame), 5.0);
  EXPECT_GT(testing::MeanAbsDiff(video.frames.front(), video.frames.back()), 1.0);
  // The car drove 4 m east: its red blob moved right across the decoded frames.
  const auto first = testing::FindPixels(video.frames.front(), testing::IsRed);
  const auto last = testing::FindPixels(video.frames.back(), testing::IsRed);
  ASSERT_GT(first.count, 20);
  ASSERT_GT(last.count, 20);
  EXPECT_GT(last.centroid.x() - first.centroid.x(), 20.0);
  fs::remove_all(folder);
}

TEST(VideoWriterTest, AWriterDestroyedWithoutFinishLeavesNoFile) {
  const fs::path folder = TestFolder();
  const fs::path target = folder / "aborted.mp4";
  {
    VideoWriter writer(target, 64, 48, Quiet());
    for (int i = 0; i < 40; ++i) writer.Write(Gradient(64, 48, i));
    EXPECT_EQ(HiddenFiles(folder), 1);  // the temporary file is being written
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(HiddenFiles(folder), 0);
  fs::remove_all(folder);
}

TEST(VideoWriterTest, AnOldVideoStaysUntilTheNewOneIsComplete) {
  const fs::path folder = TestFolder();
  const fs::path target = folder / "old.mp4";
  std::ofstream(target) << "previous run";
  {
    VideoWriter writer(target, 64, 48, Quiet());
    writer.Write(Gradient(64, 48, 0));
  }
  EXPECT_EQ(fs::file_size(target), 12u);  // aborted: the previous file is untouched
  {
    VideoWriter writer(target, 64, 48, Quiet());
    writer.Write(Gradient(64, 48, 0));
    writer.Finish();
  }
  EXPECT_EQ(testing::DecodeVideo(target).frames.size(), 1u);
  fs::remove_all(folder);
}

// A real kill: a separate process writing a video gets SIGKILL half-way.
TEST(VideoWriterTest, AKilledRunLeavesNoFileAtTheTarget) {
  const fs::path folder = TestFolder();
  const fs::path target = folder / "killed.mp4";
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    execl(AUTOPATH_VIDEO_KILL_HELPER, AUTOPATH_VIDEO_KILL_HELPER, target.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  char line[16] = {};
  FILE* from_child = fdopen(out[0], "r");
  ASSERT_NE(from_child, nullptr);
  const bool started = std::fgets(line, sizeof line, from_child) != nullptr;
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  std::fclose(from_child);
  ASSERT_TRUE(started) << "the helper never started writing";
  EXPECT_STREQ(line, "writing\n");
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(HiddenFiles(folder), 1);  // what the killed run left: only its hidden partial file
  fs::remove_all(folder);
}

TEST(VideoWriterTest, RefusesBadOptionsSizesAndFrames) {
  const fs::path folder = TestFolder();
  VideoOptions options = Quiet();
  options.fps = 0;
  try {
    VideoWriter writer(folder / "a.mp4", 64, 48, options);
    FAIL() << "fps 0 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("VideoOptions::fps = 0"));
  }
  options = Quiet();
  options.preset = "warp";
  EXPECT_THROW(VideoWriter(folder / "a.mp4", 64, 48, options), InputError);
  EXPECT_THROW(VideoWriter(folder / "a.mp4", 65, 48, Quiet()), InputError);
  try {
    VideoWriter writer(folder / "no_such_folder" / "a.mp4", 64, 48, Quiet());
    FAIL() << "missing folder accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "video");
    EXPECT_THAT(e.message(), HasSubstr("does not exist"));
  }
  VideoWriter writer(folder / "a.mp4", 64, 48, Quiet());
  EXPECT_THROW(writer.Write(Gradient(32, 48, 0)), std::invalid_argument);
  writer.Finish();
  EXPECT_THROW(writer.Write(Gradient(64, 48, 0)), std::logic_error);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace autopath::render
