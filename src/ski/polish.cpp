// Continuous polish of a ski line with NLopt's SLSQP (D. Kraft, "A software package for
// sequential quadratic programming", DFVLR-FB 88-28, 1988, as shipped in NLopt). See polish.hpp.
//
// Variables: the x of every node whose row is an interval (start and point rows stay fixed),
// bounded by the row's interval; in the second stage also the y of every between row, bounded
// to +-0.4 of the spacing to its nominal neighbours (so rows keep their order and never meet).
// Objective: the line's time by simulate_path, with the turn factor of each node frozen to the
// smooth formula of the regime it has in the starting line (free: 1; penalised: cos^power; stopped:
// 0) and the regime kept by inequality constraints on cos(delta) with a margin, so the surrogate
// equals eq. 29 wherever the constraints hold. Gradients by central differences (the objective is a
// sum of closed-form segment times, smooth inside the constraints; the L-BFGS runs on smooth
// objectives use forward differences from the line's recorded states, half the simulations),
// chained by an adjoint sweep: a node moves only its three segments, and everything below them
// depends on the speed arriving at the third one's end, so dT/dx = d(local time)/dx + lambda *
// d(arrival speed)/dx with lambda = dT/dv from one backward pass; O(rows) segment simulations per
// gradient instead of O(rows^2) for re-simulating the rest of the line per variable. Whatever
// SLSQP returns is re-timed with the true model.
#include "ski/polish.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <memory>

namespace optiline::ski {
namespace {

/** Turn regime of a node in the starting line. */
enum class Regime { kFree, kPenalised, kStopped };

/** One inequality g(x) <= 0 at node `row`: on its cos(delta), sign * (cos - bound) <= 0 (eq.
 *  29's regimes), or on its Menger radius R, (bound / R)^2 - 1 <= 0 (the radius model's
 *  R >= bound; smooth, unlike R itself at a straight node). */
struct CosConstraint {
  int row = 0;
  double bound = 0;
  double sign = 1;      // +1: cos <= bound; -1: cos >= bound
  bool radius = false;  // the radius form
};

/** One variable: the x or the y of the node of `row`, inside [lo, hi]. */
struct Var {
  int row = 0;
  bool y = false;
  double lo = 0, hi = 0;
};

constexpr double kStep = 1e-6;  // central-difference step, m
/** Forward-difference step of the L-BFGS polishes, m (and relative, of the speed, in the
 *  adjoint): half the simulations of central differences, the objective's smooth surrogate
 *  making the O(h) error (about 1e-7 of the gradient) harmless to a relative stop of 1e-10. */
constexpr double kForwardStep = 1e-7;
constexpr int kRadiusSteps = 6;  // steps of the radius bound from an infeasible start
/** L-BFGS evaluations of the narrow start's first width (Continuation::kNarrow), of the last
 *  width alone (Continuation::kLast) and of every other L-BFGS run. */
constexpr int kContinuationEvaluations = 120;
constexpr int kFinalEvaluations = 400;
/** Relative stop on the objective of the narrowest surrogate (and of every other run) and of the
 *  wider ones, which only lead the line into the narrowest one's basin: to 1e-6 (a microsecond
 *  in a 10 s run) they cost 40% fewer evaluations and moved no embedded example's answer by
 *  1e-5 s, and random course 2200 at rows_between 8 still finds its rows_between 12 answer
 *  (MeshStudy.AnswerPolishDoesNotStopShortOnRandomCourse2200). */
constexpr double kFinalFtolRel = 1e-10;
constexpr double kGuideFtolRel = 1e-6;
/** The carve model's surrogate widths, relative to 1 / R_ski, wide to narrow. */
constexpr double kSkidSmoothings[] = {0.3, 0.1, 0.03, 0.01};
/** The widest surrogate of Continuation::kNarrow. */
constexpr double kNarrowStartSmoothing = 0.03;

struct Problem {
  const Mesh* mesh = nullptr;
  const DpOptions* options = nullptr;  // set by use(), which makes `rules` from it
  PathRules rules;                     // the constants of *options
  /** A plane course under the closed form: the line's segments are kept (segs) and a moved node
   *  re-makes only the two that touch it (path_step_plane); else every step is simulate_path's. */
  bool plane = false;
  /** The gradient by forward differences against the recorded states (the L-BFGS runs), else
   *  central ones. */
  bool forward = false;
  std::vector<Var> vars;  // the variables
  std::vector<double> x;  // full line, rows; variables written into it
  std::vector<double> y;
  std::vector<Regime> regime;  // per row (interior rows only meaningful)
  std::vector<CosConstraint> constraints;
  double infeasible_time = 0;  // objective value of a line on which the skier stops
  std::int64_t simulations = 0;
  TurnFactorFn factor;
  const TurnFactorFn* factor_ptr = nullptr;  // &factor (eq. 29) or none (the radius model)
  bool radius = false;                       // the radius model's constraints
  bool carve = false;  // the carve model: the true model is the objective, no constraints
  int max_evaluations = kFinalEvaluations;  // an L-BFGS run's limit
  double ftol_rel = kFinalFtolRel;          // its relative stop on the objective
  double min_radius_m = 0;

