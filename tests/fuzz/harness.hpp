#pragma once
/** Fuzz entry points shared by the libFuzzer programs (clang, -fsanitize=fuzzer) and the
 *  regression test that replays the seed corpus and every input a fuzzer ever crashed on. */
#include <cstddef>
#include <cstdint>

namespace optiline::fuzz {

/** Feeds bytes to the IGC parser; core::InputError is an accepted outcome, anything else is a
 *  bug (an uncaught exception aborts the fuzzer). Also checks the parser's invariants. */
void igc_one(const std::uint8_t* data, std::size_t size);

/** Feeds bytes to the course JSON reader and, when it accepts them, builds the mesh of a small
 *  copy of the course (mesh construction is part of what a course file drives). */
void course_one(const std::uint8_t* data, std::size_t size);

/** Feeds bytes to the rule-file reader. */
void rules_one(const std::uint8_t* data, std::size_t size);

}  // namespace optiline::fuzz
