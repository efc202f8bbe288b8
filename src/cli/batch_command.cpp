// `optiline batch xc|ski INPUT... -o DIR` and `optiline batch merge DIR... -o OUT`: many flights
// or courses in one process, each in a forked worker (src/batch), one summary for all of them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "batch/batch_input.hpp"
#include "batch/content_hash.hpp"
#include "batch/shard.hpp"
#include "batch/summary.hpp"
#include "batch/worker_pool.hpp"
#include "cli/airspace_options.hpp"
#include "cli/command.hpp"
#include "cli/option_flags.hpp"
#include "cli/ski_solve.hpp"
#include "cli/terrain_options.hpp"
#include "cli/xc_heap.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/log.hpp"
#include "report/html_report.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"
#include "xc/claim.hpp"
#include "xc/flight.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::cli {
namespace {

namespace fs = std::filesystem;
using Row = nlohmann::ordered_json;
using batch::BatchItem;

constexpr std::size_t kMaxRulesBytes = 16u << 20;

/** Options every batch kind shares. */
struct BatchArgs {
  std::vector<std::string> inputs;
  std::string output;
  int jobs = 0;
  std::string shard;
  bool reports = false;
  bool no_timings = false;
  bool force = false;
};

void add_common_options(CLI::App& app, BatchArgs& a, const std::string& what) {
  app.add_option("INPUT", a.inputs, what)->required();
  app.add_option("-o,--output", a.output, "output folder")->required();
  app.add_option("-j,--jobs", a.jobs, "worker processes (default: the number of cores)")
      ->check(CLI::PositiveNumber);
  app.add_option("--shard", a.shard,
                 "work on shard I of N only (I/N, 1-based): a balanced subset that every machine "
                 "given the same INPUTs picks alike; `optiline batch merge` joins the shards");
  app.add_flag("--reports", a.reports, "also write an HTML report per item (reports/ID/)");
  app.add_flag("--no-timings", a.no_timings,
               "leave measured times out (ms column empty), so summaries are byte-identical");
  app.add_flag("--force", a.force, "recompute items whose outputs are up to date");
}

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

double elapsed_ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/** What working on an item made: its result (written as DIR/<results folder>/ID.json and, with
 *  --reports, reported), the title of its report and what its row shows in the kind's columns. */
struct ItemResult {
  report::ReportEntry entry;
  std::string title;
  Row columns;
  std::string json;  ///< the result file's text when it is not all of `entry` (lean XC scores)
};

/** What a kind of batch does with one item. */
struct BatchKind {
  std::string name;                  ///< "xc" | "ski"
  std::string extension;             ///< input files, e.g. ".igc"
  std::vector<std::string> columns;  ///< summary.csv columns, "file" first
  /** Fills in what an item's row shows before any work (a manifest's pilot; may be empty): a
   *  failed item's row shows it too. */
  std::function<void(const BatchItem&, Row&)> known;
  /** The up-to-date key of an item given its bytes' SHA-256 ("" : the item cannot be keyed). */
  std::function<std::string(const BatchItem&, const std::string& sha256)> key;
  /** Works on an item whose bytes are `text` (in a worker). */
  std::function<ItemResult(const BatchItem&, const std::string& text)> work;
  /** Runs once in the parent over the whole batch before any worker starts (may be empty). */
  std::function<void(const std::vector<BatchItem>&)> prepare;
};

/** An item's row before any work: its index, id and file, then every other column empty (null)
 *  but for what the kind knows beforehand. */
Row item_row(const BatchKind& kind, const BatchItem& item) {
  Row r;
  r["index"] = item.index;
  r["id"] = item.id;
  for (const std::string& column : kind.columns) r[column] = nullptr;
  r["file"] = item.file;
  if (kind.known) kind.known(item, r);
  return r;
}

/** The row of an item that failed before or while working. */
Row error_row(const BatchKind& kind, const BatchItem& item, const std::string& error) {
  Row r = item_row(kind, item);
  r["status"] = "error";
  r["error"] = error;
  r["input_sha256"] = nullptr;
  r["report"] = false;
  return r;
}

/** Writes an item's result JSON into DIR/<results folder>/ID.json and, with --reports, its
 *  report into DIR/reports/ID/. */
void write_item_outputs(const BatchArgs& a, const std::string& kind, const BatchItem& item,
                        const ItemResult& result) {
  const fs::path dir(a.output);
  const std::string json =
      !result.json.empty()
          ? result.json
          : std::visit([](const auto& r) { return nlohmann::json(r).dump(1) + "\n"; },
                       result.entry.result);
  core::write_file_atomic(dir / batch::results_folder(kind) / (item.id + ".json"), json);
  if (!a.reports) return;
  report::ReportOptions ro;
  ro.title = "optiline: " + result.title;
  ro.date = report::report_date("");
  ro.progress = false;
  ro.timings = !a.no_timings;
  report::write_report({result.entry}, dir / "reports" / item.id, ro);
}

/** Removes an item's outputs (a failed item must not leave a stale result behind). */
void remove_outputs(const fs::path& dir, const std::string& kind, const std::string& id) {
  std::error_code ec;
  fs::remove(dir / batch::results_folder(kind) / (id + ".json"), ec);
  fs::remove(dir / batch::results_folder(kind) / (id + ".row.json"), ec);
  fs::remove_all(dir / "reports" / id, ec);
}

/** The stored row of `item` when it is up to date (same key, not an error, its outputs there;
 *  never with --force); an unreadable row file is not up to date. */
std::optional<nlohmann::ordered_json> stored_row(const BatchArgs& a, const BatchItem& item,
                                                 const fs::path& dir, const fs::path& results,
                                                 const std::string& key) {
  const fs::path row_file = results / (item.id + ".row.json");
  if (a.force || !fs::exists(row_file) || !fs::exists(results / (item.id + ".json")) ||
      (a.reports && !fs::exists(dir / "reports" / item.id / "report.html")))
    return std::nullopt;
  try {
    auto stored = nlohmann::ordered_json::parse(core::read_file(row_file, 1u << 20));
    if (stored.at("key") == key && stored.at("row").at("status") != "error")
      return stored.at("row");
  } catch (const std::exception&) {
    // an unreadable row file is not up to date: recompute
  }
  return std::nullopt;
}

/** In the worker: `item`'s row (resumed when the stored row's key matches, else worked and
 *  stored with its key), as the JSON {row, resumed} the parent reads. */
std::string item_output(const BatchArgs& a, const BatchKind& kind, const BatchItem& item,
                        const fs::path& dir, const fs::path& results) {
  const auto w0 = std::chrono::steady_clock::now();
  nlohmann::ordered_json out;
  try {
    const std::string text = read_input_text(item.file);
    const std::string sha = batch::sha256_hex(text);
    const std::string key = kind.key(item, sha);
    if (auto row = stored_row(a, item, dir, results, key)) {
      out["row"] = std::move(*row);
      out["resumed"] = true;
      return out.dump();
    }
    const ItemResult result = kind.work(item, text);
    write_item_outputs(a, kind.name, item, result);
    Row row = item_row(kind, item);
    row.update(result.columns);
    row["ms"] = a.no_timings ? Row() : Row(std::round(elapsed_ms(w0) * 10) / 10);
    row["input_sha256"] = sha;
    row["report"] = a.reports;
    nlohmann::ordered_json stored;
    stored["key"] = key;
    stored["row"] = row;
    core::write_file_atomic(results / (item.id + ".row.json"), stored.dump(1) + "\n");
    out["row"] = row;
  } catch (const core::InputError& e) {
    out["row"] = error_row(kind, item, e.what());
  } catch (const core::DeviceError& e) {
    out["row"] = error_row(kind, item, std::string("device error: ") + e.what());
  } catch (const core::OutputError& e) {
    out["row"] = error_row(kind, item, std::string("output error: ") + e.what());
  }
  out["resumed"] = false;
  return out.dump();
}

/** In the parent: the row a worker's outcome gives (an error row when the worker failed or
 *  wrote something unreadable); `resumed` says whether it was up to date. */
Row outcome_row(const BatchArgs& a, const BatchKind& kind, const BatchItem& item,
                const batch::TaskOutcome& o, bool& resumed) {
  if (!o.ok) return error_row(kind, item, o.output);
  try {
    auto out = nlohmann::ordered_json::parse(o.output);
    Row row = out.at("row");
    resumed = out.at("resumed").get<bool>();
    if (a.no_timings) row["ms"] = nullptr;
    return row;
  } catch (const std::exception& e) {
    return error_row(kind, item, std::string("internal error: bad worker output: ") + e.what());
  }
}

/** Runs a batch of `kind` over `a`'s inputs; returns the exit code. */
int run_batch(const BatchArgs& a, const BatchKind& kind) {
  const auto t0 = std::chrono::steady_clock::now();
  if (kind.name == "xc") use_huge_page_heap(false);  // inherited by the forked workers
  const std::vector<BatchItem> all = batch::expand_inputs(a.inputs, kind.extension);
  if (all.empty()) {
    throw core::InputError("INPUT", "no " + kind.extension + " files found in the inputs");
  }
  const batch::Shard shard =
      a.shard.empty() ? batch::Shard{} : batch::parse_shard(a.shard, "--shard");
  const std::vector<BatchItem> items = batch::select_shard(all, shard);
  if (kind.prepare) kind.prepare(items);
  const fs::path dir(a.output);
  const fs::path results = dir / batch::results_folder(kind.name);
  std::error_code ec;
  fs::create_directories(results, ec);
  if (ec) throw core::OutputError(results.string() + ": cannot create the folder: " + ec.message());

  std::vector<Row> rows(items.size());
  std::vector<std::size_t> tasks;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (!items[k].error.empty()) {
      rows[k] = error_row(kind, items[k], items[k].error);
      remove_outputs(dir, kind.name, items[k].id);
    } else {
      tasks.push_back(k);
    }
  }

