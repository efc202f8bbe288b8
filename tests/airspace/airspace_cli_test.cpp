// `optiline xc|report|batch xc --airspace` as a user runs them: the score JSON's airspace fields
// against an independent count on the scored track (geodesic distance from the corpus circles'
// centres, written here as literals), the summary lines, and exit 2 with file:line and no output
// file for a malformed OpenAir file.
#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using optiline::test::batch_flight_score;
using optiline::test::out_dir;
using optiline::test::run_optiline;
using optiline::test::slurp;

const std::string kSrc = OPTILINE_SOURCE_DIR;
const std::string kData = kSrc + "/tests/airspace/data/";
const std::string kIgc = kSrc + "/examples/sim-fai-triangle-seed7.igc";

struct Count {
  std::int64_t inside = 0, entries = 0;
  double deepest = -1e300;
};

/** Fixes of the score's track within `r_m` of the corpus centre, and between `floor_m` (GNSS)
 *  and `ceiling_m` (pressure altitude). */
Count count_inside(const nlohmann::json& track, double r_m, double floor_m, double ceiling_m) {
  const double clat = 45 + 59.020 / 60, clon = 7 + 29.141 / 60;
  Count c;
  bool prev = false;
  for (std::size_t i = 0; i < track["lat"].size(); ++i) {
    double s = 0;
    GeographicLib::Geodesic::WGS84().Inverse(clat, clon, track["lat"][i].get<double>(),
                                             track["lon"][i].get<double>(), s);
    const double gnss = track["alt_m"][i].get<double>();
    const double pressure = track["pressure_alt_m"][i].get<double>();
    const bool in = s < r_m && gnss > floor_m && pressure < ceiling_m;
    if (in) {
      ++c.inside;
      c.entries += !prev;
      c.deepest = std::max(c.deepest, std::min(gnss - floor_m, ceiling_m - pressure));
    }
    prev = in;
  }
  return c;
}

TEST(AirspaceCli, ScoreJsonListsTheViolationsAnIndependentCountFinds) {
  const fs::path d = out_dir("json");
  const std::string out = (d / "score.json").string();
  ASSERT_EQ(run_optiline({"xc", kIgc, "--track", "--airspace", kData + "fai-seed7-crossing.txt",
                          "--airspace", kData + "plain.txt", "-o", out},
                         d / "log.txt"),
            0)
      << slurp(d / "log.txt");
  const auto j = nlohmann::json::parse(slurp(out));
  const auto& a = j["airspace"];
  ASSERT_EQ(a["files"].size(), 2u);
  EXPECT_EQ(a["airspaces_read"], 9);
  EXPECT_EQ(a["shapes"].size(), 3u);  // the high one is met horizontally, not entered
  ASSERT_EQ(a["violations"].size(), 2u);
  EXPECT_TRUE(a["skipped"].empty());
  const Count wide = count_inside(j["track"], 1852, -1e9, 1e9);
  const Count ctr = count_inside(j["track"], 926, 1500, 10000 * 0.3048);
  ASSERT_GT(ctr.inside, 0);
  for (const auto& v : a["violations"]) {
    const bool danger = v["name"] == "SEED7 DANGER GND-UNL";
    const Count& c = danger ? wide : ctr;
    SCOPED_TRACE(v.dump());
    EXPECT_EQ(v["fixes_inside"].get<std::int64_t>(), c.inside);
    EXPECT_EQ(v["entries"].get<std::int64_t>(), c.entries);
    if (danger) {
      EXPECT_TRUE(v["max_vertical_inside_m"].is_null());
      EXPECT_EQ(v["class"], "Q (DANGER)");
      EXPECT_EQ(v["floor"], "GND");
      EXPECT_EQ(v["ceiling"], "UNL");
    } else {
      EXPECT_EQ(v["name"], "SEED7 CTR 1500M-FL100");
      EXPECT_EQ(v["floor"], "1500m AMSL");
      EXPECT_NEAR(v["max_vertical_inside_m"].get<double>(), c.deepest, 0.051);
    }
    EXPECT_EQ(v["enter_utc"].get<std::string>().substr(0, 11), "2022-07-16T");
  }
}

