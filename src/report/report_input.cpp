#include "report/report_input.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "core/text.hpp"
#include "model/xc_traits.hpp"

namespace optiline::report {
namespace {

constexpr std::size_t kMaxInputBytes = 512u << 20;

std::string format_of(const nlohmann::json& j, const std::string& source) {
  const core::JsonObjectReader r(j, source, "");
  r.required("format", "optiline-ski-result/1, optiline-xc-score/1 or optiline-course/1");
  return r.text("format");
}

/** A saved result's terrain grid is one the plates can draw (the ski engine writes at most
 *  model::kSkiTerrainGridMaxNodes nodes a side, positive spacing, one height per node); anything
 *  else is an input error naming the field, never a plate drawn from a short height list. */
void check_terrain_grid(const model::SkiTerrainGrid& g, const std::string& source) {
  auto fail = [&source](const std::string& field, const std::string& what) {
    throw core::InputError(core::where_json(source, "/terrain/" + field), what);
  };
  const int max_nodes = model::kSkiTerrainGridMaxNodes;
  for (const auto& [field, n] : {std::pair{"cols", g.cols}, std::pair{"rows", g.rows}}) {
    if (n < 2 || n > max_nodes)
      fail(field,
           "expected 2 to " + std::to_string(max_nodes) + " grid nodes, got " + std::to_string(n));
  }
  for (const auto& [field, d] : {std::pair{"dx_m", g.dx_m}, std::pair{"dy_m", g.dy_m}}) {
    if (!(d > 0) || !std::isfinite(d))
      fail(field, "expected a node spacing > 0 m, got " + core::format_fixed(d, 3));
  }
  const std::size_t nodes = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  if (g.z_m.size() != nodes)
    fail("z_m", "expected cols x rows = " + std::to_string(nodes) + " heights, got " +
                    std::to_string(g.z_m.size()));
}

}  // namespace

InputKind classify_input(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return InputKind::kIgc;
  const auto j = core::parse_json(text, source);
  const std::string f = format_of(j, source);
  if (f == "optiline-ski-result/1") return InputKind::kSkiResult;
  if (f == "optiline-xc-score/1") return InputKind::kXcScore;
  if (f == "optiline-course/1") return InputKind::kCourse;
  throw core::InputError(core::where_json(source, "/format"),
                         "unknown format \"" + f +
                             "\" (expected optiline-ski-result/1, optiline-xc-score/1 or "
                             "optiline-course/1)");
}

ReportEntry parse_result(const std::string& text, const std::string& source) {
  const auto j = core::parse_json(text, source);
  const std::string f = format_of(j, source);
  ReportEntry e;
  e.source = source;
  try {
    if (f == "optiline-ski-result/1") {
      auto ski = j.get<model::SkiResult>();
      if (ski.terrain) check_terrain_grid(*ski.terrain, source);
      e.result = std::move(ski);
    } else if (f == "optiline-xc-score/1") {
      auto score = j.get<model::XcScore>();
      model::fill_traits(score);
      e.result = std::move(score);
    } else {
      throw core::InputError(core::where_json(source, "/format"),
                             "\"" + f +
                                 "\" is not a result (expected optiline-ski-result/1 or "
                                 "optiline-xc-score/1)");
    }
  } catch (const nlohmann::json::exception& ex) {
    throw core::InputError(core::where_json(source, ""),
                           std::string("not a valid result: ") + ex.what());
  }
  return e;
}

ReportEntry read_result(const std::string& path) {
  return parse_result(core::read_file(path, kMaxInputBytes), path);
}

}  // namespace optiline::report
