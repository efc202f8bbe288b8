// `optiline xc` end to end on a generated IGC flight: the score JSON's fields, the compact line
// for the peer harness, the search trace, limits and the exit code of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "independent_scorer.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::test::CliRun;

/** A 4-second-interval IGC flight: a ~25 km triangle from 45N 6E, closing near the start. */
std::string triangle_igc() {
  std::ostringstream o;
  o << "AXXX001\r\nHFDTEDATE:160722,01\r\nHFPLTPILOTINCHARGE:Test Pilot\r\n";
  const double vx[] = {0, 9, 4, 0.2}, vy[] = {0, 2, 8, 0.1};  // km east / north
  const int n = 900;
  for (int i = 0; i < n; ++i) {
    const double u = 3.0 * i / (n - 1);
    const int k = std::min(2, static_cast<int>(u));
    const double f = u - k;
    const double x = vx[k] + (vx[k + 1] - vx[k]) * f + 0.05 * std::sin(i * 0.7);
    const double y = vy[k] + (vy[k + 1] - vy[k]) * f + 0.05 * std::cos(i * 0.7);
    const double lat = 45.0 + y / 111.2, lon = 6.0 + x / (111.2 * std::cos(45.0 * M_PI / 180));
    const int t = 11 * 3600 + 4 * i;
    const int lat_mmm = static_cast<int>(std::lround((lat - 45) * 60 * 1000));
    const int lon_mmm = static_cast<int>(std::lround((lon - 6) * 60 * 1000));
    char b[80];
    std::snprintf(b, sizeof b, "B%02d%02d%02d45%05dN006%05dEA%05d%05d\r\n", t / 3600, t / 60 % 60,
                  t % 60, lat_mmm, lon_mmm, 1500 + i % 300, 1520 + i % 300);
    o << b;
  }
  return o.str();
}

// Each test has its own folder: ctest runs the tests of this file in parallel processes.
fs::path test_dir() {
  return fs::path(OPTILINE_TEST_OUT) /
         ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

/** optiline xc with `args` (shell words), run with the test's folder for its output files. */
CliRun run(const std::string& args) { return optiline::test::run_cli(test_dir(), "xc " + args); }

class XcCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_dir();
    fs::create_directories(dir_);
    igc_ = (dir_ / "triangle.igc").string();
    std::ofstream(igc_, std::ios::binary) << triangle_igc();
  }
  fs::path dir_;
  std::string igc_;
};

TEST_F(XcCli, WritesTheScoreJson) {
  const std::string out = (dir_ / "score.json").string();
  ASSERT_EQ(run(igc_ + " --rules XContest --track -o " + out).rc, 0);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  // Without --track the score is lean: the same but for the track and the solver's time.
  const std::string lean_out = (dir_ / "lean.json").string();
  ASSERT_EQ(run(igc_ + " --rules XContest -o " + lean_out).rc, 0);
  std::ifstream lean_in(lean_out);
  nlohmann::json lean = nlohmann::json::parse(lean_in);
  EXPECT_TRUE(lean["track"]["lat"].empty());
  nlohmann::json full = j;
  for (nlohmann::json* x : {&lean, &full}) x->erase("solver_ms"), x->erase("track");
  EXPECT_EQ(lean, full);
  EXPECT_EQ(j["format"], "optiline-xc-score/1");
  EXPECT_EQ(j["rules"]["name"], "xcontest");
  EXPECT_EQ(j["rules"]["earth_model"], "sphere");
  EXPECT_FALSE(j["rules"]["source"].get<std::string>().empty());
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["solutions"].size(), 5u);
  const auto& best = j["best"];
  EXPECT_TRUE(best["found"].get<bool>());
  EXPECT_GT(best["score"].get<double>(), 20);
  EXPECT_GE(j["upper_bound"].get<double>(), best["score"].get<double>());
  EXPECT_EQ(best["turnpoints"].size(), 3u);
  EXPECT_EQ(best["closing"].size(), 2u);
  double pct = 0;
  for (const auto& l : best["legs"]) pct += l["percent"].get<double>();
  EXPECT_NEAR(pct, 100, 0.05);
  const auto& tp = best["turnpoints"][0];
  EXPECT_GT(tp["igc_line"].get<int>(), 3);
  EXPECT_EQ(tp["time_utc"].get<std::string>().substr(0, 11), "2022-07-16T");
  EXPECT_EQ(j["track"]["lat"].size(), j["stats"]["fixes"].get<std::size_t>());
  EXPECT_TRUE(j["search"].is_null());  // only with --trace-search

  // Two-sided against the independent re-scorer: every solution re-scores to exactly its score,
  // and the best is the exhaustive optimum over the track's fixes (900 fixes: the search, not
  // the 110-point seeding, has to find it).
  using namespace optiline::xc;
  const indep::Rules ir = indep::read_rules("xcontest");
  std::vector<std::string> codes;
  for (const auto& sol : j["solutions"]) {
    codes.push_back(sol["type"]);
    const auto ms = sol.get<optiline::model::XcSolution>();
    if (!ms.found) continue;
    const indep::Result r = indep::rescore(ir, ms);
    EXPECT_TRUE(r.valid) << ms.type << ": " << r.why;
    EXPECT_NEAR(r.score, ms.score, 1e-9) << ms.type;
  }
  std::vector<indep::Pos> track;
  for (std::size_t i = 0; i < j["track"]["lat"].size(); ++i) {
    track.push_back({indep::truncate_deg(ir, j["track"]["lat"][i].get<double>()),
                     indep::truncate_deg(ir, j["track"]["lon"][i].get<double>())});
  }
  const std::vector<double> want = indep::exhaustive_best(ir, codes, track);
  EXPECT_NEAR(best["score"].get<double>(), *std::max_element(want.begin(), want.end()), 1e-9);
}

