/** GeoJSON, KML and GPX exports: parsed back (nlohmann::json for GeoJSON, a well-formedness
 *  checker for the XML) and checked for coordinate order, features, escaping and determinism. */
#include "export/geo_export.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "xc_input/xml_check.hpp"

using optiline::model::XcPoint;
using optiline::model::XcScore;

namespace {

const std::string kEvilPilot = "<script>alert('x')</script> & \"Co\"";

XcPoint pt(double lat, double lon, double alt, const std::string& t, int fix) {
  XcPoint p;
  p.lat = lat, p.lon = lon, p.alt_m = alt, p.time_utc = t, p.fix = fix, p.igc_line = fix + 7;
  return p;
}

/** A triangle flight: the track runs along the turnpoints; latitudes ~46, longitudes ~7, so a
 *  swapped coordinate order cannot pass. */
XcScore triangle() {
  XcScore s;
  s.file = "flight.igc";
  s.pilot = kEvilPilot;
  s.glider = "Ozone Zeno 2";
  s.date = "2022-07-16";
  s.rules.name = "XContest";
  s.rules.earth_model = optiline::model::EarthModel::kFaiSphere;
  s.status = optiline::model::XcStatus::kOptimal;
  for (int i = 0; i < 10; ++i) {
    s.track.lat.push_back(46.0 + 0.01 * i);
    s.track.lon.push_back(7.0 + 0.02 * i);
    s.track.alt_m.push_back(1500.0 + i);
    s.track.t_s.push_back(86400 - 5 + i);  // crosses midnight
  }
  auto& b = s.best;
  b.type = "fai_triangle";
  b.name = "FAI Triangle";
  b.found = true;
  b.score = 140.0;
  b.distance_km = 100.0;
  b.multiplier = 1.4;
  b.closing_km = 0.5;
  b.closing_limit_km = 20.0;
  b.turnpoints = {pt(46.01, 7.02, 1501, "2022-07-16T23:59:56Z", 1),
                  pt(46.04, 7.08, 1504, "2022-07-16T23:59:59Z", 4),
                  pt(46.07, 7.14, 1507, "2022-07-17T00:00:02Z", 7)};
  b.closing = {pt(46.0, 7.0, 1500, "2022-07-16T23:59:55Z", 0),
               pt(46.09, 7.18, 1509, "2022-07-17T00:00:04Z", 9)};
  b.legs = {{35.0, 35.0}, {33.0, 33.0}, {32.0, 32.0}};
  s.solutions = {b};
  return s;
}

}  // namespace

TEST(GeoJson, FeatureCollectionInLonLatOrder) {
  const XcScore s = triangle();
  const auto j = nlohmann::json::parse(optiline::exports::to_geojson(s));
  EXPECT_EQ(j["type"], "FeatureCollection");
  const auto& f = j["features"];
  ASSERT_EQ(f.size(), 1u + 3 + 2 + 3 + 1);  // track, TPs, closing points, legs, closing segment
  const auto& track = f[0];
  EXPECT_EQ(track["geometry"]["type"], "LineString");
  ASSERT_EQ(track["geometry"]["coordinates"].size(), 10u);
  EXPECT_DOUBLE_EQ(track["geometry"]["coordinates"][3][0].get<double>(), 7.06);  // lon first
  EXPECT_DOUBLE_EQ(track["geometry"]["coordinates"][3][1].get<double>(), 46.03);
  EXPECT_DOUBLE_EQ(track["geometry"]["coordinates"][3][2].get<double>(), 1503.0);
  EXPECT_EQ(track["properties"]["pilot"], kEvilPilot);  // JSON needs no HTML escaping
  EXPECT_EQ(track["properties"]["coordTimes"][0], "2022-07-16T23:59:55Z");
  EXPECT_EQ(track["properties"]["coordTimes"][9], "2022-07-17T00:00:04Z");
  int tps = 0, legs = 0, closing_pts = 0, closing_seg = 0;
  for (const auto& x : f) {
    const std::string kind = x["properties"]["kind"];
    if (kind == "turnpoint") {
      ++tps;
      EXPECT_EQ(x["geometry"]["type"], "Point");
      EXPECT_EQ(x["properties"]["solution"], "fai_triangle");
    }
    if (kind == "leg") {
      ++legs;
      EXPECT_EQ(x["geometry"]["coordinates"].size(), 2u);
    }
    if (kind == "closing" && x["geometry"]["type"] == "Point") ++closing_pts;
    if (kind == "closing_segment") {
      ++closing_seg;
      EXPECT_DOUBLE_EQ(x["properties"]["km"].get<double>(), 0.5);
    }
  }
  EXPECT_EQ(tps, 3);
  EXPECT_EQ(legs, 3);
  EXPECT_EQ(closing_pts, 2);
  EXPECT_EQ(closing_seg, 1);
  // Triangle legs close: TP3 back to TP1.
  EXPECT_DOUBLE_EQ(f[8]["geometry"]["coordinates"][1][1].get<double>(), 46.01);
  EXPECT_DOUBLE_EQ(f[8]["properties"]["km"].get<double>(), 32.0);
}

