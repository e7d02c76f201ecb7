#include "control/planner_worker.h"

#include <algorithm>
#include <stdexcept>

#include "common/cpu_time.h"
#include "common/invalid_config.h"

namespace autopath::control {

double PlannerLatency::Of(const planning::PlanResult& plan, double cpu_s) const {
  switch (mode) {
    case Mode::kZero: return 0.0;
    case Mode::kFixed: return fixed_s;
    case Mode::kModelled:
      return base_s + per_check_s * static_cast<double>(plan.collision_checks) +
             per_expansion_s * static_cast<double>(plan.expansions);
    case Mode::kMeasured: return cpu_s;
  }
  return 0.0;
}

double PlannerLatency::Least() const {
  switch (mode) {
    case Mode::kFixed: return fixed_s;
    case Mode::kModelled: return base_s;
    case Mode::kZero:
    case Mode::kMeasured: return 0.0;
  }
  return 0.0;
}

bool PlannerLatency::IsValid(std::string* error) const {
  auto in = [error](const char* field, double value, const Range& range) {
    return InRange(error, "PlannerLatency", field, value, range);
  };
  const Range seconds = Range::Closed(0.0, 60.0), per_item = Range::Closed(0.0, 1.0);
  return in("fixed_s", fixed_s, seconds) && in("base_s", base_s, seconds) && in("per_check_s", per_check_s, per_item) &&
         in("per_expansion_s", per_expansion_s, per_item);
}

PlannerWorker::PlannerWorker(PlanFn plan, const PlannerLatency& latency, bool real_time)
    : plan_(std::move(plan)), latency_(latency), real_time_(real_time) {
  std::string error;
  if (!latency.IsValid(&error)) throw std::invalid_argument("PlannerWorker: " + error);
  if (!plan_) throw std::invalid_argument("PlannerWorker: no plan function");
  if (real_time_ || latency_.mode != PlannerLatency::Mode::kZero) thread_ = std::thread([this] { Run(); });
}

PlannerWorker::~PlannerWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool PlannerWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return in_flight_;
}

bool PlannerWorker::Submit(double t_s, const Pose2& start, std::vector<Obstacle> obstacles) {
  if (!thread_.joinable()) {
    // kZero in simulation: inline, due at once.
    if (in_flight_) return false;
    const double cpu0 = ThreadCpuSeconds();
    result_ = {plan_(start, obstacles), t_s, 0.0, 0.0};
    result_.cpu_s = ThreadCpuSeconds() - cpu0;
    in_flight_ = done_ = true;
    return true;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (in_flight_) return false;
    in_flight_ = job_ready_ = true;
    done_ = false;
    submitted_t_s_ = t_s;
    start_ = start;
    obstacles_ = std::move(obstacles);
  }
  wake_.notify_one();
  return true;
}

std::optional<PlannerWorker::Result> PlannerWorker::Poll(double t_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!in_flight_) return std::nullopt;
  if (real_time_) {
    if (!done_) return std::nullopt;
    result_.latency_s = t_s - result_.submitted_t_s;
  } else {
    // The simulated clock decides: before the least latency the model can charge nothing is due (the
    // thread goes on beside the ticks); after it, wait for the thread, then hold the result until due.
    if (!done_ && t_s < submitted_t_s_ + latency_.Least()) return std::nullopt;
    finished_.wait(lock, [this] { return done_; });
    result_.latency_s = latency_.Of(result_.plan, result_.cpu_s);
    if (t_s < result_.submitted_t_s + result_.latency_s) return std::nullopt;
  }
  in_flight_ = false;
  max_latency_s_ = std::max(max_latency_s_, result_.latency_s);
  return std::move(result_);
}

void PlannerWorker::Run() {
  for (;;) {
    Pose2 start;
    std::vector<Obstacle> obstacles;
    double submitted_t_s = 0.0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || job_ready_; });
      if (stop_) return;
      job_ready_ = false;
      start = start_;
      obstacles = std::move(obstacles_);
      submitted_t_s = submitted_t_s_;
    }
    const double cpu0 = ThreadCpuSeconds();
    planning::PlanResult plan = plan_(start, obstacles);
    const double cpu_s = ThreadCpuSeconds() - cpu0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = {std::move(plan), submitted_t_s, 0.0, cpu_s};
      done_ = true;
    }
    finished_.notify_all();
  }
}

}  // namespace autopath::control
