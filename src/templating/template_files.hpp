#pragma once
/** Template files (the .mustache and .css files of templates/) for the report and the batch
 *  index. */
#include <string>

namespace optiline::templating {

/** The template text called `name` (e.g. "report.mustache"): from `dir` if not empty, else from
 *  $OPTILINE_TEMPLATE_DIR if set, else embedded. Throws core::InputError if missing. */
std::string load_template(const std::string& name, const std::string& dir);

}  // namespace optiline::templating
