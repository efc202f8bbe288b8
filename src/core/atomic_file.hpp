#pragma once
/** Atomic output: every file optiline writes goes through here, so a failure or a kill leaves
 *  either the previous file or none, never a partial one. */
#include <filesystem>
#include <string_view>

namespace optiline::core {

/** Writes `data` to a temporary file beside `path` and renames it over `path` (fsynced first
 *  when set_durable_writes is on). Throws OutputError (naming the path and errno text) on
 *  failure; the temporary is removed. A killed process leaves the old file or the new one,
 *  never a part: the rename is atomic either way; the fsync only adds that the new bytes are on
 *  the disk before the rename, for a machine that loses power. */
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

/** Whether write_file_atomic fsyncs each file before renaming it (off by default; `optiline
 *  --fsync`): a batch of many small files spent more time in fsync than in writing. */
void set_durable_writes(bool on) noexcept;

/** Reads a whole file; throws InputError("path", reason) if it cannot be read or exceeds
 *  `max_bytes`. */
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace optiline::core
