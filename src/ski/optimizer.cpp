// The optimiser facade: course -> mesh -> DP -> model::SkiResult (src/ski/README.md §Result).
#include "ski/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include "core/errors.hpp"
#include "core/log.hpp"
#include "ski/carving.hpp"
#include "ski/dp.hpp"
#include "ski/limits.hpp"
#include "ski/mesh.hpp"
#include "ski/polish.hpp"
#include "ski/refine.hpp"
#include "ski/solve_option.hpp"
#include "ski/surface_grid.hpp"

namespace optiline::ski {
namespace {

/** The course as the result records it, with the turn model the solve uses. */
model::SkiCourseEcho echo(const Course& c, const TurnModel& turn) {
  std::vector<model::SkiGate> gates;
  for (const Gate& g : c.gates) {
    gates.push_back({g.x_m, g.y_m, g.pass, g.line_x_min_m, g.line_x_max_m});
  }
  std::optional<model::SkiGeoFrame> geo;
  if (c.geo) {
    const GeoFrame& g = *c.geo;
    geo = model::SkiGeoFrame{g.lat_deg, g.lon_deg, g.alt_m,          g.bearing_deg,
                             g.fitted,  g.points,  g.residual_rms_m, g.residuals_m};
  }
  const bool radius = turn.kind != TurnModelKind::kPenalty;  // its parameters are recorded
  return {.name = c.name,
          .source = c.source,
          .slope_deg = c.slope_deg,
          .corridor_x_min = c.corridor_x_min_m,
          .corridor_x_max = c.corridor_x_max_m,
          .start_x = c.start_x_m,
          .start_y = c.start_y_m,
          .gates = std::move(gates),
          .finish_x_min = c.finish_x_min_m,
          .finish_x_max = c.finish_x_max_m,
          .finish_y = c.finish_y_m,
          .mu = c.skier.mu,
          .k = c.skier.k_per_m,
          .g = c.skier.g_mps2,
          .carry = c.skier.carry,
          .penalty_upper = c.penalty.upper,
          .penalty_lower = c.penalty.lower,
          .penalty_power = c.penalty.power,
          .clearance = c.clearance_m,
          .geo = std::move(geo),
          .turn_model = turn.kind,
          .min_radius_m = radius ? turn.min_radius_m : 0,
          .max_lateral_g = radius ? turn.max_lateral_g : 0,
          .skid_lateral_g = turn.kind == TurnModelKind::kRadius ? turn.skid_lateral_g : 0,
          .skid_mu = turn.kind == TurnModelKind::kCarve ? turn.skid_mu : 0};
}

/** The turn model the solve uses: the course's, with the options' overrides checked. */
TurnModel resolve_turn(const Course& course, const SolveOptions& o) {
  TurnModel t = course.turn;
  if (o.turn_model && *o.turn_model != t.kind) {
    // Another model than the course's: that model's defaults, keeping the ski's radius.
    const double min_radius_m = t.min_radius_m;
    t = TurnModel::defaults(*o.turn_model);
    t.min_radius_m = min_radius_m;
  }
  // A radius-model parameter from the options: in (0, max] (its unit in the message).
  auto take = [&t](const std::optional<double>& value, SolveOption option, double max,
                   const char* unit, double& field) {
    if (!value) return;
    if (t.kind == TurnModelKind::kPenalty)
      throw OptionError(option,
                        "applies to the carve and radius turn models only (this solve uses "
                        "penalty)");
    if (!(*value > 0 && *value <= max)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "must be in (0, %g] %s, got %g", max, unit, *value);
      throw OptionError(option, buf);
    }
    field = *value;
  };
  take(o.min_radius_m, SolveOption::kMinRadius, kMaxMinRadiusM, "m", t.min_radius_m);
  take(o.max_lateral_g, SolveOption::kLateralAcceleration, kMaxLateralG, "g", t.max_lateral_g);
  return t;
}

model::SkiMesh mesh_echo(const Mesh& mesh) {
  model::SkiMesh m;
  m.rows = mesh.row_count();
  m.columns = mesh.columns;
  m.rows_between = mesh.rows_between;
  for (const MeshRow& r : mesh.rows) {
    m.row_list.push_back(
        {r.kind, r.gate, r.y_m, r.x_min_m, r.x_max_m, static_cast<int>(r.x_m.size())});
  }
  return m;
}

/** Converts a timed line (x per row of `mesh`) to the result's line and splits. */
model::SkiLine to_line(const Mesh& mesh, const std::vector<double>& x_m, const DpSolution& s) {
  model::SkiLine out;
  if (!s.feasible) return out;
  out.time_s = s.time_s;
  for (int r = 0; r < mesh.row_count(); ++r) {
    const auto ru = static_cast<std::size_t>(r);
    const MeshRow& row = mesh.rows[ru];
    model::SkiNode n;
    n.x = x_m[ru];
    n.y = row.y_m;
    n.t_s = s.t_s[ru];
    n.v_mps = s.v_out_mps[ru];
    n.v_in_mps = s.v_in_mps[ru];
    n.row = r;
    n.column = ru < s.nodes.size() ? s.nodes[ru] : -1;
    out.line.push_back(n);
    if (row.kind == RowKind::kGate) out.splits.push_back({row.gate, s.t_s[ru], s.v_in_mps[ru]});
  }
  return out;
}

/** Node x per row of a DP solution on `mesh`. */
std::vector<double> line_x(const Mesh& mesh, const DpSolution& s) {
  std::vector<double> x;
  for (int r = 0; r < mesh.row_count(); ++r)
    x.push_back(mesh.rows[static_cast<std::size_t>(r)]
                    .x_m[static_cast<std::size_t>(s.nodes[static_cast<std::size_t>(r)])]);
  return x;
}

/** The best line of one kind (main or no-elimination) found so far, on the mesh it lies on. */
struct Incumbent {
  Mesh mesh;
  DpSolution line;
  std::vector<double> x_m;  // node x per row (set when line.feasible)
};

/** Takes the DP's line on `mesh` unless the incumbent's line, which the nested mesh contains, is
 *  faster (the min-T-per-edge rule is a heuristic). Returns true when the incumbent was kept. */
bool advance(Incumbent& inc, Mesh mesh, const DpSolution& dp, const DpOptions& d) {
  if (inc.line.feasible) {
    std::vector<int> nodes;
    for (RowId r(0); r.value() < mesh.row_count(); ++r)
      nodes.push_back(find_node(mesh, r, inc.x_m[r.at()]).value());
    DpSolution kept = simulate_line(mesh, d, nodes);
    if (kept.feasible && (!dp.feasible || kept.time_s < dp.time_s)) {
      inc.mesh = std::move(mesh);
      inc.line = std::move(kept);
      return true;
    }
  }
  if (dp.feasible) {
    inc.mesh = std::move(mesh);
    inc.line = dp;
    inc.x_m = line_x(inc.mesh, dp);
  }
  return false;
}

/** Rows between key rows for the radius model's discrete search: the most (up to the mesh's)
 *  whose spacing dy still makes a one-column step dx a carvable turn, dy >= sqrt(R_min dx)
 *  (the Menger radius of such a step is about dy^2 / dx): on closer rows every turn of the
 *  lattice is tighter than R_min and the search could only go straight. */
int search_rows_between(const Mesh& mesh, double min_radius_m) {
  const std::vector<double> spacing = row_spacings(mesh);
  double dx = 0, min_gap = std::numeric_limits<double>::infinity(), prev_key = 0;
  bool have_key = false;
  for (std::size_t r = 0; r < mesh.rows.size(); ++r) {
    const MeshRow& row = mesh.rows[r];
    if (row.kind == RowKind::kBetween) {
      dx = std::max(dx, spacing[r]);
      continue;
    }
    if (have_key) min_gap = std::min(min_gap, row.y_m - prev_key);
    prev_key = row.y_m;
    have_key = true;
  }
  if (!(dx > 0) || !std::isfinite(min_gap)) return mesh.rows_between;
  const double dy_min = std::sqrt(min_radius_m * dx);
  const int rb = static_cast<int>(std::floor(min_gap / dy_min)) - 1;
  return std::clamp(rb, 0, mesh.rows_between);
}

/** y of every row of `mesh`, m. */
std::vector<double> row_ys(const Mesh& mesh) {
  std::vector<double> y;
  for (const MeshRow& row : mesh.rows) y.push_back(row.y_m);
  return y;
}

/** The line through x_m (one x per row of `from`) on the rows of `to` (the same key rows): the
 *  natural cubic spline x(y) through the line's nodes (curvature continuous, so a line whose
 *  node radii respect R_min on `from` stays close to that on closer rows, where a polyline's
 *  corners would not), clamped to each row's interval. A tridiagonal solve (Thomas algorithm)
 *  of the textbook spline equations; not worth a library dependency. */
std::vector<double> interpolate_line(const Mesh& from, const std::vector<double>& x_m,
                                     const Mesh& to) {
  const std::size_t n = x_m.size();
  std::vector<double> y = row_ys(from), m(n, 0.0);  // m: second derivatives x''(y_i)
  if (n >= 3) {
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = y[i] - y[i - 1], h1 = y[i + 1] - y[i];
      const double rhs = 6 * ((x_m[i + 1] - x_m[i]) / h1 - (x_m[i] - x_m[i - 1]) / h0);
      const double diag = 2 * (h0 + h1) - h0 * c[i - 1];
      c[i] = h1 / diag;
      d[i] = (rhs - h0 * d[i - 1]) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  }
  std::vector<double> out;
  std::size_t a = 0;
  for (const MeshRow& row : to.rows) {
    while (a + 2 < n && y[a + 1] <= row.y_m) ++a;
    const double h = y[a + 1] - y[a];
    const double t = std::clamp((row.y_m - y[a]) / h, 0.0, 1.0), u = 1 - t;
    const double x = u * x_m[a] + t * x_m[a + 1] +
                     h * h / 6 * ((u * u * u - u) * m[a] + (t * t * t - t) * m[a + 1]);
    out.push_back(std::clamp(x, row.x_min_m, row.x_max_m));
  }
  return out;
}

/** The same polyline as x_m (one x per row of `from`) on the rows of `to`, which contain every
 *  row of `from` (nested): x linear in y between `from`'s rows, so the line, and under the carve
 *  model its time, are unchanged (a straight node loses nothing). */
std::vector<double> carry_line(const Mesh& from, const std::vector<double>& x_m, const Mesh& to) {
  const std::vector<double> y = row_ys(from);
  std::vector<double> out;
  std::size_t a = 0;
  for (const MeshRow& row : to.rows) {
    while (a + 2 < y.size() && y[a + 1] <= row.y_m) ++a;
    const double t = std::clamp((row.y_m - y[a]) / (y[a + 1] - y[a]), 0.0, 1.0);
    out.push_back(std::clamp((1 - t) * x_m[a] + t * x_m[a + 1], row.x_min_m, row.x_max_m));
  }
  return out;
}

/** Largest row spacing of the carve model's answer, m. A polyline through nodes h apart on an
 *  arc of radius R is shorter than the arc by about (h / R)^2 / 24 (0.07% at h = 2 m on the ski's
 *  15 m), and its time with it; the search's rows (the course's) are usually 3-5 m apart. */
constexpr double kMaxAnswerRowSpacingM = 2;

/** Rows between key rows of the carve model's answer: the course's rows_between, or the first
 *  nested refinement of them (every course row kept, (rows_between + 1) m - 1 rows) whose largest
 *  spacing is at most kMaxAnswerRowSpacingM. */
int answer_rows_between(const Mesh& mesh) {
  double max_gap = 0, prev = 0;
  bool have = false;
  for (const MeshRow& row : mesh.rows) {
    if (row.kind == RowKind::kBetween) continue;
    if (have) max_gap = std::max(max_gap, row.y_m - prev);
    prev = row.y_m;
    have = true;
  }
  const int parts = mesh.rows_between + 1;
  const int needed = static_cast<int>(std::ceil(max_gap / kMaxAnswerRowSpacingM - 1e-9));
  const int m = std::max(1, (needed + parts - 1) / parts);
  return std::min(m * parts - 1, kMaxRowsBetween);
}

/** Most columns of the carve model's coarse pass (continuation from coarse to fine columns): the
 *  band passes then refine around its line, and on the 29 courses of the mesh study (the
 *  examples and random courses 2200-2219) a 32-column search led to the answer of a 64- and a
 *  128-column one, at an eighth of the coarse DP's cost (Theta(R C^3); src/ski/README.md
 *  §Refinement and polish). */
constexpr int kMaxSearchColumns = 32;

std::optional<double> time_of(const Incumbent& inc) {
  if (!inc.line.feasible) return std::nullopt;
  return inc.line.time_s;
}

double ms_between(std::chrono::steady_clock::time_point a,
                  std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/** Runs DPs on the chosen backend; `auto` tries OpenCL once and stays serial after a failure. */
class Runner {
 public:
  Runner(const SolveOptions& o, model::BackendInfo& info) : o_(o), info_(info) {
    info_.requested = o.backend;
    info_.used = model::Backend::kSerial;
    try_opencl_ = o.backend != model::Backend::kSerial;
  }

  DpSolution run(const Mesh& mesh, const DpOptions& d) {
    if (try_opencl_ && (d.exact || d.model != SegmentModelKind::kClosed)) {
      const std::string why = d.exact ? "exact mode runs on the serial backend only"
                                      : "the numeric segment model runs on the serial backend only";
      if (o_.backend == model::Backend::kOpenCl)
        throw OptionError(SolveOption::kBackend, "opencl: " + why);
      fall_back(why);
    }
    if (try_opencl_) {
      try {
        DpSolution s = solve_dp_opencl(mesh, d, o_.opencl, info_);
        info_.used = model::Backend::kOpenCl;
        return s;
      } catch (const core::DeviceError& e) {
        if (o_.backend == model::Backend::kOpenCl) throw;
        fall_back(e.what());
      }
    }
    return solve_dp_serial(mesh, d);
  }

 private:
  void fall_back(const std::string& why) {
    try_opencl_ = false;
    info_.used = model::Backend::kSerial;
    info_.fallback_reason = why;
    core::warn("backend auto: falling back to serial: " + why);
  }

  const SolveOptions& o_;
  model::BackendInfo& info_;
  bool try_opencl_ = false;
};

/** Two band passes around `inc`'s line on its own rows (half-widths twice, then half, the rows'
 *  spacing `spacing`), each kept by advance() only where faster; returns the simulations run. */
std::int64_t spacing_band_passes(Incumbent& inc, const std::vector<double>& spacing, int band_nodes,
                                 Runner& runner, const DpOptions& d) {
  std::int64_t simulations = 0;
  for (double scale : {2.0, 0.5}) {
    if (!inc.line.feasible) break;
    std::vector<double> half(spacing.size());
    for (std::size_t r = 0; r < half.size(); ++r) half[r] = spacing[r] * scale;
    Mesh band = build_band_mesh(inc.mesh, inc.x_m, half, band_nodes);
    const DpSolution s = runner.run(band, d);
    simulations += s.simulations;
    advance(inc, std::move(band), s, d);
  }
  return simulations;
}

/** A line handed from one set of rows to another (transfer_line). */
struct Transfer {
  Incumbent line;  ///< the faster candidate on the new rows (line.feasible false: neither)
  std::optional<double> carried_time_s;  ///< the same polyline re-sampled there, timed there
  std::int64_t simulations = 0;
};

/** `inc`'s line onto the rows of `to` (the same key rows; src/ski/README.md §Robust search): the
 *  same polyline re-sampled there (x linear in y between its rows, so the same continuous line),
 *  and the natural spline through its nodes, both timed with `d` on `to`; the faster feasible one
 *  is handed on, so the next step never starts from a line slower than the one before
 *  re-sampled. */
Transfer transfer_line(const Incumbent& inc, const Mesh& to, const DpOptions& d) {
  Transfer out;
  out.line.mesh = to;
  if (!inc.line.feasible) return out;
  const std::vector<double> y = row_ys(to);
  out.line.x_m = carry_line(inc.mesh, inc.x_m, to);
  out.line.line = simulate_path(out.line.x_m, y, d);
  if (out.line.line.feasible) out.carried_time_s = out.line.line.time_s;
  std::vector<double> xs = interpolate_line(inc.mesh, inc.x_m, to);
  DpSolution ts = simulate_path(xs, y, d);
  out.simulations = out.line.line.simulations + ts.simulations;
  // Neither feasible: the spline, whose turns are the rounder (the radius model's polish starts
  // from it, as it has no stops).
  if (!out.line.line.feasible || (ts.feasible && ts.time_s < out.line.line.time_s)) {
    out.line.x_m = std::move(xs);
    out.line.line = std::move(ts);
  }
  return out;
}

/** `inc`'s line onto the answer's rows `answer` (nested in its own) by transfer_line, then two
 *  band passes around it that keep it unless faster. `inc` is left alone when neither candidate
 *  is feasible. Returns the simulations run; `carried_time_s` receives the re-sampled line's
 *  time. */
std::int64_t onto_answer_rows(Incumbent& inc, const Mesh& answer, Runner& runner,
                              const DpOptions& d, int band_nodes,
                              std::optional<double>& carried_time_s) {
  Transfer t = transfer_line(inc, answer, d);
  carried_time_s = t.carried_time_s;
  std::int64_t simulations = t.simulations;
  simulations += spacing_band_passes(t.line, row_spacings(answer), band_nodes, runner, d);
  if (t.line.line.feasible) inc = std::move(t.line);
  return simulations;
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/** The solve's own options (the turn model's are resolve_turn's): a clear OptionError each. */
void check_options(const SolveOptions& o, int columns, int rows_between) {
  check_mesh_options(columns, rows_between);
  for (int c : o.convergence) {
    if (c < kMinColumns || c > kMaxColumns)
      throw OptionError(SolveOption::kConvergence,
                        "column counts must be in [" + std::to_string(kMinColumns) + ", " +
                            std::to_string(kMaxColumns) + "], got " + std::to_string(c));
  }
  const RefineOptions& ro = o.refine;
  if (ro.max_passes < 0 || ro.max_passes > kMaxRefinePasses)
    throw OptionError(SolveOption::kRefinePasses, "must be in [0, " +
                                                      std::to_string(kMaxRefinePasses) + "], got " +
                                                      std::to_string(ro.max_passes));
  if (!(ro.tolerance > 0 && ro.tolerance < 1))
    throw OptionError(SolveOption::kRefineTolerance,
                      "must be a relative change in (0, 1), got " + fixed(ro.tolerance));
}

/** The coarse pass on the search's mesh: the main line (exact mode's labels and the heuristic's
 *  time into `res` when asked) and the no-elimination line, each taken by advance(). */
template <class Tick>
model::SkiPass coarse_pass(const Mesh& search, int columns, const SolveOptions& o,
                           const DpOptions& main_opt, const DpOptions& ne_opt, Runner& runner,
                           Tick& tick, model::SkiResult& res, Incumbent& main_line,
                           Incumbent& ne_line) {
  const auto t0 = std::chrono::steady_clock::now();
  model::SkiPass pass;
  pass.kind = model::SkiPassKind::kCoarse;
  pass.nodes_per_row = columns;
  DpOptions m = main_opt;
  m.exact = o.exact;
  const DpSolution s = runner.run(search, m);
  tick();
  pass.simulations += s.simulations;
  res.labels = s.labels;
  advance(main_line, search, s, main_opt);
  if (o.exact) {
    const DpSolution hs = runner.run(search, main_opt);
    tick();
    pass.simulations += hs.simulations;
    if (hs.feasible) res.heuristic_time_s = hs.time_s;
  }
  if (o.no_elimination) {
    ne_line = main_line;
  } else {
    const DpSolution ns = runner.run(search, ne_opt);
    tick();
    pass.simulations += ns.simulations;
    advance(ne_line, search, ns, ne_opt);
  }
  pass.time_s = time_of(main_line);
  pass.no_elimination_time_s = time_of(ne_line);
  pass.compute_ms = ms_between(t0, std::chrono::steady_clock::now());
  return pass;
}

/** A finer-mesh check and the line it found on its mesh (what an escalation makes the answer). */
struct FineCheck {
  model::SkiConvergenceCheck check;
  Incumbent line;  ///< on the check's rows (line.feasible false: none found)
  Mesh mesh;       ///< the check's mesh (rows_between, columns as recorded in `check`)
};

/** The finer-mesh check behind `converged` (src/ski/README.md §Honest convergence): the answer's
 *  line carried onto rows and columns of half the spacing (nested: every row and column of the
 *  answer's mesh is one of the check's), band passes and the polish there, the two times
 *  compared. The check's polish runs the narrow surrogates, and where that leaves the two
 *  apart the full continuation too: from the narrow widths only, or with 120 evaluations per
 *  wide one, the check's polish stopped short on random course 2212 (12.3935 s and 12.381 s,
 *  where a whole solve on the check's rows gives 12.3637 s and the full continuation 12.3638 s).
 *  Adds its simulations to `simulations`. */
FineCheck finer_mesh_check(const Course& course, int columns, int answer_rb,
                           const Incumbent& answer, Runner& runner, const DpOptions& d,
                           const RefineOptions& ro, bool polish_rows, std::int64_t& simulations) {
  const auto c0 = std::chrono::steady_clock::now();
  FineCheck out;
  model::SkiConvergenceCheck& ck = out.check;
  ck.rows_between = answer_rb;
  ck.columns = columns;
  ck.fine_rows_between = 2 * answer_rb + 1;
  ck.fine_columns = std::min(2 * columns - 1, kMaxColumns);
  ck.tolerance = ro.check_tolerance;
  ck.time_s = answer.line.time_s;
  out.mesh = build_mesh(course, ck.fine_columns, ck.fine_rows_between);
  Transfer t = transfer_line(answer, out.mesh, d);
  ck.carried_time_s = t.carried_time_s;
  simulations += t.simulations;
  Incumbent& inc = t.line;
  simulations += spacing_band_passes(inc, row_spacings(out.mesh), ro.band_nodes, runner, d);
  if (inc.line.feasible && ro.polish) {
    // The narrow surrogates first (the start is the polished answer); only when that line
    // does not agree, the full continuation from the same start, the faster kept.
    const DpSolution start = inc.line;
    const Mesh start_mesh = inc.mesh;
    const std::vector<double> start_x = inc.x_m;
    for (Continuation c : {Continuation::kLast, Continuation::kNarrow, Continuation::kFull}) {
      const PolishResult pr = polish_line(start_mesh, start_x, d, start, polish_rows, c);
      simulations += pr.simulations;
      if (pr.improved && pr.line.time_s < inc.line.time_s) {
        // The line itself too, for an escalation to hand on (moved rows: eq. 29 only).
        inc.line = pr.line;
        inc.x_m = pr.x_m;
        for (std::size_t r = 0; r < inc.mesh.rows.size(); ++r) inc.mesh.rows[r].y_m = pr.y_m[r];
      }
      const double fine_s = inc.line.time_s;
      if (std::fabs(*ck.time_s - fine_s) <= ro.check_tolerance * fine_s) break;
    }
  }
  if (inc.line.feasible) {
    ck.fine_time_s = inc.line.time_s;
    ck.error_estimate_s = std::fabs(*ck.time_s - *ck.fine_time_s);
  }
  ck.compute_ms = ms_between(c0, std::chrono::steady_clock::now());
  out.line = std::move(inc);
  return out;
}

/** The check's verdict alone: the two times within the check's tolerance. */
bool check_agrees(const model::SkiConvergenceCheck& ck) {
  return ck.fine_time_s && *ck.error_estimate_s <= ck.tolerance * *ck.fine_time_s;
}

/** The convergence table: single meshes (no refinement, no polish) on the answer's rows, each
 *  containing the previous one's nodes so the table is nested and its times can only fall. */
template <class Tick>
void convergence_table(const Course& course, std::vector<int> counts, int answer_rb, Runner& runner,
                       const DpOptions& main_opt, const DpOptions& ne_opt, Tick& tick,
                       std::vector<model::SkiConvergencePoint>& out) {
  Incumbent conv_main, conv_ne;
  std::optional<Mesh> nested;
  std::sort(counts.begin(), counts.end());
  for (int c : counts) {
    Mesh m = build_mesh(course, c, answer_rb);  // on the answer's rows (res.mesh)
    if (nested) m = merge_meshes(*nested, m);
    nested = m;
    model::SkiConvergencePoint pt;
    pt.columns = c;
    const auto c0 = std::chrono::steady_clock::now();
    const DpSolution s = runner.run(m, main_opt);
    tick();
    const DpSolution sn = runner.run(m, ne_opt);
    tick();
    advance(conv_main, m, s, main_opt);
    advance(conv_ne, m, sn, ne_opt);
    pt.time_s = time_of(conv_main);
    pt.no_elimination_time_s = time_of(conv_ne);
    pt.simulations = s.simulations + sn.simulations;
    pt.compute_ms = ms_between(c0, std::chrono::steady_clock::now());
    out.push_back(pt);
  }
}

/** One solve of a course (solve_course), as its steps: the plan (meshes and options), the
 *  discrete search (coarse and band passes), the carrying of the line onto the answer's and the
 *  course's rows with the polish, then the check, the result and the convergence table. The
 *  state the steps share (the two incumbent lines, the result being filled) lives here. */
class CourseSolver {
 public:
  CourseSolver(const Course& course, const SolveOptions& o)
      : course_(course), o_(o), ro_(o.refine), rf_(res_.refinement) {
    plan();
    runner_.emplace(o_, res_.backend);
    start_progress();
  }

  model::SkiResult solve() {
    const auto t0 = std::chrono::steady_clock::now();
    // Coarse pass: the search's mesh (exact mode runs here, where its cost allows).
    rf_.passes.push_back(coarse_pass(search_, search_columns_, o_, main_opt_, ne_opt_, *runner_,
                                     tick_, res_, main_line_, ne_line_));
    band_passes();
    carry_and_polish();
    check_convergence();
    write_lines();
    res_.compute_ms = ms_between(t0, std::chrono::steady_clock::now());
    convergence_table(course_, o_.convergence, answer_rb_, *runner_, main_opt_, ne_opt_, tick_,
                      res_.convergence);
    return std::move(res_);
  }

 private:
  /** The options checked, the result's header, the engine's options and the three meshes: the
   *  course's, the search's and the answer's. */
  void plan() {
    columns_ = o_.columns.value_or(course_.columns);
    rows_between_ = o_.rows_between.value_or(course_.rows_between);
    check_options(o_, columns_, rows_between_);
    const SegmentModelKind model_kind = o_.model.value_or(course_.model);
    turn_ = resolve_turn(course_, o_);
    res_.version = OPTILINE_VERSION;
    res_.course = echo(course_, turn_);
    if (course_.surface) res_.terrain = plate_grid(*course_.surface);  // for the plates
    res_.parameters.model = model_kind;
    res_.parameters.exact = o_.exact;
    res_.parameters.no_elimination = o_.no_elimination;

    DpOptions base = course_dp_options(course_);
    base.turn = turn_;
    base.model = model_kind;
    base.exact = false;
    main_opt_ = base;
    main_opt_.no_elimination = o_.no_elimination;
    ne_opt_ = base;
    ne_opt_.no_elimination = true;

    mesh_ = build_mesh(course_, columns_, rows_between_);
    rf_.enabled = ro_.enabled && ro_.max_passes > 0;
    // The discrete search's mesh: the course's, or for the radius model fewer rows when the
    // course's are too close for one column step to be a carvable turn (search_rows_between).
    search_rb_ = rf_.enabled && turn_.kind == TurnModelKind::kRadius && !o_.no_elimination
                     ? search_rows_between(mesh_, turn_.min_radius_m)
                     : rows_between_;
    carve_ = turn_.kind == TurnModelKind::kCarve && !o_.no_elimination;
    // Exact mode keeps the course's columns: its optimality is on the mesh the user gave.
    search_columns_ =
        rf_.enabled && carve_ && !o_.exact ? std::min(columns_, kMaxSearchColumns) : columns_;
    search_ = search_rb_ == rows_between_ && search_columns_ == columns_
                  ? mesh_
                  : build_mesh(course_, search_columns_, search_rb_);
    rf_.search_rows_between = search_rb_;
    // The answer's mesh: the course's, or for the carve model rows at most
    // kMaxAnswerRowSpacingM apart (nested in the course's), where the line is carried and
    // polished after the search (continuation from coarse to fine rows).
    answer_rb_ = rf_.enabled && carve_ ? answer_rows_between(mesh_) : rows_between_;
    answer_ = answer_rb_ == rows_between_ ? mesh_ : build_mesh(course_, columns_, answer_rb_);
    answer_columns_ = columns_;
    rf_.answer_rows_between = answer_rb_;
    res_.mesh = mesh_echo(answer_);  // the rows the line's nodes lie on
    rf_.polish = ro_.polish;
    // Moving rows helps eq. 29 (whose per-node turn depends on the spacing: 0.3-0.6% on the
    // examples); the radius model's line did not move by it (gs-unsymmetric, rows_between 5) at
    // ten times the polish's cost, so it keeps x only.
    rf_.polish_rows = ro_.polish && ro_.polish_rows && turn_.kind == TurnModelKind::kPenalty;
    rf_.max_passes = rf_.enabled ? ro_.max_passes : 0;
    rf_.tolerance = ro_.tolerance;
  }

  /** Progress by solve, shown only on a terminal: the coarse solves, up to two per band pass,
   *  the polish and two per convergence point. */
  void start_progress() {
    const std::int64_t per_pass = o_.no_elimination ? 1 : 2;
    const std::int64_t total = per_pass + (o_.exact ? 1 : 0) + per_pass * rf_.max_passes +
                               (ro_.polish ? 1 : 0) +
                               2 * static_cast<std::int64_t>(o_.convergence.size());
    if (o_.progress)
      progress_ =
          std::make_unique<core::Progress>("ski: solving", static_cast<std::uint64_t>(total));
    tick_ = [this] {
      if (progress_) progress_->update(++done_);
    };
  }

  /** Band passes: each row re-meshed around the incumbent line, the band halving every pass,
   *  until a pass changes the time by no more than the tolerance; then the error estimate from
   *  the last two changes. */
  void band_passes() {
    const std::vector<double> spacing = row_spacings(search_);
    double corridor_spacing = 0;
    for (std::size_t r = 0; r < search_.rows.size(); ++r)
      if (search_.rows[r].kind == RowKind::kBetween) corridor_spacing = spacing[r];
    std::vector<double> changes;  // relative change of each band pass
    double band_scale = 1;        // band half-width in coarse spacings / initial_band_spacings
    for (int p = 1; rf_.enabled && p <= ro_.max_passes && main_line_.line.feasible; ++p) {
      const double scale = ro_.initial_band_spacings * band_scale;
      std::vector<double> half(spacing.size());
      for (std::size_t r = 0; r < spacing.size(); ++r) half[r] = spacing[r] * scale;
      const double before = main_line_.line.time_s;
      band_pass(half, corridor_spacing * scale);
      band_scale *= 0.5;
      const double change = (before - main_line_.line.time_s) / main_line_.line.time_s;
      changes.push_back(change);
      if (change <= ro_.tolerance) {
        band_converged_ = true;
        break;
      }
    }
    if (changes.size() >= 2 && main_line_.line.feasible) {
      // Geometric tail of the last two changes (ratio capped at 0.9): what further passes would
      // still remove.
      const double c1 = changes[changes.size() - 2], c2 = changes.back();
      const double ratio = c1 > 0 ? std::clamp(c2 / c1, 0.0, 0.9) : 0.9;
      rf_.error_estimate_s = c2 * main_line_.line.time_s * ratio / (1 - ratio);
    }
  }

  /** One band pass of both lines, bands of half-width `half` per row. */
  void band_pass(const std::vector<double>& half, double half_width_m) {
    const auto p0 = std::chrono::steady_clock::now();
    model::SkiPass pass;
    pass.kind = model::SkiPassKind::kBand;
    pass.band_half_width_m = half_width_m;
    Mesh band = build_band_mesh(main_line_.mesh, main_line_.x_m, half, ro_.band_nodes);
    for (const MeshRow& row : band.rows)
      pass.nodes_per_row = std::max(pass.nodes_per_row, static_cast<int>(row.x_m.size()));
    const DpSolution s = runner_->run(band, main_opt_);
    tick_();
    pass.simulations += s.simulations;
    pass.kept_previous = advance(main_line_, std::move(band), s, main_opt_);
    if (o_.no_elimination) {
      ne_line_ = main_line_;
    } else if (ne_line_.line.feasible) {
      Mesh nb = build_band_mesh(ne_line_.mesh, ne_line_.x_m, half, ro_.band_nodes);
      const DpSolution ns = runner_->run(nb, ne_opt_);
      tick_();
      pass.simulations += ns.simulations;
      advance(ne_line_, std::move(nb), ns, ne_opt_);
    }
    finish_pass(pass, p0);
  }

  /** The pass's times (both lines) and wall time, appended to the refinement's passes. */
  void finish_pass(model::SkiPass& pass, std::chrono::steady_clock::time_point p0) {
    pass.time_s = time_of(main_line_);
    pass.no_elimination_time_s = time_of(ne_line_);
    pass.compute_ms = ms_between(p0, std::chrono::steady_clock::now());
    rf_.passes.push_back(pass);
  }

  /** The polish on the search's rows, or the line carried onto the answer's rows (carve) and
   *  the course's rows (a radius search on fewer rows), polished where it lands. */
  void carry_and_polish() {
    if (ro_.polish && main_line_.line.feasible && answer_rb_ == search_rb_) polish_both();
    if (answer_rb_ != search_rb_ && carve_) onto_answer();
    if (search_rb_ != rows_between_) onto_course_rows();
  }

  /** Continuous polish of both lines, re-timed with the true model. */
  void polish_both() {
    const auto p0 = std::chrono::steady_clock::now();
    model::SkiPass pass;
    pass.kind = model::SkiPassKind::kPolish;
    // A polished line whose rows moved lies on its mesh with those rows' y moved.
    auto take = [](Incumbent& inc, const PolishResult& pr) {
      if (!pr.improved) return;
      inc.x_m = pr.x_m;
      inc.line = pr.line;
      for (std::size_t r = 0; r < inc.mesh.rows.size(); ++r) inc.mesh.rows[r].y_m = pr.y_m[r];
    };
    PolishResult pm =
        polish_line(main_line_.mesh, main_line_.x_m, main_opt_, main_line_.line, rf_.polish_rows);
    pass.simulations += pm.simulations;
    pass.moved_rows = pm.moved_rows;
    take(main_line_, pm);
    if (o_.no_elimination) {
      ne_line_ = main_line_;
    } else if (ne_line_.line.feasible) {
      PolishResult pn =
          polish_line(ne_line_.mesh, ne_line_.x_m, ne_opt_, ne_line_.line, rf_.polish_rows);
      pass.simulations += pn.simulations;
      take(ne_line_, pn);
    }
    tick_();
    finish_pass(pass, p0);
  }

  /** Onto the answer's rows (continuation from the search's rows), then the polish there. The
   *  first line there is usually slower than the search's: closer rows time a turn with shorter
   *  Menger cells, which average its curvature over less and so see more of its skid
   *  (src/ski/README.md §Robust search). On the answer's rows no step is slower than the one
   *  before. */
  void onto_answer() {
    model::SkiPass pass;
    pass.kind = model::SkiPassKind::kRows;
    pass.nodes_per_row = 1;
    const auto p0 = std::chrono::steady_clock::now();
    std::optional<double> ne_carried;
    pass.simulations += onto_answer_rows(main_line_, answer_, *runner_, main_opt_, ro_.band_nodes,
                                         pass.carried_time_s);
    pass.simulations +=
        onto_answer_rows(ne_line_, answer_, *runner_, ne_opt_, ro_.band_nodes, ne_carried);
    finish_pass(pass, p0);
    if (ro_.polish && main_line_.line.feasible) polish_both();
  }

  /** Onto the course's rows: both lines interpolated (x linear in y between the search rows,
   *  which share the key rows), re-timed there, then polished there; when nothing is feasible
   *  there, the course's own mesh as the single-mesh mode solves it. */
  void onto_course_rows() {
    model::SkiPass pass;
    pass.kind = model::SkiPassKind::kRows;
    pass.nodes_per_row = 1;
    for (Incumbent* inc : {&main_line_, &ne_line_}) {
      if (!inc->line.feasible) continue;
      Transfer t = transfer_line(*inc, mesh_, inc == &main_line_ ? main_opt_ : ne_opt_);
      pass.simulations += t.simulations;
      if (inc == &main_line_) pass.carried_time_s = t.carried_time_s;
      *inc = std::move(t.line);  // also when neither is feasible: the polish has no stops
    }
    pass.time_s = time_of(main_line_);
    pass.no_elimination_time_s = time_of(ne_line_);
    rf_.passes.push_back(pass);
    if (ro_.polish) polish_both();  // also from an infeasible line: the polish has no stops
    if (main_line_.line.feasible) return;
    model::SkiPass coarse;
    coarse.kind = model::SkiPassKind::kCoarse;
    coarse.nodes_per_row = columns_;
    const DpSolution s = runner_->run(mesh_, main_opt_);
    coarse.simulations = s.simulations;
    main_line_ = Incumbent{};
    advance(main_line_, mesh_, s, main_opt_);
    coarse.time_s = time_of(main_line_);
    coarse.no_elimination_time_s = time_of(ne_line_);
    rf_.passes.push_back(coarse);
  }

  /** The finer-mesh check and the verdict (not_converged_reason), against the search pass the
   *  answer came from: the last discrete pass's time. */
  void check_convergence() {
    std::optional<double> search_time;
    for (const model::SkiPass& pass : rf_.passes)
      if (pass.kind == model::SkiPassKind::kCoarse || pass.kind == model::SkiPassKind::kBand)
        search_time = pass.time_s;
    std::optional<model::SkiConvergenceCheck> undone;
    if (rf_.enabled && ro_.check && main_line_.line.feasible) undone = escalating_check();
    rf_.not_converged = not_converged_reason(rf_, main_line_.line, search_time, band_converged_,
                                             ro_, undone ? &*undone : nullptr);
    rf_.converged = rf_.not_converged.empty();
    for (const model::SkiPass& pass : rf_.passes) res_.simulations += pass.simulations;
  }

  /** The finer-mesh check into rf_.check, escalating (src/ski/README.md §Honest convergence):
   *  while it disagrees, the check's line on its finer mesh becomes the answer and is checked one
   *  step finer, at most max_escalations times. A step whose check disagrees by more than the
   *  one that led to it is undone (the finer meshes do not converge: the finer search, not the
   *  mesh, is what differs) and returned; the answer is then the one before it. */
  std::optional<model::SkiConvergenceCheck> escalating_check() {
    // Escalation where the model has a continuous limit and an L-BFGS polish: eq. 29 has no
    // limit (its checks disagree by a third and more), the radius model polishes with dense
    // SLSQP (a minute on the doubled rows of gs-unsymmetric at rows_between 15).
    const int escalations = carve_ || o_.no_elimination ? ro_.max_escalations : 0;
    auto apart = [](const model::SkiConvergenceCheck& ck) {
      return ck.fine_time_s ? *ck.error_estimate_s / *ck.fine_time_s
                            : std::numeric_limits<double>::infinity();
    };
    Incumbent before;  // the answer before the last escalation, and its mesh
    Mesh before_mesh;
    for (int step = 0;; ++step) {
      FineCheck fc = finer_mesh_check(course_, answer_columns_, answer_rb_, main_line_, *runner_,
                                      main_opt_, ro_, rf_.polish_rows, res_.simulations);
      if (rf_.escalations && !check_agrees(fc.check) &&
          apart(fc.check) >= apart(rf_.escalations->back())) {
        rf_.check = rf_.escalations->back();
        rf_.escalations->pop_back();
        if (rf_.escalations->empty()) rf_.escalations.reset();
        set_answer(std::move(before), std::move(before_mesh));
        return fc.check;
      }
      const bool escalate = step < escalations && !check_agrees(fc.check) &&
                            fc.line.line.feasible &&
                            2 * fc.check.fine_rows_between + 1 <= kMaxRowsBetween;
      rf_.check = fc.check;
      if (!escalate) return std::nullopt;
      // The finer mesh's answer is the answer, checked again one step finer.
      if (!rf_.escalations) rf_.escalations.emplace();
      rf_.escalations->push_back(std::move(fc.check));
      before = main_line_;
      before_mesh = answer_;
      set_answer(std::move(fc.line), std::move(fc.mesh));
    }
  }

  /** `line` on `mesh` is the answer (an escalation, or one undone). */
  void set_answer(Incumbent line, Mesh mesh) {
    main_line_ = std::move(line);
    if (o_.no_elimination) ne_line_ = main_line_;
    answer_ = std::move(mesh);
    answer_rb_ = answer_.rows_between;
    answer_columns_ = answer_.columns;
    rf_.answer_rows_between = answer_rb_;
    res_.mesh = mesh_echo(answer_);
  }

  /** The answer's line, splits and carving check, and the no-elimination line. */
  void write_lines() {
    if (main_line_.line.feasible) {
      const model::SkiLine l = to_line(main_line_.mesh, main_line_.x_m, main_line_.line);
      res_.time_s = l.time_s;
      res_.line = l.line;
      res_.splits = l.splits;
      // Against the radius the solve assumed the skis carve (the course's or --min-radius; the
      // FIS GS default under eq. 29, which has no radius of its own).
      const CarvingGround ground{course_.surface.get(), course_.skier.g_mps2};
      res_.carving = carve_
                         ? check_carving(main_line_.mesh, res_.line,
                                         CarveRule::make(turn_, course_.skier.mu,
                                                         course_.skier.g_mps2, course_.slope_deg),
                                         turn_.min_radius_m, course_.skier.carry, ground)
                         : check_carving(main_line_.mesh, res_.line, turn_.min_radius_m, ground);
    }
    if (ne_line_.line.feasible)
      res_.no_elimination = to_line(ne_line_.mesh, ne_line_.x_m, ne_line_.line);
  }

  const Course& course_;
  const SolveOptions& o_;
  const RefineOptions& ro_;
  model::SkiResult res_;
  model::SkiRefinement& rf_;
  int columns_ = 0, rows_between_ = 0, search_rb_ = 0, search_columns_ = 0, answer_rb_ = 0,
      answer_columns_ = 0;
  bool carve_ = false;
  bool band_converged_ = false;  // a band pass met the tolerance
  TurnModel turn_;
  DpOptions main_opt_, ne_opt_;
  Mesh mesh_, search_, answer_;
  std::optional<Runner> runner_;
  std::unique_ptr<core::Progress> progress_;
  std::uint64_t done_ = 0;
  std::function<void()> tick_;
  Incumbent main_line_, ne_line_;
};

}  // namespace

LineOnRows line_onto_rows(const Mesh& from, const std::vector<double>& x_m, const DpSolution& line,
                          const Mesh& to, const DpOptions& d) {
  Incumbent inc{from, line, x_m};
  Transfer t = transfer_line(inc, to, d);
  return {std::move(t.line.x_m), std::move(t.line.line), t.carried_time_s};
}

std::string not_converged_reason(const model::SkiRefinement& rf, const DpSolution& line,
                                 std::optional<double> search_time_s, bool band_converged,
                                 const RefineOptions& ro,
                                 const model::SkiConvergenceCheck* undone) {
  auto pct = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g%%", 100 * v);
    return std::string(buf);
  };
  bool stops = false;
  for (std::size_t r = 1; line.feasible && r + 1 < line.v_out_mps.size(); ++r)
    stops = stops || line.v_out_mps[r] <= 0;
  if (!rf.enabled) return "no refinement ran (a single mesh)";
  if (!line.feasible) return "no feasible line";
  if (stops) return "the line stops at a node (the turn model stopped the skier there)";
  if (search_time_s && line.time_s > 1.01 * *search_time_s)
    return "the answer is " + pct(line.time_s / *search_time_s - 1) + " above its own search pass";
  if (!band_converged)
    return "the band passes did not meet the tolerance " + fixed(ro.tolerance) + " within " +
           std::to_string(ro.max_passes) + " passes";
  if (!rf.check) return "no finer-mesh check ran";
  if (!rf.check->fine_time_s) return "the finer-mesh check found no feasible line";
  const double rel = *rf.check->error_estimate_s / *rf.check->fine_time_s;
  if (rel > ro.check_tolerance) {
    // After escalations, the meshes whose answers were handed on, so the reason says how far it
    // went: "after 2 escalations (rows_between 4 -> 9 -> 19), a finer mesh ...".
    std::string after;
    if (rf.escalations && !rf.escalations->empty()) {
      const std::size_t n = rf.escalations->size();
      after = "after " + std::to_string(n) + (n == 1 ? " escalation" : " escalations") +
              " (rows_between " + std::to_string(rf.escalations->front().rows_between);
      for (const model::SkiConvergenceCheck& e : *rf.escalations)
        after += " -> " + std::to_string(e.fine_rows_between);
      after += "), ";
    }
    std::string why = after + "a finer mesh (rows_between " +
                      std::to_string(rf.check->fine_rows_between) + ", " +
                      std::to_string(rf.check->fine_columns) + " columns) differs by " + pct(rel) +
                      ", more than the tolerance " + pct(ro.check_tolerance);
    if (undone && undone->fine_time_s)
      why += "; its answer, checked on rows_between " + std::to_string(undone->fine_rows_between) +
             ", differed by " + pct(*undone->error_estimate_s / *undone->fine_time_s) +
             ", more again: the finer meshes' searches do not converge here, so it is not the "
             "answer";
    return why;
  }
  return "";
}

model::SkiResult solve_course(const Course& course, const SolveOptions& o) {
  return CourseSolver(course, o).solve();
}

}  // namespace optiline::ski
