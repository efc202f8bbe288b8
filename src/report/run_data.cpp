// Report tables of athletes' runs (SKI.md section 10), read from model::SkiResult::runs.
#include "report/run_data.hpp"

#include "core/text.hpp"
#include "render/cairo/draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace optiline::report {
namespace {

using Data = kainjow::mustache::data;

/** The plates' fixed-precision formatter, so tables and plates print numbers alike. */
using core::format_fixed;

std::string signed_s(const std::optional<double>& v) {
  if (!v) return "—";
  const std::string s = format_fixed(*v, 2);
  return (s[0] == '-' ? "" : "+") + s;
}

std::string gates_list(const std::vector<int>& gates) {
  if (gates.empty()) return "none";
  std::string s;
  for (int g : gates) s += (s.empty() ? "G" : ", G") + std::to_string(g);
  return s;
}

}  // namespace

void add_run_data(Data& d, const model::SkiResult& r) {
  d.set("has_runs", Data(r.runs.empty() ? Data::type::bool_false : Data::type::bool_true));
  Data ranking(Data::type::list);
  std::vector<const model::SkiRun*> ranked;
  for (const auto& run : r.runs) ranked.push_back(&run);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto* a, const auto* b) { return a->rank < b->rank; });
  for (const auto* run : ranked) {
    Data row;
    row.set("rank", std::to_string(run->rank));
    row.set("label", model::run_label(*run));
    row.set("source", run->source);
    row.set("time", format_fixed(run->time_s, 2));
    row.set("behind", signed_s(run->time_s - run->optimal_time_s));
    row.set("model", run->model_time_s ? format_fixed(*run->model_time_s, 2) : "—");
    row.set("line", signed_s(run->line_s));
    row.set("skiing", signed_s(run->execution_s));
    row.set("missed", gates_list(run->missed_gates));
    row.set("has_missed",
            Data(run->missed_gates.empty() ? Data::type::bool_false : Data::type::bool_true));
    row.set("path", format_fixed(run->path_length_m, 1));
    row.set("fixes", std::to_string(run->fixes) + " at " + format_fixed(run->rate_hz, 0) + " Hz" +
                         (run->simulated ? " (simulated)" : ""));
    if (run->fit) {
      const auto& f = *run->fit;
      row.set("fit",
              "μ " + format_fixed(f.mu, 3) + ", k " + format_fixed(f.k, 4) +
                  " 1/m (speed residual " + format_fixed(f.residual_mps, 2) + " m/s over " +
                  std::to_string(f.points) + " points); optimal line for this skier " +
                  (f.optimal_time_s ? format_fixed(*f.optimal_time_s, 2) + " s" : "none feasible") +
                  ", its own line " +
                  (f.model_time_s ? format_fixed(*f.model_time_s, 2) + " s" : "not skiable"));
      row.set("has_fit", Data(Data::type::bool_true));
    } else {
      row.set("has_fit", Data(Data::type::bool_false));
    }
    Data gates(Data::type::list);
    for (const auto& g : run->gates) {
      Data gr;
      gr.set("gate", "G" + std::to_string(g.gate));
      gr.set("t", format_fixed(g.t_s, 2));
      gr.set("optimal", format_fixed(g.optimal_t_s, 2));
      gr.set("delta", signed_s(g.delta_s));
      gr.set("pole", format_fixed(g.pole_distance_m, 2));
      gr.set("missed", Data(g.passed ? Data::type::bool_false : Data::type::bool_true));
      gr.set("kmh", format_fixed(g.speed_mps * 3.6, 1));
      gr.set("apex", g.apex_offset_m ? (format_fixed(std::abs(*g.apex_offset_m), 1) +
                                        (*g.apex_offset_m > 0 ? " m below" : " m above"))
                                     : "—");
      gr.set("radius", g.apex_radius_m ? format_fixed(*g.apex_radius_m, 1) : "—");
      gates.push_back(gr);
    }
    row.set("gates", gates);
    Data sectors(Data::type::list);
    for (const auto& s : run->sectors) {
      Data sr;
      sr.set("sector", s.from + "–" + s.to);
      sr.set("t", format_fixed(s.t_s, 2));
      sr.set("optimal", format_fixed(s.optimal_t_s, 2));
      sr.set("line", signed_s(s.line_s));
      sr.set("skiing", signed_s(s.execution_s));
      sr.set("path",
             format_fixed(s.path_length_m, 1) + " / " + format_fixed(s.optimal_path_length_m, 1));
      sr.set("best", Data(s.best ? Data::type::bool_true : Data::type::bool_false));
      sectors.push_back(sr);
    }
    row.set("sectors", sectors);
    ranking.push_back(row);
  }
  d.set("runs", ranking);
  d.set("run_count", std::to_string(r.runs.size()));
  d.set("gate_tolerance", format_fixed(r.gate_tolerance_m, 1));
  if (r.ideal_run) {
    std::string parts;
    for (const auto& s : r.ideal_run->sectors)
      parts += (parts.empty() ? "" : ", ") + std::to_string(s.sector) + ": " + s.run;
    d.set("ideal",
          format_fixed(r.ideal_run->time_s, 2) + " s (best sector of each: " + parts + ")");
    d.set("has_ideal", Data(Data::type::bool_true));
  } else {
    d.set("has_ideal", Data(Data::type::bool_false));
  }
}

}  // namespace optiline::report
