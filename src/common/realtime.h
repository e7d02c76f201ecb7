// Real-time scheduling for the threads that keep a drive-by-wire link's timing (issue 12): the plant's
// link thread (dbw/dbw_plant.h) and the emulated car's loop (dbw/vehicle_side.h). The PACMod3 command
// timeout is 3 periods (100 ms); under the default scheduler a link thread on a loaded machine (a
// `make check-fresh` building beside a drive-by-wire test: 5 runnable processes on 2 cores) went
// unscheduled past it and the car's watchdog tripped 0.5 s into the run. A drive-by-wire node on the
// car runs its link at a real-time priority, and the emulated car stands for an ECU of its own, so both
// ask for SCHED_FIFO. Both threads block on their sockets between periods (they never spin), and the
// kernel's real-time throttling (sched_rt_runtime_us) bounds them even if one did.
// Without the privilege (CAP_SYS_NICE or an RLIMIT_RTPRIO allowance) the request fails and the thread
// keeps the default scheduler and the link works as before: `emulate-vehicle` says which in its banner,
// DbwPlant::link_realtime() for the plant.
#pragma once

#include <pthread.h>
#include <sched.h>

namespace autopath {

// A low real-time priority (1..99): above every normal thread, below the kernel's own.
inline constexpr int kLinkRealtimePriority = 10;

// Moves the calling thread to SCHED_FIFO at `priority`; false when the kernel refuses (the thread is
// then unchanged).
inline bool RequestRealtimePriority(int priority = kLinkRealtimePriority) {
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}

}  // namespace autopath
