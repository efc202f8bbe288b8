// `optiline diff` as a CI job runs it: nothing compared never passes, every message names both
// sizes and the side at fault, --min-ssim alone decides as the README says, the README's CI
// recipe runs as written (read from README.md itself), and the gallery fits a 1280 px window
// with every image linked to itself at full size.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "render/image_diff.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::test::out_dir;
using optiline::test::run_shell;
using optiline::test::slurp;
namespace render = optiline::render;

const fs::path kSource = OPTILINE_SOURCE_DIR;
const fs::path kGoldens = kSource / "tests/render/goldens";

/** Single-quoted for sh. */
std::string q(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/** `optiline diff ARGS` run in `dir`. */
optiline::test::ShellRun diff(const std::string& args, const fs::path& dir) {
  return run_shell(q(OPTILINE_BINARY) + " diff " + args, dir);
}

/** A folder holding copies of some golden plates. */
fs::path plates_folder(const fs::path& dir, const std::vector<std::string>& goldens) {
  fs::create_directories(dir);
  for (const auto& g : goldens) fs::copy_file(kGoldens / g, dir / g);
  return dir;
}

/** Antialiasing-like noise: every 7th pixel one level lighter or darker in every colour channel
 *  (the SSIM stays near 1 while a seventh of the pixels differ). */
void add_noise(const fs::path& png) {
  render::Image img = render::read_png(png.string());
  for (std::size_t i = 0; i < img.rgba.size() / 4; i += 7) {
    for (int c = 0; c < 3; ++c) {
      auto& v = img.rgba[i * 4 + static_cast<std::size_t>(c)];
      v = static_cast<std::uint8_t>(v > 128 ? v - 1 : v + 1);
    }
  }
  optiline::core::write_file_atomic(png, render::encode_png(img));
}

TEST(DiffCommand, NothingComparedIsAnInputError) {
  const fs::path d = out_dir("diff-empty");
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  // Two empty folders: exit 2 and no gallery, where it said "0 plate(s) compared" and passed.
  auto r = diff("a b -o gallery", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("no plates found in b nor in a"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "gallery")) << "no partial output";
  // A wrong reference path (a folder without plates) names the reference...
  plates_folder(d / "full", {"xc-sim-fai-barogram-1400x600.cairo.png"});
  r = diff("full b", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("no plates found in b ("), std::string::npos) << r.out;
  // ...and a report that wrote nothing names the checked side.
  r = diff("a full", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("no plates found in a ("), std::string::npos) << r.out;
}

TEST(DiffCommand, AMissingPathIsNamedNotTheOtherSide) {
  const fs::path d = out_dir("diff-missing");
  plates_folder(d / "a", {"xc-sim-fai-barogram-1400x600.cairo.png"});
  auto r = diff("a nosuchdir", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("error: nosuchdir: no such reference image or folder"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("error: a:"), std::string::npos) << "blames A: " << r.out;
  r = diff("nosuchdir a", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("error: nosuchdir: no such image or folder to check"), std::string::npos)
      << r.out;
  // A folder against an image says which is which.
  r = diff("a a/xc-sim-fai-barogram-1400x600.cairo.png", d);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("a: is a folder but a/xc-sim-fai-barogram-1400x600.cairo.png is an image"),
            std::string::npos)
      << r.out;
}

TEST(DiffCommand, MessagesGiveBothSizes) {
  const fs::path d = out_dir("diff-sizes");
  const std::string small = q(kGoldens / "xc-sim-fai-barogram-1400x600.cairo.png");
  const std::string tall = q(kGoldens / "xc-sim-fai-map-1400x900.cairo.png");
  auto r = diff(small + " " + tall, d);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("images differ in size: actual 1400x600, reference 1400x900"),
            std::string::npos)
      << r.out;
  // Folder mode: each plate's own size, where every line said "size 0x0".
  const std::string png = "xc-sim-fai-barogram-1400x600.cairo.png";
  plates_folder(d / "a", {png, "xc-sim-fai-tree-1400x900.cairo.png"});
  plates_folder(d / "b", {png});
  fs::copy_file(kGoldens / "xc-sim-fai-map-1400x900.cairo.png",
                d / "b/xc-sim-fai-tree-1400x900.cairo.png");
  fs::rename(d / "a" / png, d / "a/tmp.png");
  fs::copy_file(kGoldens / "xc-sim-fai-triangles-1400x780.cairo.png", d / "a" / png);
  r = diff("a b", d);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT  xc-sim-fai-tree-1400x900.cairo.png: size 1400x900, differing"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("actual 1400x780, reference 1400x600"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0x0"), std::string::npos) << r.out;
}

