#include "export/geo_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include "core/text.hpp"
#include "model/json.hpp"
#include "model/xc_arithmetic.hpp"
#include "xc/igc_parser.hpp"

namespace optiline::exports {
namespace {

using xc::fix_time_utc;  // xc/igc_parser.hpp: the IGC date + seconds as an ISO time

using model::XcPoint;
using model::XcScore;
using model::XcSolution;

double round_to(double v, double scale) { return std::round(v * scale) / scale; }
double deg(double v) { return round_to(v, 1e7); }
double alt(double v) { return round_to(v, 10); }

using core::format_fixed;

std::string fdeg(double v) { return format_fixed(deg(v), 7); }
std::string falt(double v) { return format_fixed(alt(v), 1); }
std::string fkm(double v) { return format_fixed(v, 2); }

/** One segment of a solution's drawing, with the index of its leg in solution.legs (-1: none). */
struct Segment {
  XcPoint a, b;
  int leg = -1;
};

/** The legs of a solution as drawn: closed types cycle through the turnpoints (two turnpoints:
 *  out and back), open types run start, turnpoints, finish. Legs pair with solution.legs by
 *  order when the counts agree. */
std::vector<Segment> leg_segments(const XcSolution& s) {
  std::vector<XcPoint> path;
  if (!s.closing.empty()) {
    path = s.turnpoints;
    if (path.size() >= 2) path.push_back(path.front());
  } else {
    if (!s.endpoints.empty()) path.push_back(s.endpoints.front());
    path.insert(path.end(), s.turnpoints.begin(), s.turnpoints.end());
    if (s.endpoints.size() >= 2) path.push_back(s.endpoints.back());
  }
  std::vector<Segment> out;
  for (std::size_t i = 1; i < path.size(); ++i) out.push_back({path[i - 1], path[i], -1});
  if (out.size() == s.legs.size()) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i].leg = static_cast<int>(i);
  }
  return out;
}

/** Named points of a solution in drawing order: start, turnpoints, finish, closing points. */
struct NamedPoint {
  XcPoint p;
  std::string kind, name;
};

/** The solution's points in flown order (start or closing in, turnpoints, finish or closing
 *  out): the scored route. */
std::vector<NamedPoint> named_points(const XcSolution& s) {
  std::vector<NamedPoint> out;
  if (!s.endpoints.empty()) out.push_back({s.endpoints.front(), "start", "Start"});
  if (!s.closing.empty()) out.push_back({s.closing.front(), "closing", "Closing in"});
  for (std::size_t i = 0; i < s.turnpoints.size(); ++i) {
    out.push_back({s.turnpoints[i], "turnpoint", "TP" + std::to_string(i + 1)});
  }
  if (s.endpoints.size() >= 2) out.push_back({s.endpoints.back(), "finish", "Finish"});
  if (s.closing.size() >= 2) out.push_back({s.closing.back(), "closing", "Closing out"});
  return out;
}

std::string flight_title(const XcScore& s) {
  std::string t = s.pilot.empty() ? "XC flight" : s.pilot;
  if (!s.date.empty()) t += " " + s.date;
  return t;
}

std::string solution_summary(const XcSolution& s) {
  if (!s.found) return "no solution";
  std::string t = s.name + ": " + model::score_formula(s) + " points";
  if (!s.closing.empty()) t += ", closing " + fkm(s.closing_km) + " km";
  return t;
}

std::string track_time(const XcScore& score, std::size_t i) {
  return fix_time_utc(score.date, score.track.t_s[i]);
}

/** Track arrays may come from a hand-edited JSON: use only the indices all columns have. */
std::size_t track_size(const XcScore& s) {
  return std::min(
      {s.track.lat.size(), s.track.lon.size(), s.track.alt_m.size(), s.track.t_s.size()});
}

nlohmann::json lonlat(const XcPoint& p) { return {deg(p.lon), deg(p.lat), alt(p.alt_m)}; }

nlohmann::json solution_props(const XcSolution& s) {
  return {{"solution", s.type},
          {"solution_name", s.name},
          {"score", s.score},
          {"distance_km", s.distance_km},
          {"multiplier", s.multiplier}};
}

// ---- XML -------------------------------------------------------------------------------------

