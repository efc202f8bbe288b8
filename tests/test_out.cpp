#include "test_out.hpp"

#include <filesystem>
#include <string>

namespace optiline::test {

const char* test_out_dir() {
  static const std::string dir = std::filesystem::read_symlink("/proc/self/exe").string() + "-out";
  return dir.c_str();
}

}  // namespace optiline::test
