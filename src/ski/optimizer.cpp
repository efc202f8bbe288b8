// The optimiser facade: course -> mesh -> DP -> model::SkiResult (SKI.md section 5).
#include "ski/optimizer.hpp"

#include <chrono>
#include <memory>

#include "core/errors.hpp"
#include "core/log.hpp"
#include "ski/dp.hpp"
#include "ski/limits.hpp"
#include "ski/mesh.hpp"
#include "ski/solve_option.hpp"

namespace optiline::ski {
namespace {

model::SkiCourseEcho echo(const Course& c) {
  model::SkiCourseEcho e;
  e.name = c.name;
  e.source = c.source;
  e.slope_deg = c.slope_deg;
  e.corridor_x_min = c.corridor_x_min_m;
  e.corridor_x_max = c.corridor_x_max_m;
  e.start_x = c.start_x_m;
  e.start_y = c.start_y_m;
  for (const Gate& g : c.gates) {
    e.gates.push_back(
        {g.x_m, g.y_m, std::string(gate_pass_name(g.pass)), g.line_x_min_m, g.line_x_max_m});
  }
  e.finish_x_min = c.finish_x_min_m;
  e.finish_x_max = c.finish_x_max_m;
  e.finish_y = c.finish_y_m;
  e.mu = c.skier.mu;
  e.k = c.skier.k_per_m;
  e.g = c.skier.g_mps2;
  e.carry = c.skier.carry;
  e.penalty_upper = c.penalty.upper;
  e.penalty_lower = c.penalty.lower;
  e.penalty_power = c.penalty.power;
  e.clearance = c.clearance_m;
  return e;
}

model::SkiMesh mesh_echo(const Mesh& mesh) {
  model::SkiMesh m;
  m.rows = mesh.row_count();
  m.columns = mesh.columns;
  m.rows_between = mesh.rows_between;
  for (const MeshRow& r : mesh.rows) {
    m.row_list.push_back({std::string(row_kind_name(r.kind)), r.gate, r.y_m, r.x_min_m, r.x_max_m,
                          static_cast<int>(r.x_m.size())});
  }
  return m;
}

/** Converts a DP solution to the result's line and splits. */
model::SkiLine to_line(const Mesh& mesh, const DpSolution& s) {
  model::SkiLine out;
  if (!s.feasible) return out;
  out.time_s = s.time_s;
  for (int r = 0; r < mesh.row_count(); ++r) {
    const auto ru = static_cast<std::size_t>(r);
    const MeshRow& row = mesh.rows[ru];
    model::SkiNode n;
    n.x = row.x_m[static_cast<std::size_t>(s.nodes[ru])];
    n.y = row.y_m;
    n.t_s = s.t_s[ru];
    n.v_mps = s.v_out_mps[ru];
    n.v_in_mps = s.v_in_mps[ru];
    n.row = r;
    n.column = s.nodes[ru];
    out.line.push_back(n);
    if (row.kind == RowKind::kGate) out.splits.push_back({row.gate, s.t_s[ru], s.v_in_mps[ru]});
  }
  return out;
}

/** Runs DPs on the chosen backend; `auto` tries OpenCL once and stays serial after a failure. */
class Runner {
 public:
  Runner(const SolveOptions& o, model::BackendInfo& info) : o_(o), info_(info) {
    info_.requested = o.backend;
    info_.used = "serial";
    try_opencl_ = o.backend != "serial";
  }

  DpSolution run(const Mesh& mesh, const DpOptions& d) {
    if (try_opencl_ && (d.exact || d.model != SegmentModelKind::kClosed)) {
      const std::string why = d.exact ? "exact mode runs on the serial backend only"
                                      : "the numeric segment model runs on the serial backend only";
      if (o_.backend == "opencl") throw OptionError(SolveOption::kBackend, "opencl: " + why);
      fall_back(why);
    }
    if (try_opencl_) {
      try {
        DpSolution s = solve_dp_opencl(mesh, d, o_.opencl, info_);
        info_.used = "opencl";
        return s;
      } catch (const core::DeviceError& e) {
        if (o_.backend == "opencl") throw;
        fall_back(e.what());
      }
    }
    return solve_dp_serial(mesh, d);
  }

 private:
  void fall_back(const std::string& why) {
    try_opencl_ = false;
    info_.used = "serial";
    info_.fallback_reason = why;
    core::warn("backend auto: falling back to serial: " + why);
  }

