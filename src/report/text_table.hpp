#pragma once
/** A table as the report prints it: header, rows of formatted cells, which columns are numbers.
 *  The HTML templates and the PDF take their cells from the same builders (run_data, xc_tables),
 *  so the two never print a figure differently. */
#include <cmath>
#include <string>
#include <vector>

#include "core/text.hpp"

namespace optiline::report {

/** A number in a report cell: fixed precision, "n/a" where there is none. */
inline std::string num(double v, int decimals) {
  return std::isfinite(v) ? core::format_fixed(v, decimals) : "n/a";
}

/** A signed figure in a report cell: "+" unless it prints negative (a loss that rounds to zero
 *  reads "+0.00", as every other zero does). */
inline std::string signed_num(double v, int decimals) {
  const std::string s = num(v, decimals);
  return s[0] == '-' || s == "n/a" ? s : "+" + s;
}

/** Header, numeric columns (right-aligned) and rows of cells, all the same width. */
struct TextTable {
  std::vector<std::string> head;
  std::vector<bool> numeric;
  std::vector<std::vector<std::string>> rows;
};

}  // namespace optiline::report
