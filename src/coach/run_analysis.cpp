// Run analysis (README.md, "Coaching: an athlete's run against the optimal line"): see
// run_analysis.hpp for how a track is read. The run's own line is taken where the run crosses
// each row of the optimal line and re-timed as the fastest line within a band of it, with the
// same model and rules as the DP. The optimal line goes through exactly the same steps, recorded
// the way the run was (optimal_as_recorded), so the split is consistent by construction:
// line = model(run's line) - model(optimal line as recorded), skiing = (measured - optimal) -
// line, and a run on the optimal line loses 0 to its line whatever the pipeline's own biases.
// Standard errors come from seeded replicas of the recording (sigmas).
#include "coach/run_analysis.hpp"
#include "coach/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <tuple>

#include "coach/run_compare.hpp"
#include "coach/skier_fit.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "ski/dp.hpp"
#include "ski/mesh.hpp"

namespace optiline::coach {
namespace {

/** Fixes in the local fit the position error is estimated from (odd). */
constexpr std::size_t kNoiseFixes = 7;
/** Replicas of the recording the standard errors are estimated from, and their seed. */
constexpr int kReplicas = 12;
constexpr unsigned kReplicaSeed = 20261224;

/** Distance below the start line at which a standing start is timed, m. */
constexpr double kStartProbeM = 2.0;
/** Fixes nearer the standing position than this are left out of the start's fit (noise), m. */
constexpr double kStartMinR = 0.5;
/** The start's fit ends where the skier is this far from the standing position, m. */
constexpr double kStartFitMaxM = 4.0;
/** Standing time the track must hold before the start crossing for the start's fit, s. */
constexpr double kStandingS = 0.5;
/** How far before the track's first fix a standing start may be put, s. */
constexpr double kStartProbeS = 0.5;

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
  double x_at_fix(std::size_t i) const { return x_[i]; }