TEST(AirspaceCli, SummaryNamesEachViolation) {
  const fs::path d = out_dir("summary");
  ASSERT_EQ(run_optiline({"xc", kIgc, "--summary", "--airspace", kData + "fai-seed7-crossing.txt",
                          "--airspace-classes", "ctr"},
                         d / "log.txt"),
            0);
  const std::string log = slurp(d / "log.txt");
  EXPECT_NE(log.find("airspace 4 read, 1 violated, 0 skipped"), std::string::npos) << log;
  EXPECT_NE(log.find("VIOLATION SEED7 CTR 1500M-FL100 [D (CTR), 1500m AMSL - FL100]"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("SEED7 DANGER"), std::string::npos) << log;
  // The flight after --airspace is the flight (one value per flag).
  ASSERT_EQ(run_optiline({"xc", "--airspace", kData + "fai-seed7-crossing.txt", kIgc, "--summary"},
                         d / "all.txt"),
            0)
      << slurp(d / "all.txt");
  const std::string all = slurp(d / "all.txt");
  EXPECT_NE(all.find("airspace 4 read, 2 violated, 0 skipped"), std::string::npos) << all;
  EXPECT_EQ(all.find("SEED7 HIGH"), std::string::npos) << all;
}

TEST(AirspaceCli, MalformedFileExitsTwoWithItsLineAndWritesNothing) {
  for (const char* bad : {"bad-limit.txt", "bad-db.txt"}) {
    const fs::path d = out_dir(std::string("bad-") + bad);
    const std::string out = (d / "score.json").string();
    EXPECT_EQ(
        run_optiline({"xc", kIgc, "--airspace", kData + "bad/" + bad, "-o", out}, d / "log.txt"),
        2);
    const std::string log = slurp(d / "log.txt");
    EXPECT_NE(log.find(std::string(bad) + (bad[4] == 'l' ? ":5:" : ":6:")), std::string::npos)
        << log;
    EXPECT_FALSE(fs::exists(out));
  }
  const fs::path d = out_dir("classes-alone");
  EXPECT_EQ(run_optiline({"xc", kIgc, "--airspace-classes", "R"}, d / "log.txt"), 2);
  EXPECT_NE(slurp(d / "log.txt").find("--airspace-classes"), std::string::npos);
}

TEST(AirspaceCli, ReportAndBatchCarryTheCheck) {
  const fs::path d = out_dir("report");
  const std::string air = kData + "fai-seed7-crossing.txt";
  ASSERT_EQ(
      run_optiline({"report", kIgc, "--airspace", air, "-o", (d / "r").string()}, d / "log.txt"), 0)
      << slurp(d / "log.txt");
  const std::string html = slurp(d / "r" / "report.html");
  EXPECT_NE(html.find(">Airspace</h3>"), std::string::npos);
  EXPECT_NE(html.find("<td>SEED7 CTR 1500M-FL100</td>"), std::string::npos);
  EXPECT_NE(html.find("Checked against 4 airspaces of"), std::string::npos);
  // Without --airspace the section is not there at all.
  ASSERT_EQ(run_optiline({"report", kIgc, "-o", (d / "plain").string()}, d / "log2.txt"), 0);
  EXPECT_EQ(slurp(d / "plain" / "report.html").find(">Airspace</h3>"), std::string::npos);
  ASSERT_EQ(run_optiline({"batch", "xc", kIgc, "--airspace", air, "-o", (d / "b").string()},
                         d / "log3.txt"),
            0)
      << slurp(d / "log3.txt");
  const std::string score = batch_flight_score(d / "b");
  ASSERT_FALSE(score.empty());
  const auto j = nlohmann::json::parse(score);
  EXPECT_EQ(j["airspace"]["violations"].size(), 2u);
}

}  // namespace
