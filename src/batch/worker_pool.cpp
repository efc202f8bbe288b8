#include "batch/worker_pool.hpp"

#include <malloc.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <vector>

#include "core/errors.hpp"

namespace optiline::batch {
namespace {

/** A reply frame: kind (0 returned, 1 threw), the worker's peak RSS in KiB, the text's length,
 *  then the text. */
constexpr std::uint8_t kReturned = 0, kThrew = 1;
constexpr std::size_t kHeaderBytes = 1 + 8 + 8;

struct Worker {
  pid_t pid = -1;
  int fd = -1;                      ///< our end of the socket pair
  std::optional<std::size_t> task;  ///< the task it is working on
  std::size_t served = 0;           ///< tasks it was given
  std::string input;                ///< bytes of the current reply read so far
};

bool write_all(int fd, const char* p, std::size_t size, int flags) {
  std::size_t off = 0;
  while (off < size) {
    const ssize_t n = ::send(fd, p + off, size - off, flags);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<std::size_t>(n);
  }
  return true;
}

bool read_exact(int fd, char* p, std::size_t size) {
  std::size_t off = 0;
  while (off < size) {
    const ssize_t n = ::read(fd, p + off, size - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    off += static_cast<std::size_t>(n);
  }
  return true;
}

void put_u64(std::string& s, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) s.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

std::uint64_t get_u64(const char* p) {
  std::uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(p[b]);
  return v;
}

/** The worker's loop: reads task indices until its socket closes, answers each with a frame. */
[[noreturn]] void serve(int fd, const std::function<std::string(std::size_t)>& work) {
  // Keep freed memory in the heap for the next task instead of returning it to the kernel
  // (and faulting it in again): most of a fresh worker's system time was page faults.
  ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 256 << 20);
  for (;;) {
    char index[8];
    if (!read_exact(fd, index, sizeof index)) break;
    std::uint8_t kind = kReturned;
    std::string text;
    try {
      text = work(static_cast<std::size_t>(get_u64(index)));
    } catch (const std::exception& e) {
      text = e.what();
      kind = kThrew;
    } catch (...) {
      text = "unknown exception";
      kind = kThrew;
    }
    std::fflush(nullptr);
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    std::string frame(1, static_cast<char>(kind));
    put_u64(frame, static_cast<std::uint64_t>(usage.ru_maxrss));
    put_u64(frame, text.size());
    frame += text;
    if (!write_all(fd, frame.data(), frame.size(), 0)) break;
  }
  ::_exit(0);  // no atexit handlers or static destructors of the parent's state
}

Worker start(const std::vector<Worker>& others,
             const std::function<std::string(std::size_t)>& work) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    throw core::OutputError(std::string("socketpair(): ") + std::strerror(errno));
  }
  std::fflush(nullptr);  // buffered output must not be written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw core::OutputError(std::string("fork(): ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    // Another worker's socket must see end-of-file when the parent closes it.
    for (const Worker& w : others) ::close(w.fd);
    serve(fds[1], work);
  }
  ::close(fds[1]);
  Worker w;
  w.pid = pid;
  w.fd = fds[0];
  return w;
}

/** Closes a worker's socket and waits for it; the description of how it ended ("" when it
 *  exited 0). */
std::string reap(Worker& w) {
  ::close(w.fd);
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFSIGNALED(status)) {
    return "the worker was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  return "the worker exited with status " + std::to_string(WEXITSTATUS(status));
}

/** The outcome in a complete reply frame, if `input` holds one. */
std::optional<TaskOutcome> reply(const std::string& input) {
  if (input.size() < kHeaderBytes) return std::nullopt;
  const std::uint64_t size = get_u64(input.data() + 9);
  if (input.size() < kHeaderBytes + size) return std::nullopt;
  TaskOutcome o;
  o.max_rss_kib = static_cast<long>(get_u64(input.data() + 1));
  o.output = input.substr(kHeaderBytes, size);
  o.ok = static_cast<std::uint8_t>(input[0]) == kReturned;
  if (!o.ok) o.output = "internal error: " + o.output;
  return o;
}

}  // namespace

void run_workers(std::size_t count, int jobs, const std::function<std::string(std::size_t)>& work,
                 const std::function<void(std::size_t, const TaskOutcome&)>& done) {
  const std::size_t slots = static_cast<std::size_t>(jobs < 1 ? 1 : jobs);
  std::vector<Worker> workers;
  std::size_t next = 0;
  auto busy = [&] {
    std::size_t n = 0;
    for (const Worker& w : workers) n += w.task.has_value();
    return n;
  };
  while (next < count || busy() > 0) {
    // Hand out tasks: idle workers first, then new workers up to `slots`.
    for (std::size_t k = 0; next < count && k <= workers.size(); ++k) {
      if (k == workers.size()) {
        if (workers.size() >= slots) break;
        workers.push_back(start(workers, work));
      }
      Worker& w = workers[k];
      if (w.task) continue;
      std::string index;
      put_u64(index, next);
      if (!write_all(w.fd, index.data(), index.size(), MSG_NOSIGNAL)) {
        reap(w);  // it died idle: a fresh one takes its place and this task
        workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k--));
        continue;
      }
      w.task = next++;
      ++w.served;
    }
    std::vector<pollfd> fds;
    std::vector<std::size_t> polled;
    for (std::size_t k = 0; k < workers.size(); ++k) {
      if (!workers[k].task) continue;
      fds.push_back({workers[k].fd, POLLIN, 0});
      polled.push_back(k);
    }
    if (fds.empty()) continue;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw core::OutputError(std::string("poll(): ") + std::strerror(errno));
    }
    std::vector<std::size_t> gone;
    for (std::size_t p = 0; p < fds.size(); ++p) {
      if (!(fds[p].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = workers[polled[p]];
      char buf[65536];
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.input.append(buf, static_cast<std::size_t>(n));
        if (std::optional<TaskOutcome> o = reply(w.input)) {
          const std::size_t task = *w.task;
          w.task.reset();
          w.input.clear();
          if (w.served >= kTasksPerWorker) gone.push_back(polled[p]);
          done(task, *o);
        }
        continue;
      }
      // End of file in mid-task: the worker died (signal, exit, OOM killer).
      TaskOutcome o;
      o.output = reap(w);
      w.fd = -1;
      if (o.output.empty()) o.output = "the worker exited with status 0 before answering";
      const std::size_t task = *w.task;
      w.task.reset();
      gone.push_back(polled[p]);
      done(task, o);
    }
    for (std::size_t g = gone.size(); g-- > 0;) {
      Worker& w = workers[gone[g]];
      if (w.fd >= 0) reap(w);
      workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(gone[g]));
    }
  }
  for (Worker& w : workers) reap(w);
}

}  // namespace optiline::batch
