#pragma once
/** A batch's summary: one row per item, written as summary.csv (the columns), summary.json
 *  (format "optiline-batch-summary/1": every row field) and index.html (a sortable table linking
 *  each row's report or result). Rows carry no paths: an item's files are
 *  <results folder>/<id>.json and reports/<id>/report.html beside the summary, so a shard's
 *  summary and a merged one are byte-identical to a one-process batch's. */
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::batch {

/** The summary of a batch, a shard of one, or a merge of shards. */
struct Summary {
  std::string kind;                          ///< "xc" | "ski"
  std::vector<std::string> columns;          ///< CSV columns (row keys), in order
  std::vector<nlohmann::ordered_json> rows;  ///< sorted by "index"; each has index, id,
                                             ///< status, error, report (bool) and the columns
  std::size_t inputs = 0;                    ///< items in the whole batch (every shard)
  std::string shard;                         ///< "I/N" for a shard's summary, empty otherwise
};

/** The folder (beside the summary) holding the per-item result JSON of `kind`. */
std::string results_folder(const std::string& kind);

/** Rows whose status is "error". */
std::size_t failed_rows(const Summary& s);

/** Writes DIR/summary.csv, DIR/summary.json and DIR/index.html (atomically). Row k's links
 *  point into `row_dirs[k]` (relative to DIR; empty: DIR itself); `row_dirs` may be empty. */
void write_summary(const std::filesystem::path& dir, const Summary& s,
                   const std::vector<std::string>& row_dirs = {});

/** Reads DIR/summary.json. Throws core::InputError naming the file and JSON pointer. */
Summary read_summary(const std::filesystem::path& dir);

}  // namespace optiline::batch
