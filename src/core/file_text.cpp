#include "core/file_text.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace optiline::core {

FileText::FileText(const std::filesystem::path& path, std::size_t max_bytes) {
  // A regular, non-empty file within the limit is mapped; everything else (a pipe, a device, a
  // directory, an empty or an over-long file, a failed open) goes to read_file, which reads it
  // or names the error exactly as before. Only a path that names a regular file is opened here:
  // opening a named pipe and closing it again would leave its writer without a reader until
  // read_file opens it, and the writer dies of SIGPIPE.
  struct stat st {};
  const int fd = ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)
                     ? ::open(path.c_str(), O_RDONLY | O_CLOEXEC)
                     : -1;
  const bool mappable = fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0 &&
                        static_cast<std::uint64_t>(st.st_size) <= max_bytes;
  if (mappable) {
    const auto bytes = static_cast<std::size_t>(st.st_size);
    void* m = ::mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (m != MAP_FAILED) {
      map_ = m;
      data_ = static_cast<const char*>(m);
      size_ = bytes;
    }
  }
  if (fd >= 0) ::close(fd);
  if (map_ == nullptr) {
    read_ = read_file(path, max_bytes);
    data_ = read_.data();
    size_ = read_.size();
  }
}

FileText::~FileText() {
  if (map_ != nullptr) ::munmap(map_, size_);
}

}  // namespace optiline::core
