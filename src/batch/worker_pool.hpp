#pragma once
/** A pool of worker processes: each task runs in a forked child, so a crash, an abort or a
 *  runaway allocation in one input ends that task only, never the batch, and each task's peak
 *  memory is measured by the kernel. Tasks start in order; results arrive in completion order. */
#include <cstddef>
#include <functional>
#include <string>

namespace optiline::batch {

/** What one task's worker returned. */
struct TaskOutcome {
  bool ok = false;       ///< the worker ran `work` to the end and exited 0
  std::string output;    ///< what `work` returned (ok) or the failure's description
  long max_rss_kib = 0;  ///< the worker's peak resident memory, KiB (getrusage of the child)
};

/** Runs work(i) for i in [0, count) in at most `jobs` worker processes at a time and calls
 *  done(i, outcome) in this process as each finishes. `work` runs in the child; an exception
 *  escaping it, a non-zero exit or a signal is a failed outcome naming the cause. Throws
 *  core::OutputError when a worker cannot be started (fork, pipe). */
void run_workers(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(std::size_t, const TaskOutcome&)>& done);

}  // namespace optiline::batch
