#include "core/log.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace optiline::core {
namespace {
std::int64_t now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void warn(std::string_view message) {
  std::fprintf(stderr, "optiline: warning: %.*s\n", static_cast<int>(message.size()),
               message.data());
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)), total_(total), enabled_(stderr_is_terminal()), last_ms_(now_ms()) {}

Progress::~Progress() {
  if (drawn_) std::fprintf(stderr, "\r\033[K");
}

void Progress::update(std::uint64_t done) {
  if (!enabled_) return;
  const auto t = now_ms();
  if (t - last_ms_ < 100 && done < total_) return;
  last_ms_ = t;
  drawn_ = true;
  const double pct =
      total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  std::fprintf(stderr, "\r%s %5.1f%%", label_.c_str(), pct);
  std::fflush(stderr);
}

}  // namespace optiline::core