  auto work = [&](std::size_t t) -> std::string {
    return item_output(a, kind, items[tasks[t]], dir, results);
  };

  std::size_t done_count = 0, resumed = 0;
  long peak_rss_kib = 0;
  core::Progress progress(kind.name == "xc" ? "scoring flights" : "solving courses", tasks.size());
  batch::run_workers(tasks.size(), a.jobs > 0 ? a.jobs : default_jobs(), work,
                     [&](std::size_t t, const batch::TaskOutcome& o) {
                       const BatchItem& item = items[tasks[t]];
                       Row& row = rows[tasks[t]];
                       peak_rss_kib = std::max(peak_rss_kib, o.max_rss_kib);
                       bool was_resumed = false;
                       row = outcome_row(a, kind, item, o, was_resumed);
                       if (was_resumed) ++resumed;
                       if (row.value("status", "") == "error")
                         remove_outputs(dir, kind.name, item.id);
                       progress.update(++done_count);
                     });

  batch::Summary s;
  s.kind = kind.name;
  s.columns = kind.columns;
  s.rows = std::move(rows);
  s.inputs = all.size();
  if (shard.count > 1) s.shard = a.shard;
  batch::write_summary(dir, s);
  const std::size_t failed = batch::failed_rows(s);
  const double wall_s = elapsed_ms(t0) / 1000;
  std::printf(
      "%s: %zu %s (%zu up to date, %zu failed) in %.2f s, %.1f per second, %d workers, peak "
      "worker memory %.1f MiB; wrote %s\n",
      a.output.c_str(), s.rows.size(), kind.name == "xc" ? "flights" : "courses", resumed, failed,
      wall_s, wall_s > 0 ? static_cast<double>(s.rows.size()) / wall_s : 0.0,
      a.jobs > 0 ? a.jobs : default_jobs(), static_cast<double>(peak_rss_kib) / 1024,
      (dir / "summary.csv").string().c_str());
  return failed == 0 ? 0 : static_cast<int>(core::ExitCode::kNegative);
}

