// The OpenAir reader (design note src/xc/AIRSPACE.md). Format: WinPilot's "OpenAir airspace
// and terrain description language" (1998) and Naviter's extended OpenAir (AY type, AF
// frequency, AG call sign, AI identifier records). V D= resets to clockwise at each AC, as the
// openAIP parser does; so does V X=, so a circle never inherits the previous airspace's centre.
#include "xc/openair.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "xc/igc_parser.hpp"

namespace optiline::xc {
namespace {

constexpr double kMetresPerNm = 1852.0;
constexpr double kMetresPerFoot = 0.3048;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

/** A number at the front of `s` (consumed), or none. */
std::optional<double> take_number(std::string_view& s) {
  s = trim(s);
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || !std::isfinite(v)) return std::nullopt;
  s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()));
  return v;
}

/** "DD:MM:SS.s" or "DD:MM.mmm" followed by a hemisphere letter (consumed), in degrees. */
double take_angle(std::string_view& s, const char* hemispheres, double max_deg,
                  const std::string& where) {
  const auto bad = [&](const std::string& why) -> double {
    throw core::InputError(
        where, "bad coordinate: " + why + " (expected DD:MM:SS or DD:MM.mmm and N/S, E/W)");
  };
  double parts[3] = {0, 0, 0};
  int n = 0;
  for (; n < 3; ++n) {
    s = trim(s);
    if (s.empty() || !std::isdigit(static_cast<unsigned char>(s.front()))) break;
    const auto v = take_number(s);
    if (!v || *v < 0) bad("a number was expected");
    parts[n] = *v;
    if (s.empty() || s.front() != ':') {
      ++n;
      break;
    }
    s.remove_prefix(1);
  }
  if (n < 2) bad("degrees and minutes are needed");
  if (parts[1] >= 60 || parts[2] >= 60) bad("minutes and seconds must be below 60");
  if (n == 3 && parts[1] != std::floor(parts[1])) bad("decimal minutes with seconds");
  s = trim(s);
  if (s.empty()) bad("the hemisphere letter is missing");
  const char h = static_cast<char>(std::toupper(static_cast<unsigned char>(s.front())));
  if (h != hemispheres[0] && h != hemispheres[1]) {
    bad(std::string("expected ") + hemispheres[0] + " or " + hemispheres[1]);
  }
  s.remove_prefix(1);
  const double deg = parts[0] + parts[1] / 60 + parts[2] / 3600;
  if (deg > max_deg) bad("out of range");
  return h == hemispheres[0] ? deg : -deg;
}

/** The azimuth (degrees) and distance (m) of `p` from `c` on WGS84. */
void azimuth_distance(geo::LatLon c, geo::LatLon p, double& az_deg, double& s_m) {
  double azi2 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(c.lat_deg, c.lon_deg, p.lat_deg, p.lon_deg, s_m, az_deg,
                                           azi2);
}

/** The signed sweep from `from` to `to` (degrees) turning clockwise (+) or not; a zero sweep
 *  is a whole turn. */
double sweep_between(double from_deg, double to_deg, bool clockwise) {
  double d = std::fmod(clockwise ? to_deg - from_deg : from_deg - to_deg, 360.0);
  if (d <= 1e-9) d += 360;
  return clockwise ? d : -d;
}

/** Grows `box` to hold a circle of `radius_m` about `c` (a lat/lon box around it, with 1%
 *  to spare for the ellipsoid's radii of curvature). */
void extend_by_circle(geo::BoundingBox& box, geo::LatLon c, double radius_m) {
  geo::BoundingBox circle;
  circle.extend(c);
  box.extend(circle.expanded_km(radius_m * 1.01 / 1000));
}

