// `optiline demo`: both engines' embedded examples into one report, deterministically.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "report/cli_support.hpp"

namespace fs = std::filesystem;
using optiline::test::q;
using optiline::test::run;

namespace {

TEST(DemoCommand, WritesTheReportOfBothEnginesWithTheSamePixelsEachTime) {
  const fs::path out(OPTILINE_TEST_OUT);
  const auto a = run("SOURCE_DATE_EPOCH=0 " + q(OPTILINE_BINARY) + " demo --backend serial -o " +
                     q((out / "demo-a").string()));
  ASSERT_EQ(a.rc, 0) << a.out;
  const auto b = run("SOURCE_DATE_EPOCH=0 " + q(OPTILINE_BINARY) + " demo --backend serial -o " +
                     q((out / "demo-b").string()));
  ASSERT_EQ(b.rc, 0) << b.out;
  EXPECT_NE(a.out.find("plates rendered in"), std::string::npos) << a.out;
  for (const char* plate :
       {"1-ski-course", "1-ski-speed", "1-ski-convergence", "1-ski-slope-3d", "2-xc-map",
        "2-xc-tree", "2-xc-triangles", "2-xc-barogram", "2-xc-track-3d"}) {
    EXPECT_TRUE(fs::exists(out / "demo-a/plates" / (std::string(plate) + ".png"))) << plate;
  }
  // Same pixels on every run. (The HTML and the convergence plate show the solve times the demo
  // just measured, as recorded in its results, so those two may differ between runs.)
  for (const char* plate : {"1-ski-course", "1-ski-speed", "1-ski-slope-3d", "2-xc-map",
                            "2-xc-triangles", "2-xc-barogram", "2-xc-track-3d"}) {
    const std::string png = std::string(plate) + ".png";
    EXPECT_EQ(optiline::core::read_file(out / "demo-a/plates" / png, 64u << 20),
              optiline::core::read_file(out / "demo-b/plates" / png, 64u << 20))
        << plate;
  }
}

}  // namespace
