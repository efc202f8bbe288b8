// Run readers (src/coach/README.md §Athlete runs). GPX and TCX are XML: pugixml parses them (Debian
// libpugixml-dev), so entities, CDATA, namespaces and encodings are handled by a maintained
// parser; only the elements a run needs are read (GPX 1.0/1.1 trk/trkseg/trkpt with lat, lon,
// ele, time and names; TCX Activity/Lap/Track/Trackpoint with Time, Position, AltitudeMeters),
// and everything else, extensions and speeds included, is ignored. FIT is binary: GPSBabel
// (Debian gpsbabel) converts it to GPX, which the GPX reader reads.
#include "coach/run_track.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"
#include "core/subprocess.hpp"
#include "ski/course_geo.hpp"

OPTILINE_DECLARE_EMBEDDED(examples)

namespace optiline::coach {
namespace {

/** 1-based line of a byte offset. */
int line_of(std::string_view text, std::ptrdiff_t offset) {
  const auto end = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size())));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
}

std::optional<double> parse_double(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/** Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil). */
long long days_from_civil(long long y, unsigned m, unsigned d) {
  y -= m <= 2;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

/** Seconds since 1970 of an XML Schema dateTime (GPX <time>): YYYY-MM-DDThh:mm:ss[.f][Z|+hh:mm]. */
std::optional<double> parse_time(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  auto num = [&](std::size_t at, std::size_t len) -> std::optional<int> {
    if (at + len > s.size()) return std::nullopt;
    int v = 0;
    for (std::size_t i = at; i < at + len; ++i) {
      if (s[i] < '0' || s[i] > '9') return std::nullopt;
      v = v * 10 + (s[i] - '0');
    }
    return v;
  };
  if (s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') ||
      s[13] != ':' || s[16] != ':')
    return std::nullopt;
  const auto y = num(0, 4), mo = num(5, 2), d = num(8, 2), h = num(11, 2), mi = num(14, 2),
             se = num(17, 2);
  if (!y || !mo || !d || !h || !mi || !se || *mo < 1 || *mo > 12 || *d < 1 || *d > 31 || *h > 24 ||
      *mi > 59 || *se > 60)
    return std::nullopt;
  double frac = 0;
  std::size_t i = 19;
  if (i < s.size() && s[i] == '.') {
    double scale = 0.1;
    ++i;
    if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      frac += (s[i] - '0') * scale;
      scale /= 10;
      ++i;
    }
  }
  int offset_s = 0;
  if (i < s.size()) {
    if (s[i] == 'Z' && i + 1 == s.size()) {
      // UTC
    } else if ((s[i] == '+' || s[i] == '-') && i + 6 == s.size() && s[i + 3] == ':') {
      const auto oh = num(i + 1, 2), om = num(i + 4, 2);
      if (!oh || !om) return std::nullopt;
      offset_s = (s[i] == '+' ? 1 : -1) * (*oh * 3600 + *om * 60);
    } else {
      return std::nullopt;
    }
  }
  const long long days = days_from_civil(*y, static_cast<unsigned>(*mo), static_cast<unsigned>(*d));
  return static_cast<double>(days * 86400 + *h * 3600 + *mi * 60 + *se - offset_s) + frac;
}

std::string stem_of(const std::string& source) {
  std::string s = source;
  if (s.rfind("embedded:", 0) == 0) s = s.substr(9);
  return std::filesystem::path(s).stem().string();
}

/** Drops fixes repeating the previous time; throws for a time before the previous one. */
void check_times(RunTrack& run, const std::vector<double>& abs_t) {
  std::vector<RunFix> kept;
  kept.reserve(run.fixes.size());
  double prev = -INFINITY;
  for (std::size_t i = 0; i < run.fixes.size(); ++i) {
    if (abs_t[i] < prev) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "time goes backward: %.3f s before the previous fix (times must increase "
                    "through the file)",
                    prev - abs_t[i]);
      throw core::InputError(core::where(run.source, static_cast<std::size_t>(run.fixes[i].line)),
                             buf);
    }
    if (abs_t[i] == prev) continue;  // a repeated fix
    prev = abs_t[i];
    RunFix f = run.fixes[i];
    f.t_s = abs_t[i] - abs_t.front();
    run.t0_s = abs_t.front();
    kept.push_back(f);
  }
  if (kept.size() < 2) {
    throw core::InputError(run.source, "a run needs at least two fixes with different times, got " +
                                           std::to_string(kept.size()));
  }
  run.fixes = std::move(kept);
}

