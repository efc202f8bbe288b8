// A real browser loads the report from disk: headless Chromium, a fresh profile, no network.
// The report's own load handler counts the plates that decoded and marks a broken one (shown to
// catch a corrupted plate), and a screenshot is not blank. Every kind of page at every width is
// pages_test.cpp; printing is print_test.cpp. Skips only when Chromium is not installed.
#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <regex>
#include <stdexcept>
#include <string>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "render/image_diff.hpp"
#include "report/chromium.hpp"
#include "report/html_report.hpp"

namespace fs = std::filesystem;
using namespace optiline;
using optiline::test::q;

namespace {

const fs::path kOut = fs::path(OPTILINE_TEST_OUT);
/** The report every test loads or edits (SetUpTestSuite writes it). */
const fs::path kReport = kOut / "browser/report.html";
const fs::path kData = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data";

using test::chromium;

/** What the browser saw. */
struct PageCheck {
  int rc = -1;
  std::string dom;
  std::vector<std::string> console;  ///< every console line the page produced
  int images_ok = -1, images_broken = -1;
  int anchors = -1, anchors_broken = -1;  ///< in-page links, and those with no target
  int scroll_width = -1, viewport_width = -1;
};

int dom_number(const std::string& dom, const std::string& attribute) {
  std::smatch m;
  if (std::regex_search(dom, m, std::regex(attribute + R"re(="(\d+)")re"))) return std::stoi(m[1]);
  return -1;
}

std::string flags(const std::string& profile) { return test::chromium_flags(profile); }

PageCheck load(const fs::path& html, const std::string& tag, const std::string& extra = "") {
  PageCheck c;
  const fs::path profile = kOut / ("profile-" + tag);
  fs::remove_all(profile);
  const fs::path dom = kOut / (tag + ".dom.html"), log = kOut / (tag + ".log");
  // In a subshell: run() merges stderr into its own capture, which must not swallow these.
  c.rc = test::run("(timeout 120 " + q(chromium()) + flags(profile.string()) + extra +
                   " --dump-dom " + q("file://" + fs::absolute(html).string()) + " > " +
                   q(dom.string()) + " 2> " + q(log.string()) + ")")
             .rc;
  c.dom = core::read_file(dom, 256u << 20);
  EXPECT_EQ(c.dom.find(":CONSOLE"), std::string::npos) << "log lines leaked into the DOM dump";
  const std::string text = core::read_file(log, 64u << 20);
  static const std::regex kConsole(R"(:CONSOLE[^\]]*\]\s*(.*))");
  for (std::sregex_iterator it(text.begin(), text.end(), kConsole), end; it != end; ++it) {
    c.console.push_back((*it)[1].str());
  }
  c.images_ok = dom_number(c.dom, "data-images-ok");
  c.images_broken = dom_number(c.dom, "data-images-broken");
  c.anchors = dom_number(c.dom, "data-anchors");
  c.anchors_broken = dom_number(c.dom, "data-anchors-broken");
  c.scroll_width = dom_number(c.dom, "data-scroll-width");
  c.viewport_width = dom_number(c.dom, "data-viewport-width");
  return c;
}

/** The rendered report's HTML. */
std::string report_html() { return core::read_file(kReport, 256u << 20); }

/** Where `needle` first stands in `html`; throws (failing the test) when it is absent. */
std::size_t position(const std::string& html, const std::string& needle) {
  const auto at = html.find(needle);
  if (at == std::string::npos) throw std::runtime_error("the report has no " + needle);
  return at;
}

/** Writes `html` to `name` in the test folder and returns its path. */
fs::path written(const std::string& name, const std::string& html) {
  core::write_file_atomic(kOut / name, html);
  return kOut / name;
}

class Browser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (chromium().empty()) return;
    fs::create_directories(kOut);
    // Each test runs in its own process: render the report once per build of this binary.
    std::error_code ec;
    if (fs::exists(kReport) &&
        fs::last_write_time(kReport, ec) > fs::last_write_time("/proc/self/exe", ec)) {
      return;
    }
    report::ReportOptions o;
    o.progress = false;
    o.date = "2026-12-12";
    report::write_report({report::read_result((kData / "ski-gs-unsymmetric.json").string()),
                          report::read_result((kData / "xc-sim-fai.json").string())},
                         kReport.parent_path(), o);
  }
  void SetUp() override {
    // CI installs Chromium and sets OPTILINE_REQUIRE_BROWSER=1: there a missing browser fails.
    const char* required = std::getenv("OPTILINE_REQUIRE_BROWSER");
    if (chromium().empty() && required != nullptr && std::string(required) == "1") {
      FAIL() << "Chromium is not installed, and OPTILINE_REQUIRE_BROWSER=1 says it must be";
    }
    if (chromium().empty()) GTEST_SKIP() << "Chromium is not installed; browser test skipped";
  }
};

TEST_F(Browser, ScreenshotIsNotBlank) {
  const fs::path shot = kOut / "screenshot.png";
  fs::remove(shot);
  const fs::path profile = kOut / "profile-shot";
  fs::remove_all(profile);
  const auto r =
      test::run("timeout 120 " + q(chromium()) + flags(profile.string()) +
                " --window-size=1400,2200 --hide-scrollbars --screenshot=" + q(shot.string()) +
                " " + q("file://" + fs::absolute(kReport).string()));
  ASSERT_TRUE(fs::exists(shot)) << r.out;
  const auto img = render::read_png(shot.string());
  EXPECT_EQ(img.width, 1400);
  // Count pixels that are not (near) white, and distinct colours: a blank or unstyled page has
  // almost none of either.
  std::size_t ink = 0;
  std::vector<bool> seen(1 << 15, false);
  std::size_t colours = 0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const auto r8 = img.rgba[i], g8 = img.rgba[i + 1], b8 = img.rgba[i + 2];
    if (r8 < 235 || g8 < 235 || b8 < 235) ++ink;
    const std::size_t key = ((r8 >> 3) << 10) | ((g8 >> 3) << 5) | (b8 >> 3);
    if (!seen[key]) seen[key] = true, ++colours;
  }
  const double pixels = static_cast<double>(img.rgba.size() / 4);
  EXPECT_GT(ink / pixels, 0.05) << "screenshot is (nearly) blank";
  EXPECT_GT(colours, 200u) << "screenshot has too few colours to hold the plates";
}

TEST_F(Browser, TheCheckCatchesABrokenImage) {
  std::string html = report_html();
  // Corrupt the first plate's PNG payload (keep it valid base64).
  html.replace(position(html, "data:image/png;base64,") + 22 + 40, 16, "AAAAAAAAAAAAAAAA");
  const auto c = load(written("broken.html", html), "broken");
  EXPECT_EQ(c.images_broken, 1) << c.dom.substr(0, 300);
  EXPECT_EQ(c.images_ok, 8);
}

}  // namespace
