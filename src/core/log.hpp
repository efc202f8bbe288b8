#pragma once
/** Diagnostics on stderr and progress that shows only when stderr is a terminal. */
#include <cstdint>
#include <string>
#include <string_view>

namespace optiline::core {

/** Prints "optiline: warning: <message>" as one line on stderr. */
void warn(std::string_view message);

/** True when stderr is a terminal (progress output is shown only then). */
bool stderr_is_terminal();

/** Progress indicator for long loops: redraws one stderr line at most ~10 times a second,
 *  and does nothing at all when stderr is not a terminal (logs, CI, pipes stay clean). */
class Progress {
 public:
  Progress(std::string label, std::uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /** Reports `done` of `total` units finished. Cheap when nothing is drawn. */
  void update(std::uint64_t done);

 private:
  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::int64_t last_ms_ = 0;
};

}  // namespace optiline::core
