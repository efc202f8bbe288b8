// Run analysis (SKI.md section 10): see run_analysis.hpp for how a track is read. The run's own
// line is taken where the run crosses each row of the optimal line, and timed with the same
// model and rules as the DP (simulate_line on a one-node-per-row mesh), so the optimal line
// re-timed this way gives exactly its own times and the line/execution split is
// "model(run line) - model(optimal line)" and "measured - model(run line)".
#include "ski/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/errors.hpp"
#include "core/text.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski/skier_fit.hpp"

namespace optiline::ski {
namespace {

/** Distance below the start line at which a standing start is timed, m. */
constexpr double kStartProbeM = 2.0;

/** Determinant of a 3 x 3 matrix. */
double det3(const double m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/** Unknown `k` of m c = r, or nullopt when |det m| <= min_det. */
std::optional<double> solve3(const double m[3][3], const double r[3], int k, double min_det) {
  const double det = det3(m);
  if (!(std::abs(det) > min_det)) return std::nullopt;
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = j == k ? r[i] : m[i][j];
  return det3(a) / det;
}

/** The track as a smooth curve in time (smoothed fixes, cubic Hermite between them). */
class TrackCurve {
 public:
  explicit TrackCurve(const RunTrack& run) {
    const auto& f = run.fixes;
    const std::size_t n = f.size();
    t_.resize(n);
    x_.resize(n);
    y_.resize(n);
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      t_[i] = f[i].t_s;
      // Symmetric window, shrunk at the ends so the average stays centred on the fix.
      const double half =
          std::min({kSmoothHalfS, f[i].t_s - f.front().t_s, f.back().t_s - f[i].t_s});
      while (f[lo].t_s < f[i].t_s - half - 1e-9) ++lo;
      while (hi + 1 < n && f[hi + 1].t_s <= f[i].t_s + half + 1e-9) ++hi;
      // Local quadratic regression (Savitzky-Golay): unbiased for constant acceleration, so
      // a start from rest is not moved earlier as a moving average would move it.
      double m[3][3] = {}, rx[3] = {}, ry[3] = {};
      int count = 0;
      for (std::size_t j = lo; j <= hi; ++j) {
        const double tau = f[j].t_s - f[i].t_s;
        if (std::abs(tau) > half + 1e-9) continue;
        const double b[3] = {1, tau, tau * tau};
        for (int r = 0; r < 3; ++r) {
          for (int q = 0; q < 3; ++q) m[r][q] += b[r] * b[q];
          rx[r] += b[r] * f[j].x_m;
          ry[r] += b[r] * f[j].y_m;
        }
        ++count;
      }
      x_[i] = f[i].x_m;
      y_[i] = f[i].y_m;
      if (count >= 3) {
        x_[i] = solve3(m, rx, 0, 1e-18).value_or(x_[i]);
        y_[i] = solve3(m, ry, 0, 1e-18).value_or(y_[i]);
      }
    }
    mx_.resize(n);
    my_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
      const double dt = t_[b] - t_[a];
      mx_[i] = (x_[b] - x_[a]) / dt;
      my_[i] = (y_[b] - y_[a]) / dt;
    }
  }

  double t_first() const { return t_.front(); }
  double t_last() const { return t_.back(); }
  std::size_t size() const { return t_.size(); }
  double y_at_fix(std::size_t i) const { return y_[i]; }
  double t_at_fix(std::size_t i) const { return t_[i]; }

  /** Position at time t (clamped to the track). */
  void at(double t, double& x, double& y) const {
    t = std::clamp(t, t_.front(), t_.back());
    std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    i = i == 0 ? 0 : std::min(i - 1, t_.size() - 2);
    const double h = t_[i + 1] - t_[i], s = (t - t_[i]) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    x = h00 * x_[i] + h10 * h * mx_[i] + h01 * x_[i + 1] + h11 * h * mx_[i + 1];
    y = h00 * y_[i] + h10 * h * my_[i] + h01 * y_[i + 1] + h11 * h * my_[i + 1];
  }

