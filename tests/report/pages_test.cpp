// Every kind of page optiline writes, as a reader's browser shows it at 360, 390, 768 and 1280 px
// (one Chromium launch per page, page_probe.hpp): the demo, a coach's report of ten runs by three
// athletes, a flight alone, several results, the batch index and the diff gallery. Each must not
// scroll sideways, keep every table inside its box (whole on a desktop, else scrolling in a box
// of its own), log nothing to the console, decode every image, link only to what exists, and
// list every section in its contents. The probe is shown to catch a too-wide table planted in
// the runs report. Pages are written by build/optiline as a user would, once per build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"
#include "report/page_probe.hpp"
#include "report/printed_text.hpp"

namespace fs = std::filesystem;
using namespace optiline;
using optiline::test::q;

namespace {

const std::string kBin = OPTILINE_BINARY;
const fs::path kOut = fs::path(OPTILINE_TEST_OUT);
const fs::path kSource = fs::path(OPTILINE_SOURCE_DIR);
const fs::path kData = kSource / "tests/render/data";

/** `dir`, written by `command` (which writes into it) unless it is newer than the binary and
 *  this test. A command that fails fails the test with its output. */
fs::path made(const fs::path& dir, const std::string& command) {
  std::error_code ec;
  const fs::path stamp = dir / ".made";
  const auto built =
      std::max(fs::last_write_time(kBin, ec), fs::last_write_time("/proc/self/exe", ec));
  if (fs::exists(stamp) && fs::last_write_time(stamp, ec) > built) return dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = test::run(command);
  EXPECT_TRUE(r.rc == 0 || r.rc == 1) << command << "\n" << r.out;
  core::write_file_atomic(stamp, "");
  return dir;
}

/** A report of `inputs` (saved results) in `kOut/name`. */
fs::path report_of(const std::string& name, const std::vector<std::string>& inputs) {
  std::string args;
  for (const auto& i : inputs) args += " " + q((kData / i).string());
  const fs::path dir = kOut / name;
  return made(dir, "SOURCE_DATE_EPOCH=86400 " + q(kBin) + " report" + args + " --no-timings -o " +
                       q(dir.string()));
}

/** Ten simulated runs of three athletes on the realistic course (seeded: the same files every
 *  time), one with a missed gate and one with a slow sector, and the coach's report of them. */
fs::path runs_report() {
  const fs::path dir = kOut / "runs";
  const fs::path course = kSource / "examples/gs-unsymmetric-realistic.json";
  std::string cmd = "set -e; cd " + q(dir.string()) + "; ";
  std::string runs;
  const char* athletes[] = {"Ada", "Ben", "Cleo"};
  for (int i = 1; i <= 10; ++i) {
    const std::string file = "r" + std::to_string(i) + ".gpx";
    cmd += q(kBin) + " simulate-run " + q(course.string()) + " --seed " + std::to_string(i) +
           " --error 0.8 --athlete " + athletes[(i - 1) % 3] + " --name 'run " +
           std::to_string((i - 1) / 3 + 1) + "'" + (i == 4 ? " --miss-gate 5" : "") +
           (i == 7 ? " --slow-sector 3 --slow-s 0.5" : "") + (i % 2 ? " --rate 5" : "") + " -o " +
           file + "; ";
    runs += " --run " + file;
  }
  cmd += "SOURCE_DATE_EPOCH=86400 " + q(kBin) + " report " + q(course.string()) + runs +
         " --compare 'Ada · run 1,Ben · run 1' --no-timings --pdf -o report >/dev/null";
  made(dir, "(" + cmd + ")");
  return dir / "report";
}

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

/** Whether one of `problems` starts with `start` and ends with `end`. */
bool has(const std::vector<std::string>& problems, const std::string& start,
         const std::string& end = "") {
  for (const auto& p : problems) {
    if (p.rfind(start, 0) == 0 && p.size() >= start.size() + end.size() &&
        p.compare(p.size() - end.size(), end.size(), end) == 0)
      return true;
  }
  return false;
}

class Pages : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string missing = test::browser_missing();
    if (missing.empty()) return;
    if (test::browser_required()) FAIL() << missing << " missing; OPTILINE_REQUIRE_BROWSER=1";
    GTEST_SKIP() << "not installed: " << missing;
  }
  /** Probes `html` and expects it to hold at every width. */
  static test::PageProbe expect_holds(const fs::path& html, const std::string& tag,
                                      bool contents = true) {
    const auto c = test::probe_page(html, kOut / "probes", tag);
    const auto problems = test::page_problems(c, contents);
    EXPECT_TRUE(problems.empty()) << html << ":" << lines(problems);
    return c;
  }
};

