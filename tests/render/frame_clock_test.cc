#include "render/frame_clock.h"

#include <gtest/gtest.h>

namespace autopath::render {
namespace {

TEST(FrameClockTest, FineTicksGiveOneFramePerPeriod) {
  FrameClock clock(30);
  int frames = 0, ticks_with_frames = 0;
  for (int i = 0; i <= 100; ++i) {  // 100 Hz for 1 s, times summed as a runner would
    double t = 0.0;
    for (int k = 0; k < i; ++k) t += 0.01;
    const int due = clock.FramesDue(t);
    EXPECT_LE(due, 1);
    frames += due;
    ticks_with_frames += due > 0;
  }
  EXPECT_EQ(frames, 31);  // frames 0 .. 30 at 0, 1/30, ..., 1 s
  EXPECT_EQ(ticks_with_frames, 31);
  EXPECT_EQ(clock.frames_due_so_far(), 31);
}

TEST(FrameClockTest, CoarseTicksRepeatFramesSoVideoTimeIsSimTime) {
  FrameClock clock(30);
  EXPECT_EQ(clock.FramesDue(0.0), 1);
  EXPECT_EQ(clock.FramesDue(0.25), 7);  // frames 1..7 (7/30 = 0.233 s)
  EXPECT_EQ(clock.FramesDue(0.25), 0);
  EXPECT_EQ(clock.FramesDue(0.1), 0);   // going back in time adds nothing
  EXPECT_EQ(clock.FramesDue(1.0), 23);  // frames 8..30
  EXPECT_EQ(clock.frames_due_so_far(), 31);
}

}  // namespace
}  // namespace autopath::render