/** The state of the reader between records. */
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  void record(std::string_view line, std::size_t n) {
    line_ = n;
    line = trim(line);
    if (line.empty() || line.front() == '*') return;
    const std::string key = upper(line.substr(0, std::min<std::size_t>(2, line.size())));
    std::string_view rest = line.size() > 2 ? trim(line.substr(2)) : std::string_view{};
    if (key == "AC") return begin(rest);
    // WinPilot drawing records (pen, brush, labels) say nothing about the airspace.
    if (key == "SP" || key == "SB" || key == "TO" || key == "TC") return;
    if (!current_) fail("a " + key + " record before the first AC record");
    if (key == "AN") {
      current_->name = std::string(rest);
    } else if (key == "AY") {
      current_->type = std::string(rest);
    } else if (key == "AF" || key == "AG" || key == "AI" || key == "AA") {
      // Frequency, call sign, identifier, activation: not needed for the check.
    } else if (key == "AL" || key == "AH") {
      limit(key == "AL" ? current_->floor : current_->ceiling, rest,
            key == "AL" ? have_floor_ : have_ceiling_);
    } else if (key[0] == 'V' && (key.size() == 1 || key[1] == ' ')) {
      variable(trim(line.substr(1)));
    } else if (key == "DP") {
      BoundaryPiece p;
      p.point = parse_openair_coordinate(rest, here());
      current_->box.extend(p.point);
      current_->pieces.push_back(p);
    } else if (key == "DC") {
      const double r = radius_m(rest);
      add_arc(0, 360, r, r);
    } else if (key == "DA") {
      arc_by_angles(rest);
    } else if (key == "DB") {
      arc_by_points(rest);
    } else if (key == "DY") {
      fail("airway segments (DY) are not supported");
    } else {
      fail("unknown record \"" + key +
           "\" (expected AC, AN, AL, AH, AY, AF, AG, AI, V, DP, DC, "
           "DA or DB)");
    }
  }

  std::vector<Airspace> finish() {
    end_current();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw core::InputError(here(), why); }
  std::string here() const { return core::where(path_, line_); }

  void begin(std::string_view cls) {
    end_current();
    current_ = Airspace{};
    current_->cls = std::string(cls);
    current_->file = path_;
    current_->line = line_;
    clockwise_ = true;
    centre_.reset();
    have_floor_ = have_ceiling_ = false;
    if (cls.empty()) fail("AC needs a class");
  }

  void end_current() {
    if (!current_) return;
    const std::string at = core::where(path_, current_->line);
    const std::string name = "airspace \"" + current_->name + "\"";
    if (current_->name.empty()) throw core::InputError(at, "airspace without an AN name");
    if (!have_floor_) throw core::InputError(at, name + " has no AL floor");
    if (!have_ceiling_) throw core::InputError(at, name + " has no AH ceiling");
    const bool has_arc = std::any_of(current_->pieces.begin(), current_->pieces.end(),
                                     [](const BoundaryPiece& p) { return p.arc; });
    if (!has_arc && current_->pieces.size() < 3) {
      throw core::InputError(at, name + " has fewer than 3 DP points and no DA, DB or DC");
    }
    out_.push_back(std::move(*current_));
    current_.reset();
  }

  void limit(AltitudeLimit& l, std::string_view text, bool& have) {
    if (have) fail("a second limit of the same kind in one airspace");
    l = parse_altitude_limit(text, here());
    have = true;
  }

  void variable(std::string_view v) {
    const auto eq = v.find('=');
    if (eq == std::string_view::npos) fail("a V record needs NAME=VALUE");
    const std::string name = upper(trim(v.substr(0, eq)));
    const std::string_view value = trim(v.substr(eq + 1));
    if (name == "X") {
      centre_ = parse_openair_coordinate(value, here());
    } else if (name == "D") {
      if (value != "+" && value != "-") fail("V D= must be + (clockwise) or - (anticlockwise)");
      clockwise_ = value == "+";
    } else if (name != "W" && name != "Z") {
      fail("unknown variable V " + name + "= (expected X, D, W or Z)");
    }
  }

  geo::LatLon centre() const {
    if (!centre_) fail("an arc or circle before any V X= centre in this airspace");
    return *centre_;
  }

  double radius_m(std::string_view text) const {
    const auto r = take_number(text);
    if (!r || *r <= 0 || !trim(text).empty()) fail("expected a radius in nautical miles > 0");
    return *r * kMetresPerNm;
  }

  void add_arc(double from_az, double sweep, double r0, double r1) {
    BoundaryPiece p;
    p.arc = true;
    p.centre = centre();
    p.from_az_deg = from_az;
    p.sweep_deg = sweep;
    p.from_radius_m = r0;
    p.to_radius_m = r1;
    extend_by_circle(current_->box, p.centre, std::max(r0, r1));
    current_->pieces.push_back(p);
  }

  void arc_by_angles(std::string_view rest) {
    double v[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const auto x = take_number(rest);
      rest = trim(rest);
      const bool sep_ok = k < 2 ? !rest.empty() && rest.front() == ',' : rest.empty();
      if (!x || !sep_ok) fail("DA needs radius (NM), start and end bearings (degrees)");
      if (k < 2) rest.remove_prefix(1);
      v[k] = *x;
    }
    if (v[0] <= 0) fail("DA radius must be > 0");
    const double r = v[0] * kMetresPerNm;
    add_arc(v[1], sweep_between(v[1], v[2], clockwise_), r, r);
  }

  void arc_by_points(std::string_view rest) {
    const auto comma = rest.find(',');
    if (comma == std::string_view::npos) fail("DB needs two coordinates separated by a comma");
    const geo::LatLon a = parse_openair_coordinate(rest.substr(0, comma), here());
    const geo::LatLon b = parse_openair_coordinate(rest.substr(comma + 1), here());
    const geo::LatLon c = centre();
    double az0 = 0, r0 = 0, az1 = 0, r1 = 0;
    azimuth_distance(c, a, az0, r0);
    azimuth_distance(c, b, az1, r1);
    if (r0 <= 0 || r1 <= 0) fail("a DB end point lies on the centre");
    add_arc(az0, sweep_between(az0, az1, clockwise_), r0, r1);
    BoundaryPiece& p = current_->pieces.back();
    p.exact_ends = true;
    p.point = a;
    p.to_point = b;
  }

  std::string path_;
  std::size_t line_ = 0;
  std::optional<Airspace> current_;
  std::optional<geo::LatLon> centre_;
  bool clockwise_ = true;
  bool have_floor_ = false, have_ceiling_ = false;
  std::vector<Airspace> out_;
};

