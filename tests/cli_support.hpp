#pragma once
/** The one set of helpers for tests that run build/optiline (or chromium) as a user would:
 *  through the shell (`run`, `run_shell`, `run_cli`) or without one (`run_optiline`). Every
 *  helper reports a process killed by a signal as exit code 128 + signal, as a shell does. */
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace optiline::test {

/** The exit code of a wait status: the code, or 128 + signal when the process was killed. */
inline int exit_code(int status) {
  return WIFEXITED(status)     ? WEXITSTATUS(status)
         : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                               : -1;
}

/** Output and exit status of a finished command. */
struct Run {
  int rc = -1;
  std::string out;  ///< stdout and stderr together
};

/** Runs `command` through the shell, stderr merged into stdout. */
inline Run run(const std::string& command) {
  Run r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  r.rc = exit_code(::pclose(p));
  return r;
}

/** Single-quotes a path for the shell. */
inline std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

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

/** The score JSON of a flight that `optiline batch xc -o batch_out` wrote ("" if none): the
 *  flight's file, not the batch's row record beside it (NAME-HASH.row.json); the folder's order is
 *  the file system's, so the file is found by name. */
inline std::string batch_flight_score(const std::filesystem::path& batch_out) {
  std::string score;
  for (const auto& f : std::filesystem::directory_iterator(batch_out / "flights")) {
    const std::string name = f.path().filename().string();
    if (name.ends_with(".json") && !name.ends_with(".row.json")) score = slurp(f.path());
  }
  return score;
}

/** Runs build/optiline with `args` (execv: no shell), stdout and stderr to `out`; returns the
 *  exit code. */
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
  return exit_code(status);
}

/** Output and exit status of a shell command. */
using ShellRun = Run;

/** Runs `command` with sh in `dir`, stderr merged into stdout. */
inline ShellRun run_shell(const std::string& command, const std::filesystem::path& dir) {
  return run("cd " + q(dir.string()) + " && { " + command + "\n}");
}

/** What one run of build/optiline gave: its exit code, stdout and stderr apart. */
struct CliRun {
  int rc = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/** Runs `env_prefix optiline args` with bash in the current folder, stdout and stderr captured
 *  apart in files in `dir` (which must exist): the one way the CLI tests run the executable. `args`
 * are shell words (quote paths with q). */
inline CliRun run_cli(const std::filesystem::path& dir, const std::string& args,
                      const std::string& env_prefix = "") {
  const std::filesystem::path o = dir / "stdout.txt", e = dir / "stderr.txt";
  const std::string cmd = env_prefix + " " + q(OPTILINE_BINARY) + " " + args + " > " +
                          q(o.string()) + " 2> " + q(e.string());
  const int status = std::system(("bash -c " + q(cmd)).c_str());
  return {exit_code(status), slurp(o), slurp(e)};
}

}  // namespace optiline::test