TEST(GeoJson, OpenDistanceHasStartAndFinish) {
  XcScore s = triangle();
  s.best.type = "free_flight";
  s.best.closing.clear();
  s.best.endpoints = {pt(46.0, 7.0, 1500, "2022-07-16T23:59:55Z", 0),
                      pt(46.09, 7.18, 1509, "2022-07-17T00:00:04Z", 9)};
  s.best.legs = {{1, 25}, {2, 25}, {3, 25}, {4, 25}};
  const auto j = nlohmann::json::parse(optiline::exports::to_geojson(s));
  int legs = 0, ends = 0;
  for (const auto& x : j["features"]) {
    legs += x["properties"]["kind"] == "leg";
    ends += x["properties"]["kind"] == "start" || x["properties"]["kind"] == "finish";
  }
  EXPECT_EQ(legs, 4);
  EXPECT_EQ(ends, 2);
}

TEST(GeoJson, NoSolutionIsJustTheTrackAndBadUtf8IsReplaced) {
  XcScore s = triangle();
  s.best.found = false;
  s.pilot = "J\xFCrgen";  // not UTF-8
  const std::string out = optiline::exports::to_geojson(s);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["features"].size(), 1u);
  EXPECT_EQ(j["features"][0]["properties"]["pilot"], "J\xEF\xBF\xBDrgen");
}

/** Checks an XML export of triangle() into `r`: well-formed (fatal if not), root element
 *  `root`, and the hostile pilot's name escaped, never raw markup. */
void check_export(const std::string& xml, const std::string& root, optiline::test::XmlCheck& r) {
  r = optiline::test::check_xml(xml);
  ASSERT_EQ(r.error, "") << xml.substr(0, 2000);
  EXPECT_EQ(r.root, root);
  EXPECT_EQ(xml.find("<script>"), std::string::npos);
  EXPECT_NE(xml.find("&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt; &amp; &quot;Co&quot;"),
            std::string::npos);
}

TEST(Kml, WellFormedEscapedAndComplete) {
  const std::string kml = optiline::exports::to_kml(triangle());
  optiline::test::XmlCheck r;
  ASSERT_NO_FATAL_FAILURE(check_export(kml, "kml", r));
  EXPECT_NE(kml.find("xmlns=\"http://www.opengis.net/kml/2.2\""), std::string::npos);
  // Track, time-animated track, scored route + 3 legs + closing + 3 TPs + 2 closing points.
  EXPECT_EQ(r.elements.at("Placemark"), 1 + 1 + 1 + 3 + 1 + 3 + 2);
  EXPECT_EQ(r.elements.at("Style"), 4);
  EXPECT_NE(kml.find("<altitudeMode>absolute</altitudeMode>"), std::string::npos);
  EXPECT_NE(kml.find("7.0200000,46.0100000,1501.0"), std::string::npos);  // lon,lat,alt
  EXPECT_NE(kml.find("<begin>2022-07-16T23:59:55Z</begin>"), std::string::npos);
}

TEST(Gpx, WellFormedWithTimesAndWaypoints) {
  const std::string gpx = optiline::exports::to_gpx(triangle());
  optiline::test::XmlCheck r;
  ASSERT_NO_FATAL_FAILURE(check_export(gpx, "gpx", r));
  EXPECT_NE(gpx.find("version=\"1.1\""), std::string::npos);
  EXPECT_EQ(r.elements.at("trkpt"), 10);
  EXPECT_EQ(r.elements.at("wpt"), 5);
  EXPECT_EQ(r.elements.at("trk"), 1);
  EXPECT_NE(gpx.find("<trkpt lat=\"46.0300000\" lon=\"7.0600000\"><ele>1503.0</ele>"
                     "<time>2022-07-16T23:59:58Z</time></trkpt>"),
            std::string::npos);
  EXPECT_NE(gpx.find("<time>2022-07-17T00:00:04Z</time>"), std::string::npos);
  // wpt children in schema order: ele, time, name, desc, type.
  const auto w = gpx.find("<wpt ");
  ASSERT_NE(w, std::string::npos);
  EXPECT_LT(gpx.find("<ele>", w), gpx.find("<time>", w));
  EXPECT_LT(gpx.find("<time>", w), gpx.find("<name>", w));
}

TEST(Exports, Deterministic) {
  const XcScore s = triangle();
  EXPECT_EQ(optiline::exports::to_geojson(s), optiline::exports::to_geojson(triangle()));
  EXPECT_EQ(optiline::exports::to_kml(s), optiline::exports::to_kml(triangle()));
  EXPECT_EQ(optiline::exports::to_gpx(s), optiline::exports::to_gpx(triangle()));
}

TEST(XmlEscape, ControlCharactersAndBadBytes) {
  EXPECT_EQ(optiline::exports::xml_escape("a\x01"
                                          "b\tc"),
            "ab\tc");
  EXPECT_EQ(optiline::exports::xml_escape("\xC3\xBC\xFF"), "\xC3\xBC\xEF\xBF\xBD");
  EXPECT_EQ(optiline::exports::xml_escape("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
  EXPECT_EQ(optiline::test::check_xml("<a><b>x &amp; y</b></a>").error, "");
  EXPECT_NE(optiline::test::check_xml("<a><b>x & y</b></a>").error, "");
  EXPECT_NE(optiline::test::check_xml("<a><b></a></b>").error, "");
  EXPECT_NE(optiline::test::check_xml("<a x=1></a>").error, "");
}
