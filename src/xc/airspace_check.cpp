// The airspace check (design note src/xc/AIRSPACE.md). Only airspaces whose box meets the
// track's box are densified; their fixes are found through a box index over fix ranges (the
// idea of the solver's box tree, in lat/lon), and each candidate fix is tested by the even-odd
// rule on the boundary in (lon, lat), which the densification keeps within centimetres of
// the geodesic boundary.
#include "xc/airspace_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "xc/igc_parser.hpp"

namespace optiline::xc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kLeafFixes = 32;

/** A tree of lat/lon boxes over consecutive fix ranges (a track's neighbouring fixes are
 *  neighbours in space, so a few boxes cover it tightly). */
class FixBoxTree {
 public:
  FixBoxTree(const std::vector<double>& lat, const std::vector<double>& lon)
      : lat_(lat), lon_(lon) {
    if (!lat.empty()) build(0, lat.size());
  }
  /** The track's whole box. */
  geo::BoundingBox box() const { return nodes_.empty() ? geo::BoundingBox{} : nodes_[0].box; }
  /** Calls f(i) for every fix i, in ascending order, whose leaf box meets `b`. */
  template <typename F>
  void query(const geo::BoundingBox& b, F&& f) const {
    if (!nodes_.empty()) visit(0, b, f);
  }

 private:
  struct Node {
    geo::BoundingBox box;
    std::size_t first = 0, end = 0;
    std::size_t left = 0, right = 0;  // 0: a leaf (node 0 is the root, never a child)
  };
  std::size_t build(std::size_t first, std::size_t end) {
    const std::size_t k = nodes_.size();
    nodes_.emplace_back();
    nodes_[k].first = first;
    nodes_[k].end = end;
    if (end - first <= kLeafFixes) {
      for (std::size_t i = first; i < end; ++i) nodes_[k].box.extend(geo::LatLon{lat_[i], lon_[i]});
      return k;
    }
    const std::size_t mid = first + (end - first) / 2;
    const std::size_t l = build(first, mid), r = build(mid, end);
    nodes_[k].left = l;
    nodes_[k].right = r;
    nodes_[k].box.extend(nodes_[l].box);
    nodes_[k].box.extend(nodes_[r].box);
    return k;
  }
  template <typename F>
  void visit(std::size_t k, const geo::BoundingBox& b, F& f) const {
    const Node& n = nodes_[k];
    if (!n.box.intersects(b)) return;
    if (n.left == 0) {
      for (std::size_t i = n.first; i < n.end; ++i) f(i);
      return;
    }
    visit(n.left, b, f);
    visit(n.right, b, f);
  }
  const std::vector<double>& lat_;
  const std::vector<double>& lon_;
  std::vector<Node> nodes_;
};

/** The even-odd rule in (lon, lat) on a closed ring (first point not repeated), with the edges
 *  binned by latitude: a fix's horizontal ray can only cross the edges whose latitude range
 *  holds it, so only its bin's edges are tested. */
class RingIndex {
 public:
  explicit RingIndex(const std::vector<geo::LatLon>& ring) : ring_(ring) {
    for (const geo::LatLon& p : ring) box_.extend(p);
    const std::size_t bins = std::clamp<std::size_t>(ring.size() / 4, 1, 512);
    const double span = box_.lat_max_deg - box_.lat_min_deg;
    scale_ = span > 0 ? static_cast<double>(bins) / span : 0;
    bins_.resize(bins);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const double a = ring[i].lat_deg, b = ring[i == 0 ? ring.size() - 1 : i - 1].lat_deg;
      for (std::size_t k = bin(std::min(a, b)); k <= bin(std::max(a, b)); ++k) {
        bins_[k].push_back(i);
      }
    }
  }
  /** The ring's box. */
  const geo::BoundingBox& box() const noexcept { return box_; }
  /** Inside by the even-odd rule. */
  bool contains(double lat, double lon) const noexcept {
    if (!box_.contains(geo::LatLon{lat, lon})) return false;
    bool in = false;
    for (std::size_t i : bins_[bin(lat)]) {
      const geo::LatLon& a = ring_[i];
      const geo::LatLon& b = ring_[i == 0 ? ring_.size() - 1 : i - 1];
      if ((a.lat_deg > lat) != (b.lat_deg > lat)) {
        const double x =
            a.lon_deg + (lat - a.lat_deg) * (b.lon_deg - a.lon_deg) / (b.lat_deg - a.lat_deg);
        if (lon < x) in = !in;
      }
    }
    return in;
  }

 private:
  std::size_t bin(double lat) const noexcept {
    const double k = std::floor((lat - box_.lat_min_deg) * scale_);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(bins_.size() - 1)));
  }
  const std::vector<geo::LatLon>& ring_;
  geo::BoundingBox box_;
  double scale_ = 0;
  std::vector<std::vector<std::size_t>> bins_;
};

