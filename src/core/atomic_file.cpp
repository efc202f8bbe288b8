#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

bool durable_writes = false;  // set_durable_writes

}  // namespace

void set_durable_writes(bool on) noexcept { durable_writes = on; }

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
  if ((durable_writes && ::fsync(fd) != 0) || ::close(fd) != 0) {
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
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path.string(), "cannot open file: " + errno_text());
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(path.string(), "is a directory, expected a file");
  }
  std::string out;
  // A regular file is read into a string of its size at once (one allocation, no copy); a pipe
  // or a device in chunks.
  const bool regular = S_ISREG(st.st_mode);
  if (regular) {
    if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
      ::close(fd);
      throw InputError(path.string(),
                       "file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    }
    out.resize(static_cast<std::size_t>(st.st_size));
  }
  std::size_t done = 0;
  char more[1 << 16];  // past the expected size (a pipe; a file that grew)
  for (;;) {
    const bool in_place = done < out.size();
    const ssize_t n =
        in_place ? ::read(fd, out.data() + done, out.size() - done) : ::read(fd, more, sizeof more);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      throw InputError(path.string(), "read error: " + why);
    }
    if (n == 0) break;
    if (!in_place) out.append(more, static_cast<std::size_t>(n));
    done += static_cast<std::size_t>(n);
    if (done > max_bytes) {
      ::close(fd);
      throw InputError(path.string(),
                       "file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
    }
  }
  ::close(fd);
  out.resize(done);
  return out;
}

}  // namespace optiline::core