/** A batch kind's command on `app`: its arguments `Args` (with the common ones in `common`), the
 *  kind's own options (`add_options`) and, when it runs, the kind `make_kind` builds from them. */
template <class Args>
CommandRun configure_kind(CLI::App& app, const std::string& inputs,
                          void (*add_options)(CLI::App&, Args&),
                          BatchKind (*make_kind)(const Args&)) {
  auto a = std::make_shared<Args>();
  add_common_options(app, a->common, inputs);
  add_options(app, *a);
  return [a, make_kind]() { return run_batch(a->common, make_kind(*a)); };
}

// ---- xc ----

struct XcBatchArgs {
  BatchArgs common;
  std::string rules = "xcontest";
  xc::ScoreOptions search;  // the search limits (add_search_limit_options)
  bool all_types = false;
  bool track = false;  // the track in each score JSON (else lean, as `optiline xc` writes it)
  AirspaceArgs airspace;
  std::vector<std::string> terrain;  // --terrain, in order
};

void add_xc_options(CLI::App& app, XcBatchArgs& a) {
  app.add_option("--rules", a.rules, "rule set for inputs whose manifest row names none")
      ->default_str("xcontest");
  add_search_limit_options(app, a.search);
  app.add_flag("--all-types", a.all_types, "prove every flight type's optimum");
  app.add_flag("--track", a.track,
               "put each flight's track in its score JSON (as `optiline xc --track`)");
  add_airspace_options(app, a.airspace);
  add_terrain_options(app, a.terrain);
}