TEST(DiffCommand, MinSsimAloneDecidesAndWithPixelOptionsBothMust) {
  const fs::path d = out_dir("diff-ssim");
  const fs::path ref = kGoldens / "xc-sim-fai-barogram-1400x600.cairo.png";
  fs::copy_file(ref, d / "noisy.png");
  add_noise(d / "noisy.png");
  const std::string pair = "noisy.png " + q(ref);
  auto r = diff(pair + " --min-ssim 0.995", d);
  EXPECT_EQ(r.rc, 0) << "the SSIM criterion passes on its own: " << r.out;
  EXPECT_NE(r.out.find("not checked"), std::string::npos) << r.out;
  // Asking for the pixel count as well: both must hold, and a seventh of the pixels differ.
  r = diff(pair + " --min-ssim 0.995 --max-fraction 0.01", d);
  EXPECT_EQ(r.rc, 1) << r.out;
  r = diff(pair + " --min-ssim 0.995 --channel-tol 0", d);
  EXPECT_EQ(r.rc, 1) << r.out;
  r = diff(pair + " --min-ssim 0.995 --channel-tol 1", d);
  EXPECT_EQ(r.rc, 0) << r.out;
  // Without --min-ssim the pixel count decides (default: identical pixels).
  r = diff(pair, d);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("allowed 0.0000%"), std::string::npos) << r.out;
  // A high bar still notices the noise; --min-ssim 0 is "not checked", so pixels decide.
  r = diff(pair + " --min-ssim 0.99999", d);
  EXPECT_EQ(r.rc, 1) << r.out;
  r = diff(pair + " --min-ssim 0", d);
  EXPECT_EQ(r.rc, 1) << r.out;
}

/** The CI recipe line of README.md's diff section, exactly as written there. */
std::string readme_ci_recipe() {
  const std::string readme = slurp(kSource / "README.md");
  std::smatch m;
  const std::regex line(R"((^|\n)(optiline diff out/report tests/plates [^\n]*))");
  if (!std::regex_search(readme, m, line)) return "";
  return m[2].str();
}

