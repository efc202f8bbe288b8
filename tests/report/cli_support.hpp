#pragma once
// Runs build/optiline (or chromium) as a child process and captures its output and exit code.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace optiline::test {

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
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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

}  // namespace optiline::test