/** A rule set loaded once in the parent (workers inherit it), with its identity for keys. */
struct LoadedRules {
  xc::RuleSet rules;
  std::string key;    ///< changes when the rules' content or the optiline version changes
  std::string error;  ///< why the name could not be loaded
};

BatchKind xc_kind(const XcBatchArgs& a) {
  // Each rule set is loaded once, by `prepare` in the parent; the workers inherit it. A bad
  // --rules is a bad argument; a bad rules field of a manifest row fails that row only.
  auto loaded = std::make_shared<std::map<std::string, LoadedRules>>();
  auto airspace = std::make_shared<std::shared_ptr<const LoadedAirspace>>();  // set by prepare
  auto terrain = std::make_shared<std::shared_ptr<const LoadedTerrain>>();    // set by prepare
  BatchKind k;
  k.name = "xc";
  k.extension = ".igc";
  k.columns = {"file",   "pilot", "rules",       "best_type", "score",
               "status", "claim", "diagnostics", "ms",        "error"};
  auto rules_name = [a](const BatchItem& item) {
    return item.rules.empty() ? a.rules : item.rules;
  };
  k.known = [rules_name](const BatchItem& item, Row& r) {
    if (!item.pilot.empty()) r["pilot"] = item.pilot;
    r["rules"] = rules_name(item);
  };
  k.key = [a, loaded, airspace, terrain, rules_name](const BatchItem& item,
                                                     const std::string& sha) {
    const LoadedRules& lr = loaded->at(rules_name(item));
    std::string claim_sha;
    if (!item.claim.empty()) {
      try {
        claim_sha = batch::sha256_hex(core::read_file(item.claim, kMaxRulesBytes));
      } catch (const core::InputError&) {
        claim_sha = "unreadable";  // scoring reports the error
      }
    }
    return sha + "|" + lr.key + "|" + claim_sha + "|" OPTILINE_VERSION "|" +
           std::to_string(a.search.max_time_s) + "|" + std::to_string(a.search.max_nodes) + "|" +
           std::to_string(a.search.max_memory_mb) + "|" + (a.all_types ? "all" : "best") + "|" +
           (a.common.reports ? "reports" : "") + "|" + (a.track ? "track" : "lean") + "|" +
           item.pilot + (*airspace ? "|airspace:" + (*airspace)->key : "") +
           (*terrain ? "|terrain:" + (*terrain)->key : "");
  };
  k.work = [a, loaded, airspace, terrain, rules_name](const BatchItem& item,
                                                      const std::string& text) {
    const LoadedRules& lr = loaded->at(rules_name(item));
    if (!lr.error.empty()) throw core::InputError("", lr.error);
    const xc::IgcFile igc = xc::parse_igc(text, item.file);
    xc::ScoreOptions o = a.search;
    o.prove_all_types = a.all_types || a.common.reports;
    o.trace_search = a.common.reports;  // the report's tree plate needs it
    std::optional<xc::Claim> claim;
    if (!item.claim.empty()) claim = xc::read_claim(item.claim);
    model::XcScore score = xc::score_flight(igc, lr.rules, o);
    if (claim) score.claim = xc::check_claim(igc, lr.rules, *claim, score);
    check_ground_and_airspace(score, terrain->get(), airspace->get());
    Row columns{{"pilot", item.pilot.empty() ? score.pilot : item.pilot},
                {"rules", score.rules.name},
                {"best_type", score.best.found ? Row(score.best.type) : Row()},
                {"score", score.best.found ? score.best.score : 0.0},
                {"status", score.status},
                {"claim", score.claim ? Row(score.claim->valid ? "valid" : "not valid") : Row()},
                {"diagnostics", score.diagnostics.size()}};
    std::string json;
    if (!a.track) {
      // Lean, as `optiline xc` writes it; a report made here still draws the track.
      model::XcTrack track = std::move(score.track);
      score.track = {};
      json = nlohmann::json(score).dump(1) + "\n";
      score.track = std::move(track);
    }
    return ItemResult{
        {item.file, std::move(score)}, item.file, std::move(columns), std::move(json)};
  };
  k.prepare = [a, loaded, airspace, terrain](const std::vector<BatchItem>& items) {
    *airspace = load_airspace(a.airspace);
    *terrain = load_terrain(a.terrain, true);
    std::set<std::string> names{a.rules};
    for (const auto& item : items) {
      if (!item.rules.empty()) names.insert(item.rules);
    }
    for (const std::string& name : names) {
      LoadedRules lr;
      try {
        // --rules is a flag; a manifest row's rules field is not.
        lr.rules =
            name == a.rules ? at_flags([&] { return xc::load_rules(name); }) : xc::load_rules(name);
        lr.key = lr.rules.origin + "|" + lr.rules.version;
        if (lr.rules.origin.rfind("builtin:", 0) != 0) {
          lr.key += "|" + batch::sha256_hex(core::read_file(name, kMaxRulesBytes));
        }
      } catch (const core::InputError& e) {
        if (name == a.rules) throw;
        lr.error = e.what();
      }
      loaded->emplace(name, std::move(lr));
    }
  };
  return k;
}