void check_count(const RunTrack& run, std::size_t n, int line) {
  if (n > kMaxRunFixes) {
    throw core::InputError(core::where(run.source, static_cast<std::size_t>(line)),
                           "more than " + std::to_string(kMaxRunFixes) +
                               " fixes (the limit for one run): split the recording");
  }
}

}  // namespace

std::optional<double> parse_datetime_s(std::string_view s) { return parse_time(s); }

namespace {

/** Local name of an element (after any namespace prefix), so prefixed files read the same. */
std::string local(const char* name) {
  const std::string n = name;
  const auto colon = n.find(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

/** First child with local name `name`. */
pugi::xml_node child(const pugi::xml_node& n, const char* name) {
  for (pugi::xml_node c : n.children())
    if (local(c.name()) == name) return c;
  return pugi::xml_node();
}

/** An XML run file parsed, with its text for line numbers. */
struct XmlRun {
  std::string_view text;
  const std::string& source;
  pugi::xml_document doc;
  int line(const pugi::xml_node& n) const { return line_of(text, n.offset_debug()); }
  std::string at(const pugi::xml_node& n) const {
    return core::where(source, static_cast<std::size_t>(line(n)));
  }
};

void load_xml(XmlRun& x) {
  const pugi::xml_parse_result ok =
      x.doc.load_buffer(x.text.data(), x.text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!ok) {
    throw core::InputError(
        core::where(x.source, static_cast<std::size_t>(line_of(x.text, ok.offset))),
        std::string("not well-formed XML: ") + ok.description());
  }
}

ski::CourseProjection projection_for(const ski::Course& course, const std::string& source,
                                     const char* format) {
  if (!course.geo) {
    throw core::InputError(source, std::string("a ") + format +
                                       " run needs the course placed on the earth: add \"geo\": "
                                       "{\"lat\", \"lon\", \"bearing_deg\"} to " +
                                       course.source + " (or give the run as CSV t_s,x_m,y_m)");
  }
  return ski::CourseProjection(*course.geo,
                               course.surface ? 0.0 : course.slope_deg);  // terrain: y horizontal
}

/** A fix placed on the course; throws at `where` for a fix too far from the course origin. */
RunFix course_fix(const ski::CourseProjection& proj, const ski::Course& course, double lat,
                  double lon, double alt, const std::string& where, int line) {
  const ski::CoursePoint p = proj.to_course(lat, lon, alt);
  if (!(p.horizontal_m <= kMaxRunDistanceM)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "fix %.1f km from the course origin (%.5f, %.5f): this run is not on this "
                  "course (limit %.0f km)",
                  p.horizontal_m / 1000, course.geo->lat_deg, course.geo->lon_deg,
                  kMaxRunDistanceM / 1000);
    throw core::InputError(where, buf);
  }
  return {0, p.x_m, p.y_m, line, alt};
}

std::optional<double> parse_lat_lon(const char* s, double limit) {
  const auto v = parse_double(s);
  if (!v || std::abs(*v) > limit) return std::nullopt;
  return v;
}

/** The run's name, athlete and simulated flag: GPX 1.1 keeps them in <metadata> (author's
 *  <name>), GPX 1.0 directly under <gpx> (<author> is the name itself). */
void read_gpx_header(const pugi::xml_node& root, RunTrack& run) {
  if (pugi::xml_node md = child(root, "metadata")) {
    run.name = child(md, "name").text().as_string();
    run.athlete = child(child(md, "author"), "name").text().as_string();
    run.simulated = std::string(child(md, "desc").text().as_string()).rfind("Simulated", 0) == 0;
    return;
  }
  run.name = child(root, "name").text().as_string();
  run.athlete = child(root, "author").text().as_string();
  run.simulated = std::string(child(root, "desc").text().as_string()).rfind("Simulated", 0) == 0;
}

RunTrack gpx_run(const XmlRun& x, const ski::Course& course) {
  const std::string& source = x.source;
  RunTrack run;
  run.source = source;
  run.format = "gpx";
  const pugi::xml_node root = x.doc.document_element();
  const std::string root_name = root.name();
  if (local(root_name.c_str()) == "kml") {
    throw core::InputError(x.at(root),
                           "this is KML (root element <kml>), not GPX: export the run as GPX 1.1 "
                           "(<gpx> with <trk><trkseg><trkpt lat lon><time>)");
  }
  if (local(root_name.c_str()) != "gpx") {
    throw core::InputError(x.at(root),
                           "expected a GPX 1.0 or 1.1 file (root element <gpx>) or TCX "
                           "(<TrainingCenterDatabase>), got <" +
                               root_name + ">");
  }
  const ski::CourseProjection proj = projection_for(course, source, "GPX");
  read_gpx_header(root, run);
  std::vector<double> abs_t;
  std::size_t points = 0;
  bool any_time = false;
  for (pugi::xml_node trk : root.children()) {
    if (local(trk.name()) != "trk") continue;
    if (run.name.empty()) run.name = child(trk, "name").text().as_string();
    for (pugi::xml_node seg : trk.children()) {
      if (local(seg.name()) != "trkseg") continue;
      for (pugi::xml_node pt : seg.children()) {
        if (local(pt.name()) != "trkpt") continue;
        ++points;
        check_count(run, points, x.line(pt));
        const auto where = x.at(pt);
        const auto lat = parse_lat_lon(pt.attribute("lat").as_string(), 90);
        const auto lon = parse_lat_lon(pt.attribute("lon").as_string(), 180);
        if (!lat || !lon) {
          throw core::InputError(where, "<trkpt> needs lat in [-90, 90] and lon in [-180, 180]");
        }
        const pugi::xml_node time = child(pt, "time");
        if (!time) {
          throw core::InputError(where, any_time ? "<trkpt> without <time>: every fix of a run "
                                                   "needs its time"
                                                 : "no <time> in the track points: a run needs "
                                                   "times (record with time stamps)");
        }
        const auto t = parse_time(time.text().as_string());
        if (!t) {
          throw core::InputError(where, std::string("expected a time like "
                                                    "2026-01-31T10:00:00.5Z, got \"") +
                                            time.text().as_string() + "\"");
        }
        any_time = true;
        const pugi::xml_node ele = child(pt, "ele");
        const double alt = ele ? ele.text().as_double(course.geo->alt_m) : course.geo->alt_m;
        run.fixes.push_back(course_fix(proj, course, *lat, *lon, alt, where, x.line(pt)));
        if (!ele) run.fixes.back().alt_m = std::numeric_limits<double>::quiet_NaN();
        abs_t.push_back(*t);
      }
    }
  }
  if (run.fixes.empty()) {
    throw core::InputError(source, "no track points (<trk><trkseg><trkpt>) in the GPX file" +
                                       std::string(child(root, "rte") || child(root, "wpt")
                                                       ? ": routes and waypoints carry no run"
                                                       : ""));
  }
  if (run.name.empty()) run.name = stem_of(source);
  check_times(run, abs_t);
  return run;
}

/** The one <Activity> of a TCX file. */
pugi::xml_node tcx_activity(const XmlRun& x) {
  const pugi::xml_node root = x.doc.document_element();
  if (local(root.name()) != "TrainingCenterDatabase") {
    throw core::InputError(x.at(root), std::string("expected a TCX file (root element "
                                                   "<TrainingCenterDatabase>), got <") +
                                           root.name() + ">");
  }
  const pugi::xml_node activities = child(root, "Activities");
  pugi::xml_node first;
  int count = 0;
  for (pugi::xml_node a : activities.children()) {
    if (local(a.name()) != "Activity") continue;
    if (++count == 1) first = a;
  }
  if (count == 0) {
    throw core::InputError(x.at(activities ? activities : root),
                           "no <Activities><Activity> in the TCX file (a course or workout file "
                           "carries no run)");
  }
  if (count > 1) {
    throw core::InputError(x.at(activities), "the TCX file holds " + std::to_string(count) +
                                                 " activities: export one run per file");
  }
  return first;
}

/** One <Trackpoint>: false when it has no <Position> (Garmin writes those without a fix). */
bool tcx_point(const XmlRun& x, const pugi::xml_node& pt, const ski::CourseProjection& proj,
               const ski::Course& course, RunTrack& run, std::vector<double>& abs_t) {
  const auto where = x.at(pt);
  const pugi::xml_node time = child(pt, "Time");
  const auto t = parse_time(time.text().as_string());
  if (!time || !t) {
    throw core::InputError(where, std::string("expected <Time> like 2026-01-31T10:00:00.5Z in "
                                              "the <Trackpoint>, got \"") +
                                      time.text().as_string() + "\"");
  }
  const pugi::xml_node pos = child(pt, "Position");
  if (!pos) return false;
  const auto lat = parse_lat_lon(child(pos, "LatitudeDegrees").text().as_string(), 90);
  const auto lon = parse_lat_lon(child(pos, "LongitudeDegrees").text().as_string(), 180);
  if (!lat || !lon) {
    throw core::InputError(where,
                           "<Position> needs <LatitudeDegrees> in [-90, 90] and "
                           "<LongitudeDegrees> in [-180, 180]");
  }
  const pugi::xml_node ele = child(pt, "AltitudeMeters");
  const double alt = ele ? ele.text().as_double(course.geo->alt_m) : course.geo->alt_m;
  run.fixes.push_back(course_fix(proj, course, *lat, *lon, alt, where, x.line(pt)));
  if (!ele) run.fixes.back().alt_m = std::numeric_limits<double>::quiet_NaN();
  abs_t.push_back(*t);
  return true;
}

RunTrack tcx_run(const XmlRun& x, const ski::Course& course) {
  RunTrack run;
  run.source = x.source;
  run.format = "tcx";
  const pugi::xml_node activity = tcx_activity(x);
  const ski::CourseProjection proj = projection_for(course, x.source, "TCX");
  run.name = child(activity, "Notes").text().as_string();
  if (run.name.empty()) run.name = child(activity, "Id").text().as_string();
  if (run.name.empty()) run.name = stem_of(x.source);
  std::vector<double> abs_t;
  std::size_t points = 0;
  for (pugi::xml_node lap : activity.children()) {
    if (local(lap.name()) != "Lap") continue;
    for (pugi::xml_node track : lap.children()) {
      if (local(track.name()) != "Track") continue;
      for (pugi::xml_node pt : track.children()) {
        if (local(pt.name()) != "Trackpoint") continue;
        check_count(run, ++points, x.line(pt));
        if (!tcx_point(x, pt, proj, course, run, abs_t)) ++run.skipped_points;
      }
    }
  }
  if (run.fixes.empty()) {
    throw core::InputError(
        x.at(activity),
        "no <Lap><Track><Trackpoint> with a <Position> in the activity" +
            (points > 0 ? " (" + std::to_string(points) + " trackpoints, none with a position)"
                        : std::string()));
  }
  if (run.skipped_points > 0) {
    core::warn(x.source + ": " + std::to_string(run.skipped_points) +
               " trackpoints without <Position> skipped (no satellite fix)");
  }
  check_times(run, abs_t);
  return run;
}

/** Converts a FIT file to GPX with GPSBabel and reads that. */
RunTrack fit_run(const std::string& path, const ski::Course& course) {
  const auto converted = core::run_program(
      {"gpsbabel", "-i", "garmin_fit", "-f", path, "-o", "gpx", "-F", "-"}, kMaxConvertedBytes);
  if (!converted) {
    throw core::InputError(path, "FIT files need GPSBabel: apt-get install gpsbabel");
  }
  if (converted->status != 0) {
    const std::string err = converted->err.substr(0, converted->err.find_last_not_of("\r\n") + 1);
    throw core::InputError(path, "GPSBabel could not read this FIT file (exit status " +
                                     std::to_string(converted->status) + "): " + err);
  }
  if (converted->truncated) {
    throw core::InputError(path, "the FIT file converts to more than " +
                                     std::to_string(kMaxConvertedBytes >> 20) +
                                     " MiB of GPX: split the recording");
  }
  RunTrack run = parse_gpx_run(converted->out, path + " (as GPX from GPSBabel)", course);
  run.source = path;
  run.format = "fit";
  return run;
}

bool is_fit(const std::string& path, std::string_view text) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  // A FIT file's header holds ".FIT" at bytes 8-11 (FIT protocol, file header).
  return ext == ".fit" || (text.size() >= 12 && text.substr(8, 4) == ".FIT");
}

}  // namespace

