#pragma once
/** Content hashes that are the same on every machine: SHA-256 (nettle) of bytes, used for
 *  "is this output up to date" keys, output names and shard assignment. */
#include <cstdint>
#include <string>
#include <string_view>

namespace optiline::batch {

/** SHA-256 of `bytes`, 64 lower-case hex digits. */
std::string sha256_hex(std::string_view bytes);

/** The first 8 bytes of SHA-256(`bytes`) as a big-endian integer: a hash that is stable across
 *  runs, builds and machines (unlike std::hash). */
std::uint64_t stable_hash64(std::string_view bytes);

}  // namespace optiline::batch