/** The altitudes limits are compared with, per fix. */
struct TrackAltitudes {
  const std::vector<double>* amsl = nullptr;      ///< GNSS altitude (or pressure without one)
  const std::vector<double>* pressure = nullptr;  ///< pressure altitude (or GNSS without one)
  bool amsl_substituted = false, pressure_substituted = false;
};

TrackAltitudes track_altitudes(const model::XcTrack& t) {
  TrackAltitudes a;
  const bool gnss = t.alt_source == model::XcAltitudeSource::kGnss;
  a.amsl = &t.alt_m;
  a.amsl_substituted = !gnss;
  if (!t.pressure_alt_m.empty()) {
    a.pressure = &t.pressure_alt_m;
  } else {
    a.pressure = &t.alt_m;
    a.pressure_substituted = gnss;
  }
  return a;
}

bool needs_terrain(const AltitudeLimit& l) { return l.ref == LimitRef::kAgl; }

/** The fix's height above (sign +) or below the limit, m: +inf / -inf for unlimited and ground
 *  limits. `ground` is the terrain elevation (only read for AGL limits). */
double above_limit(const AltitudeLimit& l, const TrackAltitudes& alt, std::size_t i,
                   double ground) {
  switch (l.ref) {
    case LimitRef::kGround:
      return kInf;
    case LimitRef::kUnlimited:
      return -kInf;
    case LimitRef::kAmsl:
      return (*alt.amsl)[i] - l.m;
    case LimitRef::kFlightLevel:
      return (*alt.pressure)[i] - l.m;
    case LimitRef::kAgl:
      return (*alt.amsl)[i] - (ground + l.m);
  }
  return 0;
}

/** The limit as an altitude for the barogram, m (none: ground, unlimited, AGL). */
std::optional<double> drawn_altitude(const AltitudeLimit& l) {
  if (l.ref == LimitRef::kAmsl || l.ref == LimitRef::kFlightLevel) return l.m;
  return std::nullopt;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/** Consecutive runs of the ascending indices `idx` as [first, last] pairs. */
std::vector<std::pair<std::size_t, std::size_t>> runs_of(const std::vector<std::size_t>& idx) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i : idx) {
    if (!runs.empty() && runs.back().second + 1 == i) {
      runs.back().second = i;
    } else {
      runs.emplace_back(i, i);
    }
  }
  return runs;
}

/** The check of one airspace whose box meets the track's. */
class OneAirspace {
 public:
  OneAirspace(const Airspace& a, const model::XcTrack& t, const std::string& date,
              const TrackAltitudes& alt, const AirspaceCheckOptions& o)
      : a_(a), t_(t), date_(date), alt_(alt), o_(o) {}

