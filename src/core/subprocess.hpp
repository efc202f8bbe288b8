#pragma once
/** Runs another program without a shell and captures what it writes (used to convert files a
 *  maintained tool reads better than we would, e.g. FIT through GPSBabel). */
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace optiline::core {

/** How a program ended and what it wrote. */
struct ProgramOutput {
  int status = 0;          ///< exit status, or 128 + signal when it was killed
  std::string out;         ///< its stdout (at most the limit asked for)
  std::string err;         ///< its stderr (at most 64 KiB)
  bool truncated = false;  ///< stdout went past the limit (the rest was read and dropped)
};

/** Runs argv[0], looked up on PATH (posix_spawnp: no shell, so no quoting), with stdin from
 *  /dev/null, and waits for it. nullopt when the program is not on PATH; throws
 *  core::OutputError when the pipes or the spawn fail otherwise. */
std::optional<ProgramOutput> run_program(const std::vector<std::string>& argv,
                                         std::size_t max_out_bytes);

}  // namespace optiline::core
