#pragma once
/** The seed of the randomised tests: a fixed default, or OPTILINE_SEED from the environment
 *  (fixed test seeds with an env override), the one seed variable of every test. */
#include <cstdint>
#include <cstdlib>

namespace optiline::test {

/** OPTILINE_SEED when set (decimal), else `fixed`. */
inline std::uint64_t test_seed(std::uint64_t fixed = 20140901) {
  const char* s = std::getenv("OPTILINE_SEED");
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 10) : fixed;
}

}  // namespace optiline::test
