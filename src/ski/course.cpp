// Course file parsing and validation, format "optiline-course/1" (src/ski/README.md §Course file).
// Every field is checked; every error is an InputError at "file#/json/pointer" (or "file:line" for
// JSON syntax) saying what was expected, so a user can fix a file without reading the source.
#include "ski/course.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <numbers>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "core/text.hpp"
#include "model/json.hpp"
#include "ski/course_geo.hpp"
#include "ski/limits.hpp"
#include "ski/surface.hpp"

OPTILINE_DECLARE_EMBEDDED(examples)

namespace optiline::ski {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxCourseBytes = 16u << 20;
constexpr const char* kFormat = "optiline-course/1";

using core::JsonObjectReader;

/** Numbers in messages, as the JSON reader writes them. */
std::string fmt(double v) { return core::json_number_text(v); }

/** A gate as the user counts them (1-based). */
std::string gate_name(std::size_t gi) { return "gate " + std::to_string(gi + 1); }

/** The panel a gate stands on its row: from the pole across its gate line, m. */
std::pair<double, double> panel(const Gate& g) {
  return {std::min(g.x_m, g.line_x_min_m), std::max(g.x_m, g.line_x_max_m)};
}

/** Gate gi lies below the gate before it; on one row, their panels overlapping is named so. */
void check_below_previous(const JsonObjectReader& r, const Gate& prev, const Gate& g,
                          std::size_t gi) {
  if (g.y_m > prev.y_m) return;
  const auto [a0, a1] = panel(prev);
  const auto [b0, b1] = panel(g);
  if (g.y_m == prev.y_m && b0 <= a1 && a0 <= b1) {
    r.fail("y", "the panels of " + gate_name(gi - 1) + " (x " + fmt(a0) + " to " + fmt(a1) +
                    ") and " + gate_name(gi) + " (x " + fmt(b0) + " to " + fmt(b1) +
                    ") overlap on the row y = " + fmt(g.y_m) +
                    ": each gate must lie below the one before it");
  }
  r.fail("y", gate_name(gi) + " y " + fmt(g.y_m) + " must be greater than " + fmt(prev.y_m) + " (" +
                  gate_name(gi - 1) + ", the previous gate)");
}

/** Where a line may be on the last row passed (start, then each gate), moving on no flatter
 *  than kMaxTraverseDeg from the fall line: a gate or the finish it cannot reach inside the
 *  corridor is refused, naming it and the row before it. */
class Reach {
 public:
  Reach(const Course& c, std::string corridor)
      : lo_(c.start_x_m), hi_(c.start_x_m), y_(c.start_y_m), corridor_(std::move(corridor)) {}

  /** Passes the row at y between x0 and x1 (a gate's line or the finish line). */
  void pass(const JsonObjectReader& r, std::string_view key, double y, double x0, double x1,
            const std::string& name) {
    const double dy = y - y_;
    const double across = std::max(x0 - hi_, lo_ - x1);  // the least move across, m
    if (dy > 0 && across > 0 && across > dy * std::tan(kMaxTraverseDeg * kDegree)) {
      r.fail(key, name + " cannot be reached from " + from_ + " inside the corridor " + corridor_ +
                      ": the line must move " + core::format_fixed(across, 2) + " m across in " +
                      core::format_fixed(dy, 2) + " m down the slope, " +
                      core::format_fixed(std::atan2(across, dy) / kDegree, 1) +
                      " deg from the fall line (at most " + fmt(kMaxTraverseDeg) + ")");
    }
    const double reach = std::max(dy, 0.0) * std::tan(kMaxTraverseDeg * kDegree);
    lo_ = std::max(x0, lo_ - reach);
    hi_ = std::min(x1, hi_ + reach);
    y_ = y;
    from_ = name;
  }

