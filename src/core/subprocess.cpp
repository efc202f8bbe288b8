// posix_spawnp with stdout and stderr on two pipes, drained together with poll() so a program
// that fills one pipe while we wait on the other cannot deadlock.
#include "core/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/errors.hpp"

extern char** environ;

namespace optiline::core {
namespace {

constexpr std::size_t kMaxErrBytes = 64u << 10;

[[noreturn]] void fail(const std::string& call, int err) {
  throw OutputError(call + ": " + std::strerror(err));
}

/** Reads both pipes to their ends, keeping at most the limits. */
void drain(int out_fd, int err_fd, ProgramOutput& r, std::size_t max_out) {
  pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
  char buf[65536];
  int open = 2;
  while (open > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      fail("poll()", errno);
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fds[i].fd = -1;
        --open;
        continue;
      }
      std::string& to = i == 0 ? r.out : r.err;
      const std::size_t limit = i == 0 ? max_out : kMaxErrBytes;
      const std::size_t keep =
          std::min(static_cast<std::size_t>(n), limit - std::min(limit, to.size()));
      to.append(buf, keep);
      if (i == 0 && keep < static_cast<std::size_t>(n)) r.truncated = true;
    }
  }
}

}  // namespace

std::optional<ProgramOutput> run_program(const std::vector<std::string>& argv,
                                         std::size_t max_out_bytes) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) fail("pipe2()", errno);
  if (::pipe2(err, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(out[0]);
    ::close(out[1]);
    fail("pipe2()", e);
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, err[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out[1]);
  ::close(err[1]);
  if (rc != 0) {
    ::close(out[0]);
    ::close(err[0]);
    if (rc == ENOENT) return std::nullopt;
    fail("posix_spawnp(" + argv[0] + ")", rc);
  }
  ProgramOutput r;
  try {
    drain(out[0], err[0], r, max_out_bytes);
  } catch (...) {
    ::close(out[0]);
    ::close(err[0]);
    ::waitpid(pid, nullptr, 0);
    throw;
  }
  ::close(out[0]);
  ::close(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) fail("waitpid()", errno);
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace optiline::core
