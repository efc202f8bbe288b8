#include "report/report_input.hpp"

#include <algorithm>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace optiline::report {
namespace {

constexpr std::size_t kMaxInputBytes = 512u << 20;

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = std::min<std::size_t>(e.byte, text.size());
    const auto line =
        1 +
        static_cast<std::size_t>(std::count(
            text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte ? byte - 1 : 0), '\n'));
    throw core::InputError(core::where(source, line), std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large for a double (1e999), which carries no position.
    throw core::InputError(source, std::string("invalid JSON: ") + e.what());
  }
}

std::string format_of(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object())
    throw core::InputError(core::where_json(source, ""), "expected a JSON object");
  const auto it = j.find("format");
  if (it == j.end() || !it->is_string()) {
    throw core::InputError(core::where_json(source, "/format"),
                           "missing \"format\" (expected optiline-ski-result/1, "
                           "optiline-xc-score/1 or optiline-course/1)");
  }
  return it->get<std::string>();
}

}  // namespace

InputKind classify_input(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return InputKind::kIgc;
  const auto j = parse_json(text, source);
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
  const auto j = parse_json(text, source);
  const std::string f = format_of(j, source);
  ReportEntry e;
  e.source = source;
  try {
    if (f == "optiline-ski-result/1") {
      e.result = j.get<model::SkiResult>();
    } else if (f == "optiline-xc-score/1") {
      e.result = j.get<model::XcScore>();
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
