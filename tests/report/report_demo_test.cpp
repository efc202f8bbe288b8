// `optiline demo`: both engines' embedded examples into one report, deterministically.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"

namespace fs = std::filesystem;
using optiline::test::q;
using optiline::test::run;

namespace {

TEST(DemoCommand, WritesTheReportOfBothEnginesWithTheSameBytesEachTime) {
  const fs::path out(OPTILINE_TEST_OUT);
  // Two processes; --no-timings leaves the measured solve times out, so every file (the HTML,
  // every PNG and every SVG) must come out byte for byte the same.
  const auto a = run("SOURCE_DATE_EPOCH=0 " + q(OPTILINE_BINARY) +
                     " demo --no-timings --backend serial -o " + q((out / "demo-a").string()));
  ASSERT_EQ(a.rc, 0) << a.out;
  const auto b = run("SOURCE_DATE_EPOCH=0 " + q(OPTILINE_BINARY) +
                     " demo --no-timings --backend serial -o " + q((out / "demo-b").string()));
  ASSERT_EQ(b.rc, 0) << b.out;
  EXPECT_NE(a.out.find("plates rendered in"), std::string::npos) << a.out;
  for (const char* plate :
       {"1-ski-course", "1-ski-speed", "1-ski-convergence", "1-ski-runs-course", "1-ski-runs-delta",
        "1-ski-runs-speed", "1-ski-runs-loss", "1-ski-slope-3d", "2-xc-map", "2-xc-tree",
        "2-xc-triangles", "2-xc-barogram", "2-xc-track-3d"}) {
    EXPECT_TRUE(fs::exists(out / "demo-a/plates" / (std::string(plate) + ".png"))) << plate;
    EXPECT_TRUE(fs::exists(out / "demo-a/plates" / (std::string(plate) + ".svg"))) << plate;
  }
  // The three embedded example runs, compared in a coach's words and said to be simulated.
  const std::string html = optiline::core::read_file(out / "demo-a/report.html", 64u << 20);
  for (const char* text : {"Athletes' runs against the optimal line", "Ada (simulated)",
                           "Ben (simulated)", "Cleo (simulated)", "lost to the skiing"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  std::size_t compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(out / "demo-a")) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), out / "demo-a");
    ASSERT_TRUE(fs::exists(out / "demo-b" / rel)) << rel;
    EXPECT_TRUE(optiline::core::read_file(e.path(), 64u << 20) ==
                optiline::core::read_file(out / "demo-b" / rel, 64u << 20))
        << rel << " differs between two runs";
    ++compared;
  }
  EXPECT_GE(compared, 19u);
}

}  // namespace
