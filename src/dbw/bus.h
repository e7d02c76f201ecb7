// One small interface for every way a CAN frame reaches PACMod: SocketCAN on the car, UDP through a
// CAN-to-Ethernet gateway (and the emulated car), and an in-process link for unit tests.
//
// Neither call ever blocks beyond its timeout: Send does not wait for the medium (a full socket buffer
// is an error, the frame is dropped), and Receive waits at most `timeout_s` (0 polls). A control tick
// built on these cannot stall when the bus goes silent.
#pragma once

#include <string>

#include "dbw/can_frame.h"

namespace autopath::dbw {

enum class ReceiveResult { kFrame, kTimeout, kError };

class Bus {
 public:
  virtual ~Bus() = default;
  // Queues one frame for sending; false (and last_error()) when it could not be sent.
  virtual bool Send(const CanFrame& frame) = 0;
  // Waits up to timeout_s for one frame. Malformed input (a datagram of the wrong layout) is skipped and
  // counted, never returned.
  virtual ReceiveResult Receive(CanFrame* frame, double timeout_s) = 0;
  virtual std::string last_error() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace autopath::dbw
