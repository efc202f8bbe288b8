#pragma once
// Headless Chromium for the browser tests: where it is, the flags every launch takes (a fresh
// profile, no network), and the rule that CI (OPTILINE_REQUIRE_BROWSER=1) fails where it is
// missing and elsewhere a test skips.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace optiline::test {

/** The Chromium binary, or "" when none is installed. */
inline std::string chromium() {
  for (const char* c :
       {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (std::filesystem::exists(c)) return c;
  }
  return "";
}

/** Flags of every launch: headless, the profile folder `profile`, console lines on stderr. */
inline std::string chromium_flags(const std::string& profile) {
  return " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --disable-quic --user-data-dir=" +
         q(profile) + " --enable-logging=stderr --v=0";
}

/** True when `tool` (a program name) is on the PATH. */
inline bool have_tool(const std::string& tool) {
  return run("command -v " + q(tool) + " >/dev/null").rc == 0;
}

/** What of Chromium and `tools` is not installed ("" when everything is). */
inline std::string browser_missing(std::initializer_list<const char*> tools = {}) {
  std::string missing = chromium().empty() ? "Chromium" : "";
  for (const char* t : tools) {
    if (!have_tool(t)) missing += (missing.empty() ? "" : ", ") + std::string(t);
  }
  return missing;
}

/** CI installs the browser and sets OPTILINE_REQUIRE_BROWSER=1: there a missing one fails. */
inline bool browser_required() {
  const char* required = std::getenv("OPTILINE_REQUIRE_BROWSER");
  return required != nullptr && std::string(required) == "1";
}

}  // namespace optiline::test
