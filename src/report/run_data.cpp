// Report tables of athletes' runs (src/coach/README.md §Athlete runs), read from
// model::SkiResult::runs. Each table is built once as text (TextTable); the template data takes its
// cells by column name.
#include "report/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/text.hpp"
#include "render/cairo/draw.hpp"

namespace optiline::report {
namespace {

using Data = kainjow::mustache::data;

/** The plates' fixed-precision formatter, so tables and plates print numbers alike. */
using core::format_fixed;

std::string signed_s(const std::optional<double>& v) { return v ? signed_num(*v, 2) : "—"; }

/** A figure with its standard error from the track's noise: "+0.12 ± 0.03"; a loss within
 *  two standard errors of 0 says so ("+0.02 ± 0.03, within noise"). */
std::string with_sigma(const std::string& value, const std::optional<double>& sigma) {
  return sigma ? value + " ± " + format_fixed(*sigma, 2) : value;
}
std::string loss_cell(const std::optional<double>& v, const std::optional<double>& sigma) {
  if (!v) return "—";
  const bool noise = model::within_noise(*v, sigma);
  return with_sigma(signed_num(*v, 2), sigma) + (noise ? ", within noise" : "");
}

std::string gates_list(const std::vector<int>& gates) {
  if (gates.empty()) return "none";
  std::string s;
  for (int g : gates) s += (s.empty() ? "G" : ", G") + std::to_string(g);
  return s;
}

/** Sets `row[keys[c]] = cells[c]` for every column: the template's names for a table's cells. */
void set_cells(Data& row, const std::vector<const char*>& keys,
               const std::vector<std::string>& cells) {
  for (std::size_t c = 0; c < keys.size() && c < cells.size(); ++c) row.set(keys[c], cells[c]);
}

/** A table's rows as a template list, each row's cells under `keys`. */
Data rows_data(const std::vector<std::vector<std::string>>& rows,
               const std::vector<const char*>& keys) {
  Data list(Data::type::list);
  for (const auto& cells : rows) {
    Data row;
    set_cells(row, keys, cells);
    list.push_back(row);
  }
  return list;
}

/** How the run was timed: "track", or "official" with each GNSS estimate's difference from the
 *  official time ("official; GNSS start +0.40, finish +0.38"). */
std::string timing_cell(const model::SkiRun& run) {
  if (run.anchors.empty()) return "track";
  std::string s = "official; GNSS";
  for (const auto& a : run.anchors)
    s += (&a == &run.anchors.front() ? " " : ", ") + a.at + " " + signed_num(a.difference_s, 2);
  return s;
}

std::vector<std::string> ranking_cells(const model::SkiRun& run) {
  return {std::to_string(run.rank),
          model::run_label(run),
          with_sigma(format_fixed(run.time_s, 2), run.time_sigma_s),
          signed_s(run.time_s - run.optimal_time_s),
          run.model_time_s ? format_fixed(*run.model_time_s, 2) : "—",
          loss_cell(run.line_s, run.line_sigma_s),
          loss_cell(run.execution_s, run.execution_sigma_s),
          gates_list(run.missed_gates),
          format_fixed(run.path_length_m, 1),
          std::to_string(run.fixes) + " at " + format_fixed(run.rate_hz, 0) + " Hz" +
              (run.simulated ? " (simulated)" : ""),
          timing_cell(run)};
}
const std::vector<const char*> kRankingKeys = {"rank",  "label", "time",   "behind",
                                               "model", "line",  "skiing", "missed",
                                               "path",  "fixes", "timing"};

std::vector<std::string> gate_cells(const model::SkiRunGate& g) {
  return {"G" + std::to_string(g.gate),
          format_fixed(g.t_s, 2),
          format_fixed(g.optimal_t_s, 2),
          signed_s(g.delta_s),
          with_sigma(
              format_fixed(g.pole_distance_m, 2),
              g.pole_distance_sigma_m > 0 ? std::optional(g.pole_distance_sigma_m) : std::nullopt),
          format_fixed(g.speed_mps * 3.6, 1),
          g.apex_offset_m ? (format_fixed(std::abs(*g.apex_offset_m), 1) +
                             (*g.apex_offset_m > 0 ? " m below" : " m above"))
                          : "—",
          g.apex_radius_m ? format_fixed(*g.apex_radius_m, 1) : "—"};
}
const std::vector<const char*> kGateKeys = {"gate", "t",   "optimal", "delta",
                                            "pole", "kmh", "apex",    "radius"};

std::vector<std::string> sector_cells(const model::SkiRunSector& s) {
  return {s.from + "–" + s.to,
          with_sigma(format_fixed(s.t_s, 2), s.t_sigma_s),
          format_fixed(s.optimal_t_s, 2),
          loss_cell(s.line_s, s.line_sigma_s),
          loss_cell(s.execution_s, s.execution_sigma_s),
          format_fixed(s.path_length_m, 1) + " / " + format_fixed(s.optimal_path_length_m, 1),
          s.best ? "best" : ""};
}
const std::vector<const char*> kSectorKeys = {"sector", "t",    "optimal",  "line",
                                              "skiing", "path", "best_text"};

std::vector<std::string> athlete_cells(const model::SkiAthlete& a) {
  return {a.athlete,
          std::to_string(a.runs.size()),
          format_fixed(a.best_s, 2),
          a.best_run,
          format_fixed(a.mean_s, 2),
          format_fixed(a.spread_s, 2),
          std::to_string(a.missed)};
}
const std::vector<const char*> kAthleteKeys = {"athlete", "count",  "best",  "best_run",
                                               "mean",    "spread", "missed"};

/** sqrt(a^2 + b^2) of two runs' independent standard errors, or nullopt. */
std::optional<double> both(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b ? std::optional(std::hypot(*a, *b)) : std::nullopt;
}

std::vector<std::string> compared_cells(const std::string& what, double delta,
                                        const std::optional<double>& sigma,
                                        const std::optional<double>& line,
                                        const std::optional<double>& line_sigma,
                                        const std::optional<double>& skiing,
                                        const std::optional<double>& skiing_sigma) {
  return {what, loss_cell(delta, sigma), loss_cell(line, line_sigma),
          loss_cell(skiing, skiing_sigma)};
}
const std::vector<const char*> kComparedKeys = {"what", "delta", "line", "skiing"};

}  // namespace

TextTable athlete_table(const model::SkiResult& r) {
  TextTable t{{"athlete", "runs", "best (s)", "best run", "mean (s)", "spread (s)",
               "runs with a missed gate"},
              {false, true, true, false, true, true, true},
              {}};
  for (const auto& a : r.athletes) t.rows.push_back(athlete_cells(a));
  return t;
}

std::string comparison_title(const model::SkiResult& r) {
  if (!r.comparison) return "";
  return "Head to head: B " + r.comparison->b_label + " against A " + r.comparison->a_label;
}

TextTable comparison_table(const model::SkiResult& r) {
  TextTable t{{"sector", "B − A (s)", "of it, the line (s)", "of it, the skiing (s)"},
              {false, true, true, true},
              {}};
  if (!r.comparison) return t;
  const auto& c = *r.comparison;
  for (const auto& s : c.sectors) {
    t.rows.push_back(compared_cells(s.from + "–" + s.to, s.delta_s, s.sigma_s, s.line_s,
                                    s.line_sigma_s, s.execution_s, s.execution_sigma_s));
  }
  const auto& a = r.runs[static_cast<std::size_t>(c.a)];
  const auto& b = r.runs[static_cast<std::size_t>(c.b)];
  auto minus = [](const std::optional<double>& x, const std::optional<double>& y) {
    return x && y ? std::optional(*x - *y) : std::nullopt;
  };
  t.rows.push_back(compared_cells("whole run", c.time_s, c.time_sigma_s, minus(b.line_s, a.line_s),
                                  both(a.line_sigma_s, b.line_sigma_s),
                                  minus(b.execution_s, a.execution_s),
                                  both(a.execution_sigma_s, b.execution_sigma_s)));
  return t;
}

const char* const kPoleHeader = "from the pole (m; + clear on the passing side)";

std::string runs_note(const model::SkiResult& r) {
  return "Each run is timed from its start-line to its finish-line crossing. Lost to the line: "
         "the athlete's own line against the optimal line, both recorded the way the run was "
         "and skied as the model skis them. Lost to the skiing: the rest of the time behind the "
         "optimal line. ± is the standard error from the track's own noise; a loss within two "
         "of them is within noise. A gate counts as passed when the run crosses its gate line on "
         "the passing side (up to " +
         format_fixed(r.gate_tolerance_m, 1) +
         " m inside the pole, for the lean of the body), by two standard errors of the crossing; "
         "uncertain when the track cannot tell.";
}

std::vector<const model::SkiRun*> ranked_runs(const model::SkiResult& r) {
  std::vector<const model::SkiRun*> ranked;
  for (const auto& run : r.runs) ranked.push_back(&run);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto* a, const auto* b) { return a->rank < b->rank; });
  return ranked;
}

