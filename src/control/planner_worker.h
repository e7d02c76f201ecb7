// Planning off the control tick (issue 12, item 1): a PlannerWorker runs one plan at a time on its own
// thread beside the control loop and hands the result over when it is ready; the control tick never
// waits for a plan on the car, and keeps tracking the path it has.
//
// When a result is ready depends on the clock the stack runs on:
// - Real time (the car, the drive-by-wire plant): when the thread has finished, whatever that took.
//   Poll never blocks.
// - Simulated time: at the first tick at or after submit time + the latency the `PlannerLatency` model
//   charges for the plan, in simulated seconds. The plan still runs on the worker thread (beside the
//   simulated stack's ticks, so a second core is used), and a Poll at the tick the result is due waits
//   for the thread if it has not finished yet: the simulated clock, not the host's speed, decides when
//   a path arrives, so a run is the same bits on a fast and a slow machine for every mode but
//   `measured`.
//
// The latency models (`mode` in the controller file's `latency.planner`, controllers/README.md):
// - kZero: the result is handed over in the tick that asked for it (the behaviour before issue 12, for
//   studies that want the paper's idealised loop). No thread: the plan runs inline.
// - kFixed: `fixed_s` for every plan.
// - kModelled (the default): `base_s + per_check_s * collision_checks + per_expansion_s * expansions`
//   of the plan's own counters (PlanResult): a latency modelled from the work the plan did, so it is
//   deterministic and grows where the real one grows (the hybrid planner's cost is its footprint
//   checks and its searches). The coefficients of the shipped controller files were fitted to this
//   machine's `measured` latencies (controllers/README.md says how).
// - kMeasured: the thread CPU time the plan took. Realistic for the machine it runs on, not
//   reproducible.
//
// Choices: one plan in flight at a time (a request while busy is refused; the caller submits again
// when idle), because the planner object is not re-entrant and a second plan of the same world adds
// nothing; the plan function must not touch state the control thread uses (the stacks give the planner
// its own collision checker, set from the obstacles passed with the request). The destructor waits for
// a plan in flight (the planners' own budgets bound it).
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "planning/plan_result.h"

namespace autopath::control {

struct PlannerLatency {
  enum class Mode { kZero, kFixed, kModelled, kMeasured };
  Mode mode = Mode::kZero;
  double fixed_s = 0.0;           // kFixed
  double base_s = 0.0;            // kModelled
  double per_check_s = 0.0;       // kModelled, per footprint pose checked
  double per_expansion_s = 0.0;   // kModelled, per node settled

  // The latency charged for `plan` that took `cpu_s` of thread CPU time.
  double Of(const planning::PlanResult& plan, double cpu_s) const;
  // The least latency Of can charge any plan.
  double Least() const;
  bool IsValid(std::string* error) const;
};

class PlannerWorker {
 public:
  using PlanFn = std::function<planning::PlanResult(const Pose2& start, const std::vector<Obstacle>& obstacles)>;

  struct Result {
    planning::PlanResult plan;
    double submitted_t_s = 0.0;
    double latency_s = 0.0;       // the simulated latency charged, or the real one on a real-time stack
    double cpu_s = 0.0;           // the thread CPU time the plan took
  };

  // `real_time`: the stack runs on the wall clock (PlannerLatency is then not used). Throws
  // std::invalid_argument for an invalid latency.
  PlannerWorker(PlanFn plan, const PlannerLatency& latency, bool real_time);
  ~PlannerWorker();
  PlannerWorker(const PlannerWorker&) = delete;
  PlannerWorker& operator=(const PlannerWorker&) = delete;

  // Starts a plan from `start` against `obstacles` at stack time `t_s`; false (and nothing starts) while
  // a plan is in flight or waiting to be polled.
  bool Submit(double t_s, const Pose2& start, std::vector<Obstacle> obstacles);
  // The result, once it is due at stack time `t_s` (see the header); each result is returned once.
  std::optional<Result> Poll(double t_s);
  bool busy() const;
  // The largest latency of the results handed over so far (0 before the first).
  double max_latency_s() const { return max_latency_s_; }

 private:
  void Run();

  PlanFn plan_;
  PlannerLatency latency_;
  bool real_time_;
  double max_latency_s_ = 0.0;

  mutable std::mutex mutex_;
  std::condition_variable wake_;      // the worker: a job or the end
  std::condition_variable finished_;  // the control thread: a job done
  bool stop_ = false;
  bool in_flight_ = false;            // submitted, not yet polled
  bool job_ready_ = false;            // submitted, not yet taken by the worker
  bool done_ = false;                 // the worker has finished the job
  double submitted_t_s_ = 0.0;
  Pose2 start_;
  std::vector<Obstacle> obstacles_;
  Result result_;
  std::thread thread_;                // last: started once the state above exists
};

}  // namespace autopath::control