  void run(const FixBoxTree& index, model::XcAirspaceCheck& out, bool& used_pressure,
           bool& used_amsl) {
    model::XcAirspaceShape shape = shape_of();
    const std::vector<geo::LatLon> ring = airspace_boundary(a_);
    const RingIndex shape_index(ring);
    std::vector<std::size_t> inside;
    index.query(shape_index.box(), [&](std::size_t i) {
      if (shape_index.contains(t_.lat[i], t_.lon[i])) inside.push_back(i);
    });
    for (const auto& [f, l] : runs_of(inside)) shape.spans.push_back({t_.t_s[f], t_.t_s[l]});
    shape.lat.reserve(ring.size());
    for (const geo::LatLon& p : ring) {  // to 1e-6 degrees (0.1 m): the plates' data
      shape.lat.push_back(std::round(p.lat_deg * 1e6) / 1e6);
      shape.lon.push_back(std::round(p.lon_deg * 1e6) / 1e6);
    }
    if (!inside.empty()) {
      if (agl() && !o_.ground) {
        shape.skipped = true;
        out.skipped.push_back({a_.name, "AGL/ASFC limit (" + agl_text() +
                                            ") needs a terrain (--terrain FILE), none was given"});
      } else {
        std::size_t unknown = 0;
        if (auto v = vertical(inside, used_pressure, used_amsl, unknown)) {
          shape.violated = true;
          out.violations.push_back(std::move(*v));
        }
        if (unknown > 0) out.skipped.push_back({a_.name, unknown_text(unknown, inside.size())});
      }
    }
    out.shapes.push_back(std::move(shape));
  }

 private:
  bool agl() const { return needs_terrain(a_.floor) || needs_terrain(a_.ceiling); }
  const std::string& agl_text() const {
    return needs_terrain(a_.floor) ? a_.floor.text : a_.ceiling.text;
  }
  std::string unknown_text(std::size_t unknown, std::size_t inside) const {
    return "AGL/ASFC limit (" + agl_text() + "): " + std::to_string(unknown) + " of the " +
           std::to_string(inside) +
           " fixes inside horizontally have no ground height (outside the terrain or over no "
           "data) and were not judged";
  }

  model::XcAirspaceShape shape_of() const {
    model::XcAirspaceShape s;
    s.name = a_.name;
    s.cls = airspace_class_label(a_);
    s.floor = a_.floor.text;
    s.ceiling = a_.ceiling.text;
    s.floor_m = drawn_altitude(a_.floor);
    s.ceiling_m = drawn_altitude(a_.ceiling);
    return s;
  }

  /** The violation among the horizontally inside fixes, or none when all are above or below. */
  /** `unknown` counts the fixes an AGL limit could not be judged at (no ground height). */
  std::optional<model::XcAirspaceViolation> vertical(const std::vector<std::size_t>& horiz,
                                                     bool& used_pressure, bool& used_amsl,
                                                     std::size_t& unknown) const {
    std::vector<std::size_t> in;
    double deepest = -kInf;
    std::size_t deepest_fix = 0;
    for (std::size_t i : horiz) {
      double ground = 0;
      if (agl()) {
        const auto g = o_.ground(geo::LatLon{t_.lat[i], t_.lon[i]});
        if (!g) {
          ++unknown;  // outside the terrain or no data: not judged at this fix
          continue;
        }
        ground = *g;
      }
      const double over_floor = above_limit(a_.floor, alt_, i, ground);
      const double under_ceiling = -above_limit(a_.ceiling, alt_, i, ground);
      if (!(over_floor > 0 && under_ceiling > 0)) continue;
      in.push_back(i);
      const double depth = std::min(over_floor, under_ceiling);
      if (depth > deepest) {
        deepest = depth;
        deepest_fix = i;
      }
    }
    used_pressure = used_pressure || a_.floor.ref == LimitRef::kFlightLevel ||
                    a_.ceiling.ref == LimitRef::kFlightLevel;
    used_amsl = used_amsl || a_.floor.ref == LimitRef::kAmsl || a_.ceiling.ref == LimitRef::kAmsl;
    if (in.empty()) return std::nullopt;
    model::XcAirspaceViolation v;
    v.name = a_.name;
    v.cls = airspace_class_label(a_);
    v.floor = a_.floor.text;
    v.ceiling = a_.ceiling.text;
    v.enter_utc = fix_time_utc(date_, t_.t_s[in.front()]);
    v.exit_utc = fix_time_utc(date_, t_.t_s[in.back()]);
    v.entries = static_cast<std::int64_t>(runs_of(in).size());
    v.fixes_inside = static_cast<std::int64_t>(in.size());
    if (std::isfinite(deepest)) v.max_vertical_inside_m = std::round(deepest * 10) / 10;
    v.deepest_lat = t_.lat[deepest_fix];
    v.deepest_lon = t_.lon[deepest_fix];
    v.deepest_t_s = t_.t_s[deepest_fix];
    const bool fl = a_.floor.ref == LimitRef::kFlightLevel ||
                    (a_.ceiling.ref == LimitRef::kFlightLevel && a_.floor.ref != LimitRef::kAmsl);
    v.deepest_alt_m = (fl ? *alt_.pressure : *alt_.amsl)[deepest_fix];
    return v;
  }