 private:
  static constexpr double kDegree = std::numbers::pi / 180;
  double lo_, hi_, y_;
  std::string corridor_, from_ = "the start";
};

void parse_skier(const JsonObjectReader& r, Skier& s) {
  r.only({"mu", "k", "g", "carry"});
  s.mu = r.number("mu", s.mu);
  if (s.mu < 0) r.fail("mu", "friction must be >= 0, got " + fmt(s.mu));
  s.k_per_m = r.number("k", s.k_per_m);
  if (s.k_per_m < 0) r.fail("k", "drag k must be >= 0 (1/m), got " + fmt(s.k_per_m));
  s.g_mps2 = r.number("g", s.g_mps2);
  if (!(s.g_mps2 > 0)) r.fail("g", "gravity must be > 0 (m/s^2), got " + fmt(s.g_mps2));
  s.carry = r.number("carry", s.carry);
  if (!(s.carry > 0 && s.carry <= 1))
    r.fail("carry", "carry must be in (0, 1], got " + fmt(s.carry));
}

void parse_penalty(const JsonObjectReader& r, TurnPenalty& p) {
  r.only({"upper", "lower", "power"});
  p.upper = r.number("upper", p.upper);
  if (!(p.upper >= -1 && p.upper <= 1))
    r.fail("upper", "upper must be a cosine in [-1, 1], got " + fmt(p.upper));
  p.lower = r.number("lower", p.lower);
  if (!(p.lower >= -1 && p.lower <= 1))
    r.fail("lower", "lower must be a cosine in [-1, 1], got " + fmt(p.lower));
  if (p.lower > p.upper)
    r.fail("lower", "lower (" + fmt(p.lower) + ") must not exceed upper (" + fmt(p.upper) + ")");
  p.power = r.number("power", p.power);
  if (!(p.power >= 0 && p.power <= 1000))
    r.fail("power", "power must be in [0, 1000], got " + fmt(p.power));
}

GeoFrame parse_geo(const JsonObjectReader& r) {
  r.only({"lat", "lon", "alt", "bearing_deg"});
  GeoFrame g;
  g.lat_deg = r.number("lat");
  if (!(std::abs(g.lat_deg) <= 90)) r.fail("lat", "latitude must be in [-90, 90] degrees");
  g.lon_deg = r.number("lon");
  if (!(std::abs(g.lon_deg) <= 180)) r.fail("lon", "longitude must be in [-180, 180] degrees");
  g.alt_given = r.has("alt");
  g.alt_m = r.number("alt", 0.0);
  g.bearing_deg = r.number("bearing_deg");
  if (!(g.bearing_deg >= 0 && g.bearing_deg < 360))
    r.fail("bearing_deg",
           "bearing (clockwise from north) must be in [0, 360) degrees, got " + fmt(g.bearing_deg));
  return g;
}

SurveyPoint survey_point(const JsonObjectReader& r) {
  SurveyPoint p;
  p.lat_deg = r.number("lat");
  if (!(std::abs(p.lat_deg) <= 90)) r.fail("lat", "latitude must be in [-90, 90] degrees");
  p.lon_deg = r.number("lon");
  if (!(std::abs(p.lon_deg) <= 180)) r.fail("lon", "longitude must be in [-180, 180] degrees");
  p.alt_m = r.optional_number("alt");
  return p;
}

/** A surveyed course (the start given by lat/lon): fits the frame and rewrites the start, every
 *  gate and the finish in course coordinates, so the rest of the parser validates them as
 *  usual. */
std::optional<GeoFrame> place_surveyed(json& doc, const std::string& source) {
  if (!doc.is_object() || !doc.contains("start") || !doc["start"].is_object() ||
      !doc["start"].contains("lat"))
    return std::nullopt;
  const JsonObjectReader top(doc, source, "");
  if (top.has("geo"))
    top.fail("geo", "a surveyed course (start with lat/lon) fits its own frame: leave out geo");
  std::vector<SurveyPoint> pts;
  {
    const JsonObjectReader r(doc["start"], source, "/start");
    r.only({"lat", "lon", "alt"});
    pts.push_back(survey_point(r));
  }
  json empty_gates = json::array();
  json& gates = doc.contains("gates") ? doc["gates"] : empty_gates;
  {
    if (!gates.is_array())
      top.fail("gates", "expected an array, got " + core::json_type_name(gates));
    for (std::size_t i = 0; i < gates.size(); ++i) {
      const JsonObjectReader r(gates[i], source, "/gates/" + std::to_string(i));
      r.only({"lat", "lon", "alt", "pass", "width"});
      pts.push_back(survey_point(r));
    }
  }
  const JsonObjectReader fr = top.child("finish");
  fr.only({"lat", "lon", "alt", "width"});
  pts.push_back(survey_point(fr));
  const double finish_width = fr.number("width", 0.0);
  if (finish_width < 0) fr.fail("width", "width must not be negative");
  bool all_alt = true;
  for (const auto& p : pts) all_alt = all_alt && p.alt_m.has_value();
  if (all_alt && top.has("slope_deg"))
    top.fail("slope_deg",
             "the slope is fitted from the surveyed altitudes: leave slope_deg out (or the "
             "altitudes)");
  std::optional<double> slope;
  if (top.has("slope_deg")) slope = top.number("slope_deg");
  std::string error;
  const SurveyFit fit = fit_survey(pts, slope, error);
  if (!error.empty()) top.fail(slope ? "slope_deg" : "start", error);
  doc["slope_deg"] = fit.slope_deg;
  doc["start"] = json{{"x", fit.points.front().x_m}, {"y", fit.points.front().y_m}};
  for (std::size_t i = 0; i < gates.size(); ++i) {
    json& g = gates[i];
    g.erase("lat");
    g.erase("lon");
    g.erase("alt");
    g["x"] = fit.points[i + 1].x_m;
    g["y"] = fit.points[i + 1].y_m;
  }
  const CoursePoint& f = fit.points.back();
  doc["finish"] =
      json{{"x_min", f.x_m - finish_width / 2}, {"x_max", f.x_m + finish_width / 2}, {"y", f.y_m}};
  return fit.frame;
}

/** A point of a terrain course given as "lat"/"lon" (`r`, at `ptr`), rewritten in place as the
 *  horizontal course coordinates "x"/"y" of the geo frame. */
void terrain_point(json& obj, const JsonObjectReader& r, const CourseProjection& proj,
                   const char* x_key) {
  const double lat = r.number("lat"), lon = r.number("lon");
  if (!(std::abs(lat) <= 90)) r.fail("lat", "latitude must be in [-90, 90] degrees");
  if (!(std::abs(lon) <= 180)) r.fail("lon", "longitude must be in [-180, 180] degrees");
  const CoursePoint p = proj.to_course(lat, lon, 0);
  obj.erase("lat");
  obj.erase("lon");
  obj[x_key] = p.x_m;
  obj["y"] = p.y_m;
}

/** "terrain": {"file", "band"} (src/ski/README.md §Terrain): needs "geo", forbids "slope_deg" (the
 *  heights come from the raster), and rewrites start, gates and finish given by lat/lon as
 *  horizontal course coordinates. The file is resolved against the course file's folder. */
std::optional<TerrainSource> place_on_terrain(json& doc, const std::string& source) {
  if (!doc.is_object() || !doc.contains("terrain")) return std::nullopt;
  const JsonObjectReader top(doc, source, "");
  const JsonObjectReader tr = top.child("terrain");
  tr.only({"file", "band"});
  tr.required("file", "a string");
  TerrainSource ts;
  ts.file = tr.text("file", "");
  if (ts.file.empty()) tr.fail("file", "expected the path of an elevation raster");
  ts.band = tr.integer("band", 1, 1, 1 << 16);
  const std::filesystem::path file(ts.file);
  if (file.is_relative() && source.rfind("embedded:", 0) != 0)
    ts.file = (std::filesystem::path(source).parent_path() / file).string();
  if (top.has("slope_deg"))
    top.fail("slope_deg",
             "a terrain course takes its heights from the terrain: leave slope_deg out");
  if (!top.has("geo"))
    top.fail("terrain", "a terrain course needs \"geo\": {\"lat\", \"lon\", \"bearing_deg\"}");
  const GeoFrame frame = parse_geo(top.child("geo"));
  const CourseProjection proj(frame, 0.0);
  if (doc.contains("start") && doc["start"].is_object() && doc["start"].contains("lat")) {
    const JsonObjectReader r(doc["start"], source, "/start");
    r.only({"lat", "lon"});
    terrain_point(doc["start"], r, proj, "x");
  }
  if (doc.contains("gates") && doc["gates"].is_array()) {
    json& gates = doc["gates"];
    for (std::size_t i = 0; i < gates.size(); ++i) {
      if (!gates[i].is_object() || !gates[i].contains("lat")) continue;
      const JsonObjectReader r(gates[i], source, "/gates/" + std::to_string(i));
      r.only({"lat", "lon", "pass", "width"});
      terrain_point(gates[i], r, proj, "x");
    }
  }
  if (doc.contains("finish") && doc["finish"].is_object() && doc["finish"].contains("lat")) {
    json& f = doc["finish"];
    const JsonObjectReader r(f, source, "/finish");
    r.only({"lat", "lon", "width"});
    const double width = r.number("width", 0.0);
    if (width < 0) r.fail("width", "width must not be negative");
    terrain_point(f, r, proj, "x_min");
    f.erase("width");
    f["x_max"] = f["x_min"].get<double>() + width / 2;
    f["x_min"] = f["x_min"].get<double>() - width / 2;
  }
  return ts;
}

/** "turn": {"model": "penalty"} (eq. 29 with the "penalty" object), {"model": "radius",
 *  "min_radius_m", "max_lateral_g", "skid_lateral_g"} or {"model": "carve", "min_radius_m",
 *  "max_lateral_g", "skid_mu"} (turn_model.hpp); absent fields take the model's defaults. */
void parse_turn(const JsonObjectReader& r, TurnModel& t) {
  r.only({"model", "min_radius_m", "max_lateral_g", "skid_lateral_g", "skid_mu"});
  r.required("model", "a string");
  const std::string name = r.text("model", "");
  const auto kind = model::from_json_name<TurnModelKind>(name);
  if (!kind)
    r.fail("model",
           "expected " + model::json_names_text<TurnModelKind>(true) + ", got \"" + name + "\"");
  t = TurnModel::defaults(*kind);
  if (t.kind == TurnModelKind::kPenalty) {
    r.only({"model"});  // eq. 29 takes its parameters from "penalty"
    return;
  }
  if (t.kind == TurnModelKind::kCarve) {
    r.only({"model", "min_radius_m", "max_lateral_g", "skid_mu"});
    t.skid_mu = r.number("skid_mu", t.skid_mu);
    if (!(t.skid_mu >= 0 && t.skid_mu <= 5))
      r.fail("skid_mu", "skid coefficient must be in [0, 5], got " + fmt(t.skid_mu));
  } else {
    r.only({"model", "min_radius_m", "max_lateral_g", "skid_lateral_g"});
  }
  t.min_radius_m = r.number("min_radius_m", t.min_radius_m);
  if (!(t.min_radius_m > 0 && t.min_radius_m <= kMaxMinRadiusM))
    r.fail("min_radius_m", "minimum radius must be in (0, " + fmt(kMaxMinRadiusM) + "] m, got " +
                               fmt(t.min_radius_m));
  t.max_lateral_g = r.number("max_lateral_g", t.max_lateral_g);
  if (!(t.max_lateral_g >= 0 && t.max_lateral_g <= kMaxLateralG))
    r.fail("max_lateral_g", "lateral acceleration limit must be in [0, " + fmt(kMaxLateralG) +
                                "] g (0: none), got " + fmt(t.max_lateral_g));
  t.skid_lateral_g = r.number("skid_lateral_g", t.skid_lateral_g);
  if (!(t.skid_lateral_g >= 0 && t.skid_lateral_g <= kMaxLateralG))
    r.fail("skid_lateral_g", "skid lateral acceleration must be in [0, " + fmt(kMaxLateralG) +
                                 "] g (0: the skier stops), got " + fmt(t.skid_lateral_g));
}

/** Samples the terrain under a parsed course; its mean grade from the start to the finish becomes
 *  the course's slope_deg (what the echo and the plates show), which must fall. */
void attach_terrain(Course& c, const TerrainSource& ts, const JsonObjectReader& top) {
  c.terrain = ts;
  c.surface = sample_terrain(c, ts.file, ts.band);
  c.slope_deg = c.surface->mean_slope_deg(c.start_x_m, c.start_y_m, c.finish_y_m);
  if (!(c.slope_deg > 0 && c.slope_deg < 90))
    top.fail("terrain", "the terrain " + ts.file + " does not fall from the start to the finish " +
                            "(mean grade " + fmt(c.slope_deg) + " deg)");
}

/** Whether x lies in `c`'s corridor (edges included). */
bool in_corridor(const Course& c, double x) {
  return x >= c.corridor_x_min_m && x <= c.corridor_x_max_m;
}

/** The corridor as "[x_min, x_max]", for messages. */
std::string corridor_range_text(const Course& c) {
  return "[" + fmt(c.corridor_x_min_m) + ", " + fmt(c.corridor_x_max_m) + "]";
}

/** One gate of the course file (reader `r`; the `first` must lie below the start, the others are
 *  checked against their predecessor by check_below_previous): its pole, pass side and width,
 *  and the gate line the skier crosses, inside `c`'s corridor with `c`'s clearance. */
Gate parse_gate(const JsonObjectReader& r, const Course& c, bool first) {
  const std::string corridor_text = corridor_range_text(c);
  Gate g;
  g.x_m = r.number("x");
  g.y_m = r.number("y");
  const json& pass = r.required("pass", "a string");
  const auto pass_kind =
      pass.is_string() ? model::from_json_name<GatePass>(pass.get<std::string>()) : std::nullopt;
  if (!pass_kind)
    r.fail("pass", "expected " + model::json_names_text<GatePass>(true) + ", got " + pass.dump());
  g.pass = *pass_kind;
  g.width_m = r.optional_number("width");
  if (!in_corridor(c, g.x_m))
    r.fail("x", "gate x " + fmt(g.x_m) + " is outside the corridor " + corridor_text);
  if (first && !(g.y_m > c.start_y_m))
    r.fail("y",
           "gate y " + fmt(g.y_m) + " must be greater than " + fmt(c.start_y_m) + " (the start)");
  if (!(g.y_m < c.finish_y_m))
    r.fail("y",
           "gate y " + fmt(g.y_m) + " must be above the finish (y < " + fmt(c.finish_y_m) + ")");
  if (g.width_m) {
    if (g.pass == GatePass::kThrough)
      r.fail("width", "a \"through\" gate is a point and takes no width");
    if (*g.width_m < 0) r.fail("width", "width must not be negative, got " + fmt(*g.width_m));
    if (!(*g.width_m > c.clearance_m))
      r.fail("width", "width (" + fmt(*g.width_m) + ") must exceed the clearance (" +
                          fmt(c.clearance_m) + ")");
  }
  if (g.pass == GatePass::kThrough) {
    g.line_x_min_m = g.line_x_max_m = g.x_m;
  } else if (g.pass == GatePass::kRight) {
    g.line_x_min_m = g.x_m + c.clearance_m;
    g.line_x_max_m = g.width_m ? g.x_m + *g.width_m : c.corridor_x_max_m;
  } else {
    g.line_x_max_m = g.x_m - c.clearance_m;
    g.line_x_min_m = g.width_m ? g.x_m - *g.width_m : c.corridor_x_min_m;
  }
  if (!in_corridor(c, g.line_x_min_m) || !in_corridor(c, g.line_x_max_m)) {
    r.fail(g.width_m ? "width" : "x", "gate line [" + fmt(g.line_x_min_m) + ", " +
                                          fmt(g.line_x_max_m) + "] leaves the corridor " +
                                          corridor_text);
  }
  if (g.pass != GatePass::kThrough && !(g.line_x_min_m < g.line_x_max_m)) {
    r.fail("x", "gate line is empty: the pole plus clearance reaches the corridor edge");
  }
  return g;
}

}  // namespace

