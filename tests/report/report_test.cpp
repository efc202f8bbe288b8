// The HTML writer: escaping of every input string, determinism, dates from SOURCE_DATE_EPOCH or
// a flag (never the clock), input classification, template override, base64.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "render/plate.hpp"
#include "report/html_report.hpp"
#include "report/report_input.hpp"
#include "report/text_table.hpp"

namespace fs = std::filesystem;
using namespace optiline;

namespace {

const fs::path kData = fs::path(OPTILINE_SOURCE_DIR) / "tests/render/data";
const fs::path kOut = fs::path(OPTILINE_TEST_OUT);

report::ReportEntry entry(const std::string& name) {
  return report::read_result((kData / (name + ".json")).string());
}

std::string read(const fs::path& p) { return core::read_file(p, 256u << 20); }

std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = s.find(needle); pos != std::string::npos; pos = s.find(needle, pos + 1)) ++n;
  return n;
}

// Every signed figure of the report (HTML tables, PDF, plates' tables) has one sign rule: "+"
// unless it prints negative, so a loss that rounds to zero reads "+0.00" whichever side of zero
// it lies (it read "0.00" in the splits and "+0.00" in the runs tables).
TEST(ReportCells, SignedFiguresHaveOneSignRule) {
  EXPECT_EQ(report::signed_num(-0.001, 2), "+0.00");
  EXPECT_EQ(report::signed_num(0.004, 2), "+0.00");
  EXPECT_EQ(report::signed_num(0, 2), "+0.00");
  EXPECT_EQ(report::signed_num(-0.006, 2), "-0.01");
  EXPECT_EQ(report::signed_num(1.25, 1), "+1.2");  // round half to even, as printf does
  EXPECT_EQ(report::signed_num(std::nan(""), 2), "n/a");
  EXPECT_EQ(report::num(-0.001, 2), "0.00");
  EXPECT_EQ(report::num(INFINITY, 1), "n/a");
}