  /** Speed: the curve's length over +-0.5 s (shortened at the ends) over the time, m/s. */
  double speed(double t) const {
    const double a = std::max(t_.front(), t - 0.5), b = std::min(t_.back(), t + 0.5);
    if (!(b > a)) return 0;
    constexpr int kSteps = 20;
    double len = 0, px, py;
    at(a, px, py);
    for (int i = 1; i <= kSteps; ++i) {
      double x, y;
      at(a + (b - a) * i / kSteps, x, y);
      len += std::hypot(x - px, y - py);
      px = x;
      py = y;
    }
    return len / (b - a);
  }

  /** Straight-line distance between the curve's points at times a and b (clamped), m. */
  double displacement(double a, double b) const {
    double xa, ya, xb, yb;
    at(a, xa, ya);
    at(b, xb, yb);
    return std::hypot(xb - xa, yb - ya);
  }

  /** First time >= t_from at which the curve reaches y = Y going downhill, or NaN. */
  double crossing(double Y, double t_from) const {
    std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t_from) - t_.begin());
    i = i == 0 ? 0 : i - 1;
    for (; i + 1 < t_.size(); ++i) {
      double a = std::max(t_[i], t_from), b = t_[i + 1];
      double xa, ya, xb, yb;
      at(a, xa, ya);
      at(b, xb, yb);
      if (!(ya <= Y && yb > Y)) continue;
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b);
        double xm, ym;
        at(m, xm, ym);
        (ym <= Y ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
    return NAN;
  }

 private:
  std::vector<double> t_, x_, y_, mx_, my_;
};

/** A polyline with cumulative arc length. */
struct Polyline {
  std::vector<double> x, y, s;
  void push(double px, double py) {
    s.push_back(x.empty() ? 0 : s.back() + std::hypot(px - x.back(), py - y.back()));
    x.push_back(px);
    y.push_back(py);
  }
  /** Point at arc length q (clamped). */
  void at(double q, double& px, double& py) const {
    q = std::clamp(q, s.front(), s.back());
    std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin());
    i = i == 0 ? 0 : std::min(i - 1, s.size() - 2);
    const double seg = s[i + 1] - s[i];
    const double f = seg > 0 ? (q - s[i]) / seg : 0;
    px = x[i] + f * (x[i + 1] - x[i]);
    py = y[i] + f * (y[i + 1] - y[i]);
  }
};

/** The turn's apex near a gate: the point of the polyline with y in [y_lo, y_hi] furthest to
 *  the passing side (`side` +1: largest x, -1: smallest), unless it lies on the window's edge
 *  (no turn there). Returns the index, or -1. */
int apex_index(const Polyline& p, double y_lo, double y_hi, double side) {
  int best = -1, first = -1, last = -1;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.y[i] < y_lo || p.y[i] > y_hi) continue;
    if (first < 0) first = static_cast<int>(i);
    last = static_cast<int>(i);
    if (best < 0 || side * p.x[i] > side * p.x[static_cast<std::size_t>(best)])
      best = static_cast<int>(i);
  }
  if (best < 0 || best == first || best == last) return -1;
  return best;
}

/** Radius of the circle through the points +-3 m of arc from point i (Menger curvature);
 *  nullopt when straight (radius above 1 km). */
std::optional<double> radius_at(const Polyline& p, int i) {
  constexpr double kArm = 3.0;
  const double q = p.s[static_cast<std::size_t>(i)];
  double ax, ay, cx, cy;
  p.at(q - kArm, ax, ay);
  p.at(q + kArm, cx, cy);
  const double bx = p.x[static_cast<std::size_t>(i)], by = p.y[static_cast<std::size_t>(i)];
  const double area2 = std::abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
  const double prod =
      std::hypot(bx - ax, by - ay) * std::hypot(cx - bx, cy - by) * std::hypot(cx - ax, cy - ay);
  if (!(area2 > 0)) return std::nullopt;
  const double r = prod / (2 * area2);
  if (!(r < 1000)) return std::nullopt;
  return r;
}

/** Signed distance of a crossing at x from gate g's pole on its passing side, m. */
double pole_distance(const model::SkiGate& g, double x) {
  if (g.pass == model::SkiGatePass::kRight) return x - g.x;
  if (g.pass == model::SkiGatePass::kLeft) return g.x - x;
  return -std::abs(x - g.x);
}

