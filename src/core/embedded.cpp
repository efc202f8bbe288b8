#include "core/embedded.hpp"

namespace optiline::core {

std::optional<EmbeddedFile> find_embedded(std::span<const EmbeddedFile> set,
                                          std::string_view name) {
  for (const auto& f : set) {
    if (f.name == name) return f;
  }
  return std::nullopt;
}

}  // namespace optiline::core
