#pragma once
/** A table as the report prints it: header, rows of formatted cells, which columns are numbers.
 *  The HTML templates and the PDF take their cells from the same builders (run_data, xc_tables),
 *  so the two never print a figure differently. */
#include <string>
#include <vector>

namespace optiline::report {

/** Header, numeric columns (right-aligned) and rows of cells, all the same width. */
struct TextTable {
  std::vector<std::string> head;
  std::vector<bool> numeric;
  std::vector<std::vector<std::string>> rows;
};

}  // namespace optiline::report