TEST_F(Pages, TheDemoHolds) {
  const fs::path dir = kOut / "demo";
  made(dir, q(kBin) + " demo --date 2026-12-12 --no-timings -o " + q(dir.string()));
  const auto c = expect_holds(dir / "report.html", "demo");
  EXPECT_GE(c.widths.at(360).images, 13);
}

TEST_F(Pages, AReportOfTenRunsByThreeAthletesHolds) {
  const auto c = expect_holds(runs_report() / "report.html", "runs");
  EXPECT_GE(c.widths.at(360).tables, 2 + 2 + 2 * 10)
      << "the ranking, the runs per athlete, the head to head and each run's gate and sector "
         "tables";
  // The runs per athlete: Ada skied runs 1, 4, 7 and 10, Ben and Cleo three each.
  const std::string html = core::read_file(runs_report() / "report.html", 256u << 20);
  for (const char* row :
       {"<tr><td>Ada</td><td class=\"n\">4</td>", "<tr><td>Ben</td><td class=\"n\">3</td>",
        "<tr><td>Cleo</td><td class=\"n\">3</td>"}) {
    EXPECT_NE(html.find(row), std::string::npos) << row;
  }
  EXPECT_NE(html.find("Head to head: B Ben · run 1 against A Ada · run 1"), std::string::npos);
}

TEST_F(Pages, AFlightAloneHolds) {
  expect_holds(report_of("xc", {"xc-sim-fai.json"}) / "report.html", "xc");
}

TEST_F(Pages, SeveralResultsHold) {
  expect_holds(
      report_of("several", {"ski-gs-unsymmetric.json", "xc-sim-fai.json", "ski-infeasible.json"}) /
          "report.html",
      "several");
}

TEST_F(Pages, TheBatchIndexHolds) {
  const fs::path dir = kOut / "batch";
  const fs::path ex = kSource / "examples";
  // Two flights, each with its report, and a file that is no flight (a failed row).
  made(dir, "printf 'not an igc file\\n' > " + q((kOut / "bad-flight.igc").string()) + "; " +
                q(kBin) + " batch xc " + q((ex / "sim-fai-triangle-seed7.igc").string()) + " " +
                q((ex / "sim-free-distance-seed5.igc").string()) + " " +
                q((kOut / "bad-flight.igc").string()) + " --reports --no-timings --jobs 2 -o " +
                q(dir.string()) + " 2>&1");
  const auto c = expect_holds(dir / "index.html", "batch", false);
  EXPECT_GE(c.widths.at(360).links, 2) << "each scored flight links to its report or score";
}

TEST_F(Pages, TheDiffGalleryHolds) {
  // The plates of one ski result against those of another: every plate differs.
  const fs::path a = report_of("diff-a", {"ski-gs-unsymmetric.json"});
  const fs::path b = report_of("diff-b", {"ski-infeasible.json"});
  const fs::path dir = kOut / "gallery";
  made(dir, q(kBin) + " diff " + q(a.string()) + " " + q(b.string()) + " -o " + q(dir.string()) +
                " >/dev/null");
  const auto c = expect_holds(dir / "index.html", "gallery", false);
  EXPECT_GE(c.widths.at(360).images, 3);
}

TEST_F(Pages, TheProbeCatchesAWideTablePlantedInTheRunsReport) {
  std::string html = core::read_file(runs_report() / "report.html", 256u << 20);
  // Outside any scroll box: just after the runs section's heading.
  const auto heading = html.find("-runs\">Athletes' runs against the optimal line</h3>");
  ASSERT_NE(heading, std::string::npos);
  const auto table = html.find("</h3>", heading) + 5;
  html.insert(table,
              "<table id=\"planted\"><tr><td style=\"min-width:1500px\">planted</td></tr></table>"
              "<a href=\"plates/no-such-plate.svg\">x</a><h3>Planted heading</h3>"
              "<img alt=\"planted\" src=\"data:image/png;base64,AAAAAAAA\">"
              "<script>console.error('planted error');</script>");
  const fs::path planted = runs_report() / "planted.html";
  core::write_file_atomic(planted, html);
  const auto c = test::probe_page(planted, kOut / "probes", "planted");
  const auto problems = test::page_problems(c, true);
  for (int w : test::probe_widths()) {
    const std::string at = std::to_string(w) + " px: ";
    EXPECT_TRUE(has(problems, at + "the page is ")) << lines(problems);
    EXPECT_TRUE(has(problems, at + "table \"planted\" #planted: ", "not in a scroll box"));
    EXPECT_TRUE(has(problems, at + "link to a missing file ", "no-such-plate.svg"));
    EXPECT_TRUE(has(problems, at + "not in the contents: Planted heading"));
    EXPECT_TRUE(has(problems, at + "broken image planted "));
  }
  const bool logged = std::any_of(problems.begin(), problems.end(), [](const std::string& p) {
    return p.rfind("console: ", 0) == 0 && p.find("planted error") != std::string::npos;
  });
  EXPECT_TRUE(logged) << lines(problems);
}

