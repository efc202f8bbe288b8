#pragma once
/** nlohmann::json with std::optional support (an empty optional is written as null and a null or
 *  missing field reads back as empty) and strict enums (OPTILINE_JSON_ENUM). Model structs never
 *  hold NaN or infinity. */
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace nlohmann {
template <typename T>
struct adl_serializer<std::optional<T>> {
  static void to_json(json& j, const std::optional<T>& v) {
    if (v)
      j = *v;
    else
      j = nullptr;
  }
  static void from_json(const json& j, std::optional<T>& v) {
    if (j.is_null())
      v.reset();
    else
      v = j.get<T>();
  }
};
}  // namespace nlohmann

namespace optiline::model {
namespace detail {
template <typename Enum>
using EnumNames = std::span<const std::pair<Enum, const char*>>;

template <typename Enum>
const char* enum_name(EnumNames<Enum> names, Enum value) {
  for (const auto& [v, name] : names) {
    if (v == value) return name;
  }
  return names.front().second;  // every enumerator is listed; not reached
}

template <typename Enum, typename BasicJsonType>
Enum enum_value(EnumNames<Enum> names, const BasicJsonType& j, const char* type) {
  if (j.is_string()) {
    for (const auto& [v, name] : names) {
      if (j.template get_ref<const std::string&>() == name) return v;
    }
  }
  std::string expected;  // the names, for the error only
  for (const auto& [v, name] : names)
    expected += (expected.empty() ? "" : ", ") + std::string(name);
  throw BasicJsonType::type_error::create(
      302, std::string(type) + " " + j.dump() + " is none of " + expected, &j);
}
}  // namespace detail

/** A model struct's JSON reading and writing, by field name, a missing field keeping the struct's
 *  default (nlohmann's NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT), declared where the struct
 *  is and defined once, in model_json.cpp (which defines OPTILINE_JSON_DEFINE and includes every
 *  model header). Defined inline in the headers, the functions of every struct were compiled in
 *  each of the ~200 files that include a model header: about 2.4 s of a compile each. A struct
 *  declared with this macro in a header model_json.cpp does not include fails to link. */
#ifdef OPTILINE_JSON_DEFINE
#define OPTILINE_JSON_TYPE(Type, ...)                                                       \
  void to_json(nlohmann::json& nlohmann_json_j, const Type& nlohmann_json_t) {              \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))                \
  }                                                                                         \
  void from_json(const nlohmann::json& nlohmann_json_j, Type& nlohmann_json_t) {            \
    const Type nlohmann_json_default_obj{};                                                 \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_FROM_WITH_DEFAULT, __VA_ARGS__)) \
  }
/** OPTILINE_JSON_TYPE with one more field, `Omitted` (a std::optional), that is written only when
 *  it holds a value: a result without it keeps the bytes it had before the field existed (the
 *  ski result's terrain grid, absent on a plane course). A missing field reads back as empty. */
#define OPTILINE_JSON_TYPE_OMITTING(Type, Omitted, ...)                                     \
  void to_json(nlohmann::json& nlohmann_json_j, const Type& nlohmann_json_t) {              \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_TO, __VA_ARGS__))                \
    if (nlohmann_json_t.Omitted) nlohmann_json_j[#Omitted] = *nlohmann_json_t.Omitted;      \
  }                                                                                         \
  void from_json(const nlohmann::json& nlohmann_json_j, Type& nlohmann_json_t) {            \
    const Type nlohmann_json_default_obj{};                                                 \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(NLOHMANN_JSON_FROM_WITH_DEFAULT, __VA_ARGS__)) \
    NLOHMANN_JSON_FROM_WITH_DEFAULT(Omitted)                                                \
  }
#else
#define OPTILINE_JSON_TYPE(Type, ...)         \
  void to_json(nlohmann::json&, const Type&); \
  void from_json(const nlohmann::json&, Type&);
#define OPTILINE_JSON_TYPE_OMITTING(Type, Omitted, ...) OPTILINE_JSON_TYPE(Type, Omitted)
#endif

/** NLOHMANN_JSON_SERIALIZE_ENUM, except that reading a name that is none of the enum's throws
 *  (nlohmann's macro reads it as the first value): a result file with a mistyped kind is refused,
 *  not read as another kind. json_enum_names(ENUM_TYPE{}) lists the names, in one place. */
#define OPTILINE_JSON_ENUM(ENUM_TYPE, ...)                                            \
  inline ::optiline::model::detail::EnumNames<ENUM_TYPE> json_enum_names(ENUM_TYPE) { \
    static const std::pair<ENUM_TYPE, const char*> names[] = __VA_ARGS__;             \
    return names;                                                                     \
  }                                                                                   \
  template <typename BasicJsonType>                                                   \
  void to_json(BasicJsonType& j, const ENUM_TYPE& e) {                                \
    j = ::optiline::model::detail::enum_name(json_enum_names(e), e);                  \
  }                                                                                   \
  template <typename BasicJsonType>                                                   \
  void from_json(const BasicJsonType& j, ENUM_TYPE& e) {                              \
    e = ::optiline::model::detail::enum_value(json_enum_names(e), j, #ENUM_TYPE);     \
  }

/** The name an enum is written under in JSON (its OPTILINE_JSON_ENUM entry), so text output
 *  uses the same words as the JSON and the mapping lives in one place. */
template <typename Enum>
std::string json_name(Enum value) {
  return detail::enum_name(json_enum_names(value), value);
}

/** An enum's JSON names for an error message: "penalty or radius", or with `quoted`
 *  "\"left\", \"right\" or \"through\"". */
template <typename Enum>
std::string json_names_text(bool quoted) {
  const auto names = json_enum_names(Enum{});
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += quoted ? "\"" + std::string(names[i].second) + "\"" : std::string(names[i].second);
  }
  return text;
}

/** The enum value written as `name` in JSON, or nothing when `name` is none of its names. */
template <typename Enum>
std::optional<Enum> from_json_name(std::string_view name) {
  for (const auto& [v, n] : json_enum_names(Enum{})) {
    if (name == n) return v;
  }
  return std::nullopt;
}
}  // namespace optiline::model
