// Skier calibration by least squares (NLopt, Debian libnlopt-dev). The model skis the run's
// own path (its track points as a one-node-per-point line, timed exactly as the DP times lines)
// from rest; the objective is the sum of squared differences between the model's arrival speed
// and the measured speed at every point. BOBYQA (Powell's bounded quadratic-model method) needs
// no gradients, which the closed-form segment model does not provide.
#include "coach/skier_fit.hpp"

#include <nlopt.h>

#include <cmath>
#include <vector>

#include "coach/run_analysis.hpp"
#include "core/log.hpp"
#include "core/text.hpp"

namespace optiline::coach {
namespace {

struct FitProblem {
  ski::Course course;
  std::vector<double> x, y, v;
};

double objective(unsigned n, const double* p, double* grad, void* data) {
  (void)n;
  (void)grad;
  auto* fp = static_cast<FitProblem*>(data);
  fp->course.skier.mu = p[0];
  fp->course.skier.k_per_m = p[1];
  std::vector<double> v_in;
  const auto t = time_line(fp->course, fp->x, fp->y, &v_in);
  if (t.empty()) return 1e12;  // the model skier stops on this path: far worse than any fit
  double sum = 0;
  for (std::size_t i = 1; i < fp->v.size(); ++i) sum += (v_in[i] - fp->v[i]) * (v_in[i] - fp->v[i]);
  return sum;
}

/** Why a fit is not credible, or "" (skier_fit.hpp). */
std::string why_not_credible(const model::SkiRunFit& fit, std::size_t points) {
  if (points < 3) return "only " + std::to_string(points) + " points along the path";
  if (!(fit.residual_mps <= kMaxFitResidualMps)) {
    return "residual " + core::format_fixed(fit.residual_mps, 2) + " m/s above " +
           core::format_fixed(kMaxFitResidualMps, 2) + " m/s";
  }
  auto at_bound = [](double v, double hi) { return v <= kFitBoundEps || v >= hi - kFitBoundEps; };
  if (at_bound(fit.mu, kMaxFitMu))
    return "mu " + core::format_fixed(fit.mu, 4) + " at a bound of [0, 0.5]";
  if (at_bound(fit.k, kMaxFitK))
    return "k " + core::format_fixed(fit.k, 5) + " 1/m at a bound of [0, 0.05]";
  return "";
}

}  // namespace

model::SkiRunFit fit_run_skier(const ski::Course& course, const model::SkiRun& run,
                               const ski::SolveOptions& solve) {
  FitProblem fp;
  fp.course = course;
  // Speed along the path only: a track's noise makes every point a small turn, which eq. 29
  // would charge; friction and drag are what is fitted.
  fp.course.penalty.upper = -1;
  fp.course.penalty.lower = -1;
  // Points at least 0.5 m apart: the path, not the sampling, sets the segments.
  for (const auto& p : run.track) {
    if (!fp.x.empty() && std::hypot(p.x - fp.x.back(), p.y - fp.y.back()) < 0.5) continue;
    if (!fp.y.empty() && !(p.y > fp.y.back())) continue;  // rows must run downhill
    fp.x.push_back(p.x);
    fp.y.push_back(p.y);
    fp.v.push_back(p.v_mps);
  }
  model::SkiRunFit fit;
  fit.method = "NLopt LN_BOBYQA";
  fit.points = static_cast<int>(fp.v.size());
  double p[2] = {std::min(course.skier.mu, kMaxFitMu), std::min(course.skier.k_per_m, kMaxFitK)};
  if (fp.v.size() >= 3) {
    nlopt_opt o = nlopt_create(NLOPT_LN_BOBYQA, 2);
    const double lo[2] = {0, 0}, hi[2] = {kMaxFitMu, kMaxFitK};
    nlopt_set_lower_bounds(o, lo);
    nlopt_set_upper_bounds(o, hi);
    nlopt_set_min_objective(o, objective, &fp);
    nlopt_set_xtol_abs1(o, 1e-7);
    nlopt_set_maxeval(o, 4000);
    const double step[2] = {0.02, 0.001};
    nlopt_set_initial_step(o, step);
    double best = 0;
    nlopt_optimize(o, p, &best);  // a failure code leaves the best point found in p
    nlopt_destroy(o);
  }
  fit.mu = p[0];
  fit.k = p[1];
  const double sum = objective(2, p, nullptr, &fp);
  fit.residual_mps = fp.v.size() > 1 ? std::sqrt(sum / static_cast<double>(fp.v.size() - 1)) : 0;
  fit.not_credible = why_not_credible(fit, fp.v.size());
  if (!fit.not_credible.empty()) {
    fit.fitted = false;
    fit.mu = course.skier.mu;
    fit.k = course.skier.k_per_m;
    core::warn(run.source + ": --fit-skier: the fit is not credible (" + fit.not_credible +
               "); the course's mu and k are kept");
    return fit;
  }
  ski::Course fitted = course;
  fitted.skier.mu = fit.mu;
  fitted.skier.k_per_m = fit.k;
  std::vector<double> rx, ry;
  for (const auto& r : run.rows) {
    rx.push_back(r.x);
    ry.push_back(r.y);
  }
  const auto t = time_line(fitted, rx, ry, nullptr);
  if (!t.empty()) fit.model_time_s = t.back();
  ski::SolveOptions so = solve;
  so.progress = false;
  so.convergence.clear();
  const model::SkiResult res = ski::solve_course(fitted, so);
  fit.optimal_time_s = res.time_s;
  for (const auto& n : res.line) fit.line.push_back({n.t_s, n.x, n.y, n.v_mps});
  return fit;
}

}  // namespace optiline::coach