TEST_F(XcCli, CompactLineForThePeerHarness) {
  const CliRun r = run(igc_ + " --rules fai --compact");
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["optimal"].get<bool>());
  EXPECT_TRUE(j["best"].contains("type"));
  EXPECT_TRUE(j["best"].contains("distance_km"));
  EXPECT_TRUE(j.contains("ms"));
  // FAI rounds the score to 0.1
  const double s = j["best"]["score"].get<double>();
  EXPECT_NEAR(s * 10, std::round(s * 10), 1e-9);
}

TEST_F(XcCli, TraceSearchAndLimits) {
  const std::string trace = (dir_ / "trace.json").string();
  const CliRun r =
      run(igc_ + " --rules ffvl --trace-search " + trace + " --max-nodes 2 --all-types");
  ASSERT_EQ(r.rc, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["search"].is_object());
  EXPECT_GE(j["search"]["tree_levels"].size(), 5u);
  EXPECT_EQ(j["search"]["tree_levels"][0].size(), 1u);
  EXPECT_LE(j["search"]["nodes"].size(), 2000u);
  EXPECT_LE(j["nodes"].get<int>(), 2);
  // two nodes cannot prove every type of a 900-fix flight: the status says so, with a bound
  EXPECT_EQ(j["status"], "limit");
  EXPECT_GT(j["upper_bound"].get<double>(), j["best"]["score"].get<double>());
  EXPECT_GT(j["best"]["score"].get<double>(), 0);
  std::ifstream in(trace);
  const nlohmann::json t = nlohmann::json::parse(in);
  EXPECT_EQ(t["tree_levels"].size(), j["search"]["tree_levels"].size());
}

TEST_F(XcCli, MaxTimeAndMaxMemoryStopWithALimitFromTheCommandLine) {
  // The embedded free-distance example under FFVL with every type proven: about 500 000 nodes,
  // whose queue outgrows 1 MiB.
  const std::string igc =
      std::string(OPTILINE_SOURCE_DIR) + "/examples/sim-free-distance-seed5.igc";
  const optiline::xc::indep::Rules ir = optiline::xc::indep::read_rules("ffvl");
  // unlimited, every type proven: the reference
  const CliRun full = run(igc + " --rules ffvl --all-types");
  ASSERT_EQ(full.rc, 0);
  const nlohmann::json f = nlohmann::json::parse(full.out);
  ASSERT_EQ(f["status"], "optimal");
  for (const char* limit : {"--max-time 0.000001", "--max-memory 1"}) {
    SCOPED_TRACE(limit);
    const CliRun r = run(igc + " --rules ffvl --all-types " + limit);
    ASSERT_EQ(r.rc, 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "limit");
    EXPECT_LT(j["nodes"].get<double>(), f["nodes"].get<double>());
    // the bound is a true bound and the best so far no better than the optimum, and valid
    EXPECT_GE(j["upper_bound"].get<double>() + 1e-9, f["best"]["score"].get<double>());
    EXPECT_LE(j["best"]["score"].get<double>(), f["best"]["score"].get<double>() + 1e-9);
    const auto best = j["best"].get<optiline::model::XcSolution>();
    if (best.found) {
      const optiline::xc::indep::Result again = optiline::xc::indep::rescore(ir, best);
      EXPECT_TRUE(again.valid) << again.why;
      EXPECT_NEAR(again.score, best.score, 1e-9);
    }
  }
}