TEST(DiffCommand, ReadmeCiRecipeAsWritten) {
  const std::string recipe = readme_ci_recipe();
  ASSERT_NE(recipe, "") << "README.md has no line starting \"optiline diff out/report "
                           "tests/plates\"";
  ASSERT_NE(recipe.find("--min-ssim"), std::string::npos) << recipe;
  const fs::path d = out_dir("diff-recipe");
  fs::create_directories(d / "bin");
  fs::create_symlink(OPTILINE_BINARY, d / "bin/optiline");
  const std::string path = "PATH=" + q(d / "bin") + ":\"$PATH\"; ";
  // out/report: what the job just made; tests/plates: the committed reference.
  auto r = run_shell(path + "SOURCE_DATE_EPOCH=0 optiline report " +
                         q(kSource / "tests/render/data/ski-infeasible.json") + " -o out/report",
                     d);
  ASSERT_EQ(r.rc, 0) << r.out;
  fs::create_directories(d / "tests");
  fs::copy(d / "out/report/plates", d / "tests/plates");
  r = run_shell(path + recipe, d);
  EXPECT_EQ(r.rc, 0) << recipe << "\n" << r.out;
  // Another platform's antialiasing: every PNG a little different. The SSIM bar passes it
  // (where --max-fraction's default 0 used to fail it).
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(d / "tests/plates")) {
    if (e.path().extension() == ".png") add_noise(e.path()), ++pngs;
  }
  ASSERT_GE(pngs, 3u);
  r = run_shell(path + recipe, d);
  EXPECT_EQ(r.rc, 0) << recipe << "\n" << r.out;
  // A real change (another course's plate) fails, says where to look, and writes the gallery.
  fs::remove_all(d / "gallery");
  fs::copy_file(kGoldens / "ski-gs-unsymmetric-course-1400x720.cairo.png",
                d / "tests/plates/1-ski-course.png", fs::copy_options::overwrite_existing);
  r = run_shell(path + recipe, d);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("DIFFERENT  1-ski-course.png"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("see gallery/index.html"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(d / "gallery/index.html"));
  // A wrong reference path fails too, naming it.
  fs::remove_all(d / "gallery");
  fs::remove_all(d / "tests/plates");
  fs::create_directories(d / "tests/plates");
  r = run_shell(path + recipe, d);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("no plates found in tests/plates"), std::string::npos) << r.out;
}

TEST(DiffCommand, GalleryFitsTheWindowAndLinksEveryImageToFullSize) {
  const fs::path d = out_dir("diff-gallery");
  const std::string same = "xc-sim-fai-barogram-1400x600.cairo.png";
  const std::string changed = "xc-sim-fai-map-1400x900.cairo.png";
  const std::string resized = "xc-sim-fai-tree-1400x900.cairo.png";
  plates_folder(d / "a", {same, changed});
  plates_folder(d / "b", {same, changed, resized});
  add_noise(d / "a" / changed);
  fs::copy_file(kGoldens / "xc-sim-fai-triangles-1400x780.cairo.png", d / "a" / resized);
  const auto r = diff("a b -o gallery", d);
  ASSERT_EQ(r.rc, 1) << r.out;
  const std::string html = slurp(d / "gallery/index.html");
  // Never wider than the window (1280 px and less), images scaled to their column.
  EXPECT_NE(html.find("name=\"viewport\" content=\"width=device-width"), std::string::npos);
  EXPECT_NE(html.find("max-width:1280px"), std::string::npos) << html;
  EXPECT_NE(html.find("img{display:block;width:100%;height:auto"), std::string::npos) << html;
  EXPECT_NE(html.find("minmax(min(100%,240px),1fr)"), std::string::npos) << html;
  EXPECT_EQ(html.find("<table"), std::string::npos) << "a table of three images is 1364 px wide";
  // Every image sits in a link to itself, and every file a page names exists.
  const std::regex figure(R"re(<a href="([^"]+)"><img src="([^"]+)")re");
  std::set<std::string> linked;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), figure);
       it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1].str(), (*it)[2].str());
    linked.insert((*it)[2].str());
  }
  EXPECT_EQ(linked, (std::set<std::string>{"1-actual.png", "1-expected.png", "1-diff.png",
                                           "2-actual.png", "2-expected.png"}));
  std::size_t imgs = 0;
  for (auto pos = html.find("<img "); pos != std::string::npos; pos = html.find("<img ", pos + 1))
    ++imgs;
  EXPECT_EQ(imgs, linked.size()) << "an image without its link";
  const std::regex ref(R"re((?:href|src)="([^"]+)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(fs::exists(d / "gallery" / (*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_NE(html.find("actual 1400x780, reference 1400x900"), std::string::npos) << html;
  EXPECT_NE(html.find("sizes differ: no difference image"), std::string::npos) << html;
  // The same inputs give the same page, byte for byte.
  const auto again = diff("a b -o gallery2", d);
  EXPECT_EQ(again.rc, 1);
  std::string html2 = slurp(d / "gallery2/index.html");
  EXPECT_EQ(html2, html);
}

}  // namespace