  const Airspace& a_;
  const model::XcTrack& t_;
  const std::string& date_;
  const TrackAltitudes& alt_;
  const AirspaceCheckOptions& o_;
};

}  // namespace

AirspaceSet read_airspace_files(const std::vector<std::string>& paths) {
  AirspaceSet set;
  for (const std::string& p : paths) {
    std::vector<Airspace> more = read_openair(p);
    set.files.push_back(p);
    set.airspaces.insert(set.airspaces.end(), std::make_move_iterator(more.begin()),
                         std::make_move_iterator(more.end()));
  }
  return set;
}

bool airspace_selected(const Airspace& a, const std::vector<std::string>& classes) {
  if (classes.empty()) return true;
  const std::string c = lower(a.cls), t = lower(a.type);
  return std::any_of(classes.begin(), classes.end(), [&](const std::string& k) {
    const std::string l = lower(k);
    return l == c || (!t.empty() && l == t);
  });
}

std::vector<std::string> split_class_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    std::string item = text.substr(pos, end - pos);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
    pos = end + 1;
  }
  return out;
}

model::XcAirspaceCheck check_airspace(const AirspaceSet& set, const model::XcTrack& track,
                                      const std::string& date, const AirspaceCheckOptions& options,
                                      std::vector<model::XcDiagnostic>& diagnostics) {
  model::XcAirspaceCheck out;
  out.files = set.files;
  out.airspaces_read = static_cast<std::int64_t>(set.airspaces.size());
  out.classes = options.classes;
  const FixBoxTree index(track.lat, track.lon);
  const geo::BoundingBox track_box = index.box();
  const TrackAltitudes alt = track_altitudes(track);
  bool used_pressure = false, used_amsl = false;
  for (const Airspace& a : set.airspaces) {
    if (track_box.empty() || !a.box.intersects(track_box)) continue;
    if (!airspace_selected(a, options.classes)) continue;
    OneAirspace(a, track, date, alt, options).run(index, out, used_pressure, used_amsl);
  }
  std::stable_sort(out.violations.begin(), out.violations.end(),
                   [](const auto& x, const auto& y) { return x.enter_utc < y.enter_utc; });
  if (used_pressure && alt.pressure_substituted) {
    diagnostics.push_back({0, model::XcSeverity::kWarning,
                           "airspace: the file's pressure altitude is all zero, so flight-level "
                           "limits were compared with the GNSS altitude"});
  }
  if (used_amsl && alt.amsl_substituted) {
    diagnostics.push_back({0, model::XcSeverity::kWarning,
                           "airspace: the file has no GNSS altitude, so AMSL limits were "
                           "compared with the pressure altitude"});
  }
  return out;
}

void check_score_airspace(model::XcScore& score, const AirspaceSet& set,
                          const AirspaceCheckOptions& options) {
  score.airspace = check_airspace(set, score.track, score.date, options, score.diagnostics);
}

}  // namespace optiline::xc
