#pragma once
// The clocks of the benchmark programs: wall seconds on the steady clock, and CPU seconds of the
// calling thread (a serial solve) or of the whole process (solves that start worker threads).
#include <time.h>

#include <chrono>

namespace optiline::bench {

/** Seconds on the steady clock; only differences mean anything. */
inline double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/** Seconds of CPU time on `clock` (a CLOCK_*_CPUTIME_ID). */
inline double cpu_s(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/** CPU seconds of the calling thread. */
inline double thread_cpu_s() { return cpu_s(CLOCK_THREAD_CPUTIME_ID); }

/** CPU seconds of the whole process, every thread included. */
inline double process_cpu_s() { return cpu_s(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace optiline::bench