TextTable run_ranking_table(const model::SkiResult& r) {
  TextTable t{{"rank", "athlete · run", "time (s)", "behind optimal (s)",
               "model time of its line (s)", "lost to the line (s)", "lost to the skiing (s)",
               "missed gates", "path (m)", "fixes", "timed by (GNSS − official, s)"},
              {true, false, true, true, true, true, true, false, true, false, false},
              {}};
  for (const auto* run : ranked_runs(r)) t.rows.push_back(ranking_cells(*run));
  return t;
}

TextTable run_gate_table(const model::SkiRun& run) {
  TextTable t{{"gate", "time (s)", "optimal (s)", "behind (s)", kPoleHeader, "speed (km/h)",
               "turn apex", "radius at apex (m)"},
              {false, true, true, true, true, true, false, true},
              {}};
  for (const auto& g : run.gates) {
    auto cells = gate_cells(g);
    if (g.status != "passed") cells[0] += " " + g.status;
    t.rows.push_back(std::move(cells));
  }
  return t;
}

TextTable run_sector_table(const model::SkiRun& run) {
  TextTable t{{"sector", "time (s)", "optimal (s)", "lost to the line (s)",
               "lost to the skiing (s)", "path / optimal (m)", "best of the runs"},
              {false, true, true, true, true, true, false},
              {}};
  for (const auto& s : run.sectors) t.rows.push_back(sector_cells(s));
  return t;
}

