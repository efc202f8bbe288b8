// What a scorer checks beside the score (issue 12), end to end through `optiline xc` and
// `optiline report`: a report made from a saved score JSON equals the one made straight from the
// IGC file; a claim is drawn on the map and has its own verification box (claimed vs found);
// every detected flight is listed, the scored one marked; local time beside UTC from HFTZN;
// KML with a time-animated gx:Track and the scored route, GPX with the route as <rte> (both
// parsed with pugixml). Plate text is read through the draw data (render::TextRecorder).
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/plate.hpp"
#include "render/xc_plates.hpp"
#include "report/report_input.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kExamples = fs::path(OPTILINE_SOURCE_DIR) / "examples";

fs::path test_dir() {
  const fs::path d =
      fs::path(OPTILINE_TEST_OUT) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

/** Runs `optiline ARGS` with output to files in the test's folder; returns the exit code. */
int optiline(const std::string& args) {
  const fs::path d = test_dir();
  const std::string cmd = std::string(OPTILINE_BINARY) + " " + args + " > " +
                          (d / "stdout.txt").string() + " 2> " + (d / "stderr.txt").string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

json read_json(const fs::path& p) { return json::parse(slurp(p)); }

/** Texts the plate `id` of the saved score draws. */
std::vector<std::string> plate_texts(const fs::path& score_json, const std::string& id) {
  const auto entry = optiline::report::read_result(score_json.string());
  const auto& score = std::get<optiline::model::XcScore>(entry.result);
  for (const optiline::render::Plate& plate : optiline::render::xc_plates(score, "t-")) {
    if (plate.id != "t-" + id) continue;
    optiline::render::TextRecorder rec;
    const optiline::render::SurfacePtr surface = optiline::render::render_image(plate);
    std::vector<std::string> out;
    for (const auto& t : rec.texts()) out.push_back(t.text);
    return out;
  }
  ADD_FAILURE() << "no plate " << id;
  return {};
}

bool has(const std::vector<std::string>& texts, const std::string& needle) {
  return std::any_of(texts.begin(), texts.end(),
                     [&](const std::string& t) { return t.find(needle) != std::string::npos; });
}

std::size_t count(const std::string& s, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = s.find(needle); at != std::string::npos; at = s.find(needle, at + 1)) ++n;
  return n;
}

TEST(ReportPaths, ReportFromTheSavedJsonEqualsTheOneFromTheIgc) {
  const fs::path d = test_dir();
  const std::string igc = (kExamples / "sim-fai-triangle-seed7.igc").string();
  ASSERT_EQ(optiline("report " + igc + " -o " + (d / "from-igc").string() + " --no-timings"), 0);
  // The report scores with the search trace; so does the saved JSON here.
  ASSERT_EQ(optiline("xc " + igc + " --trace-search " + (d / "trace.json").string() + " -o " +
                     (d / "score.json").string()),
            0);
  ASSERT_EQ(optiline("report " + (d / "score.json").string() + " -o " + (d / "from-json").string() +
                     " --no-timings"),
            0);
  std::string a = slurp(d / "from-igc" / "report.html");
  std::string b = slurp(d / "from-json" / "report.html");
  ASSERT_FALSE(a.empty());
  // Only the provenance differs: what was read to make the report.
  auto cut = [](std::string& s, const std::string& from, const std::string& to) {
    const auto i = s.find(from);
    if (i == std::string::npos) return false;
    const auto j = s.find(to, i);
    if (j == std::string::npos) return false;
    s.erase(i, j - i);
    return true;
  };
  for (std::string* s : {&a, &b}) ASSERT_TRUE(cut(*s, "<p class=\"meta\">", "</p>"));
  if (a != b) {
    std::size_t k = 0;
    while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
    ADD_FAILURE() << "reports differ at byte " << k
                  << ":\nfrom IGC:  " << a.substr(k > 80 ? k - 80 : 0, 240)
                  << "\nfrom JSON: " << b.substr(k > 80 ? k - 80 : 0, 240);
  }
  // Every plate, byte for byte (same draw data, same PNG).
  std::size_t plates = 0;
  for (const auto& e : fs::directory_iterator(d / "from-igc" / "plates")) {
    if (e.path().extension() != ".png") continue;
    ++plates;
    EXPECT_EQ(slurp(e.path()), slurp(d / "from-json" / "plates" / e.path().filename()))
        << e.path().filename();
  }
  EXPECT_GE(plates, 4u);
}

TEST(ReportPaths, ClaimOnTheMapAndInTheVerificationBox) {
  const fs::path d = test_dir();
  const std::string igc = (kExamples / "sim-fai-triangle-seed7.igc").string();
  ASSERT_EQ(optiline("xc " + igc + " --track -o " + (d / "score.json").string()), 0);
  const json best = read_json(d / "score.json")["best"];
  ASSERT_TRUE(best["found"].get<bool>());
  // The pilot's claim: optiline's own best solution (it must verify), then a wrong score.
  for (const double off : {0.0, 5.0}) {
    json claim = {{"type", best["type"]}, {"score", best["score"].get<double>() + off}};
    for (const char* k : {"turnpoints", "closing", "endpoints"}) {
      if (!best.contains(k) || best[k].empty()) continue;
      for (const auto& p : best[k]) {
        claim[k].push_back({{"lat", p["lat"]}, {"lon", p["lon"]}, {"time_utc", p["time_utc"]}});
      }
    }
    std::ofstream(d / "claim.json") << claim.dump();
    const int rc = optiline("xc " + igc + " --track --claim " + (d / "claim.json").string() +
                            " -o " + (d / "claimed.json").string());
    EXPECT_EQ(rc, off == 0 ? 0 : 1);
    ASSERT_EQ(optiline("report " + (d / "claimed.json").string() + " -o " +
                       (d / "report").string() + " --no-timings"),
              0);
    const std::string html = slurp(d / "report" / "report.html");
    const std::string verdict = off == 0 ? "Claim VALID" : "Claim NOT VALID";
    EXPECT_EQ(count(html, verdict), 1u) << verdict;
    EXPECT_NE(html.find("claimed vs found"), std::string::npos);
    char claimed[64];
    std::snprintf(claimed, sizeof claimed, "claimed %.2f points, computed %.2f",
                  best["score"].get<double>() + off, best["score"].get<double>());
    EXPECT_NE(html.find(claimed), std::string::npos) << claimed;
    // The map draws the claim: its legend line and every claimed point by role.
    const auto texts = plate_texts(d / "claimed.json", "map");
    char legend[96];
    std::snprintf(legend, sizeof legend, "claim %.2f, computed %.2f: %s",
                  best["score"].get<double>() + off, best["score"].get<double>(),
                  off == 0 ? "valid" : "not valid");
    EXPECT_TRUE(has(texts, legend)) << legend;
    for (const char* role : {"claim TP1", "claim TP2", "claim TP3"}) {
      EXPECT_TRUE(has(texts, role)) << role;
    }
  }
  // Without a claim, none of it.
  ASSERT_EQ(optiline("report " + (d / "score.json").string() + " -o " + (d / "plain").string() +
                     " --no-timings"),
            0);
  EXPECT_EQ(slurp(d / "plain" / "report.html").find("Claim "), std::string::npos);
  EXPECT_FALSE(has(plate_texts(d / "score.json", "map"), "claim TP1"));
}

/** two-flights.igc with an HFTZN header `tz` after the A record (none when empty). */
fs::path two_flights(const std::string& tz) {
  std::string text =
      slurp(fs::path(OPTILINE_SOURCE_DIR) / "tests" / "xc_input" / "two-flights.igc");
  if (!tz.empty()) text.insert(text.find('\n') + 1, "HFTZNTIMEZONE:" + tz + "\r\n");
  const fs::path p = test_dir() / ("two-flights" + tz + ".igc");
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

TEST(ReportPaths, EveryFlightListedAndLocalTimeBesideUtc) {
  const fs::path d = test_dir();
  const fs::path igc = two_flights("+2.00");
  // The flights and times are looked at, not the proof: a node limit keeps it fast.
  ASSERT_EQ(optiline("xc " + igc.string() + " --track --max-nodes 2000 -o " +
                     (d / "score.json").string()),
            0);
  const json s = read_json(d / "score.json");
  ASSERT_EQ(s["flights"].size(), 2u);
  EXPECT_EQ(s["utc_offset_min"], 120);
  int scored = 0;
  for (const auto& f : s["flights"]) {
    scored += f["scored"].get<bool>();
    if (f["scored"].get<bool>()) {
      EXPECT_EQ(f["flight"], s["stats"]["flight"]);
    }
    EXPECT_GT(f["duration_s"].get<double>(), 0);
    EXPECT_LT(f["takeoff"]["igc_line"].get<long>(), f["landing"]["igc_line"].get<long>());
  }
  EXPECT_EQ(scored, 1);
  // UTC kept in the JSON.
  EXPECT_EQ(s["flights"][0]["takeoff"]["time_utc"].get<std::string>().back(), 'Z');
  EXPECT_LT(s["flights"][0]["landing"]["time_utc"].get<std::string>(),
            s["flights"][1]["takeoff"]["time_utc"].get<std::string>());
  ASSERT_EQ(optiline("report " + (d / "score.json").string() + " -o " + (d / "r").string() +
                     " --no-timings"),
            0);
  const std::string html = slurp(d / "r" / "report.html");
  EXPECT_NE(html.find("Flights detected"), std::string::npos);
  EXPECT_EQ(count(html, ">scored<"), 1u);
  EXPECT_EQ(count(html, ">not scored<"), 1u);
  // ... each with why it counts, as the score JSON says it.
  for (const auto& f : s["flights"]) {
    const std::string why = f["reason"].get<std::string>();
    EXPECT_EQ(why.find("a flight: "), 0u) << why;
    EXPECT_NE(html.find("<td>" + why + "</td>"), std::string::npos) << why;
  }
  // 2 h east of UTC: a take-off at hh:mm:ss UTC reads hh+2 local.
  const std::string t0 = s["stats"]["takeoff"]["time_utc"].get<std::string>().substr(11, 8);
  char local[16];
  std::snprintf(local, sizeof local, "%02d%s", (std::stoi(t0.substr(0, 2)) + 2) % 24,
                t0.substr(2).c_str());
  EXPECT_NE(html.find(t0 + " UTC (" + local + " local, UTC+2)"), std::string::npos) << local;
  EXPECT_TRUE(has(plate_texts(d / "score.json", "barogram"), "local time = UTC+2"));
  // No HFTZN: no local time anywhere.
  ASSERT_EQ(optiline("xc " + two_flights("").string() + " --track --max-nodes 2000 -o " +
                     (d / "utc.json").string()),
            0);
  EXPECT_TRUE(read_json(d / "utc.json")["utc_offset_min"].is_null());
  EXPECT_FALSE(has(plate_texts(d / "utc.json", "barogram"), "local time"));
}

TEST(ReportPaths, ALeanScoreRereadsItsIgcAndSaysSoWhenItIsGone) {
  // Written without --track, the score names its IGC file; the report draws that file's track
  // (ReportFromTheSavedJsonEqualsTheOneFromTheIgc) and, with the file gone, says so and stops.
  const fs::path d = test_dir();
  const fs::path igc = d / "gone.igc";
  fs::copy_file(kExamples / "sim-free-distance-seed5.igc", igc,
                fs::copy_options::overwrite_existing);
  ASSERT_EQ(optiline("xc " + igc.string() + " --best-only -o " + (d / "lean.json").string()), 0);
  EXPECT_TRUE(read_json(d / "lean.json")["track"]["lat"].empty());
  fs::remove(igc);
  EXPECT_EQ(optiline("report " + (d / "lean.json").string() + " -o " + (d / "r").string()), 2);
  const std::string err = slurp(d / "stderr.txt");
  EXPECT_NE(err.find("without --track"), std::string::npos) << err;
  EXPECT_NE(err.find("gone.igc"), std::string::npos) << err;
}

/** The scored route's points as the score JSON gives them, in flown order. */
std::vector<std::pair<double, double>> route_of(const json& best) {
  std::vector<std::pair<double, double>> r;
  auto add = [&](const json& p) { r.emplace_back(p["lat"].get<double>(), p["lon"].get<double>()); };
  if (best.contains("endpoints") && !best["endpoints"].empty()) add(best["endpoints"][0]);
  if (best.contains("closing") && !best["closing"].empty()) add(best["closing"][0]);
  for (const auto& p : best["turnpoints"]) add(p);
  if (best.contains("endpoints") && best["endpoints"].size() > 1) add(best["endpoints"][1]);
  if (best.contains("closing") && best["closing"].size() > 1) add(best["closing"][1]);
  return r;
}

TEST(ReportPaths, KmlTimeAnimatedTrackAndRouteGpxRte) {
  const fs::path d = test_dir();
  for (const char* name : {"sim-fai-triangle-seed7.igc", "sim-free-distance-seed5.igc"}) {
    SCOPED_TRACE(name);
    const std::string igc = (kExamples / name).string();
    ASSERT_EQ(optiline("xc " + igc + " --track -o " + (d / "s.json").string() + " --kml " +
                       (d / "f.kml").string() + " --gpx " + (d / "f.gpx").string()),
              0);
    const json s = read_json(d / "s.json");
    const auto route = route_of(s["best"]);
    ASSERT_GE(route.size(), 5u);
    const std::size_t n = s["track"]["lat"].size();

    pugi::xml_document kml;
    ASSERT_TRUE(kml.load_file((d / "f.kml").c_str()));
    const pugi::xpath_node track = kml.select_node("//*[local-name()='Track']");
    ASSERT_TRUE(track);
    EXPECT_EQ(std::string(track.node().name()), "gx:Track");
    std::vector<std::string> whens;
    std::vector<std::string> coords;
    for (pugi::xml_node c : track.node().children()) {
      if (std::string(c.name()) == "when") whens.push_back(c.text().get());
      if (std::string(c.name()) == "gx:coord") coords.push_back(c.text().get());
    }
    EXPECT_EQ(whens.size(), n);
    EXPECT_EQ(coords.size(), n);
    ASSERT_FALSE(whens.empty());
    EXPECT_EQ(whens.front(), s["stats"]["takeoff"]["time_utc"].get<std::string>());
    EXPECT_TRUE(std::is_sorted(whens.begin(), whens.end()));
    double lon = 0, lat = 0, alt = 0;
    ASSERT_EQ(std::sscanf(coords.back().c_str(), "%lf %lf %lf", &lon, &lat, &alt), 3);
    EXPECT_NEAR(lat, s["track"]["lat"][n - 1].get<double>(), 1e-6);
    EXPECT_NEAR(lon, s["track"]["lon"][n - 1].get<double>(), 1e-6);
    // The scored route: one LineString through the solution's points in flown order.
    const pugi::xpath_node rp = kml.select_node(
        "//*[local-name()='Placemark'][starts-with(*[local-name()='name'], "
        "'Scored route')]");
    ASSERT_TRUE(rp);
    std::istringstream cs(
        rp.node().select_node(".//*[local-name()='coordinates']").node().text().get());
    std::vector<std::pair<double, double>> kml_route;
    for (std::string tok; cs >> tok;) {
      double x = 0, y = 0, z = 0;
      ASSERT_EQ(std::sscanf(tok.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3);
      kml_route.emplace_back(y, x);
    }
    ASSERT_EQ(kml_route.size(), route.size());
    for (std::size_t i = 0; i < route.size(); ++i) {
      EXPECT_NEAR(kml_route[i].first, route[i].first, 1e-6) << i;
      EXPECT_NEAR(kml_route[i].second, route[i].second, 1e-6) << i;
    }

    pugi::xml_document gpx;
    ASSERT_TRUE(gpx.load_file((d / "f.gpx").c_str()));
    const pugi::xml_node root = gpx.child("gpx");
    // GPX 1.1 schema order: metadata, wpt*, rte*, trk*.
    std::vector<std::string> order;
    for (pugi::xml_node c : root.children()) {
      if (order.empty() || order.back() != c.name()) order.emplace_back(c.name());
    }
    EXPECT_EQ(order, (std::vector<std::string>{"metadata", "wpt", "rte", "trk"}));
    const pugi::xml_node rte = root.child("rte");
    std::vector<std::pair<double, double>> gpx_route;
    for (pugi::xml_node p : rte.children("rtept")) {
      gpx_route.emplace_back(p.attribute("lat").as_double(), p.attribute("lon").as_double());
      EXPECT_FALSE(std::string(p.child_value("time")).empty());
    }
    ASSERT_EQ(gpx_route.size(), route.size());
    for (std::size_t i = 0; i < route.size(); ++i) {
      EXPECT_NEAR(gpx_route[i].first, route[i].first, 1e-6) << i;
      EXPECT_NEAR(gpx_route[i].second, route[i].second, 1e-6) << i;
    }
    EXPECT_EQ(std::string(rte.child_value("type")), s["best"]["type"].get<std::string>());
  }
}

}  // namespace
