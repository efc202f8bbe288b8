#pragma once
/** The one reader of JSON input files (courses, rule sets, result files, and whatever input is
 *  added next: claims, athlete runs). Every error is a core::InputError in one wording:
 *    syntax:          "file:LINE: invalid JSON: <parser's reason>"
 *    wrong type:      "file#/ptr/key: expected a number, got a string"
 *    missing field:   "file#/ptr: missing field \"key\" (expected a number)"
 *    unknown field:   "file#/ptr/key: unknown field \"key\" (allowed: a, b, c)"
 *    out of range:    "file#/ptr/key: expected a number in [lo, hi], got x"
 *    a rule of yours: reader.fail("key", "what was expected")  ->  "file#/ptr/key: ..."
 *
 *  Use: parse_json(text, file) once, then one JsonObjectReader per object, naming the fields it
 *  allows (only(...)) so a typo never passes silently, and child(key) for nested objects. */
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace optiline::core {

/** Parses `text` (named `source` in errors). A syntax error becomes an InputError at
 *  "source:line"; a number too large for a double at the line that holds it. */
nlohmann::json parse_json(std::string_view text, const std::string& source);

/** A short name of a JSON value's type for messages ("a string", "an array", "null", ...). */
std::string json_type_name(const nlohmann::json& value);

/** A number as written in error messages (up to 10 significant digits, no trailing zeros). */
std::string json_number_text(double value);

/** Reads typed fields of one JSON object; every error names "source#/pointer". */
class JsonObjectReader {
 public:
  /** Fails with "expected an object, got ..." unless `value` is an object. `pointer` is this
   *  object's JSON pointer ("" for the document). The reader keeps references: `value` and
   *  `source` must outlive it. */
  JsonObjectReader(const nlohmann::json& value, const std::string& source, std::string pointer);

  /** Rejects any field not in `allowed` ("unknown field ... (allowed: ...)"). */
  void only(std::initializer_list<std::string_view> allowed) const;

  /** Whether the field is present. */
  bool has(std::string_view key) const;
  /** The field's value, or null when absent. */
  const nlohmann::json* find(std::string_view key) const;
  /** The field's value; fails "missing field" (naming `expected`, e.g. "a number") if absent. */
  const nlohmann::json& required(std::string_view key, std::string_view expected) const;
  /** A reader for the nested object at `key` (required). */
  JsonObjectReader child(std::string_view key) const;

  /** A required string. */
  std::string text(std::string_view key) const;
  /** An optional string. */
  std::string text(std::string_view key, const std::string& fallback) const;
  /** A required finite number. */
  double number(std::string_view key) const;
  /** An optional finite number. */
  double number(std::string_view key, double fallback) const;
  /** An optional number that must lie in [lo, hi]. */
  double number_in(std::string_view key, double fallback, double lo, double hi) const;
  /** A required number that must lie in [lo, hi]. */
  double number_in(std::string_view key, double lo, double hi) const;
  /** An optional number, empty when absent. */
  std::optional<double> optional_number(std::string_view key) const;
  /** An optional integer in [lo, hi]. */
  int integer(std::string_view key, int fallback, int lo, int hi) const;

  /** Throws InputError at this object's field `key` ("" for the object itself). */
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  /** The JSON pointer of field `key` (escaped per RFC 6901). */
  std::string pointer_of(std::string_view key) const;
  /** This object's JSON pointer. */
  const std::string& pointer() const noexcept { return pointer_; }

 private:
  double as_number(const nlohmann::json& v, std::string_view key) const;

  const nlohmann::json& j_;
  const std::string& source_;
  std::string pointer_;
};

}  // namespace optiline::core
