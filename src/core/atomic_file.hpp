#pragma once
/** Atomic output: every file optiline writes goes through here, so a failure or a kill leaves
 *  either the previous file or none, never a partial one. */
#include <filesystem>
#include <string_view>

namespace optiline::core {

/** Writes `data` to a temporary file beside `path`, fsyncs it and renames it over `path`.
 *  Throws OutputError (naming the path and errno text) on failure; the temporary is removed. */
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

/** Reads a whole file; throws InputError("path", reason) if it cannot be read or exceeds
 *  `max_bytes`. */
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace optiline::core
