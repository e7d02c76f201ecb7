// The calling thread's CPU time: what the planner worker charges as a plan's measured latency, what the
// runner records as a tick's cost, and what the MPC bench times (immune to other threads and processes
// sharing the cores, unlike wall time).
#pragma once

#include <time.h>

namespace autopath {

inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace autopath