class Xml {
 public:
  void open(const std::string& tag, const std::string& attrs = "") {
    indent();
    out_ += "<" + tag + (attrs.empty() ? "" : " " + attrs) + ">\n";
    stack_.push_back(tag);
  }
  void close() {
    const std::string tag = stack_.back();
    stack_.pop_back();
    indent();
    out_ += "</" + tag + ">\n";
  }
  /** <tag>escaped text</tag> on one line. */
  void leaf(const std::string& tag, const std::string& text) {
    indent();
    out_ += "<" + tag + ">" + xml_escape(text) + "</" + tag + ">\n";
  }
  /** <tag>raw</tag>: for numbers and coordinate lists we formatted ourselves. */
  void raw_leaf(const std::string& tag, const std::string& raw) {
    indent();
    out_ += "<" + tag + ">" + raw + "</" + tag + ">\n";
  }
  void raw(const std::string& text) { out_ += text; }
  std::string str() && { return std::move(out_); }

 private:
  void indent() { out_.append(stack_.size() * 2, ' '); }
  std::string out_;
  std::vector<std::string> stack_;
};

std::string attr(const std::string& name, const std::string& value) {
  return name + "=\"" + xml_escape(value) + "\"";
}

}  // namespace

std::string to_geojson(const XcScore& score) {
  using nlohmann::json;
  json features = json::array();
  const std::size_t n = track_size(score);
  {
    json coords = json::array(), times = json::array();
    for (std::size_t i = 0; i < n; ++i) {
      coords.push_back(
          {deg(score.track.lon[i]), deg(score.track.lat[i]), alt(score.track.alt_m[i])});
      times.push_back(track_time(score, i));
    }
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}},
                        {"properties",
                         {{"kind", "track"},
                          {"name", flight_title(score)},
                          {"pilot", score.pilot},
                          {"glider", score.glider},
                          {"date", score.date},
                          {"file", score.file},
                          {"fixes", n},
                          {"rules", score.rules.name},
                          {"earth_model", score.rules.earth_model},
                          {"status", score.status}}}});
    // Per-vertex times, as togeojson and Mapbox read them: date-times only (no HFDTE: none).
    if (!score.date.empty()) features.back()["properties"]["coordTimes"] = times;
  }
  const XcSolution& s = score.best;
  if (s.found) {
    for (const NamedPoint& np : named_points(s)) {
      json props = solution_props(s);
      props["kind"] = np.kind;
      props["name"] = np.name;
      // Without a date the time is a UTC time of day, never a date-time
      // (src/xc/README.md §Altitude outliers).
      props[score.date.empty() ? "time_of_day_utc" : "time"] = np.p.time_utc;
      props["alt_m"] = alt(np.p.alt_m);
      props["fix"] = np.p.fix;
      props["igc_line"] = np.p.igc_line;
      features.push_back({{"type", "Feature"},
                          {"geometry", {{"type", "Point"}, {"coordinates", lonlat(np.p)}}},
                          {"properties", props}});
    }
    for (const Segment& seg : leg_segments(s)) {
      json props = solution_props(s);
      props["kind"] = "leg";
      if (seg.leg >= 0) {
        const auto& leg = s.legs[static_cast<std::size_t>(seg.leg)];
        props["name"] = "Leg " + std::to_string(seg.leg + 1);
        props["km"] = leg.km;
        props["percent"] = leg.percent;
      }
      features.push_back(
          {{"type", "Feature"},
           {"geometry", {{"type", "LineString"}, {"coordinates", {lonlat(seg.a), lonlat(seg.b)}}}},
           {"properties", props}});
    }
    if (s.closing.size() >= 2) {
      json props = solution_props(s);
      props["kind"] = "closing_segment";
      props["name"] = "Closing segment";
      props["km"] = s.closing_km;
      props["limit_km"] = s.closing_limit_km;
      features.push_back(
          {{"type", "Feature"},
           {"geometry",
            {{"type", "LineString"},
             {"coordinates", {lonlat(s.closing.front()), lonlat(s.closing.back())}}}},
           {"properties", props}});
    }
  }
  const json doc = {{"type", "FeatureCollection"}, {"features", features}};
  return doc.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

/** The KML styles of the track, legs, closing segment and turnpoints (colours aabbggrr). */
void kml_styles(Xml& x) {
  auto line_style = [&](const std::string& id, const std::string& color, const std::string& width) {
    x.open("Style", attr("id", id));
    x.open("LineStyle");
    x.raw_leaf("color", color);
    x.raw_leaf("width", width);
    x.close();
    x.close();
  };
  line_style("track", "ff1e64e6", "2");
  line_style("leg", "ff0000ff", "3");
  line_style("closing", "ff00c8ff", "3");
  x.open("Style", attr("id", "turnpoint"));
  x.open("IconStyle");
  x.raw_leaf("color", "ff0000ff");
  x.open("Icon");
  x.raw_leaf("href", "http://maps.google.com/mapfiles/kml/paddle/red-circle.png");
  x.close();
  x.close();
  x.close();
}

