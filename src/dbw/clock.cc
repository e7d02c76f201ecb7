#include "dbw/clock.h"

#include <algorithm>
#include <thread>

namespace autopath::dbw {

double WallClock::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void WallClock::SleepUntil(double t_s, const std::function<bool()>& wake) {
  while (true) {
    if (wake && wake()) return;
    const double left = t_s - Now();
    if (left <= 0.0) return;
    const double slice = wake ? std::min(left, 1e-3) : left;
    std::this_thread::sleep_for(std::chrono::duration<double>(slice));
  }
}

void ManualClock::SleepUntil(double t_s, const std::function<bool()>& wake) {
  while (true) {
    if (wake && wake()) return;
    Participant* next = nullptr;
    double next_t = t_s;
    for (Participant* p : participants_) {
      const double e = p->NextEventTime();
      if (e <= next_t) {
        next_t = e;
        next = p;
      }
    }
    if (next == nullptr) {
      now_ = std::max(now_, t_s);
      return;
    }
    now_ = std::max(now_, next_t);
    next->RunEvents(now_);
  }
}

}  // namespace autopath::dbw
