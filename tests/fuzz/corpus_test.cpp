// Replays the fuzz seed corpus (examples, defect fixtures, rule files) and every input a fuzzer
// once crashed on (tests/fuzz/regressions/<target>/) through the fuzz entry points, so each
// fixed crash stays fixed in the normal and sanitizer builds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "fuzz/harness.hpp"

namespace fs = std::filesystem;

namespace {
std::vector<fs::path> files_in(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void replay(const std::vector<fs::path>& inputs, void (*one)(const std::uint8_t*, std::size_t)) {
  for (const auto& p : inputs) {
    SCOPED_TRACE(p.string());
    auto bytes = slurp(p);
    one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    // Truncated prefixes are the commonest real-world damage: replay a few of them too.
    for (std::size_t cut : {bytes.size() / 2, bytes.size() / 3, std::size_t{1}}) {
      if (cut < bytes.size()) one(reinterpret_cast<const std::uint8_t*>(bytes.data()), cut);
    }
  }
}
const fs::path kSrc = OPTILINE_SOURCE_DIR;
}  // namespace

TEST(FuzzCorpus, IgcSeedsAndRegressions) {
  auto inputs = files_in(kSrc / "examples", ".igc");
  for (auto& p : files_in(kSrc / "tests/xc_input", ".igc")) inputs.push_back(p);
  for (auto& p : files_in(kSrc / "tests/fuzz/regressions/igc", "")) inputs.push_back(p);
  ASSERT_FALSE(inputs.empty());
  replay(inputs, optiline::fuzz::igc_one);
}

TEST(FuzzCorpus, CourseSeedsAndRegressions) {
  auto inputs = files_in(kSrc / "examples", ".json");
  for (auto& p : files_in(kSrc / "tests/fuzz/regressions/course", "")) inputs.push_back(p);
  ASSERT_FALSE(inputs.empty());
  replay(inputs, optiline::fuzz::course_one);
}

TEST(FuzzCorpus, RulesSeedsAndRegressions) {
  auto inputs = files_in(kSrc / "src/xc/rules", ".json");
  for (auto& p : files_in(kSrc / "tests/fuzz/regressions/rules", "")) inputs.push_back(p);
  ASSERT_FALSE(inputs.empty());
  replay(inputs, optiline::fuzz::rules_one);
}