  /** x at time t (clamped to the track). */
  double x_at(double t) const {
    double x, y;
    at(t, x, y);
    return x;
  }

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

double gate_margin(const model::SkiGate& g, double x_m) {
  const double pole = pole_distance(g, x_m) + kGateToleranceM;
  if (g.pass == model::SkiGatePass::kRight)
    return std::min(pole, g.line_x_max + kGateToleranceM - x_m);
  if (g.pass == model::SkiGatePass::kLeft)
    return std::min(pole, x_m - (g.line_x_min - kGateToleranceM));
  return pole;
}

std::string gate_status(const model::SkiGate& g, double x_m, double sigma_m) {
  const double m = gate_margin(g, x_m);
  if (m - kGateSigmas * sigma_m >= 0) return "passed";
  if (m + kGateSigmas * sigma_m < 0) return "missed";
  return "uncertain";
}

namespace {
/** Where a line may cross the row at y: the gate line on a gate's row, the finish line on the
 *  last row, else the corridor, m. */
std::pair<double, double> legal_interval(const ski::Course& course, double y, bool finish) {
  if (finish) return {course.finish_x_min_m, course.finish_x_max_m};
  for (const ski::Gate& g : course.gates)
    if (std::abs(g.y_m - y) < 1e-9) return {g.line_x_min_m, g.line_x_max_m};
  return {course.corridor_x_min_m, course.corridor_x_max_m};
}

}  // namespace

std::vector<double> time_line(const ski::Course& course, const std::vector<double>& x_m,
                              const std::vector<double>& y_m, std::vector<double>* v_in_mps) {
  const ModelLine m = best_line_near(course, x_m, y_m, 0);
  if (!m.feasible) return {};
  if (v_in_mps) *v_in_mps = m.v_in_mps;
  return m.t_s;
}

ModelLine best_line_near(const ski::Course& course, const std::vector<double>& x_m,
                         const std::vector<double>& y_m, double band_m) {
  ski::Mesh mesh;
  mesh.columns = band_m > 0 ? kBandNodes : 1;
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    ski::MeshRow row;
    row.kind = i == 0                ? ski::RowKind::kStart
               : i + 1 == x_m.size() ? ski::RowKind::kFinish
                                     : ski::RowKind::kBetween;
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
  const ski::DpOptions o = ski::course_dp_options(course);
  const ski::DpSolution s = band_m > 0
                                ? ski::solve_dp_serial(mesh, o)
                                : ski::simulate_line(mesh, o, std::vector<int>(x_m.size(), 0));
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

namespace {

/** The run's start and finish crossings, s. */
struct Crossings {
  double t_start = NAN, t_finish = NAN;
};

/** How much of the course (start to finish) a track must climb to be named as going uphill. */
constexpr double kUphillShare = 0.5;

/** Throws core::InputError naming the run as going uphill when its smoothed track ends higher
 *  up the course than it began by kUphillShare of the course or more (a lift ride, a climb, a
 *  track written backwards, or a geo frame whose bearing points up the slope). */
void refuse_uphill(const TrackCurve& curve, const model::SkiCourseEcho& c,
                   const std::string& source) {
  const double first = curve.y_at_fix(0), last = curve.y_at_fix(curve.size() - 1);
  if (!(first - last >= kUphillShare * (c.finish_y - c.start_y))) return;
  throw core::InputError(
      source, "the track goes uphill: from y = " + core::format_fixed(first, 1) + " m to y = " +
                  core::format_fixed(last, 1) + " m on the course axis, while the course runs " +
                  "down from the start (y = " + core::format_fixed(c.start_y, 1) +
                  " m) to the finish (y = " + core::format_fixed(c.finish_y, 1) +
                  " m); a lift ride, a track written backwards, or a geo bearing pointing uphill");
}

/** Finish: the first downhill crossing of the finish line; start: the last one of the start
 *  line before it (a skier shuffling around the start hut does not start twice). Throws
 *  core::InputError naming the run when either is missing. */
Crossings start_and_finish(const TrackCurve& curve, const model::SkiCourseEcho& c,
                           const std::string& source) {
  Crossings x;
  x.t_finish = curve.crossing(c.finish_y, curve.t_first());
  double y_max = -INFINITY;
  for (std::size_t i = 0; i < curve.size(); ++i) y_max = std::max(y_max, curve.y_at_fix(i));
  if (std::isnan(x.t_finish)) {
    refuse_uphill(curve, c, source);
    if (y_max < c.start_y) {
      throw core::InputError(source,
                             "the track never reaches the course: all of it lies above the start "
                             "line (lowest point y = " +
                                 core::format_fixed(y_max, 1) +
                                 " m on the course axis); check the course's geo frame");
    }
    throw core::InputError(source, "the track never crosses the finish line (y = " +
                                       core::format_fixed(c.finish_y, 1) +
                                       " m; it gets to y = " + core::format_fixed(y_max, 1) +
                                       " m): a run must go from the start to the finish");
  }
  for (double t = curve.crossing(c.start_y, curve.t_first()); !std::isnan(t) && t < x.t_finish;
       t = curve.crossing(c.start_y, t + 1e-6)) {
    x.t_start = t;
  }
  if (std::isnan(x.t_start)) {
    throw core::InputError(source, "the track never crosses the start line (y = " +
                                       core::format_fixed(c.start_y, 1) + " m) before the finish");
  }
  return x;
}

/** The start of the run's timing, s, with its standard error where it was fitted. */
struct StartEstimate {
  double t_s = NAN;
  std::optional<double> sigma_s;
};

/** A track that begins as the skier leaves (no standing second recorded): the start is where
 *  uniform acceleration from rest covers the path to kStartProbeM below the line, d =
 *  kStartProbeM / cos(heading), at the measured time t1 and chord speed v1 there
 *  (t0 = t1 - 2 d / v1, at most kStartProbeS before the first fix). */
StartEstimate moving_start(const TrackCurve& curve, double start_y, const Crossings& x) {
  StartEstimate crossing{x.t_start, std::nullopt};
  const double t1 = curve.crossing(start_y + kStartProbeM, x.t_start);
  if (std::isnan(t1) || t1 >= x.t_finish) return crossing;
  double xa, ya, xb, yb;
  curve.at(t1 - 0.5, xa, ya);
  curve.at(t1 + 0.5, xb, yb);
  const double v1 = std::hypot(xb - xa, yb - ya);  // over 1 s
  if (!(v1 > 0) || !(yb > ya)) return crossing;
  const double t0 = t1 - 2 * (kStartProbeM * v1 / (yb - ya)) / v1;
  return t0 > curve.t_first() - kStartProbeS ? StartEstimate{t0, std::nullopt} : crossing;
}

/** A standing start (the model's), from the fixes: near rest, GNSS noise makes the crossing of
 *  the start line uncertain by tenths of a second, so when the skier stood there (the curve
 *  moved less than 1 m in the second before the crossing), the start is where uniform
 *  acceleration from rest, r = a (t - t0)^2 / 2 from the standing position (the mean of that
 *  second's fixes), fits the fixes between kStartMinR and kStartFitMaxM from it: a least-squares
 *  line sqrt(r) = c0 + c1 t, t0 = -c0 / c1, with its standard error. The distance is measured
 *  along the way the skier goes, so a start heading across the fall line is timed as one (the
 *  earlier rule, the time to kStartProbeM down the fall line at the chord speed there, put
 *  starts that leave the fall line late). A track that holds less than kStandingS before the
 *  crossing, or too few fixes for the fit (a 5 Hz watch), is timed by moving_start; one that did
 *  not stand, at the crossing (no sigma). */
StartEstimate standing_start(const RunTrack& run, const TrackCurve& curve, const Crossings& x,
                             double start_y) {
  StartEstimate crossing{x.t_start, std::nullopt};
  if (curve.displacement(x.t_start - 1, x.t_start) >= 1.0) return crossing;
  const auto& f = run.fixes;
  double px = 0, py = 0;
  int n0 = 0;
  std::size_t i = 0;
  for (; i < f.size() && f[i].t_s <= x.t_start; ++i) {
    if (f[i].t_s < x.t_start - 1) continue;
    px += f[i].x_m, py += f[i].y_m, ++n0;
  }
  if (n0 < 3 || x.t_start - curve.t_first() < kStandingS) return moving_start(curve, start_y, x);
  px /= n0, py /= n0;
  // sqrt(r) against t by least squares, over the fixes from kStartMinR on until kStartFitMaxM.
  double s1 = 0, st = 0, sr = 0, stt = 0, str = 0;
  std::vector<std::pair<double, double>> pts;
  for (; i < f.size() && f[i].t_s < x.t_finish; ++i) {
    const double r = std::hypot(f[i].x_m - px, f[i].y_m - py);
    if (r > kStartFitMaxM) break;
    if (r < kStartMinR) continue;
    pts.emplace_back(f[i].t_s, std::sqrt(r));
    s1 += 1, st += f[i].t_s, sr += std::sqrt(r), stt += f[i].t_s * f[i].t_s;
    str += f[i].t_s * std::sqrt(r);
  }
  const double den = s1 * stt - st * st;
  const StartEstimate moving = moving_start(curve, start_y, x);
  if (pts.size() < 4 || !(den > 0)) return moving;
  const double c1 = (s1 * str - st * sr) / den, c0 = (sr - c1 * st) / s1;
  if (!(c1 > 0)) return moving;
  const double t0 = -c0 / c1;
  if (!(t0 > curve.t_first() - kStartProbeS && t0 < x.t_finish)) return moving;
  // Standard error of t0 from the fit's residuals: t0 = tm - rm / c1 about the means (tm, rm).
  double ss = 0;
  for (const auto& [t, q] : pts) ss += std::pow(q - c0 - c1 * t, 2);
  const double var = ss / (s1 - 2), rm = sr / s1;
  const double var_c1 = var * s1 / den, var_rm = var / s1;
  const double sigma = std::sqrt(var_rm / (c1 * c1) + rm * rm * var_c1 / std::pow(c1, 4));
  return {t0, sigma};
}

/** Where a curve is at each row of the optimal line: the crossing times (start and finish rows:
 *  the run's) and the curve's x there. */
struct RowCrossings {
  std::vector<double> t, x, y;
};

RowCrossings at_rows(const TrackCurve& curve, const model::SkiResult& opt, double t_start,
                     double t_finish) {
  const std::size_t rows = opt.line.size();
  RowCrossings r;
  double t_prev = t_start;
  for (std::size_t k = 0; k < rows; ++k) {
    const double y_row = opt.line[k].y;
    double t = k == 0 ? t_start : k + 1 == rows ? t_finish : curve.crossing(y_row, t_prev);
    if (std::isnan(t) || t > t_finish) t = curve.crossing(y_row, t_start);
    if (std::isnan(t)) t = t_prev;  // cannot happen on a continuous curve; keeps order
    r.x.push_back(curve.x_at(t));
    r.t.push_back(t);
    r.y.push_back(y_row);
    t_prev = t;
  }
  return r;
}

/** The x of the optimal line at y (its straight segments; clamped to its ends), m. */
double optimal_x_at(const std::vector<model::SkiNode>& line, double y) {
  if (y <= line.front().y) return line.front().x;
  if (y >= line.back().y) return line.back().x;
  const auto it = std::upper_bound(line.begin(), line.end(), y,
                                   [](double v, const model::SkiNode& n) { return v < n.y; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  return a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
}

/** The optimal line recorded as the run recorded itself: at the run's fix times and y, at the
 *  optimal line's x there (a fix's noise in y moves it along the line, by the line's slope in
 *  x; a noise-free run on the optimal line is recorded exactly as itself). Timed through the same
 * smoothing, crossings and band as the run, it is what the pipeline makes of the optimal line for
 * this recording, so model(run) - model(this) is 0 for a run on the optimal line up to the run's
 * noise, whatever the pipeline's own biases (smoothing the model's corners, eq. 29's per-node
 * charge). */
RunTrack optimal_as_recorded(const RunTrack& run, const model::SkiResult& opt) {
  RunTrack o = run;
  for (RunFix& f : o.fixes) f.x_m = optimal_x_at(opt.line, f.y_m);
  return o;
}

/** The fixes' position error per axis, m: each fix's residual from a local quadratic fit of its
 *  kNoiseFixes neighbours by index (so a 5 Hz track, whose +-kSmoothHalfS window holds only 3
 *  fixes and fits them exactly, still shows its noise), each scaled for its leverage h, the
 *  share of the fix the fit keeps (E r^2 = sigma^2 (1 - h)): sigma^2 = sum r^2 / sum (1 - h)
 *  over both axes. */
double fix_noise_m(const RunTrack& run) {
  const auto& f = run.fixes;
  const std::size_t half = kNoiseFixes / 2;
  double r2 = 0, dof = 0;
  for (std::size_t i = half; i + half < f.size(); ++i) {
    double m[3][3] = {}, rx[3] = {}, ry[3] = {};
    for (std::size_t j = i - half; j <= i + half; ++j) {
      const double tau = f[j].t_s - f[i].t_s;
      const double b[3] = {1, tau, tau * tau};
      for (int r = 0; r < 3; ++r) {
        for (int q = 0; q < 3; ++q) m[r][q] += b[r] * b[q];
        rx[r] += b[r] * f[j].x_m;
        ry[r] += b[r] * f[j].y_m;
      }
    }
    const double e0[3] = {1, 0, 0};
    const auto x = solve3(m, rx, 0, 1e-18), y = solve3(m, ry, 0, 1e-18);
    const auto h = solve3(m, e0, 0, 1e-18);
    if (!x || !y || !h || !(*h < 1)) continue;
    r2 += std::pow(f[i].x_m - *x, 2) + std::pow(f[i].y_m - *y, 2);
    dof += 2 * (1 - *h);
  }
  return dof > 0 ? std::sqrt(r2 / dof) : 0;
}

/** GNSS noise left after smoothing: the RMS distance of the fixes from the smoothed curve, per
 *  axis, m. */
double residual_noise_m(const RunTrack& run, const TrackCurve& curve) {
  double noise2 = 0;
  for (std::size_t i = 0; i < run.fixes.size(); ++i) {
    noise2 += std::pow(curve.x_at_fix(i) - run.fixes[i].x_m, 2) +
              std::pow(curve.y_at_fix(i) - run.fixes[i].y_m, 2);
  }
  return std::sqrt(noise2 / (2.0 * static_cast<double>(run.fixes.size())));
}

/** The path between the crossings, sampled every 0.02 s. Throws when most of it lies more than
 *  20 m outside the corridor. */
struct FinePath {
  Polyline line;
  double t_start = 0, span = 0;
  /** Path length from the start to time t, m. */
  double length_at(double t) const {
    const double n = static_cast<double>(line.s.size());
    const double f = (t - t_start) / span * (n - 1);
    const auto i = static_cast<std::size_t>(std::clamp(std::floor(f), 0.0, n - 2.0));
    return line.s[i] + (f - static_cast<double>(i)) * (line.s[i + 1] - line.s[i]);
  }
};

FinePath fine_path(const TrackCurve& curve, const Crossings& x, const model::SkiCourseEcho& c,
                   const std::string& source) {
  FinePath p;
  p.t_start = x.t_start;
  p.span = x.t_finish - x.t_start;
  const int n_fine = std::max(2, static_cast<int>(std::ceil(p.span / 0.02)) + 1);
  int inside = 0;
  for (int i = 0; i < n_fine; ++i) {
    double px, py;
    curve.at(x.t_start + p.span * i / (n_fine - 1), px, py);
    p.line.push(px, py);
    inside += px >= c.corridor_x_min - 20 && px <= c.corridor_x_max + 20;
  }
  if (inside * 2 < n_fine) {
    throw core::InputError(source,
                           "the track runs more than 20 m outside the course corridor for most of "
                           "the way from start to finish: another course, or a wrong bearing in "
                           "the course's geo frame?");
  }
  return p;
}

/** Rows of the optimal line nearest the start, each gate and the finish. */
std::vector<std::size_t> key_rows(const model::SkiResult& opt) {
  std::vector<std::size_t> key{0};
  for (const auto& g : opt.course.gates) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < opt.line.size(); ++k)
      if (std::abs(opt.line[k].y - g.y) < std::abs(opt.line[best].y - g.y)) best = k;
    key.push_back(best);
  }
  key.push_back(opt.line.size() - 1);
  return key;
}

/** The run at gate gi (0-based) crossed at row k. */
model::SkiRunGate run_gate(const model::SkiResult& opt, std::size_t gi, std::size_t k,
                           const RowCrossings& rows, double t_start, const TrackCurve& curve,
                           const Polyline& fine, const Polyline& optimal) {
  const auto& c = opt.course;
  const auto& g = c.gates[gi];
  model::SkiRunGate rg;
  rg.gate = static_cast<int>(gi) + 1;
  rg.t_s = rows.t[k] - t_start;
  rg.optimal_t_s = opt.line[k].t_s;
  rg.delta_s = rg.t_s - rg.optimal_t_s;
  rg.x_m = rows.x[k];
  rg.pole_distance_m = pole_distance(g, rows.x[k]);
  rg.speed_mps = curve.speed(rows.t[k]);
  if (g.pass == model::SkiGatePass::kThrough) return rg;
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
  return rg;
}

/** The model times at each row of the run's line and of the optimal line as recorded (both
 *  empty when either line is not skiable). */
struct SplitTimes {
  std::vector<double> run, optimal;
};

/** Time lost to the line between rows a and b: the run's line minus the optimal line as
 *  recorded, both through the same pipeline; nullopt without model times. */
std::optional<double> line_loss(const SplitTimes& m, std::size_t a, std::size_t b) {
  if (m.run.empty()) return std::nullopt;
  return (m.run[b] - m.run[a]) - (m.optimal[b] - m.optimal[a]);
}

}  // namespace

namespace {

/** What one recording gives: its start and finish, its crossings of the optimal line's rows,
 *  and the model times of its line and of the optimal line recorded as it was (same band). */
struct Timing {
  Crossings cross;
  std::optional<double> start_sigma_s;
  RowCrossings rows;
  ModelLine model, optimal_model;
  SplitTimes split;
  std::vector<model::SkiRunAnchor> anchors;  ///< with official times: each beside its estimate
};

/** Aligns the track's timing to the official times: the track's clock is moved by the mean of
 *  its estimates' differences from the official times (start, finish and each split), and the
 *  run is timed from the official times on the moved clock (the start, the finish and each
 *  split gate's row). Records each anchor with the track's estimate. */
void anchor(Timing& t, const RunAnchors& a, const RunTrack& run, const TrackCurve& curve,
            const model::SkiResult& opt) {
  const std::vector<std::size_t> key = key_rows(opt);
  // (what, official on the track's time axis, the track's estimate)
  std::vector<std::tuple<std::string, double, double>> pairs{
      {"start", a.start_s - run.t0_s, t.cross.t_start},
      {"finish", a.finish_s - run.t0_s, t.cross.t_finish}};
  for (std::size_t g = 0; g < a.split_s.size() && g + 1 < key.size(); ++g)
    if (a.split_s[g])
      pairs.emplace_back("G" + std::to_string(g + 1), *a.split_s[g] - run.t0_s,
                         t.rows.t[key[g + 1]]);
  double offset = 0;
  for (const auto& [at, official, gnss] : pairs) offset += gnss - official;
  offset /= static_cast<double>(pairs.size());
  const double official_start = std::get<1>(pairs[0]);
  t.anchors.clear();
  for (const auto& [at, official, gnss] : pairs)
    t.anchors.push_back({at, official - official_start, gnss - official_start, gnss - official});
  t.cross.t_start = official_start + offset;
  t.cross.t_finish = std::get<1>(pairs[1]) + offset;
  t.start_sigma_s.reset();
  t.rows = at_rows(curve, opt, t.cross.t_start, t.cross.t_finish);
  for (std::size_t g = 0; g < a.split_s.size() && g + 1 < key.size(); ++g)
    if (a.split_s[g]) t.rows.t[key[g + 1]] = *a.split_s[g] - run.t0_s + offset;
}

Timing time_recording(const ski::Course& course, const model::SkiResult& opt, const RunTrack& run,
                      const TrackCurve& curve, double band_m, const RunAnchors* anchors) {
  Timing t;
  t.cross = start_and_finish(curve, opt.course, run.source);
  const StartEstimate start = standing_start(run, curve, t.cross, opt.course.start_y);
  t.cross.t_start = start.t_s;
  t.start_sigma_s = start.sigma_s;
  t.rows = at_rows(curve, opt, t.cross.t_start, t.cross.t_finish);
  if (anchors) anchor(t, *anchors, run, curve, opt);
  const TrackCurve optimal_curve(optimal_as_recorded(run, opt));
  const RowCrossings optimal_rows = at_rows(optimal_curve, opt, t.cross.t_start, t.cross.t_finish);
  t.model = best_line_near(course, t.rows.x, t.rows.y, band_m);
  t.optimal_model = best_line_near(course, optimal_rows.x, t.rows.y, band_m);
  if (t.model.feasible && t.optimal_model.feasible) t.split = {t.model.t_s, t.optimal_model.t_s};
  return t;
}

/** The figures of a recording that carry a standard error, in a fixed order: the run's time,
 *  line and skiing losses; each sector's; each gate's margin (gate_margin). Losses are NaN
 *  without model times. */
std::vector<double> figures(const Timing& t, const model::SkiResult& opt,
                            const std::vector<std::size_t>& key) {
  std::vector<double> f;
  auto add_span = [&](std::size_t a, std::size_t b) {
    const double time = t.rows.t[b] - t.rows.t[a];
    const std::optional<double> line = line_loss(t.split, a, b);
    f.push_back(time);
    f.push_back(line.value_or(NAN));
    f.push_back(line ? time - (opt.line[b].t_s - opt.line[a].t_s) - *line : NAN);
  };
  add_span(0, t.rows.t.size() - 1);
  for (std::size_t s = 0; s + 1 < key.size(); ++s) add_span(key[s], key[s + 1]);
  for (std::size_t gi = 0; gi < opt.course.gates.size(); ++gi)
    f.push_back(gate_margin(opt.course.gates[gi], t.rows.x[key[gi + 1]]));
  return f;
}

/** Standard errors of figures() from the track's own noise, by resampling: kReplicas
 *  recordings of the smoothed curve with fresh Gaussian noise of the fixes' estimated error
 *  (seeded, so the same run gives the same bytes), each timed as the run was. Replicas that
 *  lose a crossing are left out; empty with fewer than 2. */
std::vector<double> sigmas(const ski::Course& course, const model::SkiResult& opt,
                           const RunTrack& run, const TrackCurve& curve, double noise_m,
                           double band_m, const std::vector<std::size_t>& key,
                           const RunAnchors* anchors) {
  std::mt19937 rng(kReplicaSeed);
  std::normal_distribution<double> n01(0, 1);
  std::vector<std::vector<double>> all;
  for (int r = 0; r < kReplicas; ++r) {
    RunTrack replica = run;
    for (std::size_t i = 0; i < replica.fixes.size(); ++i) {
      replica.fixes[i].x_m = curve.x_at_fix(i) + noise_m * n01(rng);
      replica.fixes[i].y_m = curve.y_at_fix(i) + noise_m * n01(rng);
    }
    try {
      const TrackCurve rc(replica);
      all.push_back(figures(time_recording(course, opt, replica, rc, band_m, anchors), opt, key));
    } catch (const core::InputError&) {
    }
  }
  std::vector<double> out;
  if (all.size() < 2) return out;
  for (std::size_t j = 0; j < all.front().size(); ++j) {
    double sum = 0, sum2 = 0;
    for (const auto& f : all) sum += f[j];
    const double mean = sum / static_cast<double>(all.size());
    for (const auto& f : all) sum2 += (f[j] - mean) * (f[j] - mean);
    out.push_back(std::sqrt(sum2 / static_cast<double>(all.size() - 1)));
  }
  return out;
}

/** The sigma at index i, or nullopt (none estimated, or the figure has none). */
std::optional<double> sigma_at(const std::vector<double>& s, std::size_t i) {
  if (i >= s.size() || std::isnan(s[i])) return std::nullopt;
  return s[i];
}

/** The run's rows (the delta trace) and its totals. */
void put_totals(model::SkiRun& out, const model::SkiResult& opt, const Timing& t,
                const TrackCurve& curve) {
  const double t_start = t.cross.t_start;
  for (std::size_t k = 0; k < t.rows.t.size(); ++k) {
    model::SkiRunRow r;
    r.y = t.rows.y[k];
    r.x = t.rows.x[k];
    r.t_s = t.rows.t[k] - t_start;
    if (t.model.feasible) r.model_t_s = t.model.t_s[k];
    r.optimal_t_s = opt.line[k].t_s;
    r.v_mps = curve.speed(t.rows.t[k]);
    out.rows.push_back(r);
  }
  for (int i = 0;; ++i) {
    const double tt = std::min(t_start + 0.1 * i, t.cross.t_finish);
    double x, y;
    curve.at(tt, x, y);
    out.track.push_back({tt - t_start, x, y, curve.speed(tt)});
    if (tt >= t.cross.t_finish) break;
  }
  if (t.model.feasible) out.model_time_s = t.model.t_s.back();
  if (t.optimal_model.feasible) out.optimal_model_time_s = t.optimal_model.t_s.back();
  out.line_s = line_loss(t.split, 0, t.rows.t.size() - 1);
  if (out.line_s) out.execution_s = out.time_s - out.optimal_time_s - *out.line_s;
}

/** Sector s (0-based) between key rows a and b. */
model::SkiRunSector run_sector(const model::SkiResult& opt, const Timing& t, const FinePath& fine,
                               const Polyline& optimal, std::size_t s, std::size_t a, std::size_t b,
                               std::size_t sectors) {
  auto key_name = [&](std::size_t i) {
    return i == 0         ? std::string("start")
           : i == sectors ? std::string("finish")
                          : "G" + std::to_string(i);
  };
  model::SkiRunSector sec;
  sec.sector = static_cast<int>(s) + 1;
  sec.from = key_name(s);
  sec.to = key_name(s + 1);
  sec.t_s = t.rows.t[b] - t.rows.t[a];
  sec.optimal_t_s = opt.line[b].t_s - opt.line[a].t_s;
  if (t.model.feasible) sec.model_t_s = t.model.t_s[b] - t.model.t_s[a];
  if (t.optimal_model.feasible)
    sec.optimal_model_t_s = t.optimal_model.t_s[b] - t.optimal_model.t_s[a];
  sec.line_s = line_loss(t.split, a, b);
  if (sec.line_s) sec.execution_s = sec.t_s - sec.optimal_t_s - *sec.line_s;
  sec.path_length_m = fine.length_at(t.rows.t[b]) - fine.length_at(t.rows.t[a]);
  sec.optimal_path_length_m = optimal.s[b] - optimal.s[a];
  return sec;
}

}  // namespace

namespace {

/** What the run is: its names, source, fixes and sampling rate, and the optimal time. */
model::SkiRun describe_run(const RunTrack& run, const model::SkiResult& opt) {
  model::SkiRun out;
  out.name = run.name;
  out.athlete = run.athlete;
  out.source = run.source;
  out.format = run.format;
  out.simulated = run.simulated;
  out.fixes = static_cast<int>(run.fixes.size());
  out.rate_hz = median_rate(run);
  out.optimal_time_s = *opt.time_s;
  return out;
}

/** The fixes' position error and the band the run's line is re-timed in. */
void read_noise(model::SkiRun& out, const RunTrack& run, const TrackCurve& curve) {
  out.noise_m = fix_noise_m(run);
  // Below 8 Hz the smoothing window holds too few fixes to tell noise from turns: 1 m.
  out.line_band_m = out.rate_hz < 8
                        ? kSparseBandM
                        : std::clamp(2.5 * residual_noise_m(run, curve), kMinBandM, kMaxBandM);
}

/** Index of figure j of sector s (0-based) in figures(): 0 time, 1 line, 2 skiing. */
std::size_t sector_figure(std::size_t s, std::size_t j) { return 3 * (s + 1) + j; }

/** Every sector with its split and standard errors. */
void put_sectors(model::SkiRun& out, const model::SkiResult& opt, const Timing& t,
                 const FinePath& fine, const Polyline& optimal, const std::vector<std::size_t>& key,
                 const std::vector<double>& sigma) {
  for (std::size_t s = 0; s + 1 < key.size(); ++s) {
    model::SkiRunSector sec =
        run_sector(opt, t, fine, optimal, s, key[s], key[s + 1], key.size() - 1);
    sec.t_sigma_s = sigma_at(sigma, sector_figure(s, 0));
    sec.line_sigma_s = sigma_at(sigma, sector_figure(s, 1));
    sec.execution_sigma_s = sigma_at(sigma, sector_figure(s, 2));
    out.sectors.push_back(sec);
  }
}

/** Every gate: its crossing, pole distance and the noise-aware decision (gate_status). */
void put_gates(model::SkiRun& out, const model::SkiResult& opt, const Timing& t,
               const TrackCurve& curve, const FinePath& fine, const Polyline& optimal,
               const std::vector<std::size_t>& key, const std::vector<double>& sigma) {
  const auto& gates = opt.course.gates;
  for (std::size_t gi = 0; gi < gates.size(); ++gi) {
    model::SkiRunGate g =
        run_gate(opt, gi, key[gi + 1], t.rows, t.cross.t_start, curve, fine.line, optimal);
    g.pole_distance_sigma_m = sigma_at(sigma, 3 * key.size() + gi).value_or(0);
    g.status = gate_status(gates[gi], g.x_m, g.pole_distance_sigma_m);
    g.passed = g.status != "missed";
    if (g.status == "missed") out.missed_gates.push_back(g.gate);
    if (g.status == "uncertain") out.uncertain_gates.push_back(g.gate);
    out.gates.push_back(g);
  }
}

}  // namespace

model::SkiRun analyse_run(const ski::Course& course, const model::SkiResult& opt,
                          const RunTrack& run, const RunAnchors* anchors) {
  if (!opt.time_s || opt.line.size() < 2) {
    throw core::InputError(run.source,
                           "the course has no feasible optimal line to compare the run with");
  }
  model::SkiRun out = describe_run(run, opt);
  const TrackCurve curve(run);
  read_noise(out, run, curve);
  const Timing t = time_recording(course, opt, run, curve, out.line_band_m, anchors);
  out.start_sigma_s = t.start_sigma_s;
  out.anchors = t.anchors;
  if (anchors) out.timing = anchors->where;
  const FinePath fine = fine_path(curve, t.cross, opt.course, run.source);
  out.time_s = fine.span;
  out.path_length_m = fine.line.s.back();
  put_totals(out, opt, t, curve);

  const std::vector<std::size_t> key = key_rows(opt);
  const std::vector<double> sigma =
      sigmas(course, opt, run, curve, out.noise_m, out.line_band_m, key, anchors);
  out.time_sigma_s = sigma_at(sigma, 0);
  out.line_sigma_s = sigma_at(sigma, 1);
  out.execution_sigma_s = sigma_at(sigma, 2);
  Polyline optimal;
  for (const auto& n : opt.line) optimal.push(n.x, n.y);
  put_sectors(out, opt, t, fine, optimal, key, sigma);
  put_gates(out, opt, t, curve, fine, optimal, key, sigma);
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
  r.athletes = group_by_athlete(r);
  r.ideal_run.reset();
  if (r.runs.size() < 2) return;
  model::SkiIdealRun ideal;
  double sigma_sum = 0;
  bool known = true;
  const std::size_t sectors = r.runs.front().sectors.size();
  for (std::size_t s = 0; s < sectors; ++s) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < r.runs.size(); ++i)
      if (r.runs[i].sectors[s].t_s < r.runs[best].sectors[s].t_s) best = i;
    r.runs[best].sectors[s].best = true;
    ideal.sectors.push_back(
        {static_cast<int>(s) + 1, model::run_label(r.runs[best]), r.runs[best].sectors[s].t_s});
    ideal.time_s += r.runs[best].sectors[s].t_s;
    if (const auto sigma = r.runs[best].sectors[s].t_sigma_s)
      sigma_sum += *sigma;
    else
      known = false;
  }
  // The sum is only as good as its sectors' standard errors, and they add up linearly, not in
  // quadrature: neighbouring sectors of one run share a crossing (its error moves time from one
  // to the other, which cancels within a run but not across runs), and the least of several
  // noisy times leans towards the noise by up to about one standard error per sector.
  if (known) ideal.time_sigma_s = sigma_sum;
  r.ideal_run = ideal;
}

void add_runs(const ski::Course& course, model::SkiResult& result,
              const std::vector<RunInput>& inputs, const RunOptions& options) {
  result.gate_tolerance_m = kGateToleranceM;
  std::vector<RunTrack> tracks;
  for (const RunInput& in : inputs) {
    tracks.push_back(load_run(in.path, course));
    check_run_altitudes(course, tracks.back());  // a warning when the altitudes disagree
    if (!in.athlete.empty()) tracks.back().athlete = in.athlete;
  }
  auto anchors_of = [&](const RunTrack& track) -> const RunAnchors* {
    for (const TimingRow& row : options.timing)
      if (row.run == track.name) return &row.anchors;
    return nullptr;
  };
  for (const TimingRow& row : options.timing) {
    if (std::any_of(tracks.begin(), tracks.end(),
                    [&](const RunTrack& track) { return track.name == row.run; }))
      continue;
    std::string names;
    for (const RunTrack& track : tracks) names += (names.empty() ? "" : ", ") + track.name;
    throw core::InputError(row.anchors.where,
                           "no run named \"" + row.run + "\" (the runs: " + names + ")");
  }
  for (const RunTrack& track : tracks) {
    model::SkiRun run = analyse_run(course, result, track, anchors_of(track));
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

}  // namespace optiline::coach
