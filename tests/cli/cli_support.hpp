#pragma once
/** Helpers shared by the tests that run build/optiline as a user would. */
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "report/cli_support.hpp"

namespace optiline::test {

/** A fresh, empty folder for one test's files under the test's output folder. */
inline std::filesystem::path out_dir(const std::string& name) {
  std::filesystem::path d = std::filesystem::path(OPTILINE_TEST_OUT) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/** The whole content of a file ("" if it cannot be read). */
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/** Runs build/optiline with `args` (execv: no shell), stdout and stderr to `out`; returns the
 *  exit code (128 + signal when killed). */
inline int run_optiline(const std::vector<std::string>& args, const std::filesystem::path& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout)) ::_exit(126);
    ::dup2(::fileno(stdout), 2);
    std::vector<char*> argv{const_cast<char*>(OPTILINE_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(OPTILINE_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/** Output and exit status of a shell command (report/cli_support.hpp's). */
using ShellRun = Run;

/** Runs `command` with sh in `dir`, stderr merged into stdout. */
inline ShellRun run_shell(const std::string& command, const std::filesystem::path& dir) {
  return run("cd " + q(dir.string()) + " && { " + command + "\n}");
}

}  // namespace optiline::test
