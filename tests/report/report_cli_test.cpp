// The report and diff commands as a user runs them: exit codes, files, measured figures.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "render/image_diff.hpp"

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

TEST(ReportCommand, RunsAgainstACourseSolvedOnTheFly) {
  const fs::path dir = kOut / "cli-runs";
  fs::remove_all(dir);
  const fs::path examples = fs::path(OPTILINE_SOURCE_DIR) / "examples";
  const auto r = run(q(kBin) + " report embedded:gs-unsymmetric-realistic.json --run " +
                     q((examples / "gs-unsymmetric-realistic-run-ada.gpx").string()) + " --run " +
                     q((examples / "gs-unsymmetric-realistic-run-cleo.csv").string()) +
                     " --athlete Ada --athlete Cleo --no-timings -o " + q(dir.string()));
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const char* plate : {"runs-course", "runs-delta", "runs-speed", "runs-loss"})
    EXPECT_TRUE(fs::exists(dir / "plates" / ("1-ski-" + std::string(plate) + ".png"))) << plate;
  const std::string html = optiline::core::read_file(dir / "report.html", 64u << 20);
  for (const char* text : {"Ideal run from the best sectors", "Ada · run 1", "Cleo · run 1",
                           "<strong>missed</strong>"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  // Runs need a course to be compared with: a saved result alone is an input error.
  const auto e = run(q(kBin) + " report " + q((kData / "ski-gs-unsymmetric.json").string()) +
                     " --run " + q((examples / "gs-unsymmetric-realistic-run-cleo.csv").string()) +
                     " -o " + q((dir / "no").string()));
  EXPECT_EQ(e.rc, 2) << e.out;
  EXPECT_NE(e.out.find("--run: needs a course input"), std::string::npos) << e.out;
  EXPECT_FALSE(fs::exists(dir / "no" / "report.html"));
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

TEST(ReportCommand, TerrainResultDrawsItsGroundAndABadGridExitsTwo) {
  // Break seen: parse_result without check_terrain_grid: the short grid was drawn (rc 0, a
  // report with no relief) instead of refused.
  const fs::path dir = kOut / "cli-terrain";
  fs::remove_all(dir);
  const fs::path good = kData / "ski-terrain-runs.json";
  auto r = run(q(kBin) + " report " + q(good.string()) + " -o " + q(dir.string()));
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const char* plate : {"course", "slope-3d", "runs-course", "runs-profile"})
    EXPECT_TRUE(fs::exists(dir / "plates" / ("1-ski-" + std::string(plate) + ".png"))) << plate;
  // The same result with one height too few.
  auto j = nlohmann::json::parse(optiline::core::read_file(good, 64u << 20));
  j["terrain"]["z_m"].erase(j["terrain"]["z_m"].size() - 1);
  const fs::path bad = kOut / "short-grid.json";
  optiline::core::write_file_atomic(bad, j.dump(1));
  fs::remove_all(dir / "bad");
  r = run(q(kBin) + " report " + q(bad.string()) + " -o " + q((dir / "bad").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  const std::size_t nodes =
      j["terrain"]["cols"].get<std::size_t>() * j["terrain"]["rows"].get<std::size_t>();
  EXPECT_NE(r.out.find("short-grid.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/terrain/z_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected cols x rows = " + std::to_string(nodes) + " heights, got " +
                       std::to_string(nodes - 1)),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "bad" / "report.html"));
  // A grid of zero spacing.
  j = nlohmann::json::parse(optiline::core::read_file(good, 64u << 20));
  j["terrain"]["dx_m"] = 0;
  optiline::core::write_file_atomic(bad, j.dump(1));
  r = run(q(kBin) + " report " + q(bad.string()) + " -o " + q((dir / "bad").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("/terrain/dx_m"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "bad"));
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

TEST(DiffCommand, FoldersAndReportsPlateByPlate) {
  // Two reports of the same results: every plate (PNG and SVG) the same.
  const fs::path a = kOut / "diff-a", b = kOut / "diff-b";
  for (const auto& dir : {a, b}) {
    fs::remove_all(dir);
    const auto r = run("SOURCE_DATE_EPOCH=0 " + q(kBin) + " report " +
                       q((kData / "ski-infeasible.json").string()) + " -o " + q(dir.string()));
    ASSERT_EQ(r.rc, 0) << r.out;
  }
  auto r = run(q(kBin) + " diff " + q(a.string()) + " " + q(b.string()));
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("6 plate(s) compared, 0 differ, 0 missing, 0 extra"), std::string::npos)
      << r.out;
  // report.html names its folder; a plates/ folder works as well.
  r = run(q(kBin) + " diff " + q((a / "report.html").string()) + " " + q((b / "plates").string()));
  EXPECT_EQ(r.rc, 0) << r.out;
  // Change one SVG (a 50 x 50 px red square drawn on it), drop one PNG, add a stray plate:
  // exit 1, each listed.
  const fs::path svg = a / "plates/1-ski-course.svg";
  std::string text = optiline::core::read_file(svg, 64u << 20);
  const auto at = text.rfind("</svg>");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "<rect x=\"100\" y=\"100\" width=\"50\" height=\"50\" fill=\"red\"/>");
  optiline::core::write_file_atomic(svg, text);
  fs::remove(a / "plates/1-ski-speed.png");
  fs::copy_file(a / "plates/1-ski-course.png", a / "plates/9-extra.png");
  r = run(q(kBin) + " diff " + q(a.string()) + " " + q(b.string()) + " -o " +
          q((kOut / "gallery").string()));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT  1-ski-course.svg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("same       1-ski-course.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MISSING    1-ski-speed.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("EXTRA      9-extra.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("5 plate(s) compared, 1 differ, 1 missing, 1 extra"), std::string::npos)
      << r.out;
  const std::string gallery = optiline::core::read_file(kOut / "gallery/index.html", 1 << 20);
  EXPECT_NE(gallery.find("1-ski-course.svg"), std::string::npos);
  EXPECT_NE(gallery.find("missing: 1-ski-speed.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(kOut / "gallery/1-diff.png"));
  // A folder against an image, or a folder that does not exist: bad input.
  r = run(q(kBin) + " diff " + q(a.string()) + " " + q((b / "plates/1-ski-course.png").string()));
  EXPECT_EQ(r.rc, 2) << r.out;
  r = run(q(kBin) + " diff " + q((kOut / "no-such").string()) + " " + q(b.string()));
  EXPECT_EQ(r.rc, 2) << r.out;
}

TEST(DiffCommand, SvgFilesAndSsim) {
  const fs::path dir = kOut / "diff-a/plates";
  ASSERT_TRUE(fs::exists(dir / "1-ski-slope-3d.svg")) << "run after FoldersAndReportsPlateByPlate";
  const std::string same = (kOut / "diff-b/plates/1-ski-speed.svg").string();
  auto r = run(q(kBin) + " diff " + q(same) + " " + q(same) + " --min-ssim 0.999");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("SSIM 1.00000"), std::string::npos) << r.out;
  // The changed SVG differs in 2500 of 1008000 pixels: within a 1% pixel budget, but an SSIM
  // bar of 0.9999 notices it.
  const std::string changed = (dir / "1-ski-course.svg").string();
  const std::string ref = (kOut / "diff-b/plates/1-ski-course.svg").string();
  r = run(q(kBin) + " diff " + q(changed) + " " + q(ref) + " --max-fraction 0.01");
  EXPECT_EQ(r.rc, 0) << r.out;
  r = run(q(kBin) + " diff " + q(changed) + " " + q(ref) +
          " --max-fraction 0.01 --min-ssim 0.9999");
  EXPECT_EQ(r.rc, 1) << r.out;
  r = run(q(kBin) + " diff " + q((kData / "ski-infeasible.json").string()) + " " + q(ref));
  EXPECT_EQ(r.rc, 2) << r.out;
}

}  // namespace