  void set(const double* v) {
    for (std::size_t i = 0; i < vars.size(); ++i) coord(vars[i]) = v[i];
  }
  double& coord(const Var& var) { return (var.y ? y : x)[static_cast<std::size_t>(var.row)]; }
  std::vector<PathState> states;   // states of the line last timed from row 0
  std::vector<PathState> scratch;  // local re-simulations
  std::vector<PathSegment> segs;   // plane: segment e of the line last timed (up to a stop)
  std::vector<double> lambda;      // dT/dv per row (speed_adjoint)

  /** The options the objective times with from now on. */
  void use(const DpOptions* o) {
    options = o;
    rules = PathRules::make(*o);
    plane = !o->surface && o->model == SegmentModelKind::kClosed;
  }
  /** Time of the line in x from row 0, recording the state at every row (and on a plane its
   *  segments). */
  double time() {
    states.assign(x.size(), PathState{});
    if (!plane) {
      const double t = simulate_path_from(rules, x.data(), y.data(), static_cast<int>(x.size()), 0,
                                          {}, *options, factor_ptr, states.data(), simulations);
      return std::isfinite(t) ? t : infeasible_time;
    }
    segs.resize(x.size() - 1);
    PathState st;
    for (std::size_t e = 0; e + 1 < x.size(); ++e) {
      segs[e] = path_segment(rules, x[e], y[e], x[e + 1], y[e + 1]);
      ++simulations;
      if (!path_step_plane(rules, *options, factor_ptr, static_cast<int>(e), segs[e], st))
        return infeasible_time;
      states[e + 1] = st;
    }
    return st.t_s;
  }
  /** Time of the line in x re-simulated from row `from`, whose rows above are those of the last
   *  recorded timing. */
  double time_from(int from) {
    const double t = simulate_path_from(rules, x.data(), y.data(), static_cast<int>(x.size()), from,
                                        states[static_cast<std::size_t>(from)], *options,
                                        factor_ptr, nullptr, simulations);
    return std::isfinite(t) ? t : infeasible_time;
  }
  /** The time at row `to` of the line simulated from row `from` entered in `state`, into `end`
   *  the state there; +inf when the skier stops. The segments of the line last timed are
   *  reused (on a plane) except those touching row `moved` (-1: none), whose node moved. */
  double steps(int from, int to, PathState state, int moved, PathState& end) {
    if (!plane) {
      const double t = simulate_path_from(rules, x.data(), y.data(), to + 1, from, state, *options,
                                          factor_ptr, scratch.data(), simulations);
      end = scratch[static_cast<std::size_t>(to)];
      return t;
    }
    for (int e = from; e < to; ++e) {
      const auto eu = static_cast<std::size_t>(e);
      ++simulations;
      const bool ok =
          e == moved || e + 1 == moved
              ? path_step_plane(rules, *options, factor_ptr, e,
                                path_segment(rules, x[eu], y[eu], x[eu + 1], y[eu + 1]), state)
              : path_step_plane(rules, *options, factor_ptr, e, segs[eu], state);
      if (!ok) return std::numeric_limits<double>::infinity();
    }
    end = state;
    return state.t_s;
  }
  /** Unit directions of the segments into and out of the node of row r. */
  struct Turn {
    double ux0, uy0, ux1, uy1;
  };
  Turn turn_at(std::size_t r) const {
    const double dx0 = x[r] - x[r - 1], dy0 = y[r] - y[r - 1];
    const double dx1 = x[r + 1] - x[r], dy1 = y[r + 1] - y[r];
    const double l0 = std::sqrt(dx0 * dx0 + dy0 * dy0), l1 = std::sqrt(dx1 * dx1 + dy1 * dy1);
    return {dx0 / l0, dy0 / l0, dx1 / l1, dy1 / l1};
  }
  double cos_at(int r) const {
    const Turn t = turn_at(static_cast<std::size_t>(r));
    return t.ux0 * t.ux1 + t.uy0 * t.uy1;
  }
  /** (bound / R)^2 - 1 for the Menger radius R at row r: 4 bound^2 sin^2 / |AC|^2 - 1. */
  double radius_excess(int r, double bound) const {
    const auto ru = static_cast<std::size_t>(r);
    const Turn t = turn_at(ru);
    const double sn = t.ux0 * t.uy1 - t.uy0 * t.ux1;
    const double ax = x[ru + 1] - x[ru - 1], ay = y[ru + 1] - y[ru - 1];
    return 4 * bound * bound * sn * sn / (ax * ax + ay * ay) - 1;
  }
  double constraint(const CosConstraint& k) const {
    return k.radius ? radius_excess(k.row, k.bound) : k.sign * (cos_at(k.row) - k.bound);
  }
};

/** lambda[k] = dT/dv: the derivative of the time still to go from row k with the arrival speed
 *  there (geometry fixed), by one backward sweep over the recorded `p.states`; lambda[last] = 0. */
void speed_adjoint(Problem& p) {
  const int n = static_cast<int>(p.x.size());
  const std::vector<PathState>& states = p.states;
  std::vector<double>& lambda = p.lambda;
  lambda.assign(p.x.size(), 0.0);
  for (int k = n - 2; k >= 1; --k) {
    const PathState& s = states[static_cast<std::size_t>(k)];
    const double next_lambda = lambda[static_cast<std::size_t>(k + 1)];
    if (p.forward) {
      const double dv = kForwardStep * std::max(s.v_in_mps, 1e-3);
      PathState st = s;
      st.v_in_mps = s.v_in_mps + dv;
      PathState end;
      const PathState& e = states[static_cast<std::size_t>(k + 1)];
      if (std::isfinite(p.steps(k, k + 1, st, -1, end))) {
        lambda[static_cast<std::size_t>(k)] =
            (end.t_s - e.t_s + next_lambda * (end.v_in_mps - e.v_in_mps)) / dv;
        continue;
      }
    }
    const double dv = 1e-6 * std::max(s.v_in_mps, 1e-3);
    double t[2], v[2];
    bool ok[2];
    for (int side = 0; side < 2; ++side) {
      PathState st = s;
      st.v_in_mps = s.v_in_mps + (side ? -dv : dv);
      PathState end;
      t[side] = p.steps(k, k + 1, st, -1, end);
      ok[side] = std::isfinite(t[side]) && st.v_in_mps >= 0;
      v[side] = end.v_in_mps;
    }
    const double next = next_lambda;
    double d = 0;
    if (ok[0] && ok[1]) {
      d = (t[0] - t[1] + next * (v[0] - v[1])) / (2 * dv);
    } else if (ok[0] || ok[1]) {  // one-sided next to a stop, against the recorded state
      const int side = ok[0] ? 0 : 1;
      const PathState& e = states[static_cast<std::size_t>(k + 1)];
      d = (side ? -1 : 1) * (t[side] - e.t_s + next * (v[side] - e.v_in_mps)) / dv;
    }
    lambda[static_cast<std::size_t>(k)] = d;
  }
}

/** The objective's gradient at the line last timed (p.states), `feasible` when the skier did not
 *  stop on it: the adjoint form per variable where its three segments re-simulate, else (and on
 *  an infeasible line) the rest of the line re-simulated per variable. */
void gradient(Problem& p, bool feasible, double* grad) {
  const int rows = static_cast<int>(p.x.size());
  if (feasible) speed_adjoint(p);
  for (std::size_t i = 0; i < p.vars.size(); ++i) {
    // Moving node r changes the segments r-1 -> r -> r+1, the turns at r-1, r, r+1, and below
    // row r+2 only through the speed arriving there.
    const int r = p.vars[i].row;
    const int from = std::max(r - 1, 0), to = std::min(r + 2, rows - 1);
    double& c = p.coord(p.vars[i]);
    const double keep = c;
    if (feasible && p.forward) {
      // Against the recorded state at row `to` (the unmoved line's); central differences
      // below where the moved line stops.
      const auto tu = static_cast<std::size_t>(to);
      const PathState& e = p.states[tu];
      PathState end;
      c = keep + kForwardStep;
      const double tp = p.steps(from, to, p.states[static_cast<std::size_t>(from)], r, end);
      c = keep;
      if (std::isfinite(tp)) {
        grad[i] = (tp - e.t_s + p.lambda[tu] * (end.v_in_mps - e.v_in_mps)) / kForwardStep;
        continue;
      }
    }
    if (feasible) {
      const PathState& s = p.states[static_cast<std::size_t>(from)];
      const auto tu = static_cast<std::size_t>(to);
      PathState end;
      c = keep + kStep;
      const double tp = p.steps(from, to, s, r, end);
      const double vp = end.v_in_mps;
      c = keep - kStep;
      const double tm = p.steps(from, to, s, r, end);
      const double vm = end.v_in_mps;
      c = keep;
      if (std::isfinite(tp) && std::isfinite(tm)) {
        grad[i] = (tp - tm + p.lambda[tu] * (vp - vm)) / (2 * kStep);
        continue;
      }
    }
    c = keep + kStep;
    const double fp = p.time_from(from);
    c = keep - kStep;
    const double fm = p.time_from(from);
    c = keep;
    grad[i] = (fp - fm) / (2 * kStep);
  }
}

double objective(unsigned, const double* v, double* grad, void* data) {
  auto& p = *static_cast<Problem*>(data);
  p.set(v);
  const double f = p.time();
  if (grad) gradient(p, f != p.infeasible_time, grad);
  return f;
}

void constraints(unsigned m, double* result, unsigned n, const double* v, double* grad,
                 void* data) {
  auto& p = *static_cast<Problem*>(data);
  p.set(v);
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned c = 0; c < m; ++c) {
    const CosConstraint& k = p.constraints[c];
    result[c] = p.constraint(k);
    if (!grad) continue;
    for (unsigned i = 0; i < n; ++i) {
      const int r = p.vars[i].row;
      if (r < k.row - 1 || r > k.row + 1) continue;
      double& xi = p.coord(p.vars[i]);
      const double keep = xi;
      xi = keep + kStep;
      const double cp = p.constraint(k);
      xi = keep - kStep;
      const double cm = p.constraint(k);
      xi = keep;
      grad[static_cast<std::size_t>(c) * n + i] = (cp - cm) / (2 * kStep);
    }
  }
}

struct OptDeleter {
  void operator()(nlopt_opt o) const { nlopt_destroy(o); }
};

/** One SLSQP run from the line in p.x with regime margin `margin`; returns the line it ends on. */
std::vector<double> run_slsqp(Problem& p, double margin) {
  const TurnPenalty& pen = p.options->penalty;
  p.constraints.clear();
  if (p.radius) {
    // Every node carved, a relative margin above the minimum radius.
    for (int r = 1; r + 1 < static_cast<int>(p.x.size()); ++r)
      p.constraints.push_back({r, p.min_radius_m * (1 + margin), 1, true});
  } else if (!p.options->no_elimination && !p.carve) {
    for (int r = 1; r + 1 < static_cast<int>(p.x.size()); ++r) {
      switch (p.regime[static_cast<std::size_t>(r)]) {
        case Regime::kFree:
          p.constraints.push_back({r, pen.upper + margin, -1});
          break;
        case Regime::kPenalised:
          p.constraints.push_back({r, pen.lower + margin, -1});
          p.constraints.push_back({r, pen.upper - margin, 1});
          break;
        case Regime::kStopped:
          p.constraints.push_back({r, pen.lower - margin, 1});
          break;
      }
    }
  }
  const auto n = static_cast<unsigned>(p.vars.size());
  // Without constraints (the carve model, and every no-elimination line): L-BFGS (bounds only,
  // O(n) per iteration) instead of SLSQP, whose dense least-squares subproblem costs O(n^3) per
  // iteration on many rows.
  const bool lbfgs = p.carve || p.constraints.empty();
  p.forward = lbfgs;
  std::unique_ptr<nlopt_opt_s, OptDeleter> opt(
      nlopt_create(lbfgs ? NLOPT_LD_LBFGS : NLOPT_LD_SLSQP, n));
  std::vector<double> lb(n), ub(n), v(n);
  for (unsigned i = 0; i < n; ++i) {
    lb[i] = p.vars[i].lo;
    ub[i] = p.vars[i].hi;
    v[i] = std::clamp(p.coord(p.vars[i]), lb[i], ub[i]);
  }
  nlopt_set_lower_bounds(opt.get(), lb.data());
  nlopt_set_upper_bounds(opt.get(), ub.data());
  nlopt_set_min_objective(opt.get(), objective, &p);
  if (!p.constraints.empty()) {
    const std::vector<double> tol(p.constraints.size(), 1e-12);
    nlopt_add_inequality_mconstraint(opt.get(), static_cast<unsigned>(p.constraints.size()),
                                     constraints, &p, tol.data());
  }
  nlopt_set_ftol_rel(opt.get(), p.ftol_rel);
  nlopt_set_xtol_abs1(opt.get(), 1e-9);
  nlopt_set_maxeval(opt.get(), p.radius ? 3000 : lbfgs ? p.max_evaluations : 300);
  double f = 0;
  // Any outcome (converged, a limit, a roundoff stop or a failure) leaves v at the best point
  // SLSQP reached or the start; the caller re-times it with the true model and keeps it only
  // when it is faster, so the status does not change what is reported.
  (void)nlopt_optimize(opt.get(), v.data(), &f);
  p.set(v.data());
  return p.x;
}

/** The x variable of every interval row, and with `move_rows` the y of every between row. */
std::vector<Var> make_vars(const Mesh& mesh, bool move_rows) {
  std::vector<Var> vars;
  for (int r = 0; r < mesh.row_count(); ++r) {
    const MeshRow& row = mesh.rows[static_cast<std::size_t>(r)];
    if (row.x_max_m > row.x_min_m) vars.push_back({r, false, row.x_min_m, row.x_max_m});
  }
  if (!move_rows) return vars;
  for (int r = 1; r + 1 < mesh.row_count(); ++r) {
    const auto ru = static_cast<std::size_t>(r);
    if (mesh.rows[ru].kind != RowKind::kBetween) continue;
    const double y = mesh.rows[ru].y_m;
    vars.push_back(
        {r, true, y - 0.4 * (y - mesh.rows[ru - 1].y_m), y + 0.4 * (mesh.rows[ru + 1].y_m - y)});
  }
  return vars;
}

/** One polish of one line (polish_line): the problem, the best line so far and the steps, each a
 *  named member. Holds pointers into itself (the regime factor, the options the objective
 *  reads), so it is neither copied nor moved. */
class Polisher {
 public:
  Polisher(const Mesh& mesh, const std::vector<double>& x0_m, const DpOptions& options,
           const DpSolution& start, Continuation continuation)
      : options_(options), carved_(options), smooth_(options), continuation_(continuation) {
    out_.x_m = x0_m;
    out_.line = start;
    for (const MeshRow& row : mesh.rows) out_.y_m.push_back(row.y_m);
    best_s_ = start.feasible ? start.time_s : std::numeric_limits<double>::infinity();
    // The radius model's surrogate: every node carved (a minimum radius of 0 keeps only the
    // lateral-acceleration cap, continuous in x), the minimum radius kept by the constraints.
    carved_.turn.min_radius_m = 0;
    const bool elim = !options.no_elimination;
    p_.radius = elim && options.turn.kind == TurnModelKind::kRadius;
    p_.carve = elim && options.turn.kind == TurnModelKind::kCarve;
    p_.mesh = &mesh;
    p_.use(p_.radius ? &carved_ : &options);
    p_.factor_ptr = p_.radius || p_.carve ? nullptr : &p_.factor;
    p_.min_radius_m = options.turn.min_radius_m;
    p_.x = x0_m;
    p_.y = out_.y_m;
    p_.states.resize(x0_m.size());
    p_.scratch.resize(x0_m.size());
    p_.factor = [this, power = options.penalty.power](int r, double c) {
      if (options_.no_elimination) return 1.0;
      switch (p_.regime[static_cast<std::size_t>(r)]) {
        case Regime::kFree:
          return 1.0;
        case Regime::kPenalised:
          return std::pow(std::max(c, 0.0), power);
        case Regime::kStopped:
          return 0.0;
      }
      return 1.0;
    };
  }
  Polisher(const Polisher&) = delete;
  Polisher& operator=(const Polisher&) = delete;

