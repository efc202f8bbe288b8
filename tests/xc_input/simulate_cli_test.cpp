/** `optiline simulate-flight` and the map exports through the executable: the documented commands
 *  remake the committed examples, bad options exit 2, and `xc --geojson/--kml/--gpx` on a
 *  simulated flight writes files that parse back. */
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.hpp"
#include "xc_input/xml_check.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kOut = fs::path(OPTILINE_TEST_OUT);
const fs::path kExamples = fs::path(OPTILINE_SOURCE_DIR) / "examples";

int run(const std::string& args) {
  const std::string cmd = std::string("\"") + OPTILINE_BINARY + "\" " + args + " 2>\"" +
                          (kOut / "stderr.txt").string() + "\"";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) { return optiline::core::read_file(p, 64 << 20); }

}  // namespace

TEST(SimulateCli, DocumentedCommandRemakesTheExample) {
  fs::create_directories(kOut);
  const fs::path out = kOut / "fai7.igc";
  ASSERT_EQ(run("simulate-flight --course fai --seed 7 -o \"" + out.string() + "\""), 0);
  EXPECT_TRUE(slurp(out) == slurp(kExamples / "sim-fai-triangle-seed7.igc"));
  EXPECT_NE(slurp(kOut / "stderr.txt").find("7665 fixes"), std::string::npos);
}

TEST(SimulateCli, BadOptionsExitTwo) {
  fs::create_directories(kOut);
  EXPECT_EQ(run("simulate-flight --course square -o \"" + (kOut / "x.igc").string() + "\""), 2);
  const std::string course = slurp(kOut / "stderr.txt");
  EXPECT_NE(course.find("expected fai, flat, oar or free"), std::string::npos) << course;
  EXPECT_NE(course.find("--course"), std::string::npos) << course;
  EXPECT_EQ(run("simulate-flight --defects glitch -q -o \"" + (kOut / "x.igc").string() + "\""), 2);
  EXPECT_EQ(run("simulate-flight --wind-mps 20 -q -o \"" + (kOut / "x.igc").string() + "\""), 2);
  // The simulator names the setting ("wind speed"); the CLI puts its flag in the message.
  const std::string wind = slurp(kOut / "stderr.txt");
  EXPECT_NE(wind.find("--wind-mps"), std::string::npos) << wind;
  EXPECT_EQ(wind.find("wind speed"), std::string::npos) << wind;
  EXPECT_FALSE(fs::exists(kOut / "x.igc"));
}

TEST(SimulateCli, ExportsOfAScoredFlightParseBack) {
  fs::create_directories(kOut);
  const fs::path igc = kOut / "free5.igc";
  ASSERT_EQ(run("simulate-flight --course free --seed 5 -q --pilot \"A <b>&amp;</b>\" -o \"" +
                igc.string() + "\""),
            0);
  const fs::path gj = kOut / "f.geojson", kml = kOut / "f.kml", gpx = kOut / "f.gpx";
  ASSERT_EQ(
      run("xc \"" + igc.string() + "\" -o \"" + (kOut / "score.json").string() + "\" --geojson \"" +
          gj.string() + "\" --kml \"" + kml.string() + "\" --gpx \"" + gpx.string() + "\""),
      0);
  const auto j = nlohmann::json::parse(slurp(gj));
  EXPECT_EQ(j["type"], "FeatureCollection");
  EXPECT_EQ(j["features"][0]["properties"]["pilot"], "A <b>&amp;</b>");
  int tps = 0;
  for (const auto& f : j["features"]) tps += f["properties"]["kind"] == "turnpoint";
  EXPECT_GE(tps, 1);
  const auto k = optiline::test::check_xml(slurp(kml));
  EXPECT_EQ(k.error, "");
  EXPECT_EQ(k.root, "kml");
  const auto g = optiline::test::check_xml(slurp(gpx));
  EXPECT_EQ(g.error, "");
  EXPECT_GT(g.elements.at("trkpt"), 4000);
}
