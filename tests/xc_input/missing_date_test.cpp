// A file without HFDTE (src/xc/README.md §Altitude outliers): a diagnostic says so, and the formats
// that need a date-time (GeoJSON coordTimes, KML TimeSpan) get none rather than a time-only string.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "export/geo_export.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

using exports::to_geojson;
using exports::to_kml;

std::string igc(bool with_date) {
  std::string o = "AXXX001\r\n";
  if (with_date) o += "HFDTE030619\r\n";
  for (int i = 0; i < 400; ++i) {
    const int t = 11 * 3600 + 2 * i;
    char b[80];
    std::snprintf(b, sizeof b, "B%02d%02d%02d4600%03dN00700%03dEA%05d%05d\r\n", t / 3600,
                  t / 60 % 60, t % 60, (i * 7) % 1000, (i * 13) % 1000, 1500 + i, 1500 + i);
    o += b;
  }
  return o;
}

TEST(MissingDate, DiagnosedAndNoTimeOnlyDateTimes) {
  const RuleSet rules = load_rules("xcontest");
  for (bool dated : {true, false}) {
    const IgcFile f = parse_igc(igc(dated), "d.igc");
    bool diagnosed = false;
    for (const auto& d : f.diagnostics)
      diagnosed |= d.message.find("no HFDTE") != std::string::npos;
    EXPECT_EQ(diagnosed, !dated);
    const model::XcScore s = score_flight(f, rules);
    const auto g = nlohmann::json::parse(to_geojson(s));
    const auto& props = g["features"][0]["properties"];
    EXPECT_EQ(props.contains("coordTimes"), dated);
    if (dated) {
      EXPECT_EQ(props["coordTimes"][0], "2019-06-03T11:00:00Z");
    }
    // Turnpoint times: a date-time with a date, else named as a UTC time of day.
    std::size_t points = 0;
    for (const auto& feature : g["features"]) {
      if (feature["geometry"]["type"] != "Point") continue;
      ++points;
      const auto& p = feature["properties"];
      EXPECT_EQ(p.contains("time"), dated);
      EXPECT_EQ(p.contains("time_of_day_utc"), !dated);
      const std::string t = dated ? p["time"] : p["time_of_day_utc"];
      EXPECT_EQ(t.find('T') != std::string::npos, dated) << t;
    }
    EXPECT_GT(points, 0u);
    const std::string kml = to_kml(s);
    EXPECT_EQ(kml.find("<begin>") != std::string::npos, dated);
    EXPECT_EQ(kml.find("<begin>11:00:00Z"), std::string::npos);
  }
}

}  // namespace
}  // namespace optiline::xc