// ---- ski ----

struct SkiBatchArgs {
  BatchArgs common;
  std::string backend = "auto";
  int columns = 0;
  TurnArgs turn;
};

void add_ski_options(CLI::App& app, SkiBatchArgs& a) {
  app.add_option("--backend", a.backend, "serial | opencl | auto")->default_str("auto");
  app.add_option("--columns", a.columns, "nodes per row (default: each course's)")
      ->check(CLI::PositiveNumber);
  add_turn_options(app, a.turn);
}

double max_speed_mps(const model::SkiResult& r) {
  double v = 0;
  for (const auto& n : r.line) v = std::max({v, n.v_mps, n.v_in_mps});
  return v;
}

BatchKind ski_kind(const SkiBatchArgs& a) {
  ski::SolveOptions check;
  apply_turn_options(a.turn, check);  // a bad model name fails here, before any course
  const model::Backend backend = enum_flag<model::Backend>("--backend", a.backend);
  BatchKind k;
  k.name = "ski";
  k.extension = ".json";
  k.columns = {"file",    "course", "time_s", "max_speed_mps", "columns",
               "backend", "status", "ms",     "error"};
  k.key = [a](const BatchItem&, const std::string& sha) {
    return sha + "|" OPTILINE_VERSION "|" + a.backend + "|" + std::to_string(a.columns) + "|" +
           (a.common.reports ? "reports" : "") + "|" + turn_options_key(a.turn);
  };
  k.work = [a, backend](const BatchItem& item, const std::string& text) {
    const ski::Course course = ski::parse_course(text, item.file);
    ski::SolveOptions o;
    o.backend = backend;
    if (a.columns > 0) o.columns = a.columns;
    apply_turn_options(a.turn, o);
    o.progress = false;
    model::SkiResult res = solve_ski(course, o);
    Row columns{{"course", course.name},
                {"time_s", res.time_s ? Row(*res.time_s) : Row()},
                {"max_speed_mps", res.time_s ? Row(max_speed_mps(res)) : Row()},
                {"columns", res.mesh.columns},
                {"backend", res.backend.used},
                {"status", res.time_s ? "solved" : "infeasible"}};
    return ItemResult{{item.file, std::move(res)}, course.name, std::move(columns), {}};
  };
  return k;
}

