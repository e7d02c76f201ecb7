// A CAN link between two parties in one thread, for unit tests: end(0) and end(1) are the two nodes;
// a frame sent on one end is received on the other at once. Receive waits through the clock, so on a
// ManualClock the peer's events run while one end waits (see clock.h). Every frame is also recorded on
// a tap with its time and sending end, so a test can read the bus afterwards. Not thread-safe.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "dbw/bus.h"
#include "dbw/clock.h"

namespace autopath::dbw {

struct TappedFrame {
  double time_s = 0.0;
  int from_end = 0;
  CanFrame frame;
};

class InProcessLink {
 public:
  explicit InProcessLink(Clock& clock);
  ~InProcessLink();
  InProcessLink(const InProcessLink&) = delete;
  InProcessLink& operator=(const InProcessLink&) = delete;
  Bus& end(int i);
  // Frames waiting to be received by end i.
  bool pending(int i) const { return !queues_[static_cast<std::size_t>(i)].empty(); }
  const std::vector<TappedFrame>& tap() const { return tap_; }

 private:
  class End;
  Clock& clock_;
  std::deque<CanFrame> queues_[2];
  std::vector<TappedFrame> tap_;
  std::unique_ptr<End> ends_[2];
};

}  // namespace autopath::dbw
