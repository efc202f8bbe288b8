#pragma once
/** nlohmann::json with std::optional support: an empty optional is written as null and a null
 *  or missing field reads back as empty. Model structs never hold NaN or infinity. */
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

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
/** The name an enum is written under in JSON (its NLOHMANN_JSON_SERIALIZE_ENUM entry), so text
 *  output uses the same words as the JSON and the mapping lives in one place. */
template <typename Enum>
std::string json_name(Enum value) {
  return nlohmann::json(value).template get<std::string>();
}
}  // namespace optiline::model