// ---- merge ----

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string output;
};

CommandRun configure_merge(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  app.add_option("DIR", a->dirs, "batch output folders (shards) to merge")->required();
  app.add_option("-o,--output", a->output, "folder for the merged summary and index")->required();
  return [a]() {
    batch::Summary merged;
    std::vector<std::pair<Row, std::string>> rows;  // row, its folder relative to the output
    const fs::path out_abs = fs::absolute(a->output).lexically_normal();
    for (std::size_t d = 0; d < a->dirs.size(); ++d) {
      const batch::Summary s = batch::read_summary(a->dirs[d]);
      const std::string name = (fs::path(a->dirs[d]) / "summary.json").string();
      if (d == 0) {
        merged.kind = s.kind;
        merged.columns = s.columns;
        merged.inputs = s.inputs;
      } else if (s.kind != merged.kind || s.columns != merged.columns ||
                 s.inputs != merged.inputs) {
        throw core::InputError(name, "a different batch (kind, columns or input count) from " +
                                         a->dirs[0] + "/summary.json");
      }
      std::string rel =
          fs::absolute(a->dirs[d]).lexically_normal().lexically_relative(out_abs).generic_string();
      if (rel == ".") rel.clear();
      for (const auto& r : s.rows) rows.emplace_back(r, rel);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
      return x.first.at("index").template get<std::size_t>() <
             y.first.at("index").template get<std::size_t>();
    });
    std::vector<std::string> row_dirs;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (k > 0 && rows[k].first.at("index") == rows[k - 1].first.at("index")) {
        throw core::InputError("DIR", "input " + rows[k].first.at("file").get<std::string>() +
                                          " appears in two of the merged folders");
      }
      merged.rows.push_back(rows[k].first);
      row_dirs.push_back(rows[k].second);
    }
    std::error_code ec;
    fs::create_directories(a->output, ec);
    if (ec) throw core::OutputError(a->output + ": cannot create the folder: " + ec.message());
    batch::write_summary(a->output, merged, row_dirs);
    const std::size_t failed = batch::failed_rows(merged);
    const std::size_t missing = merged.inputs - std::min(merged.inputs, merged.rows.size());
    if (missing > 0) {
      core::warn(std::to_string(missing) + " of " + std::to_string(merged.inputs) +
                 " inputs have no row (a shard missing or unfinished?)");
    }
    std::printf("%s: merged %zu folders, %zu rows of %zu inputs, %zu failed\n", a->output.c_str(),
                a->dirs.size(), merged.rows.size(), merged.inputs, failed);
    return failed == 0 && missing == 0 ? 0 : static_cast<int>(core::ExitCode::kNegative);
  };
}

CommandRun configure_batch(CLI::App& app) {
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, CommandRun>> subs;
  CLI::App* xc = app.add_subcommand("xc", "score many IGC flights (files, folders, manifests)");
  subs.emplace_back(xc, configure_kind<XcBatchArgs>(*xc,
                                                    "IGC file, folder (every *.igc below it) or "
                                                    "manifest CSV (file,pilot,rules,claim)",
                                                    add_xc_options, xc_kind));
  CLI::App* ski = app.add_subcommand("ski", "solve many ski courses");
  subs.emplace_back(ski, configure_kind<SkiBatchArgs>(
                             *ski,
                             "course JSON, folder (every *.json below it), manifest CSV (file "
                             "column) or embedded:NAME",
                             add_ski_options, ski_kind));
  CLI::App* merge = app.add_subcommand("merge", "merge shard outputs into one summary and index");
  subs.emplace_back(merge, configure_merge(*merge));
  return [subs]() {
    for (const auto& [sub, run] : subs) {
      if (sub->parsed()) return run();
    }
    return static_cast<int>(core::ExitCode::kInputError);
  };
}

const int registered_batch = register_command(
    {"batch", "many flights or courses in one process (pool of workers, shards, merge)",
     configure_batch, 70});

}  // namespace
}  // namespace optiline::cli