double median_rate(const RunTrack& run) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < run.fixes.size(); ++i)
    dt.push_back(run.fixes[i].t_s - run.fixes[i - 1].t_s);
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const double m = dt[dt.size() / 2];
  return m > 0 ? 1 / m : 0;
}

}  // namespace

bool gate_passed(const model::SkiGate& g, double x_m) {
  if (pole_distance(g, x_m) < -kGateToleranceM) return false;
  if (g.pass == model::SkiGatePass::kRight) return x_m <= g.line_x_max + kGateToleranceM;
  if (g.pass == model::SkiGatePass::kLeft) return x_m >= g.line_x_min - kGateToleranceM;
  return true;
}

namespace {
/** Where a line may cross the row at y: the gate line on a gate's row, the finish line on the
 *  last row, else the corridor, m. */
std::pair<double, double> legal_interval(const Course& course, double y, bool finish) {
  if (finish) return {course.finish_x_min_m, course.finish_x_max_m};
  for (const Gate& g : course.gates)
    if (std::abs(g.y_m - y) < 1e-9) return {g.line_x_min_m, g.line_x_max_m};
  return {course.corridor_x_min_m, course.corridor_x_max_m};
}

DpOptions dp_options(const Course& course) {
  DpOptions o;
  o.slope_deg = course.slope_deg;
  o.skier = course.skier;
  o.penalty = course.penalty;
  o.model = course.model;
  return o;
}
}  // namespace

std::vector<double> time_line(const Course& course, const std::vector<double>& x_m,
                              const std::vector<double>& y_m, std::vector<double>* v_in_mps) {
  const ModelLine m = best_line_near(course, x_m, y_m, 0);
  if (!m.feasible) return {};
  if (v_in_mps) *v_in_mps = m.v_in_mps;
  return m.t_s;
}

ModelLine best_line_near(const Course& course, const std::vector<double>& x_m,
                         const std::vector<double>& y_m, double band_m) {
  Mesh mesh;
  mesh.columns = band_m > 0 ? kBandNodes : 1;
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    MeshRow row;
    row.kind = i == 0                ? RowKind::kStart
               : i + 1 == x_m.size() ? RowKind::kFinish
                                     : RowKind::kBetween;
    row.y_m = y_m[i];
    const double b = i == 0 ? 0.0 : band_m;  // the DP starts from one node
    // The band keeps to what the course allows there (the gate line on a gate's row, the
    // finish line, the corridor), as the optimiser's mesh does: a band through a pole would
    // time a line that cuts the gate. A crossing that passes (up to kGateToleranceM inside,
    // as the gate check counts it) is timed at the nearest legal point; one farther out (a
    // missed gate) keeps its own band; band 0 times the line as given.
    const auto [lo, hi] = legal_interval(course, y_m[i], i + 1 == x_m.size());
    const bool passes = b > 0 && x_m[i] >= lo - kGateToleranceM && x_m[i] <= hi + kGateToleranceM;
    const double x = passes ? std::clamp(x_m[i], lo, hi) : x_m[i];
    row.x_min_m = passes ? std::max(lo, x - b) : x - b;
    row.x_max_m = passes ? std::min(hi, x + b) : x + b;
    const int n = b > 0 && row.x_max_m > row.x_min_m ? kBandNodes : 1;
    for (int j = 0; j < n; ++j)
      row.x_m.push_back(n == 1 ? x : row.x_min_m + (row.x_max_m - row.x_min_m) * j / (n - 1));
    // The line itself is always one of the band's nodes.
    if (n > 1) {
      row.x_m.push_back(x);
      std::sort(row.x_m.begin(), row.x_m.end());
      row.x_m.erase(std::unique(row.x_m.begin(), row.x_m.end()), row.x_m.end());
    }
    mesh.rows.push_back(row);
  }
  const DpOptions o = dp_options(course);
  const DpSolution s = band_m > 0 ? solve_dp_serial(mesh, o)
                                  : simulate_line(mesh, o, std::vector<int>(x_m.size(), 0));
  ModelLine out;
  if (!s.feasible) return out;
  out.feasible = true;
  for (std::size_t i = 0; i < x_m.size(); ++i)
    out.x_m.push_back(mesh.rows[i].x_m[static_cast<std::size_t>(s.nodes[i])]);
  out.t_s = s.t_s;
  out.v_in_mps = s.v_in_mps;
  out.v_out_mps = s.v_out_mps;
  return out;
}

