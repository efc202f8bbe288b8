#pragma once
/** A simulated athlete's run (for examples and tests, never for coaching a real athlete): a
 *  skier who follows a line near the optimal one with a chosen error, skis it as the model does
 *  (optionally slower, or losing time in one sector, or passing one gate on the wrong side),
 *  recorded at 1-20 Hz with Gaussian GNSS noise, seeded and deterministic. */
#include <optional>
#include <string>
#include <vector>

#include "coach/run_track.hpp"
#include "model/ski_result.hpp"
#include "ski/course.hpp"

namespace optiline::sim {

/** What the simulated athlete does and how the run is recorded. */
struct RunSimConfig {
  unsigned seed = 1;            ///< same seed, same run
  double line_error_m = 0.7;    ///< typical distance of the athlete's line from the optimal, m
  double rate_hz = 10;          ///< fixes per second, [1, 20]
  double noise_m = 0.3;         ///< GNSS noise, standard deviation per axis, m
  double execution = 0.02;      ///< fraction slower than the model skis the athlete's line
  int slow_sector = 0;          ///< 1-based sector with an extra loss (0: none)
  double slow_s = 0;            ///< that loss, s
  int miss_gate = 0;            ///< 1-based gate passed on the wrong side (0: none)
  std::optional<double> mu, k;  ///< the athlete's friction and drag (default: the course's)
  std::string athlete = "Simulated athlete";
  std::string name;                  ///< run name (default: "simulated run, seed N")
  double before_s = 2, after_s = 2;  ///< recording before the start and after the finish, s
};

/** Simulates a run on `course` near the optimal line of `optimal` (its solved result). Fix
 *  times start at 0 with the recording. Throws core::InputError for a bad config or when the
 *  athlete's line cannot be skied (the model skier stops). */
coach::RunTrack simulate_run(const ski::Course& course, const model::SkiResult& optimal,
                             const RunSimConfig& config);

/** The run as GPX 1.1 (needs the course's geo frame), its metadata saying it is simulated and
 *  how. Times count from 2026-01-31T10:00:00Z. */
std::string run_gpx(const ski::Course& course, const coach::RunTrack& run,
                    const RunSimConfig& config);

/** The run as CSV t_s,x_m,y_m in course coordinates, with a comment saying it is simulated. */
std::string run_csv(const coach::RunTrack& run, const RunSimConfig& config);

}  // namespace optiline::sim
