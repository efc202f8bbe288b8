// `optiline report --pdf` carries what the HTML report carries, read back with pdftotext: for
// athletes' runs the ranking and each run's gate and sector tables; for a flight the flight
// types, legs, closing gap, turnpoints with their IGC lines and every verification box; every
// plate's title and caption whole (wrapped, never cut with "…"); each page's number and source.
// The bytes are the same run to run. Skips where pdftotext is missing, except under
// OPTILINE_REQUIRE_BROWSER=1 (CI installs poppler-utils with Chromium).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "report/chromium.hpp"
#include "report/printed_text.hpp"

namespace fs = std::filesystem;
using namespace optiline;
using optiline::test::q;

namespace {

const std::string kBin = OPTILINE_BINARY;
const fs::path kOut = fs::path(OPTILINE_TEST_OUT);
const fs::path kSource = fs::path(OPTILINE_SOURCE_DIR);
const fs::path kData = kSource / "tests/render/data";

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

/** The report's HTML and its PDF's text, page by page. */
struct Written {
  std::string html, pdf_bytes;
  std::vector<std::string> pages;
};

/** `optiline report ARGS --pdf -o kOut/name`, read back. */
Written report(const std::string& name, const std::string& args) {
  const fs::path dir = kOut / name;
  fs::remove_all(dir);
  const auto r = test::run("SOURCE_DATE_EPOCH=86400 " + q(kBin) + " report " + args +
                           " --no-timings --pdf -o " + q(dir.string()));
  EXPECT_EQ(r.rc, 0) << r.out;
  Written w;
  w.html = core::read_file(dir / "report.html", 256u << 20);
  w.pdf_bytes = core::read_file(dir / "report.pdf", 256u << 20);
  EXPECT_EQ(test::run("pdftotext " + q((dir / "report.pdf").string()) + " " +
                      q((dir / "report.txt").string()))
                .rc,
            0);
  const std::string text = core::read_file(dir / "report.txt", 64u << 20);
  std::size_t from = 0;
  for (auto ff = text.find('\f'); ff != std::string::npos; ff = text.find('\f', from)) {
    w.pages.push_back(text.substr(from, ff - from));
    from = ff + 1;
  }
  return w;
}

std::string all(const Written& w) {
  std::string s;
  for (const auto& p : w.pages) s += p + "\n";
  return s;
}

/** Problems with the footers: each page names `source` and says "page N of M". */
std::vector<std::string> footer_problems(const Written& w, const std::string& source) {
  std::vector<std::string> out;
  const std::string m = std::to_string(w.pages.size());
  for (std::size_t p = 0; p < w.pages.size(); ++p) {
    const std::string n = std::to_string(p + 1), text = test::one_line(w.pages[p]);
    if (text.find("page " + n + " of " + m) == std::string::npos)
      out.push_back("page " + n + " has no \"page " + n + " of " + m + "\"");
    if (text.find(source) == std::string::npos)
      out.push_back("page " + n + " does not name " + source);
  }
  return out;
}

/** Plate titles and captions of the HTML that the PDF does not hold whole. */
std::vector<std::string> uncaptioned(const Written& w) {
  static const std::regex kCaption(R"(<figcaption><strong>([^<]*)\.</strong> ([^<]*) <span)");
  const std::string printed = test::one_line(all(w));
  std::vector<std::string> out;
  int n = 0;
  for (std::sregex_iterator it(w.html.begin(), w.html.end(), kCaption), end; it != end; ++it) {
    ++n;
    for (const std::string& part : {(*it)[1].str(), (*it)[2].str()}) {
      const std::string whole = test::one_line(test::html_text(part));
      if (printed.find(whole) == std::string::npos) out.push_back(whole);
    }
  }
  if (n == 0) out.push_back("the HTML has no plate captions");
  return out;
}

class Pdf : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test::have_tool("pdftotext")) return;
    if (test::browser_required()) FAIL() << "pdftotext missing; OPTILINE_REQUIRE_BROWSER=1";
    GTEST_SKIP() << "pdftotext is not installed";
  }
};