model::SkiRun analyse_run(const Course& course, const model::SkiResult& opt, const RunTrack& run) {
  const auto& c = opt.course;
  if (!opt.time_s || opt.line.size() < 2) {
    throw core::InputError(run.source,
                           "the course has no feasible optimal line to compare the run with");
  }
  model::SkiRun out;
  out.name = run.name;
  out.athlete = run.athlete;
  out.source = run.source;
  out.format = run.format;
  out.simulated = run.simulated;
  out.fixes = static_cast<int>(run.fixes.size());
  out.rate_hz = median_rate(run);
  out.optimal_time_s = *opt.time_s;
  const TrackCurve curve(run);

  // Finish: the first downhill crossing of the finish line; start: the last one of the start
  // line before it (a skier shuffling around the start hut does not start twice).
  const double t_finish = curve.crossing(c.finish_y, curve.t_first());
  double y_max = -INFINITY;
  for (std::size_t i = 0; i < curve.size(); ++i) y_max = std::max(y_max, curve.y_at_fix(i));
  if (std::isnan(t_finish)) {
    if (y_max < c.start_y) {
      throw core::InputError(run.source,
                             "the track never reaches the course: all of it lies above the start "
                             "line (lowest point y = " +
                                 core::format_fixed(y_max, 1) +
                                 " m on the course axis); check the course's geo frame");
    }
    throw core::InputError(run.source, "the track never crosses the finish line (y = " +
                                           core::format_fixed(c.finish_y, 1) +
                                           " m; it gets to y = " + core::format_fixed(y_max, 1) +
                                           " m): a run must go from the start to the finish");
  }
  double t_start = NAN;
  for (double t = curve.crossing(c.start_y, curve.t_first()); !std::isnan(t) && t < t_finish;
       t = curve.crossing(c.start_y, t + 1e-6)) {
    t_start = t;
  }
  if (std::isnan(t_start)) {
    throw core::InputError(run.source, "the track never crosses the start line (y = " +
                                           core::format_fixed(c.start_y, 1) +
                                           " m) before the finish");
  }
  // A standing start (the model's): near rest, GNSS noise makes the crossing itself uncertain
  // by tenths of a second, so the start is put where uniform acceleration from rest reaches
  // kStartProbeM at the measured time and speed (t0 = t1 - 2 d / v1), when the skier stood
  // there (moved less than 1 m in the second before).
  {
    const double t1 = curve.crossing(c.start_y + kStartProbeM, t_start);
    if (!std::isnan(t1) && t1 < t_finish) {
      const double v1 = curve.displacement(t1 - 0.5, t1 + 0.5);
      const double t0 = t1 - 2 * kStartProbeM / std::max(v1, 1e-3);
      if (v1 > 0 && t0 > curve.t_first() && curve.displacement(t0 - 1, t0) < 1.0) t_start = t0;
    }
  }
  // Fine samples of the path between the crossings.
  Polyline fine;
  std::vector<double> fine_t;
  const double span = t_finish - t_start;
  const int n_fine = std::max(2, static_cast<int>(std::ceil(span / 0.02)) + 1);
  int inside = 0;
  for (int i = 0; i < n_fine; ++i) {
    const double t = t_start + span * i / (n_fine - 1);
    double x, y;
    curve.at(t, x, y);
    fine.push(x, y);
    fine_t.push_back(t);
    inside += x >= c.corridor_x_min - 20 && x <= c.corridor_x_max + 20;
  }
  if (inside * 2 < n_fine) {
    throw core::InputError(run.source,
                           "the track runs more than 20 m outside the course corridor for most of "
                           "the way from start to finish: another course, or a wrong bearing in "
                           "the course's geo frame?");
  }
  auto length_at = [&](double t) {
    const double f = (t - t_start) / span * (n_fine - 1);
    const auto i = static_cast<std::size_t>(std::clamp(std::floor(f), 0.0, n_fine - 2.0));
    return fine.s[i] + (f - static_cast<double>(i)) * (fine.s[i + 1] - fine.s[i]);
  };
  out.time_s = span;
  out.path_length_m = fine.s.back();
  for (int i = 0;; ++i) {
    const double t = std::min(t_start + 0.1 * i, t_finish);
    double x, y;
    curve.at(t, x, y);
    out.track.push_back({t - t_start, x, y, curve.speed(t)});
    if (t >= t_finish) break;
  }

  // The run at every row of the optimal line.
  const std::size_t rows = opt.line.size();
  std::vector<double> row_t(rows), row_x(rows), row_y(rows);
  double t_prev = t_start;
  for (std::size_t k = 0; k < rows; ++k) {
    row_y[k] = opt.line[k].y;
    double t = k == 0 ? t_start : k + 1 == rows ? t_finish : curve.crossing(row_y[k], t_prev);
    if (std::isnan(t) || t > t_finish) t = curve.crossing(row_y[k], t_start);
    if (std::isnan(t)) t = t_prev;  // cannot happen on a continuous curve; keeps order
    double x, y;
    curve.at(t, x, y);
    row_t[k] = t;
    row_x[k] = x;
    t_prev = t;
  }
  // GNSS noise left after smoothing: the RMS distance of the fixes from the smoothed curve.
  double noise2 = 0;
  for (std::size_t i = 0; i < run.fixes.size(); ++i) {
    double x, y;
    curve.at(run.fixes[i].t_s, x, y);
    noise2 += (x - run.fixes[i].x_m) * (x - run.fixes[i].x_m) +
              (y - run.fixes[i].y_m) * (y - run.fixes[i].y_m);
  }
  const double noise_m = std::sqrt(noise2 / (2.0 * static_cast<double>(run.fixes.size())));
  // Below 8 Hz the smoothing window holds too few fixes to tell noise from turns: 1 m.
  out.line_band_m =
      out.rate_hz < 8 ? kSparseBandM : std::clamp(2.5 * noise_m, kMinBandM, kMaxBandM);
  const ModelLine model = best_line_near(course, row_x, row_y, out.line_band_m);
  const std::vector<double> model_t = model.feasible ? model.t_s : std::vector<double>();
  for (std::size_t k = 0; k < rows; ++k) {
    model::SkiRunRow r;
    r.y = row_y[k];
    r.x = row_x[k];
    r.t_s = row_t[k] - t_start;
    if (!model_t.empty()) r.model_t_s = model_t[k];
    r.optimal_t_s = opt.line[k].t_s;
    r.v_mps = curve.speed(row_t[k]);
    out.rows.push_back(r);
  }
  if (!model_t.empty()) {
    out.model_time_s = model_t.back();
    out.line_s = *out.model_time_s - out.optimal_time_s;
    out.execution_s = out.time_s - *out.model_time_s;
  }

  // Key rows: start, each gate, finish.
  std::vector<std::size_t> key{0};
  for (const auto& g : c.gates) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < rows; ++k)
      if (std::abs(opt.line[k].y - g.y) < std::abs(opt.line[best].y - g.y)) best = k;
    key.push_back(best);
  }
  key.push_back(rows - 1);
  Polyline optimal;
  for (const auto& n : opt.line) optimal.push(n.x, n.y);

  for (std::size_t gi = 0; gi < c.gates.size(); ++gi) {
    const auto& g = c.gates[gi];
    const std::size_t k = key[gi + 1];
    model::SkiRunGate rg;
    rg.gate = static_cast<int>(gi) + 1;
    rg.t_s = row_t[k] - t_start;
    rg.optimal_t_s = opt.line[k].t_s;
    rg.delta_s = rg.t_s - rg.optimal_t_s;
    rg.x_m = row_x[k];
    rg.pole_distance_m = pole_distance(g, row_x[k]);
    rg.passed = gate_passed(g, row_x[k]);
    rg.speed_mps = curve.speed(row_t[k]);
    if (g.pass != model::SkiGatePass::kThrough) {
      const double side = g.pass == model::SkiGatePass::kRight ? 1 : -1;
      const double y_lo = 0.5 * ((gi == 0 ? c.start_y : c.gates[gi - 1].y) + g.y);
      const double y_hi = 0.5 * (g.y + (gi + 1 == c.gates.size() ? c.finish_y : c.gates[gi + 1].y));
      const int a = apex_index(fine, y_lo, y_hi, side);
      if (a >= 0) {
        rg.apex_offset_m = fine.y[static_cast<std::size_t>(a)] - g.y;
        rg.apex_radius_m = radius_at(fine, a);
      }
      const int oa = apex_index(optimal, y_lo, y_hi, side);
      if (oa >= 0) rg.optimal_apex_offset_m = optimal.y[static_cast<std::size_t>(oa)] - g.y;
    }
    if (!rg.passed) out.missed_gates.push_back(rg.gate);
    out.gates.push_back(rg);
  }
  auto key_name = [&](std::size_t i) {
    return i == 0                ? std::string("start")
           : i + 1 == key.size() ? std::string("finish")
                                 : "G" + std::to_string(i);
  };
  for (std::size_t s = 0; s + 1 < key.size(); ++s) {
    const std::size_t a = key[s], b = key[s + 1];
    model::SkiRunSector sec;
    sec.sector = static_cast<int>(s) + 1;
    sec.from = key_name(s);
    sec.to = key_name(s + 1);
    sec.t_s = row_t[b] - row_t[a];
    sec.optimal_t_s = opt.line[b].t_s - opt.line[a].t_s;
    if (!model_t.empty()) {
      sec.model_t_s = model_t[b] - model_t[a];
      sec.line_s = *sec.model_t_s - sec.optimal_t_s;
      sec.execution_s = sec.t_s - *sec.model_t_s;
    }
    sec.path_length_m = length_at(row_t[b]) - length_at(row_t[a]);
    sec.optimal_path_length_m = optimal.s[b] - optimal.s[a];
    out.sectors.push_back(sec);
  }
  return out;
}