TEST_F(XcCli, BadInputIsExitCode2) {
  EXPECT_EQ(run(igc_ + " --rules nosuch").rc, 2);
  const std::string bad = (dir_ / "bad-rules.json").string();
  std::ofstream(bad) << R"({"format": "optiline-xc-rules/1", "name": "x"})";
  EXPECT_EQ(run(igc_ + " --rules " + bad).rc, 2);
  std::ifstream err(dir_ / "stderr.txt");
  std::stringstream ss;
  ss << err.rdbuf();
  EXPECT_NE(ss.str().find("bad-rules.json#/"), std::string::npos) << ss.str();
  EXPECT_EQ(run((dir_ / "missing.igc").string()).rc, 2);
  EXPECT_EQ(run(igc_ + " --flight 7").rc, 2);
}

// The engine names what an option means; the command line names the flag that set it.
TEST_F(XcCli, OptionErrorsNameTheFlag) {
  const auto stderr_text = [&] {
    std::ifstream err(dir_ / "stderr.txt");
    std::stringstream ss;
    ss << err.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(run(igc_ + " --flight 7").rc, 2);
  EXPECT_NE(stderr_text().find("--flight: flight 7 does not exist (" + igc_ + " has 1 flights)"),
            std::string::npos)
      << stderr_text();
  EXPECT_EQ(stderr_text().find("flight number"), std::string::npos) << stderr_text();
  EXPECT_EQ(run(igc_ + " --rules nosuch").rc, 2);
  EXPECT_NE(stderr_text().find("--rules: unknown rule set \"nosuch\""), std::string::npos)
      << stderr_text();
}

TEST_F(XcCli, ClaimExitCodesAndSection) {
  const std::string out = (dir_ / "score.json").string();
  ASSERT_EQ(run(igc_ + " -o " + out).rc, 0);
  nlohmann::json score;
  std::ifstream(out) >> score;
  // A claim made from the best solution of the score JSON (the solution's shape plus a score).
  nlohmann::json claim = score["best"];
  const std::string claim_file = (dir_ / "claim.json").string();
  std::ofstream(claim_file) << claim.dump();
  const std::string verified = (dir_ / "verified.json").string();
  ASSERT_EQ(run(igc_ + " --claim " + claim_file + " -o " + verified).rc, 0);
  nlohmann::json v;
  std::ifstream(verified) >> v;
  ASSERT_TRUE(v["claim"].is_object());
  EXPECT_TRUE(v["claim"]["valid"].get<bool>());
  EXPECT_DOUBLE_EQ(v["claim"]["computed_score"].get<double>(),
                   score["best"]["score"].get<double>());
  EXPECT_GE(v["claim"]["checks"].size(), 4u);
  // With -o the verdict is still printed (the exit code alone says nothing to a person).
  const CliRun printed = run(igc_ + " --claim " + claim_file + " -o " + verified);
  EXPECT_EQ(printed.out.find("claim    VALID: "), 0u) << printed.out;
  EXPECT_NE(printed.out.find("computed from the matched fixes"), std::string::npos) << printed.out;
  // A wrong claimed score: exit 1, the JSON still written and saying why.
  claim["score"] = claim["score"].get<double>() + 0.02;
  std::ofstream(claim_file) << claim.dump();
  const CliRun wrong = run(igc_ + " --claim " + claim_file + " -o " + verified);
  ASSERT_EQ(wrong.rc, 1);
  EXPECT_EQ(wrong.out.find("claim    NOT VALID: "), 0u) << wrong.out;
  std::ifstream(verified) >> v;
  EXPECT_FALSE(v["claim"]["valid"].get<bool>());
  // A bad claim file: exit 2, no output file.
  std::ofstream(claim_file) << R"({"type": "fai_triangle", "score": "many"})";
  const std::string none = (dir_ / "none.json").string();
  EXPECT_EQ(run(igc_ + " --claim " + claim_file + " -o " + none).rc, 2);
  EXPECT_FALSE(fs::exists(none));
}

TEST_F(XcCli, SummaryAndExplainShowTheDeduction) {
  const CliRun r = run(igc_ + " --summary --explain");
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(r.out.find('{'), std::string::npos);  // no JSON on stdout
  const std::string out = (dir_ / "score.json").string();
  ASSERT_EQ(run(igc_ + " -o " + out).rc, 0);
  nlohmann::json j;
  std::ifstream(out) >> j;
  const auto& b = j["best"];
  // Additive fields: perimeter - deducted = scored distance; the score is its product.
  EXPECT_NEAR(b["perimeter_km"].get<double>(), b["distance_km"].get<double>(), 1e-9);
  EXPECT_NEAR(b["perimeter_km"].get<double>() - b["deducted_km"].get<double>(),
              b["scored_distance_km"].get<double>(), 1e-9);
  EXPECT_GT(b["deducted_km"].get<double>(), 0);
  EXPECT_NEAR(
      std::round(b["scored_distance_km"].get<double>() * b["multiplier"].get<double>() * 100) / 100,
      b["score"].get<double>(), 1e-9);
  char formula[128];
  std::snprintf(formula, sizeof formula, "(%.2f km - %.2f km) x %.2f = %.2f",
                b["perimeter_km"].get<double>(), b["deducted_km"].get<double>(),
                b["multiplier"].get<double>(), b["score"].get<double>());
  EXPECT_NE(r.out.find(std::string("score    ") + formula), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("deduction: gap rounded to 0.01 km and deducted"), std::string::npos);
  EXPECT_NE(r.out.find("closing gap: "), std::string::npos);
}

TEST_F(XcCli, FormulaWithTheDeductionInKmlGpxAndReport) {
  const std::string out = (dir_ / "score.json").string(), kml = (dir_ / "f.kml").string(),
                    gpx = (dir_ / "f.gpx").string();
  ASSERT_EQ(run(igc_ + " -o " + out + " --kml " + kml + " --gpx " + gpx).rc, 0);
  nlohmann::json j;
  std::ifstream(out) >> j;
  const auto& b = j["best"];
  ASSERT_GT(b["deducted_km"].get<double>(), 0);  // a gap-deducted flight
  char formula[128];
  std::snprintf(formula, sizeof formula, "(%.2f km - %.2f km) x %.2f = %.2f",
                b["perimeter_km"].get<double>(), b["deducted_km"].get<double>(),
                b["multiplier"].get<double>(), b["score"].get<double>());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_NE(slurp(kml).find(formula), std::string::npos) << formula;
  EXPECT_NE(slurp(gpx).find(formula), std::string::npos) << formula;
  // The report made from the saved JSON: summary, lead and verification box.
  const fs::path rep = dir_ / "report";
  const std::string cmd = std::string(OPTILINE_BINARY) + " report " + out + " -o " + rep.string() +
                          " --no-timings > " + (dir_ / "report.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0);
  const std::string html = slurp(rep / "report.html");
  std::size_t count = 0;
  for (auto at = html.find(formula); at != std::string::npos; at = html.find(formula, at + 1)) {
    ++count;
  }
  EXPECT_GE(count, 3u) << "summary card, lead and verification box";
  EXPECT_NE(html.find("gap rounded to 0.01 km and deducted"), std::string::npos);
  EXPECT_EQ(html.find(" km × "), std::string::npos);  // no formula without its deduction
}

}  // namespace

// The summary names what matters: take-off at the site the file names, landing, duration,
// maximum altitude and climb, each leg with its times, duration, speed and share, the route's
// average speed, and the first warnings by line, not only counted.
TEST_F(XcCli, SummaryNamesPlacesTimesLegsAndWarnings) {
  std::string text = triangle_igc();
  text.insert(text.find("\r\n") + 2, "HFSITSITE:Col de la Forclaz\r\nHFTZNUTCOFFSET:  8.00h\r\n");
  // Fixes 600-899 written before fixes 0-599: a segment out of order, reordered and named.
  const std::size_t first_b = text.find("\r\nB") + 2;
  std::size_t cut = first_b;
  for (int k = 0; k < 600; ++k) cut = text.find("\r\n", cut) + 2;
  text = text.substr(0, first_b) + text.substr(cut) + text.substr(first_b, cut - first_b);
  std::ofstream(igc_, std::ios::binary) << text;
  const CliRun r = run(igc_ + " --summary");
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::size_t takeoff = r.out.find("take-off ");
  ASSERT_NE(takeoff, std::string::npos) << r.out;
  const std::string line = r.out.substr(takeoff, r.out.find('\n', takeoff) - takeoff);
  EXPECT_NE(line.find(" local, UTC+8), Col de la Forclaz, 45.0"), std::string::npos) << line;
  // The site is the take-off's: the landing is given by its coordinates only.
  const std::size_t landing = r.out.find("landing  ");
  ASSERT_NE(landing, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(landing, r.out.find('\n', landing) - landing).find("Forclaz"),
            std::string::npos);
  EXPECT_NE(r.out.find("duration 0:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", maximum altitude "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" m/s, track "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("legs     1. "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" km/h, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("km/h average over the route"), std::string::npos) << r.out;
  // The reordering is a named warning with the moved lines (after five header lines and the 300
  // B records written first, lines 306-905 hold fixes 0-599).
  const std::size_t named = r.out.find("warning(s), the first:\n");
  ASSERT_NE(named, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 306: the file holds 2 segments written out of time order (fixes on "
                       "lines 306-905",
                       named),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("Glider"), std::string::npos);
}

namespace {

/** Two flights, a fix every 2 s: 15 min circling on the spot (the longer, the default), then a
 *  5 min straight glide of 4.5 km (the better score), each between still minutes. */
std::string long_circle_then_far_glide() {
  std::ostringstream o;
  o << "AXXX001\r\nHFDTEDATE:160722,01\r\n";
  double x = 0, y = 0, alt = 1500;
  int t = 10 * 3600;
  auto fix = [&] {
    const double lat = 45.0 + y / 111195.0,
                 lon = 6.0 + x / (111195.0 * std::cos(45.0 * M_PI / 180));
    const int lat_mmm = static_cast<int>(std::lround((lat - 45) * 60 * 1000));
    const int lon_mmm = static_cast<int>(std::lround((lon - 6) * 60 * 1000));
    char b[80];
    std::snprintf(b, sizeof b, "B%02d%02d%02d45%05dN006%05dEA%05d%05d\r\n", t / 3600, t / 60 % 60,
                  t % 60, lat_mmm, lon_mmm, static_cast<int>(alt), static_cast<int>(alt));
    o << b;
    t += 2;
  };
  auto still = [&](int s) {
    for (int k = 0; k < s; k += 2) fix();
  };
  still(120);
  for (int k = 0; k < 900; k += 2) {  // one turn every 30 s at 8 m/s, climbing 1 m/s
    fix();
    x += 16 * std::cos(2 * M_PI * k / 30);
    y += 16 * std::sin(2 * M_PI * k / 30);
    alt += 2;
  }
  still(120);
  for (int k = 0; k < 300; k += 2) {  // east at 15 m/s, sinking 1 m/s
    fix();
    x += 30;
    alt -= 2;
  }
  still(120);
  return o.str();
}

}  // namespace

// --flight best scores every flight and keeps the best. The longer flight (the default) circles
// on the spot; the shorter one glides 4.5 km: --flight best is flight 2, its score, and it says
// so; the default is flight 1.
TEST_F(XcCli, FlightBestKeepsTheBestScoringFlight) {
  const std::string two = (dir_ / "two.igc").string();
  std::ofstream(two, std::ios::binary) << long_circle_then_far_glide();
  auto score_of = [&](const std::string& flight) {
    const std::string out = (dir_ / ("flight-" + flight + ".json")).string();
    EXPECT_EQ(run(two + (flight.empty() ? "" : " --flight " + flight) + " -o " + out).rc, 0);
    nlohmann::json j;
    std::ifstream(out) >> j;
    return j;
  };
  const nlohmann::json deflt = score_of(""), one = score_of("1"), second = score_of("2"),
                       best = score_of("best");
  ASSERT_EQ(deflt["flights"].size(), 2u);
  EXPECT_EQ(deflt["stats"]["flight"].get<int>(), 1);  // the longest
  const double s1 = one["best"]["score"].get<double>(), s2 = second["best"]["score"].get<double>();
  ASSERT_GT(s2, s1 + 1);
  EXPECT_EQ(best["best"]["score"].get<double>(), s2);
  EXPECT_EQ(best["stats"]["flight"].get<int>(), 2);
  EXPECT_EQ(run(two + " --flight worst").rc, 2);
  std::ifstream err(dir_ / "stderr.txt");
  std::stringstream ss;
  ss << err.rdbuf();
  EXPECT_NE(ss.str().find("expected a flight number (1, 2, ...) or best"), std::string::npos)
      << ss.str();
}