TEST(Base64, Rfc4648TestVectors) {
  EXPECT_EQ(report::base64(""), "");
  EXPECT_EQ(report::base64("f"), "Zg==");
  EXPECT_EQ(report::base64("fo"), "Zm8=");
  EXPECT_EQ(report::base64("foo"), "Zm9v");
  EXPECT_EQ(report::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(report::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(report::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(report::base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(ReportDate, FromFlagOrSourceDateEpochNeverTheClock) {
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(report::report_date(""), "");
  EXPECT_EQ(report::report_date("race day 3"), "race day 3");
  ::setenv("SOURCE_DATE_EPOCH", "0", 1);
  EXPECT_EQ(report::report_date(""), "1970-01-01 00:00 UTC");
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  EXPECT_EQ(report::report_date(""), "2023-11-14 22:13 UTC");
  EXPECT_EQ(report::report_date("flag wins"), "flag wins");
  ::setenv("SOURCE_DATE_EPOCH", "yesterday", 1);
  EXPECT_THROW(report::report_date(""), core::InputError);
  ::unsetenv("SOURCE_DATE_EPOCH");
}

TEST(ReportInput, ClassifiesByFormatField) {
  EXPECT_EQ(report::classify_input(read(kData / "ski-gs-unsymmetric.json"), "a"),
            report::InputKind::kSkiResult);
  EXPECT_EQ(report::classify_input(read(kData / "xc-sim-fai.json"), "b"),
            report::InputKind::kXcScore);
  EXPECT_EQ(report::classify_input(R"({"format": "optiline-course/1"})", "c"),
            report::InputKind::kCourse);
  EXPECT_EQ(report::classify_input("AXXX001\r\nHFDTE160722\r\n", "d.igc"), report::InputKind::kIgc);
  EXPECT_THROW(report::classify_input(R"({"format": "something/9"})", "e"), core::InputError);
  EXPECT_THROW(report::classify_input(R"({"name": 1})", "f"), core::InputError);
}

TEST(ReportInput, BadJsonNamesFileAndLine) {
  try {
    report::parse_result("{\n\"format\": \"optiline-ski-result/1\",\n oops\n}", "bad.json");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.where(), "bad.json:3") << e.what();
  }
  try {
    report::parse_result(R"({"format": "optiline-ski-result/1", "time_s": "fast"})", "t.json");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos);
  }
  EXPECT_THROW(report::parse_result(R"({"format": "optiline-course/1"})", "c.json"),
               core::InputError);
}

TEST(ReportInput, AKindThatIsNoneOfItsNamesIsRefused) {
  // Every model enum reads strictly: nlohmann's own enum macro would read a mistyped name as the
  // enum's first value (a "dominated" status as "optimal", a "through" gate as "left").
  struct Case {
    std::string file, from, to, expected;
  };
  const std::vector<Case> cases = {
      {"xc-sim-fai.json", R"("status": "optimal")", R"("status": "optimall")",
       R"(XcStatus "optimall" is none of optimal, limit, none, dominated, claim)"},
      {"xc-sim-fai.json", R"("kind": "triangle")", R"("kind": "triangel")", "XcFlightKind"},
      {"ski-gs-unsymmetric.json", R"("pass": "left")", R"("pass": 3)", "SkiGatePass 3"},
      {"ski-gs-unsymmetric.json", R"("kind": "gate")", R"("kind": "door")", "SkiRowKind"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    std::string text = read(kData / c.file);
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos);
    EXPECT_NO_THROW(report::parse_result(text, c.file));  // the edit, not the data, fails
    text.replace(at, c.from.size(), c.to);
    try {
      report::parse_result(text, c.file);
      ADD_FAILURE() << "read";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(HtmlReport, WritesOneSelfContainedFileAndEveryPlate) {
  const fs::path dir = kOut / "full";
  fs::remove_all(dir);
  report::ReportOptions o;
  o.date = "2026-12-12";
  o.progress = false;
  const auto stats = report::write_report(
      {entry("ski-gs-unsymmetric"), entry("xc-sim-fai"), entry("ski-infeasible")}, dir, o);
  EXPECT_EQ(stats.plates, 4 + 5 + 3);
  const std::string html = read(dir / "report.html");
  // Vector plates inline as SVG (sharp on high-density screens), the 3-D plates as PNG.
  EXPECT_EQ(count(html, "<img src=\"data:image/svg+xml;base64,"), 9u);
  EXPECT_EQ(count(html, "<img src=\"data:image/png;base64,"), 3u);
  EXPECT_EQ(count(html, "<style>"), 1u);
  EXPECT_EQ(html.find("<link"), std::string::npos) << "no external stylesheet";
  EXPECT_EQ(html.find("http://"), std::string::npos) << "nothing fetched from the network";
  for (const char* id : {"1-ski-course", "1-ski-speed", "1-ski-convergence", "1-ski-slope-3d",
                         "2-xc-map", "2-xc-tree", "2-xc-triangles", "2-xc-barogram",
                         "2-xc-track-3d", "3-ski-course", "3-ski-speed", "3-ski-slope-3d"}) {
    EXPECT_TRUE(fs::exists(dir / "plates" / (std::string(id) + ".png"))) << id;
    EXPECT_TRUE(fs::exists(dir / "plates" / (std::string(id) + ".svg"))) << id;
    EXPECT_NE(html.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  }
  // Summary first: the best score and fastest time come before the first table.
  const auto summary = html.find("class=\"summary\"");
  ASSERT_NE(summary, std::string::npos);
  EXPECT_LT(summary, html.find("<table"));
  EXPECT_LT(html.find("10.55 s"), html.find("<table"));  // the ski fixture's time
  EXPECT_LT(html.find("56.22"), html.find("<table"));    // the XC best score
  EXPECT_NE(html.find("no feasible line"), std::string::npos);
  EXPECT_NE(html.find("generated 2026-12-12"), std::string::npos);
  // Recorded timings only: compute_ms and solver_ms exactly as in the inputs.
  const auto ski_entry = entry("ski-gs-unsymmetric");
  const auto& ski = std::get<model::SkiResult>(ski_entry.result);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f ms", ski.compute_ms);
  EXPECT_NE(html.find(buf), std::string::npos) << buf;
  // Tables: splits, legs, turnpoints, rule set and its source, backend, diagnostics.
  for (const char* heading : {"Gate splits", "Legs of the best solution", "Turnpoints and times",
                              "Rule set", "Backend", "Diagnostics", "Mesh convergence"}) {
    EXPECT_NE(html.find(heading), std::string::npos) << heading;
  }
  const auto xc_entry = entry("xc-sim-fai");
  EXPECT_NE(html.find(std::get<model::XcScore>(xc_entry.result).rules.source), std::string::npos);
  // The title says what the report is about; the header says where the results came from.
  EXPECT_NE(html.find("<title>3 results: Ski line: Unsymmetric giant slalom, 10.55 s · XC flight: "
                      "Demo Pilot, 2022-07-16, 56.22 points (Closed FAI Triangle) · …</title>"),
            std::string::npos);
  EXPECT_NE(html.find("drawn from the saved result JSON only"), std::string::npos);
  // A contents list with an anchor for every section, and the words of the issue.
  EXPECT_NE(html.find("<nav class=\"toc\""), std::string::npos);
  EXPECT_NE(html.find("href=\"#r2-diagnostics\""), std::string::npos);
  EXPECT_NE(html.find("id=\"r2-diagnostics\""), std::string::npos);
  EXPECT_EQ(html.find("no elimination"), std::string::npos) << "the paper's term, not a coach's";
  EXPECT_NE(html.find("ideal line ignoring turn losses: a lower bound, not skiable"),
            std::string::npos);
  EXPECT_NE(html.find("speed falls to zero before the finish line at y"), std::string::npos);
}

/** Every file under `dir` (relative path -> bytes). */
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read(e.path());
  }
  return files;
}

TEST(HtmlReport, SameInputSameBytesInEveryFileWhateverTheThreadCount) {
  // Cairo numbers SVG surfaces process-wide, so a second report in the same process, or plates
  // finishing in another order on more threads, used to shift every id="surfaceN".
  const std::vector<report::ReportEntry> in = {entry("xc-sim-fai"), entry("ski-gs-unsymmetric")};
  std::map<std::string, std::string> first;
  for (unsigned threads : {1u, 3u, 1u}) {
    report::ReportOptions o;
    o.progress = false;
    o.threads = threads;
    const fs::path dir = kOut / ("det-" + std::to_string(threads));
    fs::remove_all(dir);
    report::write_report(in, dir, o);
    const auto files = files_under(dir);
    if (first.empty()) {
      first = files;
      EXPECT_EQ(files.size(), 1u + 2 * 9) << "report.html and 9 plates as PNG and SVG";
      continue;
    }
    ASSERT_EQ(files.size(), first.size());
    for (const auto& [name, bytes] : files) {
      EXPECT_TRUE(bytes == first[name]) << name << " differs with " << threads << " threads";
    }
  }
}

TEST(PlateSvg, RenumbersCairoSurfaceIdsInOrderOfFirstUse) {
  const std::string in =
      "<g id=\"surface345\"><use xlink:href=\"#image12\"/><image id=\"image12\"/>"
      "<g id=\"surface17\" clip-path=\"url(#clip3)\"/><use xlink:href=\"#surface345\"/>"
      "<symbol id=\"glyph0-7\"/>surface99</g>";
  EXPECT_EQ(render::renumber_svg_ids(in),
            "<g id=\"surface1\"><use xlink:href=\"#image1\"/><image id=\"image1\"/>"
            "<g id=\"surface2\" clip-path=\"url(#clip3)\"/><use xlink:href=\"#surface1\"/>"
            "<symbol id=\"glyph0-7\"/>surface99</g>");
}

TEST(PdfReport, VectorPagesWithFixedDatesAndTheSameBytesEachTime) {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  report::ReportOptions o;
  o.progress = false;
  o.pdf = true;
  const std::vector<report::ReportEntry> in = {entry("ski-gs-unsymmetric"), entry("xc-sim-fai")};
  const auto stats = report::write_report(in, kOut / "pdf-a", o);
  report::write_report(in, kOut / "pdf-b", o);
  ::unsetenv("SOURCE_DATE_EPOCH");
  ASSERT_EQ(stats.pdf, kOut / "pdf-a/report.pdf");
  const std::string a = read(kOut / "pdf-a/report.pdf"), b = read(kOut / "pdf-b/report.pdf");
  EXPECT_EQ(a.rfind("%PDF-", 0), 0u);
  EXPECT_TRUE(a == b) << "PDF bytes differ between two runs";
  // The date comes from SOURCE_DATE_EPOCH (2023-11-14 22:13:20 UTC), never the clock.
  EXPECT_NE(a.find("/CreationDate (20231114221320"), std::string::npos);
  // Four pages of the results' tables (the flight's five verification boxes take two), then
  // one page per plate (4 ski + 5 XC).
  std::size_t pages = 0;
  for (auto p = a.find("/Type /Page"); p != std::string::npos; p = a.find("/Type /Page", p + 1)) {
    if (a.compare(p, 12, "/Type /Pages") != 0) ++pages;
  }
  EXPECT_EQ(pages, 4u + 9u);
  // Vector plates: the 2-D plates add no images; only the two 3-D plates are pictures (each
  // an image and its soft mask).
  EXPECT_EQ(count(a, "/Subtype /Image"), 4u);
  EXPECT_FALSE(fs::exists(kOut / "det-1/report.pdf")) << "no PDF unless asked for";
}

TEST(HtmlReport, HeaderSaysWhichResultsWereMadeForTheReport) {
  auto xc = entry("xc-sim-fai");
  xc.origin = report::EntryOrigin::kScoredIgc;
  report::ReportOptions o;
  o.progress = false;
  report::write_report({xc, entry("ski-infeasible")}, kOut / "origin", o);
  const std::string html = read(kOut / "origin/report.html");
  EXPECT_EQ(html.find("saved result JSON only"), std::string::npos);
  EXPECT_NE(html.find("1 IGC file(s) scored for this report, 1 saved result(s) read"),
            std::string::npos);
}

TEST(HtmlReport, RepeatedDiagnosticsAreGroupedWithTheirTrueCount) {
  auto xc = entry("xc-sim-fai");
  auto& s = std::get<model::XcScore>(xc.result);
  s.diagnostics.clear();
  for (int i = 0; i < 20; ++i)
    s.diagnostics.push_back({100 + i, model::XcSeverity::kWarning, "fix out of order"});
  s.diagnostics.push_back({7, model::XcSeverity::kInfo, "unknown record L"});
  s.diagnostics.push_back({9, model::XcSeverity::kInfo, "unknown record L"});
  report::ReportOptions o;
  o.progress = false;
  report::write_report({xc}, kOut / "diag", o);
  const std::string html = read(kOut / "diag/report.html");
  EXPECT_NE(html.find("22 parser and scorer message(s), 2 kind(s)"), std::string::npos);
  EXPECT_EQ(count(html, "fix out of order"), 1u);
  EXPECT_NE(html.find("<td class=\"n\">20</td><td class=\"lines\">100, 101, 102"),
            std::string::npos);
  EXPECT_NE(html.find("(8 more)"), std::string::npos) << "12 lines shown, 8 more counted";
  EXPECT_NE(html.find("<td class=\"n\">2</td><td class=\"lines\">7, 9</td>"), std::string::npos);
}

TEST(HtmlReport, EveryInputStringIsEscaped) {
  auto xc = entry("xc-sim-fai");
  auto& s = std::get<model::XcScore>(xc.result);
  s.pilot = "<script>alert('pilot')</script>";
  s.glider = "Wing \"X\" & <b>bold</b>";
  s.rules.source = "<a href=javascript:alert(1)>rules</a>";
  s.diagnostics.push_back({7, model::XcSeverity::kWarning, "<img src=x onerror=alert(2)>"});
  s.best.name = "<i>Best</i>";
  auto ski = entry("ski-gs-unsymmetric");
  auto& r = std::get<model::SkiResult>(ski.result);
  r.course.name = "</title><script>alert(3)</script>";
  r.backend.device = "<svg onload=alert(4)>";
  report::ReportOptions o;
  o.progress = false;
  o.title = "Title <u>x</u>";
  o.date = "<script>alert(5)</script>";
  report::write_report({xc, ski}, kOut / "escape", o);
  const std::string html = read(kOut / "escape/report.html");
  // The only script element is the report's own image check.
  EXPECT_EQ(count(html, "<script"), 1u);
  for (const char* raw : {"<script>alert", "<img src=x", "<svg onload", "<a href=javascript",
                          "<b>bold</b>", "<i>Best</i>", "<u>x</u>", "</title><script>"}) {
    EXPECT_EQ(html.find(raw), std::string::npos) << raw;
  }
  EXPECT_NE(html.find("&lt;script&gt;alert(&apos;pilot&apos;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("Wing &quot;X&quot; &amp; &lt;b&gt;bold&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(2)&gt;"), std::string::npos);
}

TEST(HtmlReport, TemplatesCanComeFromADirectory) {
  const fs::path tdir = kOut / "templates";
  fs::create_directories(tdir);
  core::write_file_atomic(
      tdir / "report.mustache",
      "<html><style>{{{css}}}</style>{{#sections}}[{{index}}]{{#ski}}{{> ski_section}}{{/ski}}"
      "{{#figures}}<img src=\"{{src}}\">{{/figures}}{{/sections}}</html>");
  core::write_file_atomic(tdir / "report.css", "body{color:red}");
  core::write_file_atomic(tdir / "ski_section.mustache", "SKI {{name}}");
  core::write_file_atomic(tdir / "xc_section.mustache", "XC {{pilot}}");
  report::ReportOptions o;
  o.progress = false;
  o.template_dir = tdir.string();
  report::write_report({entry("ski-infeasible")}, kOut / "custom", o);
  const std::string html = read(kOut / "custom/report.html");
  EXPECT_EQ(html.rfind("<html><style>body{color:red}</style>[1]SKI Unsymmetric giant slalom", 0),
            0u)
      << html.substr(0, 200);
  EXPECT_EQ(count(html, "<img src=\"data:image/svg+xml;base64,"), 2u);
  EXPECT_EQ(count(html, "<img src=\"data:image/png;base64,"), 1u);
  o.template_dir = (kOut / "no-such-dir").string();
  EXPECT_THROW(report::write_report({entry("ski-infeasible")}, kOut / "custom2", o),
               core::InputError);
}

TEST(HtmlReport, UnwritableFolderIsAnOutputError) {
  core::write_file_atomic(kOut / "a-file", "x");
  report::ReportOptions o;
  o.progress = false;
  EXPECT_THROW(report::write_report({entry("ski-infeasible")}, kOut / "a-file" / "sub", o),
               core::OutputError);
}

}  // namespace
