// Files from strangers: HTML, quotes, control characters, invalid UTF-8 and very long lines in
// IGC headers and course names come out escaped in the report and valid in JSON; output paths
// are taken as given (no shell, no expansion).
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSrc = OPTILINE_SOURCE_DIR;
const std::string kScript = "<script>alert('x')</script>";

using optiline::test::out_dir;
using optiline::test::slurp;

void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

/** Runs optiline with `args` directly (execv: no shell), output to `out`; returns exit code. */
int run(const std::vector<std::string>& args, const fs::path& out) {
  return optiline::test::run_optiline(args, out);
}

/** An IGC flight whose pilot, glider and an unknown record carry hostile text. */
std::string hostile_igc() {
  std::string igc = slurp(kSrc / "examples/sim-free-distance-seed5.igc");
  auto replace_line = [&](const std::string& prefix, const std::string& with) {
    auto at = igc.find("\n" + prefix);
    ASSERT_NE(at, std::string::npos) << prefix;
    auto end = igc.find('\n', at + 1);
    igc.replace(at + 1, end - at - 1, with);
  };
  replace_line("HFPLTPILOTINCHARGE:",
               "HFPLTPILOTINCHARGE:" + kScript + " \"Bob\" & 'Al' \x01\x1b[31m \xff\xfe\xc3");
  replace_line("HFGTYGLIDERTYPE:",
               "HFGTYGLIDERTYPE:<img src=x onerror=alert(1)>" + std::string(70000, 'W'));
  igc.insert(igc.find("\nB") + 1, "LXXX" + std::string(200000, '<') + "\r\n");
  return igc;
}

}  // namespace

TEST(HostileInput, IgcHeaderIsEscapedInReportAndValidInJson) {
  auto dir = out_dir("hostile-igc");
  // A file name with spaces, quotes and shell syntax: used as given, never expanded.
  const fs::path igc = dir / "pilot $(touch pwned) 'q' \"d\".igc";
  spit(igc, hostile_igc());
  const fs::path score = dir / "score $(touch pwned).json";
  ASSERT_EQ(run({"xc", igc.string(), "-o", score.string()}, dir / "stdout.txt"), 0);
  ASSERT_TRUE(fs::exists(score));
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists("pwned"));
  auto j = nlohmann::json::parse(slurp(score));  // throws on invalid JSON or UTF-8
  const std::string pilot = j.at("pilot");
  EXPECT_NE(pilot.find(kScript), std::string::npos) << "the name itself is kept, as text";
  EXPECT_EQ(pilot.find('\x1b'), std::string::npos) << "control characters are dropped";

  const fs::path report = dir / "report dir";
  ASSERT_EQ(
      run({"report", score.string(), igc.string(), "-o", report.string()}, dir / "stdout2.txt"), 0);
  const std::string html = slurp(report / "report.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find(kScript), std::string::npos) << "raw <script> from an IGC header";
  EXPECT_EQ(html.find("<img src=x"), std::string::npos) << "raw <img> from an IGC header";
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos) << "the name appears escaped";
  EXPECT_EQ(html.find('\x1b'), std::string::npos);
}

TEST(HostileInput, CourseNameIsEscapedInReport) {
  auto dir = out_dir("hostile-course");
  auto course = nlohmann::json::parse(slurp(kSrc / "examples/gs-symmetric.json"));
  course["name"] = kScript + " & <b>bold</b> \"quoted\" \u0007";
  course["mesh"]["columns"] = 8;
  const fs::path path = dir / "course.json";
  spit(path, course.dump());
  const fs::path result = dir / "result.json";
  ASSERT_EQ(
      run({"ski", path.string(), "--backend", "serial", "-o", result.string()}, dir / "stdout.txt"),
      0);
  auto j = nlohmann::json::parse(slurp(result));
  EXPECT_EQ(j.at("course").at("name"), course["name"]);
  ASSERT_EQ(run({"report", result.string(), "-o", (dir / "report").string()}, dir / "o.txt"), 0);
  const std::string html = slurp(dir / "report" / "report.html");
  EXPECT_EQ(html.find(kScript), std::string::npos);
  EXPECT_EQ(html.find("<b>bold</b>"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;bold&lt;/b&gt;"), std::string::npos);
}

TEST(HostileInput, InvalidUtf8InCourseJsonIsAnInputError) {
  auto dir = out_dir("hostile-utf8");
  std::string text = slurp(kSrc / "examples/gs-symmetric.json");
  auto at = text.find("\"name\"");
  ASSERT_NE(at, std::string::npos);
  text.insert(text.find('"', at + 7) + 1, "\xff\xfe");
  spit(dir / "bad.json", text);
  const fs::path out = dir / "never.json";
  EXPECT_EQ(run({"ski", (dir / "bad.json").string(), "-o", out.string()}, dir / "o.txt"), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(HostileInput, NumberOverflowInAnyJsonInputIsAnInputError) {
  // 4e1101 does not fit a double: nlohmann throws out_of_range, not parse_error (found by
  // fuzz_rules; tests/fuzz/regressions/rules/number-overflow.json).
  auto dir = out_dir("hostile-overflow");
  spit(dir / "rules.json", "4e1101");
  spit(dir / "result.json", "{\"format\": \"optiline-ski-result/1\", \"time_s\": 1e999}");
  const fs::path igc = kSrc / "examples/sim-free-distance-seed5.igc";
  const fs::path out = dir / "never.json";
  EXPECT_EQ(run({"xc", igc.string(), "--rules", (dir / "rules.json").string(), "-o", out.string()},
                dir / "o1.txt"),
            2);
  EXPECT_EQ(
      run({"report", (dir / "result.json").string(), "-o", (dir / "rep").string()}, dir / "o2.txt"),
      2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "rep" / "report.html"));
}
