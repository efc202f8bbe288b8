#include "ski_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace optiline::ski::test {

SolveOptions serial_options(int columns, int rows_between) {
  SolveOptions o;
  o.columns = columns;
  o.rows_between = rows_between;
  o.backend = model::Backend::kSerial;
  o.progress = false;
  return o;
}

DpOptions options_for(const Course& c, bool no_elimination, bool exact) {
  DpOptions o = course_dp_options(c);
  o.no_elimination = no_elimination;
  o.exact = exact;
  return o;
}

std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y,
                             const Mesh& to) {
  std::vector<double> out;
  std::size_t a = 0;
  for (const MeshRow& row : to.rows) {
    while (a + 2 < x.size() && y[a + 1] <= row.y_m) ++a;
    const double t = std::clamp((row.y_m - y[a]) / (y[a + 1] - y[a]), 0.0, 1.0);
    out.push_back(std::clamp(x[a] + t * (x[a + 1] - x[a]), row.x_min_m, row.x_max_m));
  }
  return out;
}

std::vector<double> row_ys_of(const Mesh& mesh) {
  std::vector<double> y;
  for (const MeshRow& row : mesh.rows) y.push_back(row.y_m);
  return y;
}

Course course_from(const std::string& body) {
  Course c = parse_course("{\"format\": \"optiline-course/1\", " + body + "}", "test.json");
  if (body.find("\"turn\"") == std::string::npos) c.turn = TurnModel{};  // eq. 29
  return c;
}

Course penalty_course(const std::string& name) {
  Course c = load_course(name);
  c.turn = TurnModel{};
  return c;
}

double cycloid_time(double x, double y, double slope_deg, double g) {
  // (th - sin th) / (1 - cos th) = x / y, increasing in th on (0, 2 pi): bisection.
  double lo = 1e-9, hi = 2 * M_PI - 1e-9;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((mid - std::sin(mid)) / (1 - std::cos(mid)) < x / y)
      lo = mid;
    else
      hi = mid;
  }
  const double th = 0.5 * (lo + hi);
  const double r = y / (1 - std::cos(th));
  return th * std::sqrt(r / (g * std::sin(slope_deg * M_PI / 180)));
}

DpSolution brute_force(const Mesh& mesh, const DpOptions& options) {
  const int rows = mesh.row_count();
  std::vector<int> nodes(static_cast<std::size_t>(rows), 0);
  DpSolution best;
  best.time_s = std::numeric_limits<double>::infinity();
  while (true) {
    DpSolution s = simulate_line(mesh, options, nodes);
    if (s.feasible && s.time_s < best.time_s) best = s;
    int r = rows - 1;
    while (r >= 0) {
      auto& n = nodes[static_cast<std::size_t>(r)];
      if (++n < mesh.size(r)) break;
      n = 0;
      --r;
    }
    if (r < 0) break;
  }
  return best;
}

Course random_tiny_course(std::mt19937& rng, const TinyDraw& draw) {
  std::uniform_real_distribution<double> u(0, 1);
  Course c;
  c.turn = TurnModel{};  // eq. 29 unless the caller sets another
  c.name = "tiny";
  c.slope_deg = 15;
  c.corridor_x_min_m = -6;
  c.corridor_x_max_m = 6;
  const int gates = 1 + (u(rng) < 0.5);
  double y = 0;
  for (int g = 0; g < gates; ++g) {
    Gate gate;
    y += std::round(draw.step_min_m + draw.step_span_m * u(rng));
    gate.y_m = y;
    gate.x_m = std::round(-5 + 10 * u(rng));
    const double side = u(rng);
    gate.pass =
        side < draw.through
            ? GatePass::kThrough
            : (side < draw.through + (1 - draw.through) / 2 ? GatePass::kRight : GatePass::kLeft);
    gate.line_x_min_m = gate.pass == GatePass::kLeft ? -6 : gate.x_m;
    gate.line_x_max_m = gate.pass == GatePass::kRight ? 6 : gate.x_m;
    c.gates.push_back(gate);
  }
  c.finish_y_m = y + std::round(draw.step_min_m + draw.step_span_m * u(rng));
  c.finish_x_min_m = -6;
  c.finish_x_max_m = 6;
  c.skier.mu = std::round(u(rng) * draw.mu_max_pct) / 100;
  c.skier.k_per_m = std::round(u(rng) * draw.k_max_pct) / 100;
  c.skier.carry = u(rng) < 0.75 ? 1.0 : 0.95;
  return c;
}

}  // namespace optiline::ski::test
