// A real browser loads the report from disk: headless Chromium, a fresh profile, no network.
// Checks: no console message at all (errors, failed loads and uncaught exceptions all log to the
// console), every image decoded with a non-zero size (the report's own load handler records
// the counts in the DOM, read back with --dump-dom), and a screenshot that is not blank. The
// checker is shown to fail on a broken image and on a console error. Skips only when Chromium
// is not installed.
#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <regex>

#include "core/atomic_file.hpp"
#include "render/image_diff.hpp"
#include "report/cli_support.hpp"
#include "report/html_report.hpp"

namespace fs = std::filesystem;
using namespace optiline;
using optiline::test::q;

namespace {

const fs::path kOut = fs::path(OPTILINE_TEST_OUT);
const fs::path kData = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data";

std::string chromium() {
  for (const char* c :
       {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (fs::exists(c)) return c;
  }
  return "";
}

/** What the browser saw. */
struct PageCheck {
  int rc = -1;
  std::string dom;
  std::vector<std::string> console;  ///< every console line the page produced
  int images_ok = -1, images_broken = -1;
};

std::string flags(const std::string& profile) {
  return " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --disable-quic --user-data-dir=" +
         q(profile) + " --enable-logging=stderr --v=0";
}

PageCheck load(const fs::path& html, const std::string& tag) {
  PageCheck c;
  const fs::path profile = kOut / ("profile-" + tag);
  fs::remove_all(profile);
  const fs::path dom = kOut / (tag + ".dom.html"), log = kOut / (tag + ".log");
  // In a subshell: run() merges stderr into its own capture, which must not swallow these.
  c.rc = test::run("(timeout 120 " + q(chromium()) + flags(profile.string()) + " --dump-dom " +
                   q("file://" + fs::absolute(html).string()) + " > " + q(dom.string()) + " 2> " +
                   q(log.string()) + ")")
             .rc;
  c.dom = core::read_file(dom, 256u << 20);
  EXPECT_EQ(c.dom.find(":CONSOLE"), std::string::npos) << "log lines leaked into the DOM dump";
  const std::string text = core::read_file(log, 64u << 20);
  static const std::regex kConsole(R"(:CONSOLE[^\]]*\]\s*(.*))");
  for (std::sregex_iterator it(text.begin(), text.end(), kConsole), end; it != end; ++it) {
    c.console.push_back((*it)[1].str());
  }
  std::smatch m;
  if (std::regex_search(c.dom, m, std::regex(R"re(data-images-ok="(\d+)")re")))
    c.images_ok = std::stoi(m[1]);
  if (std::regex_search(c.dom, m, std::regex(R"re(data-images-broken="(\d+)")re"))) {
    c.images_broken = std::stoi(m[1]);
  }
  return c;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

class Browser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (chromium().empty()) return;
    fs::create_directories(kOut);
    // Each test runs in its own process: render the report once per build of this binary.
    const fs::path html = kOut / "browser/report.html";
    std::error_code ec;
    if (fs::exists(html) &&
        fs::last_write_time(html, ec) > fs::last_write_time("/proc/self/exe", ec)) {
      return;
    }
    report::ReportOptions o;
    o.progress = false;
    o.date = "2026-12-12";
    report::write_report({report::read_result((kData / "ski-gs-unsymmetric.json").string()),
                          report::read_result((kData / "xc-sim-fai.json").string())},
                         kOut / "browser", o);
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

TEST_F(Browser, ReportLoadsWithoutConsoleMessagesAndEveryImageDecodes) {
  const auto c = load(kOut / "browser/report.html", "good");
  ASSERT_EQ(c.rc, 0) << "chromium failed";
  EXPECT_TRUE(c.console.empty()) << "console:" << joined(c.console);
  EXPECT_EQ(c.images_ok, 9) << "the load handler did not run or images failed";
  EXPECT_EQ(c.images_broken, 0);
}

TEST_F(Browser, ScreenshotIsNotBlank) {
  const fs::path shot = kOut / "screenshot.png";
  fs::remove(shot);
  const fs::path profile = kOut / "profile-shot";
  fs::remove_all(profile);
  const auto r =
      test::run("timeout 120 " + q(chromium()) + flags(profile.string()) +
                " --window-size=1400,2200 --hide-scrollbars --screenshot=" + q(shot.string()) +
                " " + q("file://" + fs::absolute(kOut / "browser/report.html").string()));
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
  std::string html = core::read_file(kOut / "browser/report.html", 256u << 20);
  const auto at = html.find("data:image/png;base64,");
  ASSERT_NE(at, std::string::npos);
  // Corrupt the first plate's PNG payload (keep it valid base64).
  html.replace(at + 22 + 40, 16, "AAAAAAAAAAAAAAAA");
  core::write_file_atomic(kOut / "broken.html", html);
  const auto c = load(kOut / "broken.html", "broken");
  EXPECT_EQ(c.images_broken, 1) << c.dom.substr(0, 300);
  EXPECT_EQ(c.images_ok, 8);
}

TEST_F(Browser, TheCheckCatchesAConsoleError) {
  std::string html = core::read_file(kOut / "browser/report.html", 256u << 20);
  const auto at = html.find("</body>");
  ASSERT_NE(at, std::string::npos);
  html.insert(at, "<script>console.error('planted error'); undefined_function();</script>");
  core::write_file_atomic(kOut / "console.html", html);
  const auto c = load(kOut / "console.html", "console");
  ASSERT_GE(c.console.size(), 2u) << joined(c.console);
  EXPECT_NE(joined(c.console).find("planted error"), std::string::npos);
  EXPECT_NE(joined(c.console).find("undefined_function"), std::string::npos);
}

}  // namespace