/** Appends the densified arc `p` to `ring`. */
void densify_arc(const BoundaryPiece& p, std::vector<geo::LatLon>& ring) {
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  const double r = std::max(p.from_radius_m, p.to_radius_m);
  // The sagitta of a chord subtending angle t on radius r is r (1 - cos(t / 2)).
  const double by_error = 2 * std::acos(std::max(-1.0, 1 - kArcChordErrorM / r));
  const double step_rad = std::min(by_error, kMaxBoundaryPieceM / r);
  const double sweep_rad = std::abs(p.sweep_deg) * M_PI / 180;
  const int n = std::max(2, static_cast<int>(std::ceil(sweep_rad / step_rad)));
  const bool closed = std::abs(std::abs(p.sweep_deg) - 360) < 1e-9 && !p.exact_ends;
  for (int k = 0; k <= n; ++k) {
    if (closed && k == n) break;  // a circle's last point is its first
    if (p.exact_ends && (k == 0 || k == n)) {
      ring.push_back(k == 0 ? p.point : p.to_point);
      continue;
    }
    const double f = static_cast<double>(k) / n;
    const double az = p.from_az_deg + p.sweep_deg * f;
    const double radius = p.from_radius_m + (p.to_radius_m - p.from_radius_m) * f;
    geo::LatLon q;
    g.Direct(p.centre.lat_deg, p.centre.lon_deg, az, radius, q.lat_deg, q.lon_deg);
    ring.push_back(q);
  }
}

/** Appends the points strictly between `a` and `b` on their geodesic, at most
 *  kMaxBoundaryPieceM apart. */
void densify_edge(geo::LatLon a, geo::LatLon b, std::vector<geo::LatLon>& ring) {
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  double s = 0, az1 = 0, az2 = 0;
  g.Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s, az1, az2);
  const int n = static_cast<int>(std::ceil(s / kMaxBoundaryPieceM));
  if (n <= 1) return;
  const GeographicLib::GeodesicLine line = g.Line(a.lat_deg, a.lon_deg, az1);
  for (int k = 1; k < n; ++k) {
    geo::LatLon q;
    line.Position(s * k / n, q.lat_deg, q.lon_deg);
    ring.push_back(q);
  }
}

}  // namespace

