#include "dbw/in_process_bus.h"

namespace autopath::dbw {

class InProcessLink::End final : public Bus {
 public:
  End(InProcessLink& link, int index) : link_(link), index_(index) {}

  bool Send(const CanFrame& frame) override {
    link_.tap_.push_back({link_.clock_.Now(), index_, frame});
    link_.queues_[1 - index_].push_back(frame);
    return true;
  }

  ReceiveResult Receive(CanFrame* frame, double timeout_s) override {
    auto& q = link_.queues_[index_];
    if (q.empty() && timeout_s > 0.0) {
      link_.clock_.SleepUntil(link_.clock_.Now() + timeout_s, [&q] { return !q.empty(); });
    }
    if (q.empty()) return ReceiveResult::kTimeout;
    *frame = q.front();
    q.pop_front();
    return ReceiveResult::kFrame;
  }

  std::string last_error() const override { return ""; }
  std::string name() const override { return "inprocess:" + std::to_string(index_); }

 private:
  InProcessLink& link_;
  int index_;
};

InProcessLink::InProcessLink(Clock& clock) : clock_(clock) {
  ends_[0] = std::make_unique<End>(*this, 0);
  ends_[1] = std::make_unique<End>(*this, 1);
}

InProcessLink::~InProcessLink() = default;

Bus& InProcessLink::end(int i) { return *ends_[static_cast<std::size_t>(i)]; }

}  // namespace autopath::dbw