  /** Whether there is a line to polish; sets the objective's value for a line that stops. An
   *  infeasible start (a radius-model line moved onto closer rows, stopping at a corner on a
   *  slope it cannot restart on) is polished too under the radius model: its surrogate has no
   *  stops. */
  bool ready() {
    double t = best_s_;
    if (!std::isfinite(t)) {
      if (!p_.radius) return false;
      const DpSolution s = simulate_path(out_.x_m, p_.y, carved_);
      if (!s.feasible) return false;
      t = s.time_s;
    }
    p_.infeasible_time = 10 * t + 100;
    return true;
  }

  /** One stage from the best line so far with the variables `vars`: the carve model's
   *  continuation, else eq. 29's or the radius model's constrained runs at each of `margins`.
   *  Returns true when it improved the line. */
  bool stage(std::vector<Var> vars, std::initializer_list<double> margins) {
    p_.vars = std::move(vars);
    if (p_.vars.empty()) return false;
    const double before = best_s_;
    restart();
    if (p_.carve) {
      carve_continuation();
    } else {
      regime_attempts(margins);
    }
    return best_s_ < before;
  }

  PolishResult finish() {
    out_.simulations = p_.simulations;
    return std::move(out_);
  }

  PolishResult& result() { return out_; }

 private:
  /** The problem's line back to the best so far, each node's eq. 29 regime read from it. */
  void restart() {
    p_.x = out_.x_m;
    p_.y = out_.y_m;
    p_.regime.assign(p_.x.size(), Regime::kFree);
    const TurnPenalty& pen = options_.penalty;
    for (int r = 1; r + 1 < static_cast<int>(p_.x.size()); ++r) {
      const double c = p_.cos_at(r);
      p_.regime[static_cast<std::size_t>(r)] = c >= pen.upper  ? Regime::kFree
                                               : c > pen.lower ? Regime::kPenalised
                                                               : Regime::kStopped;
    }
  }