/** The track as a line with its time span. */
void kml_track(Xml& x, const XcScore& score) {
  const std::size_t n = track_size(score);
  x.open("Placemark");
  x.leaf("name", "Track");
  x.leaf("description",
         (score.glider.empty() ? "" : score.glider + ", ") + std::to_string(n) + " fixes");
  if (n > 0 && !score.date.empty()) {  // KML times are date-times
    x.open("TimeSpan");
    x.raw_leaf("begin", xml_escape(track_time(score, 0)));
    x.raw_leaf("end", xml_escape(track_time(score, n - 1)));
    x.close();
  }
  x.raw_leaf("styleUrl", "#track");
  x.open("LineString");
  x.raw_leaf("altitudeMode", "absolute");
  std::string coords;
  coords.reserve(n * 32);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) coords += ' ';
    coords += fdeg(score.track.lon[i]) + "," + fdeg(score.track.lat[i]) + "," +
              falt(score.track.alt_m[i]);
  }
  x.raw_leaf("coordinates", coords);
  x.close();
  x.close();
}

/** The time-animated track (KML 2.2 gx:Track: every <when> first, then every <gx:coord>); only
 *  with a date and a track, as <when> needs a date-time. */
void kml_animated_track(Xml& x, const XcScore& score) {
  const std::size_t n = track_size(score);
  if (n == 0 || score.date.empty()) return;
  x.open("Placemark");
  x.leaf("name", "Track (time-animated)");
  x.raw_leaf("styleUrl", "#track");
  x.open("gx:Track");
  x.raw_leaf("altitudeMode", "absolute");
  std::string body;
  body.reserve(n * 70);
  for (std::size_t i = 0; i < n; ++i)
    body += "<when>" + xml_escape(track_time(score, i)) + "</when>";
  for (std::size_t i = 0; i < n; ++i) {
    body += "<gx:coord>" + fdeg(score.track.lon[i]) + " " + fdeg(score.track.lat[i]) + " " +
            falt(score.track.alt_m[i]) + "</gx:coord>";
  }
  x.raw(body);
  x.close();
  x.close();
}

/** The found solution's folder: legs, closing segment, scored route and its points. */
void kml_solution(Xml& x, const XcSolution& s) {
  x.open("Folder");
  x.leaf("name", solution_summary(s));
  auto placemark_line = [&](const std::string& name, const std::string& style, const XcPoint& a,
                            const XcPoint& b) {
    x.open("Placemark");
    x.leaf("name", name);
    x.raw_leaf("styleUrl", "#" + style);
    x.open("LineString");
    x.raw_leaf("tessellate", "1");
    x.raw_leaf("altitudeMode", "clampToGround");
    x.raw_leaf("coordinates",
               fdeg(a.lon) + "," + fdeg(a.lat) + ",0 " + fdeg(b.lon) + "," + fdeg(b.lat) + ",0");
    x.close();
    x.close();
  };
  for (const Segment& seg : leg_segments(s)) {
    std::string name = "Leg";
    if (seg.leg >= 0) {
      const auto& leg = s.legs[static_cast<std::size_t>(seg.leg)];
      name = "Leg " + std::to_string(seg.leg + 1) + ": " + fkm(leg.km) + " km (" +
             model::leg_share_text(s, static_cast<std::size_t>(seg.leg)) + ")";
    }
    placemark_line(name, "leg", seg.a, seg.b);
  }
  if (s.closing.size() >= 2) {
    placemark_line(
        "Closing: " + fkm(s.closing_km) + " km (limit " + fkm(s.closing_limit_km) + " km)",
        "closing", s.closing.front(), s.closing.back());
  }
  {  // the scored route, its points in flown order
    x.open("Placemark");
    x.leaf("name", "Scored route: " + solution_summary(s));
    x.raw_leaf("styleUrl", "#leg");
    x.open("LineString");
    x.raw_leaf("tessellate", "1");
    x.raw_leaf("altitudeMode", "clampToGround");
    std::string route;
    for (const NamedPoint& np : named_points(s)) {
      route += (route.empty() ? "" : " ") + fdeg(np.p.lon) + "," + fdeg(np.p.lat) + ",0";
    }
    x.raw_leaf("coordinates", route);
    x.close();
    x.close();
  }
  for (const NamedPoint& np : named_points(s)) {
    x.open("Placemark");
    x.leaf("name", np.name);
    x.leaf("description", np.p.time_utc + ", " + falt(np.p.alt_m) + " m, fix " +
                              std::to_string(np.p.fix) + ", IGC line " +
                              std::to_string(np.p.igc_line));
    x.raw_leaf("styleUrl", "#turnpoint");
    x.open("Point");
    x.raw_leaf("altitudeMode", "absolute");
    x.raw_leaf("coordinates", fdeg(np.p.lon) + "," + fdeg(np.p.lat) + "," + falt(np.p.alt_m));
    x.close();
    x.close();
  }
  x.close();
}

}  // namespace

