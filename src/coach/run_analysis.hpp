#pragma once
/** An athlete's run against the optimal line (src/coach/README.md §Athlete runs): start and finish
 *  crossings, gate crossings and missed gates, splits and speed, the run's own line re-timed with
 *  the course's skier model (so time lost splits into line choice and execution), apex position and
 *  turn radius, path length; several runs ranked, with the best sectors and the ideal run.
 *
 *  How a track is read: fixes are smoothed by a local quadratic least-squares fit
 *  (Savitzky-Golay) over +-kSmoothHalfS (shrinking at the ends, so the first and last fixes stay
 *  as recorded; unbiased for constant acceleration), then joined by a
 *  cubic Hermite curve in time. A crossing of a line y = Y is the first time after the previous
 *  one at which that curve reaches Y going downhill (bisection). Speed is the chord speed over
 *  +-0.5 s. A gate is passed when its crossing lies on the passing side of the pole, or less
 *  than kGateToleranceM inside it (the antenna is on the body, which leans into the turn, and
 *  GNSS error is of that order), and within the gate line's extent. The run's line re-timed
 *  with the model is the fastest line within a band of 2.5 times the track's residual noise
 *  (kMinBandM to kMaxBandM) around where the run crossed each row of the optimal line. */
#include <string>
#include <vector>

#include "coach/run_timing.hpp"
#include "coach/run_track.hpp"
#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

namespace optiline::coach {

/** Half-width of the smoothing window, s. */
inline constexpr double kSmoothHalfS = 0.25;
/** How far inside the pole a crossing still passes the gate, m. */
inline constexpr double kGateToleranceM = 0.5;

/** Whether a crossing of gate g's row at x passes it: its distance from the pole on the passing
 *  side is not below -kGateToleranceM (a crossing exactly kGateToleranceM inside passes), and it
 *  is within the gate line's extent plus kGateToleranceM. Through gates: within
 *  kGateToleranceM of x. */
bool gate_passed(const model::SkiGate& g, double x_m);

/** How far a crossing at x is from failing gate g, m: the smaller of its distances to the
 *  limits gate_passed applies (positive: passed; 0: at a limit). */
double gate_margin(const model::SkiGate& g, double x_m);

/** Noise-aware gate decision: how many standard errors of the crossing the margin must clear. */
inline constexpr double kGateSigmas = 2.0;

/** "passed" when gate_margin clears 0 by kGateSigmas sigma_m, "missed" when it falls short of
 *  it by that much, else "uncertain" (the track cannot tell). sigma_m 0: gate_passed. */
std::string gate_status(const model::SkiGate& g, double x_m, double sigma_m);

/** Compares one run with the optimal line of `optimal` (a solved result of `course`). With
 *  `anchors` (official times), the run is timed from them: the track's clock is moved by the
 *  mean difference of its own estimates from them, and each estimate is reported beside its
 *  official time (SkiRun::anchors). Throws core::InputError naming the run file when the track
 *  never reaches the course, never crosses the start or finish line, or runs outside the
 *  corridor. */
model::SkiRun analyse_run(const ski::Course& course, const model::SkiResult& optimal,
                          const RunTrack& run, const RunAnchors* anchors = nullptr);

/** A line timed with the skier model: its x per row, times and speeds. */
struct ModelLine {
  bool feasible = false;  ///< false: the model skier stops
  std::vector<double> x_m, t_s, v_in_mps, v_out_mps;
};

/** Nodes per row of the band searched by best_line_near. */
inline constexpr int kBandNodes = 9;
/** Smallest and largest band around a run's line, m. */
inline constexpr double kMinBandM = 0.0, kMaxBandM = 2.0;
/** The band for tracks sampled below 8 Hz, m. */
inline constexpr double kSparseBandM = 1.0;

/** The fastest line the model finds within +-band_m of a given line (one point per row, rows
 *  ascending in y; the first point fixed): the DP on a band of kBandNodes nodes per row (plus
 *  the line's own point), kept to the gate line on a gate's row, the finish line and the
 *  corridor as the optimiser's mesh is (a point up to kGateToleranceM outside is moved onto
 *  it; one farther out, a missed gate, keeps its band). A track cannot show turns finer than
 *  its noise, and eq. 29 charges per node, so the run's own line is timed as the best line the
 *  track cannot tell from it. band_m = 0 times the line itself, as given. */
ModelLine best_line_near(const ski::Course& course, const std::vector<double>& x_m,
                         const std::vector<double>& y_m, double band_m);

/** Times a line given by one point per row (x, y ascending in y) from rest with the course's
 *  skier model and turn penalty, exactly as the DP times its lines (dp.hpp simulate_line).
 *  Returns the time at each point, or an empty vector if the skier stops. */
std::vector<double> time_line(const ski::Course& course, const std::vector<double>& x_m,
                              const std::vector<double>& y_m, std::vector<double>* v_in_mps);

/** Ranks the runs of `result` (rank 1: fastest), marks each sector's fastest run and, with two
 *  or more runs, builds the ideal run from the best sectors. */
void compare_runs(model::SkiResult& result);

/** One run to add: the file and the athlete's name (empty: the file's). */
struct RunInput {
  std::string path;
  std::string athlete;
};

/** What to do with the runs. */
struct RunOptions {
  bool fit_skier = false;   ///< fit mu and k per run and solve the optimal line for that skier
  ski::SolveOptions solve;  ///< how to solve the fitted skier's optimal line
  std::vector<TimingRow> timing;  ///< official times (--timing), matched to runs by name
};

/** Reads, analyses and compares `inputs`, storing them in `result.runs`; a run whose name (the
 *  file's track name, else its stem) has a timing row is timed from it. Throws
 *  core::InputError at a timing row's "file:line" when it names no run. */
void add_runs(const ski::Course& course, model::SkiResult& result,
              const std::vector<RunInput>& inputs, const RunOptions& options);

}  // namespace optiline::coach