/** A printed page rasterised in grey: width, height, one byte per pixel. */
struct Raster {
  int width = 0, height = 0;
  std::string pixels;
};

/** Reads a binary PGM (P5, 8 bit) as pdftoppm -gray writes it. */
Raster read_pgm(const fs::path& file) {
  const std::string bytes = core::read_file(file, 64u << 20);
  std::istringstream in(bytes);
  std::string magic;
  int maxval = 0;
  Raster r;
  in >> magic >> r.width >> r.height >> maxval;
  in.get();
  r.pixels = bytes.substr(static_cast<std::size_t>(in.tellg()));
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(r.pixels.size(), static_cast<std::size_t>(r.width) * r.height) << file;
  return r;
}

/** A page as printed: its text (pdftotext -layout) and its raster. */
struct PrintedPage {
  std::string text;
  Raster raster;
};

/** Prints `html` with Chromium (its own margins and paper, no header or footer lines), then
 *  reads each page's text and rasterises it at 30 dpi. */
std::vector<PrintedPage> print(const fs::path& html, const std::string& tag) {
  const fs::path dir = kOut / ("print-" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path pdf = dir / "printed.pdf";
  const auto r = test::run("timeout 120 " + q(test::chromium()) +
                           test::chromium_flags((dir / "profile").string()) +
                           " --no-pdf-header-footer --print-to-pdf=" + q(pdf.string()) + " " +
                           q("file://" + fs::absolute(html).string()));
  fs::remove_all(dir / "profile");
  EXPECT_TRUE(fs::exists(pdf)) << r.out;
  EXPECT_EQ(
      test::run("pdftotext -layout " + q(pdf.string()) + " " + q((dir / "text").string()) +
                " && pdftoppm -r 30 -gray " + q(pdf.string()) + " " + q((dir / "page").string()))
          .rc,
      0);
  std::vector<fs::path> rasters;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".pgm") rasters.push_back(e.path());
  }
  std::sort(rasters.begin(), rasters.end());  // page-01.pgm, page-02.pgm, ...
  const std::string text = core::read_file(dir / "text", 64u << 20);
  std::vector<PrintedPage> pages;
  std::size_t from = 0;
  for (const auto& file : rasters) {
    const auto ff = text.find('\f', from);
    pages.push_back({text.substr(from, ff == std::string::npos ? std::string::npos : ff - from),
                     read_pgm(file)});
    from = ff == std::string::npos ? text.size() : ff + 1;
  }
  EXPECT_GE(pages.size(), 2u);
  return pages;
}

/** Pages with ink within 4 mm of the paper's left or right edge: the page's own margins are
 *  12 mm, so there a column ran off the page and was cut. */
std::vector<std::string> cut_pages(const std::vector<PrintedPage>& pages) {
  std::vector<std::string> out;
  const int band = 5;  // px at 30 dpi: 4.2 mm
  for (std::size_t p = 0; p < pages.size(); ++p) {
    const Raster& r = pages[p].raster;
    for (int y = 0; y < r.height; ++y) {
      bool ink = false;
      for (int x = 0; x < r.width && !ink; ++x) {
        if (x >= band && x < r.width - band) continue;
        ink = static_cast<unsigned char>(r.pixels[static_cast<std::size_t>(y) * r.width + x]) < 160;
      }
      if (ink) {
        out.push_back("page " + std::to_string(p + 1) + ": ink at the paper's edge, row " +
                      std::to_string(y));
        break;
      }
    }
  }
  return out;
}