std::string to_kml(const XcScore& score) {
  Xml x;
  x.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  x.open("kml",
         "xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\"");
  x.open("Document");
  x.leaf("name", flight_title(score));
  x.leaf("description", solution_summary(score.best) +
                            (score.rules.name.empty() ? "" : " (" + score.rules.name + ")"));
  kml_styles(x);
  kml_track(x, score);
  kml_animated_track(x, score);
  if (score.best.found) kml_solution(x, score.best);
  x.close();
  x.close();
  return std::move(x).str();
}

std::string to_gpx(const XcScore& score) {
  Xml x;
  x.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  x.open("gpx",
         "version=\"1.1\" creator=\"optiline\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:schemaLocation=\"http://www.topografix.com/GPX/1/1 "
         "http://www.topografix.com/GPX/1/1/gpx.xsd\"");
  const std::size_t n = track_size(score);
  x.open("metadata");
  x.leaf("name", flight_title(score));
  x.leaf("desc", solution_summary(score.best));
  if (!score.pilot.empty()) {
    x.open("author");
    x.leaf("name", score.pilot);
    x.close();
  }
  // The flight's own start, never the wall clock: the file stays reproducible.
  if (n > 0 && !score.date.empty()) x.raw_leaf("time", xml_escape(track_time(score, 0)));
  x.close();
  // Schema order inside wpt/trkpt: ele, time, ..., name, cmt, desc, ..., type.
  auto point_body = [&](double alt_m, const std::string& time) {
    x.raw_leaf("ele", falt(alt_m));
    if (time.size() > 10) x.raw_leaf("time", xml_escape(time));  // only full date-times
  };
  if (score.best.found) {
    for (const NamedPoint& np : named_points(score.best)) {
      x.open("wpt", "lat=\"" + fdeg(np.p.lat) + "\" lon=\"" + fdeg(np.p.lon) + "\"");
      point_body(np.p.alt_m, np.p.time_utc);
      x.leaf("name", np.name);
      x.leaf("desc", score.best.name + ", fix " + std::to_string(np.p.fix) + ", IGC line " +
                         std::to_string(np.p.igc_line));
      x.leaf("type", np.kind);
      x.close();
    }
  }
  if (score.best.found) {  // the scored route (schema order: wpt, rte, trk)
    x.open("rte");
    x.leaf("name", solution_summary(score.best));
    x.leaf("type", score.best.type);
    for (const NamedPoint& np : named_points(score.best)) {
      x.open("rtept", "lat=\"" + fdeg(np.p.lat) + "\" lon=\"" + fdeg(np.p.lon) + "\"");
      point_body(np.p.alt_m, np.p.time_utc);
      x.leaf("name", np.name);
      x.leaf("type", np.kind);
      x.close();
    }
    x.close();
  }
  x.open("trk");
  x.leaf("name", flight_title(score));
  if (!score.glider.empty()) x.leaf("desc", score.glider);
  x.open("trkseg");
  // One line per point: a day's track stays a few MB.
  std::string pts;
  pts.reserve(n * 100);
  for (std::size_t i = 0; i < n; ++i) {
    pts += "      <trkpt lat=\"" + fdeg(score.track.lat[i]) + "\" lon=\"" +
           fdeg(score.track.lon[i]) + "\"><ele>" + falt(score.track.alt_m[i]) + "</ele>";
    if (!score.date.empty()) pts += "<time>" + xml_escape(track_time(score, i)) + "</time>";
    pts += "</trkpt>\n";
  }
  x.raw(pts);
  x.close();
  x.close();
  x.close();
  return std::move(x).str();
}

}  // namespace optiline::exports
