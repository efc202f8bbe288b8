#include "batch/worker_pool.hpp"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

#include "core/errors.hpp"

namespace optiline::batch {
namespace {

constexpr int kWorkFailed = 70;  // exit status of a child whose `work` threw

struct Running {
  std::size_t task = 0;
  pid_t pid = -1;
  int fd = -1;
  std::string output;
};

void write_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    off += static_cast<std::size_t>(n);
  }
}

[[noreturn]] void run_child(int fd, std::size_t task,
                            const std::function<std::string(std::size_t)>& work) {
  int status = 0;
  try {
    write_all(fd, work(task));
  } catch (const std::exception& e) {
    write_all(fd, e.what());
    status = kWorkFailed;
  } catch (...) {
    write_all(fd, "unknown exception");
    status = kWorkFailed;
  }
  std::fflush(nullptr);
  ::_exit(status);  // no atexit handlers or static destructors of the parent's state
}

Running start(std::size_t task, const std::function<std::string(std::size_t)>& work) {
  int fds[2];
  if (::pipe(fds) != 0) throw core::OutputError(std::string("pipe(): ") + std::strerror(errno));
  std::fflush(nullptr);  // buffered output must not be written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw core::OutputError(std::string("fork(): ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], task, work);
  }
  ::close(fds[1]);
  return {task, pid, fds[0], {}};
}

TaskOutcome finish(Running& r) {
  ::close(r.fd);
  int status = 0;
  rusage usage{};
  while (::wait4(r.pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  TaskOutcome o;
  o.max_rss_kib = usage.ru_maxrss;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    o.ok = true;
    o.output = std::move(r.output);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kWorkFailed) {
    o.output = "internal error: " + r.output;
  } else if (WIFSIGNALED(status)) {
    o.output = "the worker was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
               strsignal(WTERMSIG(status)) + ")";
  } else {
    o.output = "the worker exited with status " + std::to_string(WEXITSTATUS(status));
  }
  return o;
}

}  // namespace

void run_workers(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(std::size_t, const TaskOutcome&)>& done) {
  const std::size_t slots = static_cast<std::size_t>(jobs < 1 ? 1 : jobs);
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < count || !running.empty()) {
    while (next < count && running.size() < slots) running.push_back(start(next++, work));
    std::vector<pollfd> fds;
    for (const Running& r : running) fds.push_back({r.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw core::OutputError(std::string("poll(): ") + std::strerror(errno));
    }
    for (std::size_t k = running.size(); k-- > 0;) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[65536];
      const ssize_t n = ::read(running[k].fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        running[k].output.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      const TaskOutcome o = finish(running[k]);
      const std::size_t task = running[k].task;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      done(task, o);
    }
  }
}

}  // namespace optiline::batch