  /** A polished line re-timed with the true model, kept when faster than the best so far. */
  bool keep_if_faster(const std::vector<double>& x) {
    DpSolution s = simulate_path(x, p_.y, options_);
    p_.simulations += s.simulations;
    if (!(s.feasible && s.time_s < best_s_)) return false;
    best_s_ = s.time_s;
    out_.x_m = x;
    out_.y_m = p_.y;
    out_.line = std::move(s);
    out_.improved = true;
    return true;
  }

  /** The carve model's kinks (where a turn starts to skid, where the lateral limit takes over)
   *  rounded in the surrogate, narrowing (continuation); every line re-timed with the true
   *  model and kept only when faster. */
  void carve_continuation() {
    const double narrowest = kSkidSmoothings[std::size(kSkidSmoothings) - 1];
    for (double width : kSkidSmoothings) {
      if (continuation_ == Continuation::kNarrow && width > kNarrowStartSmoothing) continue;
      if (continuation_ == Continuation::kLast && width > narrowest) continue;
      smooth_.turn.skid_smoothing = width;
      p_.use(&smooth_);  // the surrogate's rule with this width
      p_.max_evaluations = continuation_ == Continuation::kLast ? kContinuationEvaluations
                           : width == narrowest || continuation_ == Continuation::kFull
                               ? kFinalEvaluations
                               : kContinuationEvaluations;
      p_.ftol_rel = width == narrowest ? kFinalFtolRel : kGuideFtolRel;
      keep_if_faster(run_slsqp(p_, 0));
    }
    p_.ftol_rel = kFinalFtolRel;
    p_.max_evaluations = kFinalEvaluations;
    p_.use(&options_);
  }

