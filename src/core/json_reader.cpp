// The one JSON input reader (json_reader.hpp): parsing with line numbers and typed field access
// with one error wording.
#include "core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"

namespace optiline::core {

using nlohmann::json;

namespace {

/** nlohmann's text without its "[json.exception.parse_error.101] " tag. */
std::string reason(const json::exception& e) {
  std::string what = e.what();
  const auto pos = what.find("] ");
  return pos == std::string::npos ? what : what.substr(pos + 2);
}

std::size_t line_at(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + end, '\n'));
}

std::string escape_key(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

}  // namespace

json parse_json(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    throw InputError(where(source, line_at(text, e.byte > 0 ? e.byte - 1 : 0)),
                     "invalid JSON: " + reason(e));
  } catch (const json::exception& e) {
    // A number too large for a double (1e999) carries no position: find the token it quotes.
    const std::string what = reason(e);
    const auto q0 = what.find('\''), q1 = what.rfind('\'');
    const auto at = q0 != std::string::npos && q1 > q0 ? text.find(what.substr(q0 + 1, q1 - q0 - 1))
                                                       : std::string_view::npos;
    if (at == std::string_view::npos) throw InputError(source, "invalid JSON: " + what);
    throw InputError(where(source, line_at(text, at)), "invalid JSON: " + what);
  }
}

std::string json_type_name(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string json_number_text(double value) {
  std::ostringstream o;
  o.precision(10);
  o << value;
  return o.str();
}

JsonObjectReader::JsonObjectReader(const json& value, const std::string& source,
                                   std::string pointer)
    : j_(value), source_(source), pointer_(std::move(pointer)) {
  if (!j_.is_object()) fail("", "expected an object, got " + json_type_name(j_));
}

void JsonObjectReader::only(std::initializer_list<std::string_view> allowed) const {
  for (const auto& item : j_.items()) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture those in lambdas.
    const std::string& key = item.key();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(key, "unknown field \"" + key + "\" (allowed: " + list + ")");
  }
}

bool JsonObjectReader::has(std::string_view key) const { return find(key) != nullptr; }

const json* JsonObjectReader::find(std::string_view key) const {
  const auto it = j_.find(key);
  return it == j_.end() ? nullptr : &*it;
}

const json& JsonObjectReader::required(std::string_view key, std::string_view expected) const {
  const json* v = find(key);
  if (!v) {
    fail("", "missing field \"" + std::string(key) + "\" (expected " + std::string(expected) + ")");
  }
  return *v;
}

JsonObjectReader JsonObjectReader::child(std::string_view key) const {
  return JsonObjectReader(required(key, "an object"), source_, pointer_of(key));
}

std::string JsonObjectReader::text(std::string_view key) const {
  const json& v = required(key, "a string");
  if (!v.is_string()) fail(key, "expected a string, got " + json_type_name(v));
  return v.get<std::string>();
}

std::string JsonObjectReader::text(std::string_view key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

double JsonObjectReader::number(std::string_view key) const {
  return as_number(required(key, "a number"), key);
}

double JsonObjectReader::number(std::string_view key, double fallback) const {
  const json* v = find(key);
  return v ? as_number(*v, key) : fallback;
}

double JsonObjectReader::number_in(std::string_view key, double fallback, double lo,
                                   double hi) const {
  return has(key) ? number_in(key, lo, hi) : fallback;
}

double JsonObjectReader::number_in(std::string_view key, double lo, double hi) const {
  const double x = number(key);
  if (x < lo || x > hi) {
    fail(key, "expected a number in [" + json_number_text(lo) + ", " + json_number_text(hi) +
                  "], got " + json_number_text(x));
  }
  return x;
}

std::optional<double> JsonObjectReader::optional_number(std::string_view key) const {
  const json* v = find(key);
  if (!v) return std::nullopt;
  return as_number(*v, key);
}

int JsonObjectReader::integer(std::string_view key, int fallback, int lo, int hi) const {
  const json* v = find(key);
  if (!v) return fallback;
  const double d = as_number(*v, key);
  if (std::floor(d) != d) fail(key, "expected an integer, got " + v->dump());
  if (d < lo || d > hi) {
    fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + v->dump());
  }
  return static_cast<int>(d);
}

void JsonObjectReader::fail(std::string_view key, const std::string& what) const {
  const std::string p = key.empty() ? pointer_ : pointer_of(key);
  throw InputError(where_json(source_, p.empty() ? "/" : p), what);
}

std::string JsonObjectReader::pointer_of(std::string_view key) const {
  return pointer_ + "/" + escape_key(key);
}

double JsonObjectReader::as_number(const json& v, std::string_view key) const {
  if (!v.is_number()) fail(key, "expected a number, got " + json_type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "expected a finite number, got " + v.dump());
  return d;
}

}  // namespace optiline::core
