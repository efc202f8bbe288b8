#pragma once
/** An athlete's run compared with the optimal line (src/coach/README.md §Athlete runs): what the
 * run analysis writes under a ski result's `runs[]` and the coaching plates read. */
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "model/json.hpp"

namespace optiline::model {

/** The run at one gate: when and where it crossed the gate line, against the optimal line. */
struct SkiRunGate {
  int gate = 0;        ///< 1-based gate number
  bool passed = true;  ///< crossed the gate line on the required side (or uncertain)
  /** "passed", "missed", or "uncertain": the pole distance is within 2 sigma of the tolerance. */
  std::string status = "passed";
  double t_s = 0;              ///< crossing time since the start crossing, s
  double optimal_t_s = 0;      ///< the optimal line's time at this gate, s
  double delta_s = 0;          ///< t_s - optimal_t_s, s (positive: behind the optimal line)
  double pole_distance_m = 0;  ///< distance from the pole on the passing side (negative: wrong
                               ///< side), m
  double pole_distance_sigma_m = 0;             ///< its standard error from the track's noise, m
  double x_m = 0;                               ///< crossing position across the slope, m
  double speed_mps = 0;                         ///< speed at the crossing, m/s
  std::optional<double> apex_offset_m;          ///< turn apex below (+) or above (-) the gate, m
  std::optional<double> apex_radius_m;          ///< turn radius at the apex, m (absent: straight)
  std::optional<double> optimal_apex_offset_m;  ///< the optimal line's apex, m below the gate
};
OPTILINE_JSON_TYPE(SkiRunGate, gate, passed, status, t_s, optimal_t_s, delta_s, pole_distance_m,
                   pole_distance_sigma_m, x_m, speed_mps, apex_offset_m, apex_radius_m,
                   optimal_apex_offset_m)

/** One sector (start to gate 1, gate to gate, last gate to finish): time lost split into line
 *  choice (model time of the run's line minus the model time of the optimal line recorded as
 *  the run was, both through the same smoothing and re-timing) and execution (the rest of the
 *  time lost, so line + execution = t_s - optimal_t_s). */
struct SkiRunSector {
  int sector = 0;                   ///< 1-based sector number
  std::string from, to;             ///< "start", "G1", ..., "finish"
  double t_s = 0;                   ///< measured sector time, s
  std::optional<double> model_t_s;  ///< the run's own line skied as the model skis it, s
  double optimal_t_s = 0;           ///< the optimal line's sector time, s
  /** The optimal line recorded as the run was (its fix times and y), re-timed the same way, s. */
  std::optional<double> optimal_model_t_s;
  std::optional<double> line_s;       ///< time lost to the line: model_t_s - optimal_model_t_s, s
  std::optional<double> execution_s;  ///< time lost to the skiing: t_s - optimal_t_s - line_s, s
  /** Standard errors of t_s, line_s and execution_s from the track's noise, s. */
  std::optional<double> t_sigma_s, line_sigma_s, execution_sigma_s;
  double path_length_m = 0;          ///< length of the run's path in the sector, m
  double optimal_path_length_m = 0;  ///< length of the optimal line in the sector, m
  bool best = false;                 ///< the fastest of the result's runs in this sector
};
OPTILINE_JSON_TYPE(SkiRunSector, sector, from, to, t_s, model_t_s, optimal_t_s, optimal_model_t_s,
                   line_s, execution_s, t_sigma_s, line_sigma_s, execution_sigma_s, path_length_m,
                   optimal_path_length_m, best)

/** The run where it crosses one row of the optimal line (the delta-time trace). */
struct SkiRunRow {
  double y = 0;                     ///< row, down the fall line, m
  double x = 0;                     ///< where the run crosses it, m
  double t_s = 0;                   ///< measured time since the start crossing, s
  std::optional<double> model_t_s;  ///< the run's line re-timed with the skier model, s
  double optimal_t_s = 0;           ///< the optimal line's time at this row, s
  double v_mps = 0;                 ///< measured speed, m/s
};
OPTILINE_JSON_TYPE(SkiRunRow, y, x, t_s, model_t_s, optimal_t_s, v_mps)

/** One point of the run's path from start to finish crossing (smoothed, resampled). */
struct SkiRunPoint {
  double t_s = 0;    ///< time since the start crossing, s
  double x = 0;      ///< m
  double y = 0;      ///< m
  double v_mps = 0;  ///< speed, m/s
};
OPTILINE_JSON_TYPE(SkiRunPoint, t_s, x, y, v_mps)

/** Friction and drag fitted to the run's measured speed (least squares), and the optimal line
 *  for that skier. */
struct SkiRunFit {
  double mu = 0;            ///< fitted Coulomb friction
  double k = 0;             ///< fitted drag over mass, 1/m
  double residual_mps = 0;  ///< RMS speed residual of the fit, m/s
  int points = 0;           ///< speed samples fitted
  std::string method;       ///< optimiser (NLopt algorithm)
  /** false: the fit is not credible (`not_credible` says why); mu and k are the course's and
   *  nothing is re-timed or solved for them. */
  bool fitted = true;
  std::string not_credible;
  std::optional<double> model_time_s;    ///< the run's line re-timed with the fitted skier, s
  std::optional<double> optimal_time_s;  ///< optimal line for the fitted skier, s
  std::vector<SkiRunPoint> line;         ///< that optimal line (its nodes)
};
OPTILINE_JSON_TYPE(SkiRunFit, mu, k, residual_mps, points, method, fitted, not_credible,
                   model_time_s, optimal_time_s, line)

/** One official time of an anchored run (--timing) beside the GNSS track's own estimate of it. */
struct SkiRunAnchor {
  std::string at;           ///< "start", "finish" or "G<n>" (a split at gate n)
  double official_s = 0;    ///< the timing system's time since its start time, s
  double gnss_s = 0;        ///< the track's own estimate, on the same clock, s
  double difference_s = 0;  ///< gnss_s - official_s, s (the GNSS clock and estimate's error)
};
OPTILINE_JSON_TYPE(SkiRunAnchor, at, official_s, gnss_s, difference_s)

/** One athlete's run against the optimal line. */
struct SkiRun {
  std::string name;        ///< run name (the file's track name, else its stem)
  std::string athlete;     ///< athlete (--athlete, else the file's, else "")
  std::string source;      ///< file it was read from
  std::string format;      ///< gpx | csv
  bool simulated = false;  ///< the file says it was made by optiline simulate-run
  int fixes = 0;           ///< fixes read
  double rate_hz = 0;      ///< median sampling rate, Hz
  int rank = 0;            ///< 1 = fastest of the result's runs
  double time_s = 0;       ///< start-line to finish-line crossing, s
  /** Standard error of a standing start fitted to the fixes, s (absent: timed at the crossing). */
  std::optional<double> start_sigma_s;
  std::optional<double> model_time_s;  ///< the run's own line re-timed with the skier model, s
  double optimal_time_s = 0;           ///< the optimal line's time, s
  /** The optimal line recorded as the run was (its fix times and y), re-timed the same way, s. */
  std::optional<double> optimal_model_time_s;
  std::optional<double> line_s;  ///< time lost to the line: model_time_s - optimal_model_time_s
  std::optional<double> execution_s;  ///< time lost to the skiing: time_s - optimal_time_s - line_s
  /** Standard errors of time_s, line_s and execution_s from the track's noise, s. */
  std::optional<double> time_sigma_s, line_sigma_s, execution_sigma_s;
  double noise_m = 0;                ///< the fixes' estimated position error per axis, m
  std::vector<int> missed_gates;     ///< 1-based gates not passed on the required side
  std::vector<int> uncertain_gates;  ///< 1-based gates the track's noise leaves undecided
  double path_length_m = 0;          ///< start to finish, m
  double line_band_m = 0;  ///< the model re-times the fastest line within this band of the run's, m
  std::vector<SkiRunGate> gates;
  std::vector<SkiRunSector> sectors;
  std::vector<SkiRunRow> rows;     ///< the run at each row of the optimal line
  std::vector<SkiRunPoint> track;  ///< the path, start to finish
  std::optional<SkiRunFit> fit;    ///< --fit-skier
  /** Where the run's official times were read ("file:line" of its --timing row; empty: the
   *  run is timed from its own track). */
  std::string timing;
  std::vector<SkiRunAnchor> anchors;  ///< the official times and the track's estimates of them
};
OPTILINE_JSON_TYPE(SkiRun, name, athlete, source, format, simulated, fixes, rate_hz, rank, time_s,
                   start_sigma_s, model_time_s, optimal_time_s, optimal_model_time_s, line_s,
                   execution_s, time_sigma_s, line_sigma_s, execution_sigma_s, noise_m,
                   missed_gates, uncertain_gates, path_length_m, line_band_m, gates, sectors, rows,
                   track, fit, timing, anchors)

/** How many standard errors a loss or a difference must exceed to count as more than noise. */
inline constexpr double kNoiseSigmas = 2;

/** Whether a figure is within noise: within kNoiseSigmas standard errors of 0 (never, without a
 *  standard error). The tables and the plates both ask this. */
inline bool within_noise(double v, const std::optional<double>& sigma) {
  return sigma && std::abs(v) <= kNoiseSigmas * *sigma;
}

/** "Athlete · run name", or whichever of the two is set: how plates and reports name a run. */
inline std::string run_label(const SkiRun& run) {
  if (!run.athlete.empty() && !run.name.empty() && run.athlete != run.name)
    return run.athlete + " · " + run.name;
  return run.athlete.empty() ? run.name : run.athlete;
}

/** A sector of the ideal run: the best run's time in it. */
struct SkiIdealSector {
  int sector = 0;   ///< 1-based
  std::string run;  ///< the run that was fastest there, as run_label names it
  double t_s = 0;   ///< its sector time, s
};
OPTILINE_JSON_TYPE(SkiIdealSector, sector, run, t_s)

/** The "ideal run": every sector at the best time any run skied in it. */
struct SkiIdealRun {
  double time_s = 0;                   ///< sum of the best sector times, s
  std::optional<double> time_sigma_s;  ///< its standard error from the tracks' noise, s
  std::vector<SkiIdealSector> sectors;
};
OPTILINE_JSON_TYPE(SkiIdealRun, time_s, time_sigma_s, sectors)

/** One athlete's runs together (a run without an athlete stands alone, under its label). */
struct SkiAthlete {
  std::string athlete;            ///< the athlete (a run without one: its label)
  std::vector<std::string> runs;  ///< the athlete's runs, as run_label names them, ranked
  std::string best_run;           ///< the fastest run without a missed gate (else the fastest)
  double best_s = 0;              ///< its time, s
  double mean_s = 0;              ///< mean time of the athlete's runs, s
  double spread_s = 0;            ///< slowest minus fastest of them, s (0 with one run)
  int missed = 0;                 ///< runs with a missed gate
};
OPTILINE_JSON_TYPE(SkiAthlete, athlete, runs, best_run, best_s, mean_s, spread_s, missed)

/** One sector of two runs head to head: run b minus run a, each split as its own run is. */
struct SkiComparedSector {
  int sector = 0;                             ///< 1-based
  std::string from, to;                       ///< "start", "G1", ..., "finish"
  double delta_s = 0;                         ///< b's sector time minus a's, s (positive: b slower)
  std::optional<double> sigma_s;              ///< its standard error from both tracks' noise, s
  std::optional<double> line_s, execution_s;  ///< b minus a of the line and skiing losses, s
  std::optional<double> line_sigma_s, execution_sigma_s;  ///< their standard errors, s
};
OPTILINE_JSON_TYPE(SkiComparedSector, sector, from, to, delta_s, sigma_s, line_s, execution_s,
                   line_sigma_s, execution_sigma_s)

/** One gate of two runs head to head. */
struct SkiComparedGate {
  int gate = 0;                       ///< 1-based
  double delta_s = 0;                 ///< b's time at the gate minus a's, s
  std::optional<double> sigma_s;      ///< its standard error (the sectors' up to the gate), s
  double dx_m = 0;                    ///< b's crossing minus a's, across the slope, m
  double pole_a_m = 0, pole_b_m = 0;  ///< each run's distance from the pole (SkiRunGate), m
};
OPTILINE_JSON_TYPE(SkiComparedGate, gate, delta_s, sigma_s, dx_m, pole_a_m, pole_b_m)

/** Two chosen runs head to head (--compare A,B): run b against run a. */
struct SkiRunComparison {
  int a = 0, b = 0;                    ///< 0-based places of the two runs in runs[]
  std::string a_label, b_label;        ///< as run_label names them
  double time_s = 0;                   ///< b's time minus a's, s
  std::optional<double> time_sigma_s;  ///< its standard error, s
  std::vector<SkiComparedSector> sectors;
  std::vector<SkiComparedGate> gates;
};
OPTILINE_JSON_TYPE(SkiRunComparison, a, b, a_label, b_label, time_s, time_sigma_s, sectors, gates)

}  // namespace optiline::model
