#include "batch/summary.hpp"

#include <kainjow/mustache.hpp>

#include <algorithm>

#include "batch/batch_input.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "templating/template_files.hpp"

namespace optiline::batch {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormat = "optiline-batch-summary/1";
constexpr std::size_t kMaxSummaryBytes = 1u << 30;

/** A CSV/HTML cell: strings as they are, numbers as JSON writes them, null as empty. */
std::string cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string join(const std::string& dir, const std::string& rel) {
  return dir.empty() ? rel : dir + "/" + rel;
}

std::string index_html(const Summary& s, const std::vector<std::string>& row_dirs) {
  using Data = kainjow::mustache::data;
  Data root;
  root.set("kind", s.kind);
  root.set("rows_count", std::to_string(s.rows.size()));
  root.set("failed", std::to_string(failed_rows(s)));
  root.set("inputs", std::to_string(s.inputs));
  // Mustache shows a section for any string, the empty one too: only a sharded batch has one.
  if (!s.shard.empty()) root.set("shard", s.shard);
  Data header(Data::type::list);
  for (const auto& c : s.columns) header.push_back(Data("name", c));
  root.set("columns", header);
  Data rows(Data::type::list);
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const auto& r = s.rows[k];
    const std::string dir = k < row_dirs.size() ? row_dirs[k] : "";
    const std::string id = r.value("id", "");
    const bool report = r.value("report", false);
    const std::string link = r.value("status", "") == "error"
                                 ? ""
                                 : join(dir, report ? "reports/" + id + "/report.html"
                                                    : results_folder(s.kind) + "/" + id + ".json");
    Data row;
    row.set("failed", Data(r.value("status", "") == "error" ? Data::type::bool_true
                                                            : Data::type::bool_false));
    Data cells(Data::type::list);
    for (std::size_t c = 0; c < s.columns.size(); ++c) {
      const auto it = r.find(s.columns[c]);
      const nlohmann::ordered_json v = it == r.end() ? nlohmann::ordered_json() : *it;
      Data d;
      d.set("text", cell(v));
      d.set("sort", v.is_number() ? v.dump() : cell(v));
      d.set("numeric", Data(v.is_number() ? Data::type::bool_true : Data::type::bool_false));
      if (c == 0 && !link.empty()) d.set("link", link);
      cells.push_back(d);
    }
    row.set("cells", cells);
    rows.push_back(row);
  }
  root.set("rows", rows);
  kainjow::mustache::mustache tmpl(templating::load_template("batch_index.mustache", ""));
  if (!tmpl.is_valid()) throw core::OutputError("batch_index.mustache: " + tmpl.error_message());
  return tmpl.render(root);
}

}  // namespace

std::string results_folder(const std::string& kind) {
  return kind == "ski" ? "courses" : "flights";
}

std::size_t failed_rows(const Summary& s) {
  return static_cast<std::size_t>(std::count_if(s.rows.begin(), s.rows.end(), [](const auto& r) {
    return r.value("status", "") == "error";
  }));
}

void write_summary(const fs::path& dir, const Summary& s,
                   const std::vector<std::string>& row_dirs) {
  std::string csv = csv_record(s.columns);
  for (const auto& r : s.rows) {
    std::vector<std::string> fields;
    for (const auto& c : s.columns) {
      const auto it = r.find(c);
      fields.push_back(it == r.end() ? "" : cell(*it));
    }
    csv += csv_record(fields);
  }
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["kind"] = s.kind;
  j["version"] = OPTILINE_VERSION;
  j["inputs"] = s.inputs;
  if (!s.shard.empty()) j["shard"] = s.shard;
  j["rows_count"] = s.rows.size();
  j["failed"] = failed_rows(s);
  j["columns"] = s.columns;
  j["rows"] = s.rows;
  core::write_file_atomic(dir / "summary.csv", csv);
  core::write_file_atomic(dir / "summary.json", j.dump(1) + "\n");
  core::write_file_atomic(dir / "index.html", index_html(s, row_dirs));
}

Summary read_summary(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  const std::string name = file.string();
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(core::read_file(file, kMaxSummaryBytes));
  } catch (const nlohmann::json::parse_error& e) {
    throw core::InputError(name, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kFormat) {
    throw core::InputError(core::where_json(name, "/format"),
                           std::string("expected \"") + kFormat + "\"");
  }
  Summary s;
  try {
    s.kind = j.at("kind").get<std::string>();
    s.columns = j.at("columns").get<std::vector<std::string>>();
    s.inputs = j.at("inputs").get<std::size_t>();
    s.shard = j.value("shard", "");
    for (const auto& r : j.at("rows")) {
      if (!r.is_object() || !r.contains("index") || !r.contains("id")) {
        throw core::InputError(core::where_json(name, "/rows"),
                               "every row needs an index and an id");
      }
      s.rows.push_back(r);
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(name, std::string("not a batch summary: ") + e.what());
  }
  return s;
}

}  // namespace optiline::batch