  /** Eq. 29: two starts of the same line, every node constrained free (penalised turns of the
   *  discrete line usually vanish once the nodes may move), then, unless that won, each node
   *  kept in its own regime. The radius model: one start, every node carved. Each start runs
   *  the margins in turn (a coarse one with the constraints well inside the free region, then a
   *  tiny one from there, where the line may lie on the jump and eq. 29 still gives f = 1). */
  void regime_attempts(std::initializer_list<double> margins) {
    const std::vector<double> x0 = p_.x, y0 = p_.y;
    const std::vector<Regime> own = p_.regime;
    bool improved = false;
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (p_.radius && attempt > 0) break;
      if (!p_.radius && attempt == 0) {
        p_.regime.assign(own.size(), Regime::kFree);
        if (p_.regime == own) continue;  // the same problem as the second attempt
      } else if (!p_.radius) {
        if (improved) break;  // the free line won; the own-regime start is the fallback
        p_.regime = own;
      }
      p_.x = x0;
      p_.y = y0;
      if (p_.radius) raise_radius_bound();
      for (double margin : margins) improved |= keep_if_faster(run_slsqp(p_, margin));
    }
  }

  /** The radius model from a start with nodes tighter than R_min (a line moved onto closer
   *  rows), and from a feasible one (a low first bound lets the line leave its basin): the bound
   *  rises from just below the start's tightest radius to R_min in steps, each run starting
   *  feasible, so SLSQP never starts far outside its constraints. */
  void raise_radius_bound() {
    const double r_min = options_.turn.min_radius_m;
    double tightest = 0.2 * r_min;
    for (int r = 1; r + 1 < static_cast<int>(p_.x.size()); ++r)
      tightest = std::min(tightest, 1 / std::sqrt(p_.radius_excess(r, 1) + 1));
    for (int step = 1; step < kRadiusSteps && tightest < r_min; ++step) {
      p_.min_radius_m =
          0.99 * tightest *
          std::pow(r_min / (0.99 * tightest), static_cast<double>(step) / kRadiusSteps);
      run_slsqp(p_, 0);
    }
    p_.min_radius_m = r_min;
  }

