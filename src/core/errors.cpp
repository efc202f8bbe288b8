#include "core/errors.hpp"

namespace optiline::core {

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line);
}

std::string where_json(const std::string& path, const std::string& pointer) {
  return path + "#" + (pointer.empty() ? std::string("/") : pointer);
}

}  // namespace optiline::core
