// Rule sets as data: parsing and validation of "optiline-xc-rules/1" files and the built-in sets
// embedded from src/xc/rules/*.json (src/xc/README.md §Rule sets). Every error names the file and
// the field by JSON pointer, so a league can debug its own file.
#include "xc/rules.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "xc/score_option.hpp"
#include "xc/search_node.hpp"

OPTILINE_DECLARE_EMBEDDED(rules)

namespace optiline::xc {
namespace {

using core::JsonObjectReader;
using nlohmann::json;

constexpr std::size_t kMaxRuleFileBytes = 1 << 20;
constexpr std::size_t kMaxTypes = 16;
// The solver keeps one bit per flight type in a search node (BBNode::alive): a rule set may not
// have more types than that mask has bits.
static_assert(kMaxTypes <= std::numeric_limits<decltype(BBNode::alive)>::digits,
              "BBNode::alive has a bit per flight type");

const char* const kBuiltinNames[] = {"xcontest", "ffvl",     "fai",     "fai-cylinders",
                                     "fai-oar",  "fai-oar2", "xcleague"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

FlightKind parse_kind(const JsonObjectReader& r) {
  const std::string k = r.text("kind");
  for (FlightKind kind : {FlightKind::kOpenDistance, FlightKind::kTriangle,
                          FlightKind::kOutAndReturn1, FlightKind::kOutAndReturn2}) {
    if (k == model::json_name(kind)) return kind;
  }
  r.fail("kind", "unknown kind \"" + k +
                     "\" (expected open_distance, triangle, out_and_return_1, out_and_return_2)");
}

FlightType parse_type(const json& j, const std::string& path, const std::string& pointer) {
  JsonObjectReader r(j, path, pointer);
  r.only({"code", "name", "kind", "multiplier", "min_leg_fraction", "max_leg_fraction",
          "min_distance_km", "cylinder_radius_km", "closing"});
  FlightType t;
  t.code = r.text("code");
  if (t.code.empty()) r.fail("code", "must not be empty");
  t.name = r.text("name");
  t.kind = parse_kind(r);
  t.multiplier = r.number_in("multiplier", 0.0, 100.0);
  if (t.multiplier <= 0) r.fail("multiplier", "must be positive");
  t.min_leg_fraction = r.number_in("min_leg_fraction", 0.0, 0.0, 1.0 / 3.0);
  t.max_leg_fraction = r.number_in("max_leg_fraction", 0.0, 0.0, 1.0);
  if (t.max_leg_fraction > 0 && t.max_leg_fraction < 1.0 / 3.0) {
    r.fail("max_leg_fraction", "no triangle has every leg below a third of its perimeter");
  }
  if ((t.min_leg_fraction > 0 || t.max_leg_fraction > 0) && t.kind != FlightKind::kTriangle) {
    r.fail(t.min_leg_fraction > 0 ? "min_leg_fraction" : "max_leg_fraction",
           "leg fractions apply to triangles only");
  }
  t.min_distance_km = r.number_in("min_distance_km", 0.0, 0.0, 1e5);
  t.cylinder_radius_km = r.number_in("cylinder_radius_km", 0.0, 0.0, 10.0);
  if (t.cylinder_radius_km > 0 && t.kind != FlightKind::kOpenDistance &&
      t.kind != FlightKind::kTriangle) {
    r.fail("cylinder_radius_km", "cylinders apply to open distance and triangles only");
  }
  const json* c = r.find("closing");
  const bool closed = model::is_closed(t.kind);
  if (closed && !c) r.fail("closing", "missing (a closed flight type needs a closing rule)");
  if (!closed && c) r.fail("closing", "an open distance has no closing rule");
  if (c) {
    JsonObjectReader cr(*c, path, r.pointer_of("closing"));
    cr.only({"fixed_km", "relative", "free_km"});
    t.closing.fixed_km = cr.number_in("fixed_km", 0.0, 0.0, 1e4);
    t.closing.relative = cr.number_in("relative", 0.0, 0.0, 1.0);
    t.closing.free_km = cr.number_in("free_km", 0.0, 0.0, 1e4);
    if (t.kind == FlightKind::kOutAndReturn1) {
      // The solver bounds the turn at mid(start, finish) from a start/finish pair at most the
      // fixed limit apart (node_bounds.cpp), which needs a short, fixed limit.
      if (t.closing.relative > 0) {
        cr.fail("relative", "an out_and_return_1 closes within a fixed distance only");
      }
      if (t.closing.fixed_km <= 0 || t.closing.fixed_km > 10) {
        cr.fail("fixed_km", "an out_and_return_1 needs a fixed closing limit in (0, 10] km");
      }
    }
  }
  return t;
}

}  // namespace

double round_to_general(double value, int decimals) noexcept {
  if (value < 0) return -round_to_general(-value, decimals);
  static constexpr long double kPow[] = {1.0L,     10.0L,     100.0L,    1000.0L,
                                         10000.0L, 100000.0L, 1000000.0L};
  const int d = std::clamp(decimals, 0, 6);
  const double pd = static_cast<double>(kPow[d]);
  const double vd = value * pd;
  const double fr = vd - std::floor(vd);
  if (std::fabs(fr - 0.5) > 1e-6) {
    // Far from a .5 boundary the double product rounds the same way as the exact value.
    const double r = std::floor(vd + 0.5);
    return r / pd;
  }
  // Near a boundary: long double keeps 11 more bits, so x * 10^d lands on the right side of
  // .5 whenever the double's exact value does (ties round away from zero, like toFixed).
  const long double p = kPow[d];
  const long double v = static_cast<long double>(value) * p;
  const long double r = std::floor(v + 0.5L);
  return static_cast<double>(r / p);
}

RuleSet parse_rules(std::string_view json_text, const std::string& path) {
  const json j = core::parse_json(json_text, path);
  JsonObjectReader r(j, path, "");
  r.only({"format", "name", "title", "version", "source", "source_date", "notes", "earth_model",
          "rounding", "position_resolution_min", "types"});
  const std::string format = r.text("format");
  if (format != "optiline-xc-rules/1") {
    r.fail("format", "expected \"optiline-xc-rules/1\", got \"" + format + "\"");
  }
  RuleSet rs;
  rs.name = lower(r.text("name"));
  if (rs.name.empty()) r.fail("name", "must not be empty");
  rs.title = r.text("title", rs.name);
  rs.version = r.text("version");
  rs.source = r.text("source");
  if (rs.source.empty()) r.fail("source", "cite the rule source");
  rs.source_date = r.text("source_date");
  rs.notes = r.text("notes", "");
  const std::string earth = r.text("earth_model");
  try {
    rs.earth = geo::parse_earth_model(earth);
  } catch (const core::InputError& e) {
    r.fail("earth_model", e.what());
  }
  if (const json* rounding = r.find("rounding")) {
    JsonObjectReader rr(*rounding, path, r.pointer_of("rounding"));
    rr.only({"leg_decimals", "final_decimals"});
    rs.leg_decimals = rr.integer("leg_decimals", 2, 0, 6);
    rs.final_decimals = rr.integer("final_decimals", 2, 0, 6);
  }
  rs.position_resolution_min = r.number_in("position_resolution_min", 0.0, 0.0, 1.0);
  const json* types = r.find("types");
  if (!types) r.fail("types", "missing (expected an array of flight types)");
  if (!types->is_array() || types->empty()) r.fail("types", "expected a non-empty array");
  if (types->size() > kMaxTypes) {
    r.fail("types", "at most " + std::to_string(kMaxTypes) + " flight types per rule set");
  }
  std::set<std::string> codes;
  for (std::size_t i = 0; i < types->size(); ++i) {
    const std::string ptr = "/types/" + std::to_string(i);
    rs.types.push_back(parse_type((*types)[i], path, ptr));
    if (!codes.insert(rs.types.back().code).second) {
      throw core::InputError(core::where_json(path, ptr + "/code"),
                             "duplicate code \"" + rs.types.back().code + "\"");
    }
  }
  rs.origin = path;
  return rs;
}

std::vector<std::string> builtin_rule_names() {
  return {std::begin(kBuiltinNames), std::end(kBuiltinNames)};
}

RuleSet load_rules(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && lower(name_or_path.substr(name_or_path.size() - 5)) == ".json");
  if (is_path) {
    const std::string text = core::read_file(name_or_path, kMaxRuleFileBytes);
    return parse_rules(text, name_or_path);
  }
  const std::string name = lower(name_or_path);
  const auto file = core::find_embedded(embedded::rules(), name + ".json");
  if (!file) {
    std::string known;
    for (const char* n : kBuiltinNames) known += std::string(known.empty() ? "" : ", ") + n;
    throw OptionError(ScoreOption::kRules, "unknown rule set \"" + name_or_path + "\" (built in: " +
                                               known + "; or give a .json rule file)");
  }
  RuleSet rs = parse_rules(file->data, "builtin:" + name);
  rs.origin = "builtin:" + name;
  return rs;
}

}  // namespace optiline::xc