RunTrack parse_gpx_run(std::string_view text, const std::string& source,
                       const ski::Course& course) {
  XmlRun x{text, source, {}};
  load_xml(x);
  return gpx_run(x, course);
}

RunTrack parse_tcx_run(std::string_view text, const std::string& source,
                       const ski::Course& course) {
  XmlRun x{text, source, {}};
  load_xml(x);
  return tcx_run(x, course);
}

RunTrack parse_csv_run(std::string_view text, const std::string& source) {
  RunTrack run;
  run.source = source;
  run.format = "csv";
  run.name = stem_of(source);
  std::vector<double> abs_t;
  bool header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? nl : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.front() == '#') {
      run.simulated = run.simulated || line.rfind("# Simulated", 0) == 0;
      if (line.rfind("# athlete: ", 0) == 0) run.athlete = std::string(line.substr(11));
      if (line.rfind("# name: ", 0) == 0) run.name = std::string(line.substr(8));
      continue;
    }
    if (line.empty()) continue;
    std::vector<std::string_view> cells;
    std::size_t c = 0;
    while (true) {
      const std::size_t comma = line.find(',', c);
      cells.push_back(line.substr(c, comma == std::string_view::npos ? comma : comma - c));
      if (comma == std::string_view::npos) break;
      c = comma + 1;
    }
    const auto where = core::where(source, static_cast<std::size_t>(line_no));
    if (!header) {
      std::string h;
      for (auto cell : cells) {
        while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
        while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
        h += (h.empty() ? "" : ",") + std::string(cell);
      }
      if (h != "t_s,x_m,y_m") {
        throw core::InputError(where,
                               "expected the header t_s,x_m,y_m (time in s, course x and y "
                               "in m), got \"" +
                                   std::string(line.substr(0, 80)) + "\"");
      }
      header = true;
      continue;
    }
    check_count(run, run.fixes.size() + 1, line_no);
    if (cells.size() != 3) {
      throw core::InputError(
          where, "expected 3 numbers t_s,x_m,y_m, got " + std::to_string(cells.size()) + " fields");
    }
    const auto t = parse_double(cells[0]), x = parse_double(cells[1]), y = parse_double(cells[2]);
    if (!t || !x || !y) {
      throw core::InputError(where, "expected 3 finite numbers t_s,x_m,y_m, got \"" +
                                        std::string(line.substr(0, 80)) + "\"");
    }
    run.fixes.push_back({0, *x, *y, line_no});
    abs_t.push_back(*t);
  }
  if (!header) throw core::InputError(source, "empty run file: expected the header t_s,x_m,y_m");
  check_times(run, abs_t);
  return run;
}

RunTrack load_run(const std::string& path_or_embedded, const ski::Course& course) {
  std::string text;
  const bool embedded = path_or_embedded.rfind("embedded:", 0) == 0;
  if (embedded) {
    const auto f = core::find_embedded(embedded::examples(), path_or_embedded.substr(9));
    if (!f) throw core::InputError(path_or_embedded, "no embedded run of that name");
    text = std::string(f->data);
  } else {
    text = core::read_file(path_or_embedded, kMaxRunBytes);
    if (is_fit(path_or_embedded, text)) return fit_run(path_or_embedded, course);
  }
  std::size_t first = text.find_first_not_of(" \t\r\n");
  // A UTF-8 byte-order mark before the XML declaration.
  if (first != std::string::npos && text.compare(first, 3, "\xEF\xBB\xBF") == 0) first += 3;
  if (first == std::string::npos || text[first] != '<')
    return parse_csv_run(text, path_or_embedded);
  XmlRun x{text, path_or_embedded, {}};
  load_xml(x);
  if (local(x.doc.document_element().name()) == "TrainingCenterDatabase") return tcx_run(x, course);
  return gpx_run(x, course);
}

}  // namespace optiline::coach