/** Pages where a row matching `row` comes before any header matching `head` on that page: a
 *  table split over pages that did not repeat its header. */
std::vector<std::string> headless_pages(const std::vector<PrintedPage>& pages,
                                        const std::regex& row, const std::regex& head) {
  std::vector<std::string> out;
  for (std::size_t p = 0; p < pages.size(); ++p) {
    std::istringstream in(pages[p].text);
    bool headed = false;
    for (std::string line; std::getline(in, line);) {
      if (std::regex_search(line, head)) headed = true;
      if (std::regex_search(line, row) && !headed) {
        out.push_back("page " + std::to_string(p + 1) + ": " + line);
        break;
      }
    }
  }
  return out;
}

/** Words of the page's table cells that print fewer times than the cells hold them. */
std::vector<std::string> unprinted_cell_words(const fs::path& html,
                                              const std::vector<PrintedPage>& pages) {
  std::string printed;
  for (const auto& p : pages) printed += " " + p.text;
  return test::unprinted_cell_words(core::read_file(html, 256u << 20), printed);
}

std::size_t count(const std::vector<PrintedPage>& pages, const std::string& needle) {
  std::size_t n = 0;
  for (const auto& p : pages) {
    for (auto at = p.text.find(needle); at != std::string::npos; at = p.text.find(needle, at + 1)) {
      ++n;
    }
  }
  return n;
}

class Print : public Pages {
 protected:
  void SetUp() override {
    const std::string missing = test::browser_missing({"pdftotext", "pdftoppm"});
    if (missing.empty()) return;
    if (test::browser_required()) FAIL() << missing << " missing; OPTILINE_REQUIRE_BROWSER=1";
    GTEST_SKIP() << "not installed: " << missing;
  }
};

TEST_F(Print, TheRunsReportPrintsEveryColumnAndRepeatsSplitTablesHeaders) {
  const fs::path html = runs_report() / "report.html";
  const auto pages = print(html, "runs");
  EXPECT_TRUE(cut_pages(pages).empty()) << lines(cut_pages(pages));
  const auto unprinted = unprinted_cell_words(html, pages);
  EXPECT_TRUE(unprinted.empty()) << lines(unprinted);
  // The ranking's last column, on every run's row.
  EXPECT_EQ(count(pages, " Hz"), 10u);
  // The runs per athlete and the head to head print too.
  EXPECT_GE(count(pages, "Runs per athlete"), 1u);
  EXPECT_GE(count(pages, "Head to head: B Ben · run 1 against A Ada · run 1"), 1u);
  // Each run's gate table (a row: "G3   7.12   7.30 ...") and sector table ("G2–G3   1.54 ...").
  const auto gate_rows = headless_pages(pages, std::regex(R"(^\s*G\d+( missed)?\s+\d+\.\d\d\s)"),
                                        std::regex(R"(^\s*gate(\s|$))"));
  EXPECT_TRUE(gate_rows.empty()) << lines(gate_rows);
  const auto sector_rows =
      headless_pages(pages, std::regex(R"(^\s*(start|G\d+)–(G\d+|finish)?\s+\d+\.\d\d\s)"),
                     std::regex(R"(^\s*sector(\s|$))"));
  EXPECT_TRUE(sector_rows.empty()) << lines(sector_rows);
  const auto ranking_rows = headless_pages(pages, std::regex(R"(^\s*\d+\s+\d+\.\d\d\s+[+-]\d)"),
                                           std::regex(R"(^\s*rank(\s|$))"));
  EXPECT_TRUE(ranking_rows.empty()) << lines(ranking_rows);
}

TEST_F(Print, AFlightPrintsEveryVerificationBoxOpenAndEveryIgcLine) {
  const fs::path html = report_of("xc", {"xc-sim-fai.json"}) / "report.html";
  const auto pages = print(html, "xc");
  EXPECT_TRUE(cut_pages(pages).empty()) << lines(cut_pages(pages));
  const auto unprinted = unprinted_cell_words(html, pages);
  EXPECT_TRUE(unprinted.empty()) << lines(unprinted);
  // Five found solutions, each box ends with its final rounding; closed, only its title prints.
  EXPECT_EQ(count(pages, "final rounding"), 5u);
  EXPECT_GE(count(pages, "IGC line"), 1u);
  for (const char* line : {"257", "1273", "5202", "9800", "10511"}) {
    EXPECT_GE(count(pages, line), 1u) << "IGC line " << line;
  }
}

}  // namespace