Course parse_course(std::string_view json_text, const std::string& source_name) {
  json doc = core::parse_json(json_text, source_name);
  const std::optional<TerrainSource> terrain = place_on_terrain(doc, source_name);
  const std::optional<GeoFrame> surveyed = place_surveyed(doc, source_name);
  JsonObjectReader top(doc, source_name, "");
  top.only({"format", "name", "description", "slope_deg", "corridor", "start", "gates", "finish",
            "skier", "penalty", "turn", "mesh", "clearance", "model", "geo", "terrain"});
  Course c;
  c.source = source_name;
  c.geo = surveyed;
  if (top.has("geo")) c.geo = parse_geo(top.child("geo"));
  const json& format = top.required("format", "a string");
  if (!format.is_string() || format.get<std::string>() != kFormat) {
    top.fail("format", std::string("expected \"") + kFormat + "\", got " + format.dump());
  }
  c.name = top.text("name", std::filesystem::path(source_name).stem().string());
  c.description = top.text("description", "");
  if (!terrain) c.slope_deg = top.number("slope_deg");
  if (!terrain && !(c.slope_deg > 0 && c.slope_deg < 90))
    top.fail("slope_deg", "slope must be in (0, 90) degrees, got " + fmt(c.slope_deg));

  {
    const JsonObjectReader r = top.child("corridor");
    r.only({"x_min", "x_max"});
    c.corridor_x_min_m = r.number("x_min");
    c.corridor_x_max_m = r.number("x_max");
    if (!(c.corridor_x_min_m < c.corridor_x_max_m)) {
      r.fail("x_max", "x_max (" + fmt(c.corridor_x_max_m) + ") must exceed x_min (" +
                          fmt(c.corridor_x_min_m) + ")");
    }
  }
  const std::string corridor_text = corridor_range_text(c);
  {
    const JsonObjectReader r = top.child("start");
    r.only({"x", "y"});
    c.start_x_m = r.number("x");
    c.start_y_m = r.number("y");
    if (!in_corridor(c, c.start_x_m))
      r.fail("x", "start x " + fmt(c.start_x_m) + " is outside the corridor " + corridor_text);
  }
  {
    const JsonObjectReader r = top.child("finish");
    r.only({"x_min", "x_max", "y"});
    c.finish_x_min_m = r.number("x_min");
    c.finish_x_max_m = r.number("x_max");
    c.finish_y_m = r.number("y");
    if (c.finish_x_min_m > c.finish_x_max_m)
      r.fail("x_max", "x_max (" + fmt(c.finish_x_max_m) + ") must not be less than x_min (" +
                          fmt(c.finish_x_min_m) + ")");
    if (!in_corridor(c, c.finish_x_min_m))
      r.fail("x_min",
             "finish x_min " + fmt(c.finish_x_min_m) + " is outside the corridor " + corridor_text);
    if (!in_corridor(c, c.finish_x_max_m))
      r.fail("x_max",
             "finish x_max " + fmt(c.finish_x_max_m) + " is outside the corridor " + corridor_text);
    if (!(c.finish_y_m > c.start_y_m))
      r.fail("y", "finish y (" + fmt(c.finish_y_m) + ") must be below the start, y > " +
                      fmt(c.start_y_m));
  }
  c.clearance_m = top.number("clearance", 0.0);
  if (c.clearance_m < 0)
    top.fail("clearance", "clearance must be >= 0 m, got " + fmt(c.clearance_m));
  if (top.has("model")) {
    const json& m = *top.find("model");
    const auto kind = m.is_string() ? model::from_json_name<SegmentModelKind>(m.get<std::string>())
                                    : std::nullopt;
    if (!kind)
      top.fail("model",
               "expected " + model::json_names_text<SegmentModelKind>(true) + ", got " + m.dump());
    c.model = *kind;
  }
  if (top.has("skier")) parse_skier(top.child("skier"), c.skier);
  if (top.has("penalty")) parse_penalty(top.child("penalty"), c.penalty);
  if (top.has("turn")) parse_turn(top.child("turn"), c.turn);
  if (top.has("mesh")) {
    const JsonObjectReader r = top.child("mesh");
    r.only({"columns", "rows_between"});
    c.columns = r.integer("columns", c.columns, kMinColumns, kMaxColumns);
    c.rows_between = r.integer("rows_between", c.rows_between, 0, kMaxRowsBetween);
  }
  Reach reach(c, corridor_text);
  if (top.has("gates")) {
    const json& gates = *top.find("gates");
    if (!gates.is_array())
      top.fail("gates", "expected an array, got " + core::json_type_name(gates));
    for (std::size_t gi = 0; gi < gates.size(); ++gi) {
      const std::string ptr = "/gates/" + std::to_string(gi);
      const JsonObjectReader r(gates[gi], source_name, ptr);
      r.only({"x", "y", "pass", "width"});
      const Gate g = parse_gate(r, c, gi == 0);
      if (gi > 0) check_below_previous(r, c.gates.back(), g, gi);
      reach.pass(r, "x", g.y_m, g.line_x_min_m, g.line_x_max_m, gate_name(gi) + "'s passing side");
      c.gates.push_back(g);
    }
  }
  reach.pass(top.child("finish"), "y", c.finish_y_m, c.finish_x_min_m, c.finish_x_max_m,
             "the finish line");
  if (terrain) attach_terrain(c, *terrain, top);
  return c;
}

std::vector<std::string> embedded_course_names() {
  std::vector<std::string> names;
  for (const auto& f : embedded::examples()) {
    const std::string n(f.name);
    if (n.size() > 5 && n.substr(n.size() - 5) == ".json") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

Course load_course(const std::string& path_or_embedded) {
  constexpr std::string_view kPrefix = "embedded:";
  if (path_or_embedded.rfind(kPrefix, 0) == 0) {
    std::string name = path_or_embedded.substr(kPrefix.size());
    if (name.size() < 5 || name.substr(name.size() - 5) != ".json") name += ".json";
    const auto file = core::find_embedded(embedded::examples(), name);
    if (!file) {
      std::string list;
      for (const auto& n : embedded_course_names()) list += (list.empty() ? "" : ", ") + n;
      throw core::InputError(path_or_embedded,
                             "no embedded course \"" + name + "\" (embedded: " + list + ")");
    }
    return parse_course(file->data, "embedded:" + name);
  }
  return parse_course(core::read_file(path_or_embedded, kMaxCourseBytes), path_or_embedded);
}

}  // namespace optiline::ski