TEST_F(Pdf, ARunsReportCarriesTheSplitsRankingGateAndSectorTables) {
  const fs::path ex = kSource / "examples";
  const std::string args = q((ex / "gs-unsymmetric-realistic.json").string()) + " --run " +
                           q((ex / "gs-unsymmetric-realistic-run-ada.gpx").string()) + " --run " +
                           q((ex / "gs-unsymmetric-realistic-run-ben.gpx").string()) + " --run " +
                           q((ex / "gs-unsymmetric-realistic-run-cleo.csv").string());
  const Written a = report("pdf-runs", args);
  ASSERT_GE(a.pages.size(), 3u);
  // The gate splits and the runs section of the HTML: the ranking, then each run's gate and
  // sector tables.
  const std::string runs = test::html_between(a.html, "id=\"r1-splits\"", "<div class=\"facts\">");
  ASSERT_NE(runs.find("radius at apex"), std::string::npos) << "the HTML has no runs section";
  const auto missing = test::unprinted_cell_words(runs, all(a));
  EXPECT_TRUE(missing.empty()) << lines(missing);
  for (const char* text : {"Athletes' runs against the optimal line", "Ideal run from the best",
                           "G5 missed", "Cleo (simulated) · run 1"}) {
    EXPECT_NE(test::one_line(all(a)).find(text), std::string::npos) << text;
  }
  const auto footers = footer_problems(a, "gs-unsymmetric-realistic.json");
  EXPECT_TRUE(footers.empty()) << lines(footers);
  const auto captions = uncaptioned(a);
  EXPECT_TRUE(captions.empty()) << lines(captions);
  EXPECT_EQ(report("pdf-runs-again", args).pdf_bytes, a.pdf_bytes) << "not the same bytes";
}

TEST_F(Pdf, AFlightCarriesLegsClosingTurnpointsAndEveryVerificationBox) {
  const std::string args = q((kData / "xc-sim-fai.json").string());
  const Written a = report("pdf-xc", args);
  // From the flight types to the turnpoints: types, status key, verification, legs, points.
  const std::string flight = test::html_between(a.html, "id=\"r1-types\"", "id=\"r1-rules\"");
  ASSERT_NE(flight.find("IGC line"), std::string::npos) << "the HTML has no turnpoints";
  const auto missing = test::unprinted_cell_words(flight, all(a));
  EXPECT_TRUE(missing.empty()) << lines(missing);
  const std::string printed = test::one_line(all(a));
  for (const char* text :
       {"Legs of the best solution", "Closing gap 0.02 km of 1.76 km allowed",
        "Closed FAI Triangle (best): (35.16 km - 0.02 km) x 1.60 = 56.22", "final rounding"}) {
    EXPECT_NE(printed.find(text), std::string::npos) << text;
  }
  const auto footers = footer_problems(a, "xc-sim-fai.json");
  EXPECT_TRUE(footers.empty()) << lines(footers);
  const auto captions = uncaptioned(a);
  EXPECT_TRUE(captions.empty()) << lines(captions);
  EXPECT_EQ(report("pdf-xc-again", args).pdf_bytes, a.pdf_bytes) << "not the same bytes";
}

TEST_F(Pdf, EachPlatePageNamesOnlyItsOwnResultsSource) {
  const Written a = report("pdf-two", q((kData / "ski-gs-unsymmetric.json").string()) + " " +
                                          q((kData / "xc-sim-fai.json").string()));
  int plates = 0;
  for (const auto& page : a.pages) {
    const std::string text = test::one_line(page);
    if (text.find("Plate ") != 0) continue;
    ++plates;
    // Plates 1-4 are the ski result's, 5-9 the flight's.
    const bool ski = text.compare(0, 8, "Plate 1:") == 0 || text.compare(0, 8, "Plate 2:") == 0 ||
                     text.compare(0, 8, "Plate 3:") == 0 || text.compare(0, 8, "Plate 4:") == 0;
    EXPECT_EQ(text.find("ski-gs-unsymmetric.json") != std::string::npos, ski) << text.substr(0, 60);
    EXPECT_EQ(text.find("xc-sim-fai.json") != std::string::npos, !ski) << text.substr(0, 60);
  }
  EXPECT_EQ(plates, 9);
}

}  // namespace
