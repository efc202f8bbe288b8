// libFuzzer program for the course reader (see harness.hpp); built by the OPTILINE_FUZZ build.
#include <cstddef>
#include <cstdint>

#include "fuzz/harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  optiline::fuzz::course_one(data, size);
  return 0;
}
