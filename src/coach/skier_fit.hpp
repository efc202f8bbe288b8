#pragma once
/** Calibration (src/coach/README.md §Athlete runs): the friction mu and drag k that make the skier
 *  model reproduce a run's measured speed along its own path, by least squares with NLopt (BOBYQA,
 *  bounded), and the optimal line for that skier. */
#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/optimizer.hpp"

namespace optiline::coach {

/** Bounds of the fit: mu in [0, kMaxFitMu], k in [0, kMaxFitK] (1/m). */
inline constexpr double kMaxFitMu = 0.5, kMaxFitK = 0.05;
/** A fit is credible when its RMS speed residual is at most this, m/s (GNSS chord speeds over
 *  1 s scatter by tenths of a m/s; a clean fit leaves under 0.15), and neither parameter is
 *  within kFitBoundEps of a bound (the least squares ran into the box, not to a minimum). */
inline constexpr double kMaxFitResidualMps = 1.0, kFitBoundEps = 1e-6;

/** Fits mu and k to `run.track` (the model skis the run's path from rest; the residual is the
 *  RMS difference of model and measured speed over the path), re-times the run's line with the
 *  fitted skier and solves the course for that skier with `solve`. A fit that is not credible
 *  (residual above kMaxFitResidualMps, a parameter at its bound, or too few points) keeps the
 *  course's mu and k, is marked `fitted` false with the reason, and is warned about on stderr
 *  naming the run; nothing is re-timed or solved. */
model::SkiRunFit fit_run_skier(const ski::Course& course, const model::SkiRun& run,
                               const ski::SolveOptions& solve);

}  // namespace optiline::coach
