#pragma once
/** The ski engine's result (src/ski/README.md §Result): what the engine writes and the renderer
 *  reads. */
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/backend_info.hpp"
#include "model/json.hpp"
#include "model/ski_kinds.hpp"
#include "model/ski_run.hpp"

namespace optiline::model {

/** One node of a line on the slope plane: position (m), elapsed time (s), speed (m/s). */
struct SkiNode {
  double x = 0;         ///< across the slope, m (positive to the skier's right facing downhill)
  double y = 0;         ///< down the fall line, m
  double t_s = 0;       ///< elapsed time at the node, s
  double v_mps = 0;     ///< speed at the node (after the turn penalty when leaving it), m/s
  int row = 0;          ///< mesh row index
  int column = 0;       ///< node index within the row
  double v_in_mps = 0;  ///< speed arriving at the node, before the turn penalty, m/s
};
OPTILINE_JSON_TYPE(SkiNode, x, y, t_s, v_mps, row, column, v_in_mps)

/** Elapsed time and speed when the line crosses a gate row. */
struct SkiSplit {
  int gate = 0;      ///< 0-based gate index
  double t_s = 0;    ///< elapsed time, s
  double v_mps = 0;  ///< speed, m/s
};
OPTILINE_JSON_TYPE(SkiSplit, gate, t_s, v_mps)

/** A complete line from start to finish. `time_s` is absent when no feasible line exists. */
struct SkiLine {
  std::optional<double> time_s;  ///< total time, s
  std::vector<SkiNode> line;
  std::vector<SkiSplit> splits;
};
OPTILINE_JSON_TYPE(SkiLine, time_s, line, splits)

/** A gate as the course defines it, with the gate line the mesh spans. */
struct SkiGate {
  double x = 0, y = 0;                     ///< turning pole, m
  SkiGatePass pass = SkiGatePass::kRight;  ///< left | right | through
  double line_x_min = 0;                   ///< gate line extent across the slope, m
  double line_x_max = 0;
};
OPTILINE_JSON_TYPE(SkiGate, x, y, pass, line_x_min, line_x_max)

/** Where the course lies on the earth (src/ski/README.md §On the earth): the start's position and
 *  the fall line's bearing; for surveyed courses also the fit's residuals. */
struct SkiGeoFrame {
  double lat = 0, lon = 0;  ///< the course origin (start), degrees WGS84
  double alt_m = 0;         ///< its altitude, m (0 when not surveyed)
  double bearing_deg = 0;   ///< fall line, clockwise from north, degrees (+x: bearing + 90)
  bool fitted = false;      ///< frame and slope fitted to surveyed gate positions
  int points = 0;           ///< surveyed points used by the fit
  std::optional<double> residual_rms_m;  ///< RMS of the altitude residuals of the plane fit, m
  std::vector<double> residuals_m;       ///< per surveyed point (start, gates, finish), m
};
OPTILINE_JSON_TYPE(SkiGeoFrame, lat, lon, alt_m, bearing_deg, fitted, points, residual_rms_m,
                   residuals_m)

/** The course and skier parameters, echoed so a result is self-describing. */
struct SkiCourseEcho {
  std::string name;
  std::string source;  ///< file the course came from (or "embedded:NAME")
  double slope_deg = 0;
  double corridor_x_min = 0, corridor_x_max = 0;  ///< m
  double start_x = 0, start_y = 0;                ///< m
  std::vector<SkiGate> gates;
  double finish_x_min = 0, finish_x_max = 0, finish_y = 0;  ///< m
  double mu = 0;                                            ///< Coulomb friction coefficient
  double k = 0;                                             ///< drag over mass, 1/m
  double g = 9.81;                                          ///< gravity, m/s^2
  double carry = 1;  ///< speed factor kept across a node (paper eq. 27)
  double penalty_upper = 0.98, penalty_lower = 0.5, penalty_power = 4;  ///< paper eq. 29
  double clearance = 0;            ///< m between pole and the first gate-line node
  std::optional<SkiGeoFrame> geo;  ///< where the course lies on the earth (absent: not placed)
  SkiTurnModel turn_model = SkiTurnModel::kPenalty;  ///< penalty (eq. 29) | radius | carve
  double min_radius_m = 0;                           ///< radius model: smallest carved radius, m
  double max_lateral_g = 0;   ///< radius model: lateral acceleration limit, g (0: none)
  double skid_lateral_g = 0;  ///< radius model: what a tighter turn holds, g (0: the skier stops)
  double skid_mu = 0;         ///< carve model: braking over lateral force of a skid
};
OPTILINE_JSON_TYPE(SkiCourseEcho, name, source, slope_deg, corridor_x_min, corridor_x_max, start_x,
                   start_y, gates, finish_x_min, finish_x_max, finish_y, mu, k, g, carry,
                   penalty_upper, penalty_lower, penalty_power, clearance, geo, turn_model,
                   min_radius_m, max_lateral_g, skid_lateral_g, skid_mu)

/** One mesh row: `nodes` points evenly spaced over [x_min, x_max] at `y` (ends included). */
struct SkiMeshRow {
  SkiRowKind kind = SkiRowKind::kBetween;  ///< start | gate | between | finish
  int gate = -1;                           ///< gate index for gate rows
  double y = 0;                            ///< m
  double x_min = 0, x_max = 0;             ///< m
  int nodes = 0;
};
OPTILINE_JSON_TYPE(SkiMeshRow, kind, gate, y, x_min, x_max, nodes)

/** The mesh that was solved. */
struct SkiMesh {
  int rows = 0;
  int columns = 0;
  int rows_between = 0;
  std::vector<SkiMeshRow> row_list;
};
OPTILINE_JSON_TYPE(SkiMesh, rows, columns, rows_between, row_list)

/** Solver parameters as run. */
struct SkiParameters {
  SkiSegmentModel model = SkiSegmentModel::kClosed;  ///< segment model: closed | numeric
  bool exact = false;                                ///< Pareto-label exact mode
  bool no_elimination = false;  ///< the main answer was solved with f = 1 (no turn penalty)
};
OPTILINE_JSON_TYPE(SkiParameters, model, exact, no_elimination)

/** One solve in a mesh-refinement sequence (the paper's Table 1). */
struct SkiConvergencePoint {
  int columns = 0;
  std::optional<double> time_s;                 ///< feasible line, s
  std::optional<double> no_elimination_time_s;  ///< brachistochrone line, s
  double compute_ms = 0;
  std::int64_t simulations = 0;
};
OPTILINE_JSON_TYPE(SkiConvergencePoint, columns, time_s, no_elimination_time_s, compute_ms,
                   simulations)

/** One step of the solve: the coarse mesh, a band-refinement pass or the continuous polish. */
struct SkiPass {
  SkiPassKind kind = SkiPassKind::kCoarse;      ///< coarse | band | polish | rows
  int nodes_per_row = 0;                        ///< most nodes in a row (0 for the polish)
  double band_half_width_m = 0;                 ///< band pass: a corridor row's band, +- m
  std::optional<double> time_s;                 ///< main line after this step, s
  std::optional<double> no_elimination_time_s;  ///< no-elimination line after this step, s
  std::int64_t simulations = 0;                 ///< segment simulations of this step (both lines)
  double compute_ms = 0;                        ///< wall time of this step, ms
  /** The DP's own line on this pass's mesh was slower than the previous line (the min-T-per-edge
   *  rule is a heuristic), so the previous line, which is also on this mesh, was kept. */
  bool kept_previous = false;
  /** Polish: the main line kept moved the y of some rows between key rows (off the mesh's
   *  rows, each within 0.4 of the spacing to its neighbours). */
  bool moved_rows = false;
  /** Rows pass: the line before it, the same polyline re-sampled onto this pass's rows, timed
   *  there with the same model, s; the pass's line (time_s) is never slower. */
  std::optional<double> carried_time_s;
};
OPTILINE_JSON_TYPE(SkiPass, kind, nodes_per_row, band_half_width_m, time_s, no_elimination_time_s,
                   simulations, compute_ms, kept_previous, moved_rows, carried_time_s)

/** The finer-mesh check behind `converged` (src/ski/README.md §Honest convergence): the answer
 *  re-solved on rows and columns of about half the spacing (the answer's line carried onto the
 *  finer rows, band passes and the polish there) and the two times compared. */
struct SkiConvergenceCheck {
  int rows_between = 0;               ///< the answer's mesh: rows between key rows
  int columns = 0;                    ///< the answer's mesh: nodes per row
  int fine_rows_between = 0;          ///< the check's mesh
  int fine_columns = 0;               ///< the check's mesh
  std::optional<double> time_s;       ///< the answer, s
  std::optional<double> fine_time_s;  ///< the check's answer, s
  /** The answer's line re-sampled onto the check's rows (the same polyline) and timed there, s;
   *  the check's answer is never slower. */
  std::optional<double> carried_time_s;
  /** |time_s - fine_time_s|, s: the estimated discretisation error of the answer. */
  std::optional<double> error_estimate_s;
  double tolerance = 0;   ///< relative agreement asked for
  double compute_ms = 0;  ///< wall time of the check, ms
};
OPTILINE_JSON_TYPE(SkiConvergenceCheck, rows_between, columns, fine_rows_between, fine_columns,
                   time_s, fine_time_s, carried_time_s, error_estimate_s, tolerance, compute_ms)

/** How converged the answer is: successive band refinement and the polish (src/ski/README.md
 *  §Refinement and polish). */
struct SkiRefinement {
  bool enabled = false;      ///< band refinement ran after the coarse mesh
  bool polish = false;       ///< the continuous polish ran after the discrete search
  bool polish_rows = false;  ///< the polish may move the y of rows between key rows
  int max_passes = 0;        ///< band-pass limit
  double tolerance = 0;      ///< relative time change of a band pass at which refinement stops
  /** Rows between key rows of the discrete search (coarse and band passes): the mesh's, or fewer
   *  for the radius model, whose line then goes onto the mesh's rows (pass "rows") and is
   *  polished there. */
  int search_rows_between = 0;
  /** Rows between key rows of the answer's mesh: the course's, or for the carve model finer
   *  rows nested in them (at most 2 m apart) onto which the search's line is carried (pass
   *  "rows") and polished. */
  int answer_rows_between = 0;
  /** The answer is converged: the band passes met `tolerance`, the finer-mesh `check` agreed
   *  within its tolerance, the line does not stop and is not more than 1% above its own search
   *  pass. Otherwise `not_converged` says why. */
  bool converged = false;
  std::string not_converged;                 ///< why the answer is not converged (empty when it is)
  std::optional<SkiConvergenceCheck> check;  ///< the finer-mesh check (absent: not run)
  /** The checks that disagreed before `check`, in order: after each, its finer mesh's answer
   *  became the answer and was checked one step finer (the escalation of
   *  src/ski/README.md §Honest convergence). Absent (and not written, so such a result keeps its
   *  bytes) when the first check's verdict stands. */
  std::optional<std::vector<SkiConvergenceCheck>> escalations;
  /** Estimated further fall of the discrete search's time had the band passes gone on (the
   *  geometric tail of the last two passes' changes), s; absent when fewer than two band passes
   *  ran. The polish may lower the time further; time_s is always a re-simulated line. */
  std::optional<double> error_estimate_s;
  std::vector<SkiPass> passes;  ///< coarse, band passes, polish, in order
};
OPTILINE_JSON_TYPE_OMITTING(SkiRefinement, escalations, enabled, polish, polish_rows, max_passes,
                            tolerance, search_rows_between, answer_rows_between, converged,
                            not_converged, check, error_estimate_s, passes)

/** The carved-turn check at one gate (src/ski/README.md §Carved-turn check): the line's tightest
 *  discrete (Menger) radius around the gate against the ski's carving radius. */
struct SkiGateTurn {
  int gate = 0;                    ///< 0-based gate index
  std::optional<double> radius_m;  ///< tightest node radius near the gate, m (absent: straight)
  double y_m = 0;                  ///< down the fall line where that radius occurs, m
  bool carvable = true;            ///< radius_m >= the carving radius (or straight)
  /** Carve model: speed the skid costs around the gate, m/s (absent: the model carved it;
   *  then carvable). */
  std::optional<double> skid_loss_mps;
  /** Carve model: the radius the ski carves at the speed of the tightest node, m (the larger
   *  of the ski's and v^2 / a_lat). */
  std::optional<double> carve_limit_m;
};
OPTILINE_JSON_TYPE(SkiGateTurn, gate, radius_m, y_m, carvable, skid_loss_mps, carve_limit_m)

/** The carved-turn check of the final line. */
struct SkiCarving {
  double sidecut_radius_m =
      0;                      ///< sidecut radius that carves carving_radius_m at edge_angle_deg, m
  double edge_angle_deg = 0;  ///< largest edge angle assumed, degrees
  double carving_radius_m = 0;  ///< sidecut * cos(edge angle), m: tighter turns skid
  std::vector<SkiGateTurn> gates;
};
OPTILINE_JSON_TYPE(SkiCarving, sidecut_radius_m, edge_angle_deg, carving_radius_m, gates)

/** Most nodes a side of the terrain grid the result carries (SkiTerrainGrid). */
constexpr int kSkiTerrainGridMaxNodes = 200;

/** The ground of a terrain course as the plates draw it (src/ski/README.md §Terrain,
 * render/README.md §Terrain): heights on a regular grid over the corridor from the start to the
 * finish, in the course frame (x across, y down the fall line, horizontal metres), decimated from
 * the solver's sampling to square cells with at most kSkiTerrainGridMaxNodes nodes a side; enough
 * for relief, contours and profiles, not for re-solving. Absent on a plane course. */
struct SkiTerrainGrid {
  double x0_m = 0, y0_m = 0;  ///< the first node (corridor x_min, start y), m
  double dx_m = 0, dy_m = 0;  ///< node spacing across and down the fall line, m
  int cols = 0, rows = 0;     ///< nodes across (x) and down (y)
  double base_m = 0;          ///< the start's height in the raster's vertical datum, m
  std::vector<double> z_m;    ///< heights above the start's, m (to the cm), row-major: y rows
};
OPTILINE_JSON_TYPE(SkiTerrainGrid, x0_m, y0_m, dx_m, dy_m, cols, rows, base_m, z_m)

/** The whole ski result, format "optiline-ski-result/1". */
struct SkiResult {
  std::string format = "optiline-ski-result/1";
  std::string version;  ///< optiline version that wrote it
  SkiCourseEcho course;
  SkiParameters parameters;
  SkiMesh mesh;
  BackendInfo backend;
  std::optional<double> time_s;  ///< best feasible time, s (absent: no feasible line)
  std::vector<SkiNode> line;
  std::vector<SkiSplit> splits;
  SkiLine no_elimination;                        ///< always computed alongside
  std::int64_t simulations = 0;                  ///< segment simulations run (both solves)
  double compute_ms = 0;                         ///< wall time of the solves, ms
  std::vector<SkiConvergencePoint> convergence;  ///< optional refinement sequence
  std::optional<double> heuristic_time_s;        ///< exact mode: the min-T-per-edge DP's time, s
  std::int64_t labels = 0;                       ///< exact mode: Pareto labels kept (main solve)
  SkiRefinement refinement;                      ///< passes and convergence of the answer
  SkiCarving carving;                            ///< carved-turn check of the final line
  std::vector<SkiRun> runs;                      ///< athletes' runs against the line
  std::optional<SkiIdealRun> ideal_run;          ///< best sectors of the runs, when several
  double gate_tolerance_m = 0;                   ///< runs: how far inside a pole still passes, m
  std::vector<SkiAthlete> athletes;              ///< runs grouped per athlete, fastest first
  std::optional<SkiRunComparison> comparison;    ///< two chosen runs head to head (--compare)
  /** The ground under a terrain course, for the plates; absent (not written) on a plane. */
  std::optional<SkiTerrainGrid> terrain;
};
OPTILINE_JSON_TYPE_OMITTING(SkiResult, terrain, format, version, course, parameters, mesh, backend,
                            time_s, line, splits, no_elimination, simulations, compute_ms,
                            convergence, heuristic_time_s, labels, refinement, carving, runs,
                            ideal_run, gate_tolerance_m, athletes, comparison)

}  // namespace optiline::model
