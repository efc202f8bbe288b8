#pragma once
/** A pool of worker processes: tasks run in forked children, each serving tasks one after
 *  another (a fresh one every kTasksPerWorker tasks), so a crash, an abort or a runaway allocation
 * in one input ends that task only (a new worker takes the next), never the batch, and the heap a
 *  task leaves is reused by the next without page faults. Tasks start in order; results arrive
 *  in completion order. */
#include <cstddef>
#include <functional>
#include <string>

namespace optiline::batch {

/** Tasks one worker serves before it exits and a fresh one takes over: the heap stays reused
 *  (no page faults for memory an earlier task touched) while what a leak or fragmentation
 *  could accumulate over a season stays bounded. */
constexpr std::size_t kTasksPerWorker = 128;

/** What one task's worker returned. */
struct TaskOutcome {
  bool ok = false;       ///< the worker ran `work` to the end and exited 0
  std::string output;    ///< what `work` returned (ok) or the failure's description
  long max_rss_kib = 0;  ///< its worker's peak resident memory so far, KiB (getrusage); 0 when
                         ///< the worker died
};

/** Runs work(i) for i in [0, count) in at most `jobs` worker processes and calls done(i,
 *  outcome) in this process as each finishes. `work` runs in a worker; an exception escaping
 *  it is a failed outcome ("internal error: " + what) and the worker goes on; an exit or a
 *  signal in mid-task is a failed outcome naming the cause, and a new worker goes on. Throws
 *  core::OutputError when a worker cannot be started (fork, socketpair). */
void run_workers(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(std::size_t, const TaskOutcome&)>& done);

}  // namespace optiline::batch