  const SolveOptions& o_;
  model::BackendInfo& info_;
  bool try_opencl_ = false;
};

}  // namespace

model::SkiResult solve_course(const Course& course, const SolveOptions& o) {
  if (o.backend != "serial" && o.backend != "opencl" && o.backend != "auto") {
    throw OptionError(SolveOption::kBackend,
                      "expected serial, opencl or auto, got \"" + o.backend + "\"");
  }
  const int columns = o.columns.value_or(course.columns);
  const int rows_between = o.rows_between.value_or(course.rows_between);
  check_mesh_options(columns, rows_between);
  for (int c : o.convergence) {
    if (c < kMinColumns || c > kMaxColumns)
      throw OptionError(SolveOption::kConvergence,
                        "column counts must be in [" + std::to_string(kMinColumns) + ", " +
                            std::to_string(kMaxColumns) + "], got " + std::to_string(c));
  }
  const SegmentModelKind model_kind = o.model.value_or(course.model);

  model::SkiResult res;
  res.version = OPTILINE_VERSION;
  res.course = echo(course);
  res.parameters.model = std::string(segment_model_name(model_kind));
  res.parameters.exact = o.exact;
  res.parameters.no_elimination = o.no_elimination;

  DpOptions base;
  base.slope_deg = course.slope_deg;
  base.skier = course.skier;
  base.penalty = course.penalty;
  base.model = model_kind;
  base.exact = o.exact;

  const Mesh mesh = build_mesh(course, columns, rows_between);
  res.mesh = mesh_echo(mesh);

  // Progress over every row of every solve, shown only on a terminal.
  // Main solve, the heuristic alongside exact mode, the no-elimination solve unless the main one
  // is it, and two solves per convergence point.
  const std::int64_t main_solves = 1 + (o.exact ? 1 : 0) + (o.no_elimination ? 0 : 1);
  std::int64_t total_rows = static_cast<std::int64_t>(mesh.row_count() - 1) * main_solves;
  for (int c : o.convergence) {
    total_rows +=
        static_cast<std::int64_t>(build_mesh(course, c, rows_between).row_count() - 1) * 2;
  }
  std::unique_ptr<core::Progress> progress;
  if (o.progress)
    progress =
        std::make_unique<core::Progress>("ski: solving", static_cast<std::uint64_t>(total_rows));
  std::int64_t rows_done = 0;
  auto with_progress = [&](DpOptions d) {
    if (progress) {
      const std::int64_t start = rows_done;
      d.progress = [&, start](int done, int) {
        progress->update(static_cast<std::uint64_t>(start + done));
      };
    }
    return d;
  };
  auto account = [&](const Mesh& m) { rows_done += m.row_count() - 1; };

  Runner runner(o, res.backend);
  const auto t0 = std::chrono::steady_clock::now();

  DpOptions main_opt = with_progress(base);
  main_opt.no_elimination = o.no_elimination;
  const DpSolution main = runner.run(mesh, main_opt);
  account(mesh);
  res.simulations += main.simulations;
  res.labels = main.labels;
  const model::SkiLine main_line = to_line(mesh, main);
  res.time_s = main_line.time_s;
  res.line = main_line.line;
  res.splits = main_line.splits;
  if (o.exact) {
    DpOptions h = with_progress(base);
    h.exact = false;
    h.no_elimination = o.no_elimination;
    const DpSolution hs = runner.run(mesh, h);
    account(mesh);
    res.simulations += hs.simulations;
    if (hs.feasible) res.heuristic_time_s = hs.time_s;
  }
  if (o.no_elimination) {
    res.no_elimination = main_line;
  } else {
    DpOptions ne = with_progress(base);
    ne.no_elimination = true;
    const DpSolution ns = runner.run(mesh, ne);
    account(mesh);
    res.simulations += ns.simulations;
    res.no_elimination = to_line(mesh, ns);
  }
  const auto t1 = std::chrono::steady_clock::now();
  res.compute_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();

  for (int c : o.convergence) {
    const Mesh m = build_mesh(course, c, rows_between);
    model::SkiConvergencePoint pt;
    pt.columns = c;
    const auto c0 = std::chrono::steady_clock::now();
    DpOptions d = with_progress(base);
    d.no_elimination = o.no_elimination;
    const DpSolution s = runner.run(m, d);
    account(m);
    DpOptions dn = with_progress(base);
    dn.no_elimination = true;
    const DpSolution sn = runner.run(m, dn);
    account(m);
    const auto c1 = std::chrono::steady_clock::now();
    if (s.feasible) pt.time_s = s.time_s;
    if (sn.feasible) pt.no_elimination_time_s = sn.time_s;
    pt.simulations = s.simulations + sn.simulations;
    pt.compute_ms = std::chrono::duration<double, std::milli>(c1 - c0).count();
    res.convergence.push_back(pt);
  }
  return res;
}

}  // namespace optiline::ski
