#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/errors.hpp"

namespace optiline::core {
namespace {

std::string errno_text() { return std::strerror(errno); }

// Fault injection for the kill-mid-write test: OPTILINE_TEST_WRITE_DELAY_MS makes each 4 KiB
// chunk wait that long, so a test can kill the process while the temporary is half written.
unsigned write_delay_ms() {
  const char* v = std::getenv("OPTILINE_TEST_WRITE_DELAY_MS");
  return v ? static_cast<unsigned>(std::strtoul(v, nullptr, 10)) : 0u;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view data) {
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // The temporary name only has to be unique among concurrent writers; the pid does that.
  auto tmp = dir / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot create " + tmp.string() + ": " + errno_text());
  std::size_t done = 0;
  const unsigned delay_ms = write_delay_ms();
  const std::size_t chunk = delay_ms ? 4096 : data.size();
  while (done < data.size()) {
    if (delay_ms) ::usleep(delay_ms * 1000);
    ssize_t n = ::write(fd, data.data() + done, std::min(chunk, data.size() - done));
    if (n < 0) {
      if (errno == EINTR) continue;
      std::string why = errno_text();
      ::close(fd);
      ::unlink(tmp.c_str());
      throw OutputError("cannot write " + path.string() + ": " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::string why = errno_text();
    ::unlink(tmp.c_str());
    throw OutputError("cannot write " + path.string() + ": " + why);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    std::string why = errno_text();
    ::unlink(tmp.c_str());
    throw OutputError("cannot rename " + tmp.string() + " to " + path.string() + ": " + why);
  }
}

std::string read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string(), "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open file: " + errno_text());
  std::string out;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      throw InputError(path.string(),
                       "file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    }
  }
  if (in.bad()) throw InputError(path.string(), "read error: " + errno_text());
  return out;
}

}  // namespace optiline::core
