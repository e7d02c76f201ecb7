// Which simulation ticks become video frames. Frame k belongs at time k / fps; at each tick the
// caller asks how many frames have fallen due since the last tick, renders once and writes that
// frame as many times (more than once only when ticks are further apart than a frame period).
// Video time thus equals simulated time, whatever the tick rate.
#pragma once

namespace autopath::render {

class FrameClock {
 public:
  // `fps` > 0 (checked by VideoOptions::IsValid upstream; values <= 0 are treated as 1).
  explicit FrameClock(int fps);

  // Number of frames with times in (last asked, t_s], counting frame 0 at t_s = 0. Times earlier
  // than already asked give 0.
  int FramesDue(double t_s);
  int frames_due_so_far() const { return next_frame_; }

 private:
  int fps_;
  int next_frame_ = 0;    // index of the first frame not handed out yet
};

}  // namespace autopath::render