std::string run_fit_text(const model::SkiRun& run) {
  if (!run.fit) return "";
  const auto& f = *run.fit;
  if (!f.fitted) {
    return "not fitted: " + f.not_credible + "; the course's μ " + format_fixed(f.mu, 3) + ", k " +
           format_fixed(f.k, 4) + " 1/m kept";
  }
  return "μ " + format_fixed(f.mu, 3) + ", k " + format_fixed(f.k, 4) + " 1/m (speed residual " +
         format_fixed(f.residual_mps, 2) + " m/s over " + std::to_string(f.points) +
         " points); optimal line for this skier " +
         (f.optimal_time_s ? format_fixed(*f.optimal_time_s, 2) + " s" : "none feasible") +
         ", its own line " +
         (f.model_time_s ? format_fixed(*f.model_time_s, 2) + " s" : "not skiable");
}

std::string ideal_run_text(const model::SkiResult& r) {
  if (!r.ideal_run) return "";
  std::string parts;
  for (const auto& s : r.ideal_run->sectors)
    parts += (parts.empty() ? "" : ", ") + std::to_string(s.sector) + ": " + s.run;
  std::string text = with_sigma(format_fixed(r.ideal_run->time_s, 2), r.ideal_run->time_sigma_s) +
                     " s (best sector of each: " + parts + ")";
  // Best sectors of noisy runs can undercut the optimal line; say whether noise explains it.
  if (r.time_s && r.ideal_run->time_s < *r.time_s) {
    const double under = *r.time_s - r.ideal_run->time_s;
    text += model::within_noise(under, r.ideal_run->time_sigma_s)
                ? ", under the optimal line's " + format_fixed(*r.time_s, 2) + " s by " +
                      format_fixed(under, 2) + " s, within its uncertainty"
                : ", faster than the optimal line's " + format_fixed(*r.time_s, 2) + " s by " +
                      format_fixed(under, 2) +
                      " s beyond its uncertainty: faster than the "
                      "model's skier";
  }
  return text;
}

void add_run_data(Data& d, const model::SkiResult& r) {
  d.set("has_runs", flag(!r.runs.empty()));
  Data ranking(Data::type::list);
  const auto ranked = ranked_runs(r);
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const model::SkiRun& run = *ranked[i];
    Data row;
    // The heading's id: the place in the ranking, which is unique where ranks tie.
    row.set("run_id", std::to_string(i + 1));
    set_cells(row, kRankingKeys, ranking_cells(run));
    row.set("source", run.source);
    row.set("has_missed", flag(!run.missed_gates.empty()));
    row.set("fit", run_fit_text(run));
    row.set("has_fit", flag(run.fit.has_value()));
    Data gates(Data::type::list);
    for (const auto& g : run.gates) {
      Data gr;
      set_cells(gr, kGateKeys, gate_cells(g));
      gr.set("missed", flag(!g.passed));
      gr.set("uncertain", flag(g.status == "uncertain"));
      gates.push_back(gr);
    }
    row.set("gates", gates);
    Data sectors(Data::type::list);
    for (const auto& s : run.sectors) {
      Data sr;
      set_cells(sr, kSectorKeys, sector_cells(s));
      sr.set("best", flag(s.best));
      sectors.push_back(sr);
    }
    row.set("sectors", sectors);
    ranking.push_back(row);
  }
  d.set("runs", ranking);
  d.set("run_count", std::to_string(r.runs.size()));
  d.set("gate_tolerance", format_fixed(r.gate_tolerance_m, 1));
  d.set("runs_note", runs_note(r));
  d.set("pole_header", kPoleHeader);
  d.set("ideal", ideal_run_text(r));
  d.set("has_ideal", flag(r.ideal_run.has_value()));
  d.set("athletes", rows_data(athlete_table(r).rows, kAthleteKeys));
  d.set("has_athletes", flag(!r.athletes.empty()));
  d.set("compared", rows_data(comparison_table(r).rows, kComparedKeys));
  d.set("has_comparison", flag(r.comparison.has_value()));
  d.set("comparison_title", comparison_title(r));
}

}  // namespace optiline::report
