#include "templating/template_files.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.hpp"
#include "core/embedded.hpp"
#include "core/errors.hpp"

OPTILINE_DECLARE_EMBEDDED(templates)

namespace optiline::templating {

std::string load_template(const std::string& name, const std::string& dir) {
  std::string from = dir;
  if (from.empty()) {
    const char* env = std::getenv("OPTILINE_TEMPLATE_DIR");
    if (env && *env) from = env;
  }
  if (!from.empty()) return core::read_file(std::filesystem::path(from) / name, 16u << 20);
  const auto file = core::find_embedded(embedded::templates(), name);
  if (!file) throw core::InputError(name, "template is not embedded in this build");
  return std::string(file->data);
}

}  // namespace optiline::templating
