// Runs per athlete and two runs head to head (run_compare.hpp).
#include "coach/run_compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>

namespace optiline::coach {
namespace {

/** sqrt(a^2 + b^2), or nullopt when either is unknown. */
std::optional<double> quadrature(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return std::nullopt;
  return std::hypot(*a, *b);
}

/** b - a, or nullopt when either is unknown. */
std::optional<double> minus(const std::optional<double>& b, const std::optional<double>& a) {
  if (!a || !b) return std::nullopt;
  return *b - *a;
}

}  // namespace

std::vector<model::SkiAthlete> group_by_athlete(const model::SkiResult& r) {
  std::map<std::string, std::vector<const model::SkiRun*>> by;
  std::vector<std::string> order;  // first appearance, for a stable tie-break
  for (const auto& run : r.runs) {
    const std::string who = run.athlete.empty() ? model::run_label(run) : run.athlete;
    if (!by.count(who)) order.push_back(who);
    by[who].push_back(&run);
  }
  std::vector<model::SkiAthlete> out;
  for (const std::string& who : order) {
    auto runs = by[who];
    std::stable_sort(runs.begin(), runs.end(),
                     [](const auto* x, const auto* y) { return x->rank < y->rank; });
    model::SkiAthlete a;
    a.athlete = who;
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (const auto* run : runs) {
      a.runs.push_back(model::run_label(*run));
      lo = std::min(lo, run->time_s);
      hi = std::max(hi, run->time_s);
      sum += run->time_s;
      if (!run->missed_gates.empty()) ++a.missed;
    }
    // Ranked runs put a clean run before any with a missed gate: the first is the best.
    a.best_run = a.runs.front();
    a.best_s = runs.front()->time_s;
    a.mean_s = sum / static_cast<double>(runs.size());
    a.spread_s = hi - lo;
    out.push_back(a);
  }
  std::stable_sort(out.begin(), out.end(), [&](const auto& x, const auto& y) {
    return std::pair{x.missed == static_cast<int>(x.runs.size()), x.best_s} <
           std::pair{y.missed == static_cast<int>(y.runs.size()), y.best_s};
  });
  return out;
}

std::optional<std::size_t> find_run(const model::SkiResult& r, std::string_view name) {
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    if (r.runs[i].name != name && model::run_label(r.runs[i]) != name) continue;
    if (found && *found != i) return std::nullopt;  // two runs answer to it
    found = i;
  }
  if (found) return found;
  std::size_t place = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), place);
  if (ec == std::errc() && end == name.data() + name.size() && place >= 1 && place <= r.runs.size())
    return place - 1;
  return std::nullopt;
}

model::SkiRunComparison compare_two(const model::SkiResult& r, std::size_t a, std::size_t b) {
  const model::SkiRun& ra = r.runs.at(a);
  const model::SkiRun& rb = r.runs.at(b);
  model::SkiRunComparison c;
  c.a = static_cast<int>(a);
  c.b = static_cast<int>(b);
  c.a_label = model::run_label(ra);
  c.b_label = model::run_label(rb);
  c.time_s = rb.time_s - ra.time_s;
  c.time_sigma_s = quadrature(ra.time_sigma_s, rb.time_sigma_s);
  const std::size_t sectors = std::min(ra.sectors.size(), rb.sectors.size());
  for (std::size_t s = 0; s < sectors; ++s) {
    const auto& sa = ra.sectors[s];
    const auto& sb = rb.sectors[s];
    c.sectors.push_back({sa.sector, sa.from, sa.to, sb.t_s - sa.t_s,
                         quadrature(sa.t_sigma_s, sb.t_sigma_s), minus(sb.line_s, sa.line_s),
                         minus(sb.execution_s, sa.execution_s),
                         quadrature(sa.line_sigma_s, sb.line_sigma_s),
                         quadrature(sa.execution_sigma_s, sb.execution_sigma_s)});
  }
  const std::size_t gates = std::min(ra.gates.size(), rb.gates.size());
  for (std::size_t g = 0; g < gates; ++g) {
    const auto& ga = ra.gates[g];
    const auto& gb = rb.gates[g];
    // The time at gate g carries the error of two crossings (the start's and the gate's), as
    // the sector ending at the gate does: that sector's standard error stands for it.
    const std::optional<double> sigma = g < c.sectors.size() ? c.sectors[g].sigma_s : std::nullopt;
    c.gates.push_back(
        {ga.gate, gb.t_s - ga.t_s, sigma, gb.x_m - ga.x_m, ga.pole_distance_m, gb.pole_distance_m});
  }
  return c;
}

}  // namespace optiline::coach
