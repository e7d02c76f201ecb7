#include "render/frame_clock.h"

#include <cmath>

namespace autopath::render {
namespace {
// Tick times are sums of floating-point steps: 0.1 s made of ten 0.01 s steps is 0.0999999...
constexpr double kTimeTolerance_s = 1e-9;
}  // namespace

FrameClock::FrameClock(int fps) : fps_(fps > 0 ? fps : 1) {}

int FrameClock::FramesDue(double t_s) {
  if (!std::isfinite(t_s) || t_s < -kTimeTolerance_s) return 0;
  const int last_due = static_cast<int>(std::floor((t_s + kTimeTolerance_s) * fps_));
  if (last_due < next_frame_) return 0;
  const int due = last_due - next_frame_ + 1;
  next_frame_ = last_due + 1;
  return due;
}


}  // namespace autopath::render
