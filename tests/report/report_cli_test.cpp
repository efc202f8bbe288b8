// The report and diff commands as a user runs them: exit codes, files, measured figures.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.hpp"
#include "render/image_diff.hpp"
#include "report/cli_support.hpp"

namespace fs = std::filesystem;
using optiline::test::q;
using optiline::test::run;

namespace {

const std::string kBin = OPTILINE_BINARY;
const fs::path kData = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data";
const fs::path kGoldens = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/goldens";
const fs::path kOut = fs::path(OPTILINE_TEST_OUT);

TEST(ReportCommand, RendersSavedResultsOfBothEngines) {
  const fs::path dir = kOut / "cli-report";
  fs::remove_all(dir);
  const auto r = run("SOURCE_DATE_EPOCH=86400 " + q(kBin) + " report " +
                     q((kData / "ski-gs-unsymmetric.json").string()) + " " +
                     q((kData / "xc-sim-fai.json").string()) + " -o " + q(dir.string()));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("9 plates"), std::string::npos) << r.out;
  const std::string html = optiline::core::read_file(dir / "report.html", 64u << 20);
  EXPECT_NE(html.find("generated 1970-01-02 00:00 UTC"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "plates/1-ski-course.svg"));
  EXPECT_TRUE(fs::exists(dir / "plates/2-xc-map.png"));
}

TEST(ReportCommand, SolvesACourseOnTheFly) {
  const fs::path dir = kOut / "cli-course";
  const auto r = run(q(kBin) + " report embedded:cycloid.json -o " + q(dir.string()));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "plates/1-ski-course.png"));
  EXPECT_FALSE(fs::exists(dir / "plates/1-ski-convergence.png")) << "default options: no sequence";
}

TEST(ReportCommand, BadInputsExitTwoAndNameTheFile) {
  const fs::path bad = kOut / "bad.json";
  optiline::core::write_file_atomic(bad, "{\"format\": \"optiline-ski-result/1\",\n  nope }");
  auto r = run(q(kBin) + " report " + q(bad.string()) + " -o " + q((kOut / "x").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("bad.json:2"), std::string::npos) << r.out;
  r = run(q(kBin) + " report " + q((kOut / "missing.json").string()) + " -o " +
          q((kOut / "x").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_FALSE(fs::exists(kOut / "x" / "report.html"));
}

TEST(DiffCommand, ExitCodesAndFigures) {
  const std::string golden = (kGoldens / "xc-sim-fai-barogram-1400x600.cairo.png").string();
  auto r = run(q(kBin) + " diff " + q(golden) + " " + q(golden));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("differing 0 of 840000 pixels"), std::string::npos) << r.out;
  // Change a 10 x 10 block: 100 pixels of 840000.
  auto img = optiline::render::read_png(golden);
  for (int y = 100; y < 110; ++y) {
    for (int x = 200; x < 210; ++x)
      img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4] ^= 0x80;
  }
  const fs::path changed = kOut / "changed.png";
  optiline::core::write_file_atomic(changed, optiline::render::encode_png(img));
  r = run(q(kBin) + " diff " + q(changed.string()) + " " + q(golden) + " -o " +
          q((kOut / "diff.png").string()));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("differing 100 of 840000 pixels"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(kOut / "diff.png"));
  r = run(q(kBin) + " diff " + q(changed.string()) + " " + q(golden) + " --max-fraction 0.0002");
  EXPECT_EQ(r.rc, 0) << r.out;
  r = run(q(kBin) + " diff " + q(changed.string()) + " " + q(golden) + " --channel-tol 128");
  EXPECT_EQ(r.rc, 0) << r.out;
  r = run(q(kBin) + " diff " + q(changed.string()) + " " +
          q((kData / "ski-infeasible.json").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  r = run(q(kBin) + " diff " + q(golden) + " --channel-tol 300 " + q(golden));
  EXPECT_EQ(r.rc, 2) << r.out;
}

}  // namespace