  const DpOptions& options_;
  DpOptions carved_;  ///< the radius model's surrogate (every node carved)
  DpOptions smooth_;  ///< the carve model's surrogate (kinks rounded)
  Problem p_;
  PolishResult out_;
  double best_s_ = 0;  ///< true-model time of the best line so far (out_), s
  Continuation continuation_ = Continuation::kFull;
};

}  // namespace

PolishResult polish_line(const Mesh& mesh, const std::vector<double>& x0_m,
                         const DpOptions& options, const DpSolution& start, bool move_rows,
                         Continuation continuation) {
  Polisher polisher(mesh, x0_m, options, start, continuation);
  if (!polisher.ready()) return polisher.finish();
  polisher.stage(make_vars(mesh, false), {1e-4, 1e-9});
  // From the x-polished line, which already keeps the tiny margin: one run at it (a coarse
  // margin first doubled the cost and found the same line on every example).
  if (move_rows) polisher.result().moved_rows = polisher.stage(make_vars(mesh, true), {1e-9});
  return polisher.finish();
}

double path_time_gradient(const std::vector<double>& x_m, const std::vector<double>& y_m,
                          const DpOptions& options, const TurnFactorFn* factor,
                          std::vector<double>& grad_x, std::vector<double>& grad_y, bool forward) {
  Problem p;
  p.forward = forward;
  p.use(&options);
  p.factor_ptr = factor;
  p.x = x_m;
  p.y = y_m;
  p.states.resize(x_m.size());
  p.scratch.resize(x_m.size());
  p.infeasible_time = std::numeric_limits<double>::infinity();
  for (int r = 0; r < static_cast<int>(x_m.size()); ++r) {
    p.vars.push_back({r, false, 0, 0});
    p.vars.push_back({r, true, 0, 0});
  }
  const double t = p.time();
  if (!std::isfinite(t)) return t;
  std::vector<double> g(p.vars.size());
  gradient(p, true, g.data());
  grad_x.assign(x_m.size(), 0.0);
  grad_y.assign(x_m.size(), 0.0);
  for (std::size_t i = 0; i < p.vars.size(); ++i)
    (p.vars[i].y ? grad_y : grad_x)[static_cast<std::size_t>(p.vars[i].row)] = g[i];
  return t;
}

}  // namespace optiline::ski