void compare_runs(model::SkiResult& r) {
  std::vector<std::size_t> order(r.runs.size());
  std::iota(order.begin(), order.end(), 0);
  // A run that missed a gate is disqualified in a race: it ranks after every clean run.
  auto key = [&](std::size_t i) {
    return std::pair{!r.runs[i].missed_gates.empty(), r.runs[i].time_s};
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t i = 0; i < order.size(); ++i) r.runs[order[i]].rank = static_cast<int>(i) + 1;
  r.ideal_run.reset();
  if (r.runs.size() < 2) return;
  model::SkiIdealRun ideal;
  const std::size_t sectors = r.runs.front().sectors.size();
  for (std::size_t s = 0; s < sectors; ++s) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < r.runs.size(); ++i)
      if (r.runs[i].sectors[s].t_s < r.runs[best].sectors[s].t_s) best = i;
    r.runs[best].sectors[s].best = true;
    ideal.sectors.push_back(
        {static_cast<int>(s) + 1, model::run_label(r.runs[best]), r.runs[best].sectors[s].t_s});
    ideal.time_s += r.runs[best].sectors[s].t_s;
  }
  r.ideal_run = ideal;
}

void add_runs(const Course& course, model::SkiResult& result, const std::vector<RunInput>& inputs,
              const RunOptions& options) {
  result.gate_tolerance_m = kGateToleranceM;
  for (const RunInput& in : inputs) {
    RunTrack track = load_run(in.path, course);
    if (!in.athlete.empty()) track.athlete = in.athlete;
    model::SkiRun run = analyse_run(course, result, track);
    if (options.fit_skier) run.fit = fit_run_skier(course, run, options.solve);
    result.runs.push_back(std::move(run));
  }
  // Two runs of one name are told apart by their number.
  for (std::size_t i = 0; i < result.runs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (model::run_label(result.runs[j]) == model::run_label(result.runs[i])) {
        result.runs[i].name += " (" + std::to_string(i + 1) + ")";
        break;
      }
    }
  }
  compare_runs(result);
}

}  // namespace optiline::ski
