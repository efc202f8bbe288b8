#include "report/report_input.hpp"

#include <algorithm>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/json_reader.hpp"
#include "model/xc_traits.hpp"

namespace optiline::report {
namespace {

constexpr std::size_t kMaxInputBytes = 512u << 20;

std::string format_of(const nlohmann::json& j, const std::string& source) {
  const core::JsonObjectReader r(j, source, "");
  r.required("format", "optiline-ski-result/1, optiline-xc-score/1 or optiline-course/1");
  return r.text("format");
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
      e.result = j.get<model::SkiResult>();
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
