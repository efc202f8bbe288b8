#include "batch/batch_input.hpp"

#include <csv.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <utility>

#include "batch/content_hash.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace optiline::batch {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxManifestBytes = 256u << 20;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool has_extension(const fs::path& p, std::string_view extension) {
  return lower(p.extension().string()) == extension;
}

/** "stem-1a2b3c4d": readable, safe in any file system, and unique per (file, rules, claim). */
std::string item_id(const BatchItem& item) {
  std::string stem = fs::path(item.file).stem().string();
  if (item.file.rfind("embedded:", 0) == 0) stem = item.file.substr(9);
  std::string safe;
  for (char c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    safe += ok ? c : '_';
    if (safe.size() >= 60) break;
  }
  if (safe.empty() || safe[0] == '.') safe.insert(safe.begin(), '_');
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(
                    stable_hash64(item.file + "\n" + item.rules + "\n" + item.claim)));
  return safe + "-" + std::string(hex, 8);
}

struct CsvState {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
};

void on_field(void* data, std::size_t len, void* state) {
  auto* s = static_cast<CsvState*>(state);
  s->row.emplace_back(data ? static_cast<const char*>(data) : "", data ? len : 0);
}

void on_record(int, void* state) {
  auto* s = static_cast<CsvState*>(state);
  s->rows.push_back(std::move(s->row));
  s->row.clear();
}

void add_manifest(const fs::path& manifest, std::vector<BatchItem>& items) {
  const std::string name = manifest.string();
  const auto rows = parse_csv(core::read_file(manifest, kMaxManifestBytes), name);
  if (rows.empty()) throw core::InputError(name + ":1", "empty manifest; expected a header row");
  static const std::vector<std::string> kColumns = {"file", "pilot", "rules", "claim"};
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < rows[0].size(); ++i) {
    const std::string c = lower(rows[0][i]);
    if (std::find(kColumns.begin(), kColumns.end(), c) == kColumns.end()) {
      throw core::InputError(
          name + ":1", "unknown column \"" + rows[0][i] + "\"; expected file, pilot, rules, claim");
    }
    if (!col.emplace(c, i).second) {
      throw core::InputError(name + ":1", "column \"" + c + "\" appears twice");
    }
  }
  if (!col.count("file")) throw core::InputError(name + ":1", "no \"file\" column in the header");
  const fs::path base = manifest.parent_path();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row.size() == 1 && row[0].empty()) continue;  // a blank line
    BatchItem item;
    item.source = core::where(name, r + 1);
    auto field = [&](const std::string& c) -> std::string {
      auto it = col.find(c);
      return it != col.end() && it->second < row.size() ? row[it->second] : std::string();
    };
    if (row.size() != rows[0].size()) {
      item.error = item.source + ": " + std::to_string(row.size()) + " fields, the header has " +
                   std::to_string(rows[0].size());
    }
    const std::string file = field("file");
    if (file.empty() && item.error.empty()) item.error = item.source + ": empty \"file\" field";
    item.file = file.empty() || fs::path(file).is_absolute() || file.rfind("embedded:", 0) == 0
                    ? file
                    : (base / file).string();
    if (item.file.empty()) item.file = item.source;
    item.pilot = field("pilot");
    item.rules = field("rules");
    const std::string claim = field("claim");
    item.claim = claim.empty() || fs::path(claim).is_absolute() ? claim : (base / claim).string();
    items.push_back(std::move(item));
  }
}

BatchItem named(std::string file, const std::string& source) {
  BatchItem item;
  item.file = std::move(file);
  item.source = source;
  return item;
}

}  // namespace

std::vector<std::vector<std::string>> parse_csv(std::string_view text, const std::string& source) {
  csv_parser p;
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL | CSV_EMPTY_IS_NULL) != 0) {
    throw std::bad_alloc();
  }
  CsvState state;
  const std::size_t used = csv_parse(&p, text.data(), text.size(), on_field, on_record, &state);
  const bool ok = used == text.size() && csv_fini(&p, on_field, on_record, &state) == 0;
  const std::string why = ok ? "" : csv_strerror(csv_error(&p));
  csv_free(&p);
  if (!ok) {
    throw core::InputError(core::where(source, state.rows.size() + 1),
                           "malformed CSV (" + why + "); expected RFC 4180 quoting");
  }
  return state.rows;
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\r\n") == std::string::npos) {
      out += f;
      continue;
    }
    std::string quoted(2 * f.size() + 2, '\0');
    quoted.resize(csv_write(quoted.data(), quoted.size(), f.data(), f.size()));
    out += quoted;
  }
  return out + "\n";
}

std::vector<BatchItem> expand_inputs(const std::vector<std::string>& inputs,
                                     std::string_view extension) {
  std::vector<BatchItem> items;
  for (const std::string& input : inputs) {
    if (input.rfind("embedded:", 0) == 0) {
      items.push_back(named(input, input));
      continue;
    }
    const fs::path p(input);
    std::error_code ec;
    const auto st = fs::status(p, ec);
    if (fs::is_directory(st)) {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(
               p, fs::directory_options::follow_directory_symlink, ec);
           !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && has_extension(it->path(), extension)) {
          found.push_back(it->path().string());
        }
      }
      if (ec) throw core::InputError(input, "cannot list the folder: " + ec.message());
      std::sort(found.begin(), found.end());
      for (auto& f : found) items.push_back(named(std::move(f), input));
    } else if (fs::is_regular_file(st) && has_extension(p, ".csv")) {
      add_manifest(p, items);
    } else if (fs::is_regular_file(st) && has_extension(p, extension)) {
      items.push_back(named(input, input));
    } else if (fs::exists(st)) {
      throw core::InputError(
          input, "expected a " + std::string(extension) + " file, a folder or a manifest .csv");
    } else {
      throw core::InputError(input, "no such file or folder");
    }
  }
  std::map<std::string, std::string> first_source;
  for (std::size_t i = 0; i < items.size(); ++i) {
    BatchItem& item = items[i];
    item.index = i;
    item.id = item_id(item);
    auto [it, fresh] =
        first_source.emplace(item.file + "\n" + item.rules + "\n" + item.claim, item.source);
    if (!fresh && item.error.empty()) {
      item.error = "the same file, rules and claim as " + it->second;
      item.id += "-" + std::to_string(i);
    }
  }
  return items;
}

}  // namespace optiline::batch
