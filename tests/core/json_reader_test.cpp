/** The one JSON input reader: every error in its one wording, at the right place. */
#include "core/json_reader.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

using optiline::core::InputError;
using optiline::core::JsonObjectReader;
using optiline::core::parse_json;

namespace {

/** Runs `read` on the parsed `text` and returns "where|what" of its InputError. */
template <typename Read>
std::string error_of(const std::string& text, Read read) {
  try {
    const auto j = parse_json(text, "f.json");
    const std::string source = "f.json";
    const JsonObjectReader r(j, source, "");
    read(r);
  } catch (const InputError& e) {
    return e.where() + "|" + e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(JsonReader, SyntaxErrorsNameTheLine) {
  const auto e = error_of("{\n \"a\": 1,\n oops\n}", [](const JsonObjectReader&) {});
  EXPECT_EQ(e.substr(0, e.find('|')), "f.json:3") << e;
  EXPECT_NE(e.find("invalid JSON: "), std::string::npos) << e;
  EXPECT_EQ(e.find("[json.exception"), std::string::npos) << e;
  const auto big = error_of("{\n\n \"a\": 1e999}", [](const JsonObjectReader&) {});
  EXPECT_EQ(big.substr(0, big.find('|')), "f.json:3") << big;
}

TEST(JsonReader, FieldErrorsInOneWording) {
  const std::string doc = R"({"s": "x", "n": 2.5, "i": 7, "o": {"k": true}, "a": [1]})";
  auto n = [](const JsonObjectReader& r) { (void)r.number("s"); };
  EXPECT_EQ(error_of(doc, n), "f.json#/s|f.json#/s: expected a number, got a string");
  auto t = [](const JsonObjectReader& r) { (void)r.text("n"); };
  EXPECT_EQ(error_of(doc, t), "f.json#/n|f.json#/n: expected a string, got a number");
  auto m = [](const JsonObjectReader& r) { (void)r.number("z"); };
  EXPECT_EQ(error_of(doc, m), "f.json#/|f.json#/: missing field \"z\" (expected a number)");
  auto range = [](const JsonObjectReader& r) { (void)r.number_in("n", 0, 1); };
  EXPECT_EQ(error_of(doc, range), "f.json#/n|f.json#/n: expected a number in [0, 1], got 2.5");
  auto integer = [](const JsonObjectReader& r) { (void)r.integer("n", 0, 0, 9); };
  EXPECT_EQ(error_of(doc, integer), "f.json#/n|f.json#/n: expected an integer, got 2.5");
  auto int_range = [](const JsonObjectReader& r) { (void)r.integer("i", 0, 0, 5); };
  EXPECT_EQ(error_of(doc, int_range), "f.json#/i|f.json#/i: expected an integer in [0, 5], got 7");
  auto only = [](const JsonObjectReader& r) { r.only({"s", "n", "i", "o"}); };
  EXPECT_EQ(error_of(doc, only), "f.json#/a|f.json#/a: unknown field \"a\" (allowed: s, n, i, o)");
  auto child = [](const JsonObjectReader& r) { (void)r.child("o").number("k"); };
  EXPECT_EQ(error_of(doc, child), "f.json#/o/k|f.json#/o/k: expected a number, got a boolean");
  auto not_object = [](const JsonObjectReader& r) { (void)r.child("a"); };
  EXPECT_EQ(error_of(doc, not_object), "f.json#/a|f.json#/a: expected an object, got an array");
  auto own = [](const JsonObjectReader& r) { r.child("o").fail("k", "must be false"); };
  EXPECT_EQ(error_of(doc, own), "f.json#/o/k|f.json#/o/k: must be false");
}

TEST(JsonReader, ReadsValuesAndFallbacks) {
  const auto j = parse_json(R"({"s": "x", "n": 2.5, "i": 7, "a/b": 1})", "f.json");
  const std::string source = "f.json";
  const JsonObjectReader r(j, source, "");
  EXPECT_EQ(r.text("s"), "x");
  EXPECT_EQ(r.text("missing", "fb"), "fb");
  EXPECT_DOUBLE_EQ(r.number("n"), 2.5);
  EXPECT_DOUBLE_EQ(r.number("missing", 4.0), 4.0);
  EXPECT_DOUBLE_EQ(r.number_in("n", 9.0, 0.0, 3.0), 2.5);
  EXPECT_EQ(r.integer("i", 0, 0, 9), 7);
  EXPECT_EQ(r.integer("missing", 3, 0, 9), 3);
  EXPECT_FALSE(r.optional_number("missing").has_value());
  EXPECT_EQ(r.pointer_of("a/b"), "/a~1b");  // RFC 6901 escaping
  EXPECT_NO_THROW(r.only({"s", "n", "i", "a/b"}));
}
