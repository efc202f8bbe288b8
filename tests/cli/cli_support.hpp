#pragma once
/** Helpers shared by the tests that run build/optiline as a user would. */
#include <filesystem>
#include <fstream>
#include <string>

namespace optiline::test {

/** A fresh, empty folder for one test's files under the test's output folder. */
inline std::filesystem::path out_dir(const std::string& name) {
  std::filesystem::path d = std::filesystem::path(OPTILINE_TEST_OUT) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/** The whole content of a file ("" if it cannot be read). */
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace optiline::test
