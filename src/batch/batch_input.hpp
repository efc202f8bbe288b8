#pragma once
/** What a batch works on: the INPUT arguments expanded into one item per file, in a fixed order
 *  (arguments in order, a folder's files sorted by path, a manifest's rows in file order). */
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace optiline::batch {

/** One unit of batch work (a flight or a course). */
struct BatchItem {
  std::size_t index = 0;  ///< position in the whole expanded list (before any shard is taken)
  std::string file;       ///< the file as found: INPUT, INPUT/path-in-folder, or a manifest row
                          ///< resolved against the manifest's folder
  std::string pilot;      ///< manifest column (empty: from the file)
  std::string rules;      ///< manifest column (empty: the batch's --rules)
  std::string claim;      ///< manifest column: a claim file, resolved like `file` (empty: none)
  std::string source;     ///< where it was named: the argument, or "manifest.csv:4"
  std::string id;         ///< output file stem, unique in the batch and across its shards
  std::string error;      ///< why the item cannot be worked on (it becomes its row's error)
};

/** Expands INPUT arguments: a file ending in `extension` (case-insensitive, e.g. ".igc") or
 *  named "embedded:NAME" is one item; a folder gives every such file below it (recursively,
 *  sorted by path); a file ending in ".csv" is a manifest with a header naming the columns
 *  file (required), pilot, rules, claim (optional, may be empty), relative paths resolved
 *  against the manifest's folder. An unusable manifest row or a repeated (file, rules, claim)
 *  is an item with `error` set. Throws core::InputError for a missing INPUT, a file of another
 *  kind, an unreadable manifest or a bad header. */
std::vector<BatchItem> expand_inputs(const std::vector<std::string>& inputs,
                                     std::string_view extension);

/** Rows of CSV text (RFC 4180, via libcsv). Throws core::InputError naming `source` and the row
 *  for malformed quoting. */
std::vector<std::vector<std::string>> parse_csv(std::string_view text, const std::string& source);

/** One CSV record (RFC 4180 quoting where needed), ending in "\n". */
std::string csv_record(const std::vector<std::string>& fields);

}  // namespace optiline::batch