AltitudeLimit parse_altitude_limit(std::string_view text, const std::string& where) {
  AltitudeLimit l;
  l.text = std::string(trim(text));
  const std::string u = upper(l.text);
  if (u == "GND" || u == "SFC" || u == "GROUND") return l;
  if (u == "UNL" || u == "UNLIM" || u == "UNLIMITED") {
    l.ref = LimitRef::kUnlimited;
    return l;
  }
  std::string_view s = u;
  const auto bad = [&]() -> AltitudeLimit {
    throw core::InputError(where, "bad altitude limit \"" + l.text +
                                      "\" (expected GND, SFC, UNL, FL n, or a height in ft or m "
                                      "with AMSL, MSL, AGL or ASFC)");
  };
  if (s.rfind("FL", 0) == 0) {
    s.remove_prefix(2);
    const auto fl = take_number(s);
    if (!fl || *fl < 0 || !trim(s).empty()) return bad();
    l.ref = LimitRef::kFlightLevel;
    l.m = *fl * 100 * kMetresPerFoot;
    return l;
  }
  const auto v = take_number(s);
  if (!v) return bad();
  s = trim(s);
  double unit = kMetresPerFoot;  // OpenAir heights are feet unless marked
  if (s.rfind("FT", 0) == 0) {
    s.remove_prefix(2);
  } else if (s.rfind("F", 0) == 0 && (s.size() == 1 || s[1] == ' ')) {
    s.remove_prefix(1);
  } else if (s.rfind("M", 0) == 0 && (s.size() == 1 || s[1] == ' ')) {
    s.remove_prefix(1);
    unit = 1;
  }
  const std::string_view ref = trim(s);
  l.m = *v * unit;
  if (ref.empty() || ref == "AMSL" || ref == "MSL" || ref == "ALT") {
    l.ref = LimitRef::kAmsl;
  } else if (ref == "AGL" || ref == "ASFC" || ref == "SFC" || ref == "GND") {
    l.ref = *v == 0 ? LimitRef::kGround : LimitRef::kAgl;
  } else {
    return bad();
  }
  return l;
}

geo::LatLon parse_openair_coordinate(std::string_view text, const std::string& where) {
  std::string_view s = trim(text);
  geo::LatLon p;
  p.lat_deg = take_angle(s, "NS", 90, where);
  s = trim(s);
  if (!s.empty() && s.front() == ',') s.remove_prefix(1);
  p.lon_deg = take_angle(s, "EW", 180, where);
  if (!trim(s).empty()) {
    throw core::InputError(
        where, "unexpected text after the coordinate: \"" + std::string(trim(s)) + "\"");
  }
  return p;
}

std::vector<Airspace> parse_openair(std::string_view text, const std::string& path) {
  const std::string decoded = is_valid_utf8(text) ? std::string(text) : windows1252_to_utf8(text);
  Reader reader(path);
  std::size_t n = 0, pos = 0;
  std::string_view all = decoded;
  if (all.rfind("\xEF\xBB\xBF", 0) == 0) all.remove_prefix(3);  // a UTF-8 byte order mark
  while (pos <= all.size()) {
    const std::size_t end = std::min(all.find('\n', pos), all.size());
    reader.record(all.substr(pos, end - pos), ++n);
    pos = end + 1;
  }
  return reader.finish();
}

std::vector<Airspace> read_openair(const std::string& path) {
  return parse_openair(core::read_file(path, kMaxOpenAirBytes), path);
}

std::vector<geo::LatLon> airspace_boundary(const Airspace& a) {
  std::vector<geo::LatLon> ring;
  for (const BoundaryPiece& p : a.pieces) {
    const std::size_t before = ring.size();
    if (p.arc) {
      densify_arc(p, ring);
    } else {
      ring.push_back(p.point);
    }
    // Split the straight edge that led to this piece along its geodesic.
    if (before > 0 && ring.size() > before) {
      std::vector<geo::LatLon> mid;
      densify_edge(ring[before - 1], ring[before], mid);
      ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(before), mid.begin(), mid.end());
    }
  }
  if (ring.size() >= 2) densify_edge(ring.back(), ring.front(), ring);  // the closing edge
  return ring;
}

std::string airspace_class_label(const Airspace& a) {
  return a.type.empty() || upper(a.type) == upper(a.cls) ? a.cls : a.cls + " (" + a.type + ")";
}

}  // namespace optiline::xc
