#pragma once
/** A whole input file's bytes, read-only: a regular file is mapped, anything else (a pipe, a
 *  device) is read into memory. */
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace optiline::core {

/** A file's bytes for parsing. A regular file is mapped (mmap with MAP_POPULATE): the page
 *  cache's pages are mapped as they are, so nothing is copied and no fresh buffer is touched
 *  page by page (a 490 KB IGC file: 0.13-0.2 ms mapped against 1.5-1.7 ms read into a new
 *  string on the virtual machines this project is measured on, README "Speed and memory"). A
 *  pipe or a device is read in chunks, as read_file does. Errors are read_file's, word for
 *  word. The mapping is private and read-only; a file truncated by another process while it is
 *  mapped would fault on access (SIGBUS), as it would for any program that maps its input. */
class FileText {
 public:
  /** Opens and maps (or reads) `path`; throws InputError("path", reason) if it cannot be read
   *  or exceeds `max_bytes`. */
  FileText(const std::filesystem::path& path, std::size_t max_bytes);
  ~FileText();
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;

  /** The bytes (valid while this object lives). */
  std::string_view text() const noexcept { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  void* map_ = nullptr;  // the mapping, or null when the bytes are in read_
  std::string read_;     // a file that could not be mapped (a pipe, a device), read
};

}  // namespace optiline::core
