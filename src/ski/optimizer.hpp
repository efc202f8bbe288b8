#pragma once
/** The ski-line optimiser facade: course -> mesh -> DP (serial or OpenCL) -> model::SkiResult.
 *  The CLI, `optiline report` and `optiline demo` call only this. */
#include <optional>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "ski/course.hpp"
#include "ski/dp_opencl.hpp"

namespace optiline::ski {

/** Successive band refinement and the continuous polish after the coarse mesh (paper section
 *  4.3; src/ski/README.md §Refinement and polish). On by default; `enabled = false` and `polish =
 *  false` give the paper's single mesh. */
struct RefineOptions {
  bool enabled = true;      ///< band passes after the coarse mesh
  int max_passes = 12;      ///< band-pass limit, [0, kMaxRefinePasses]
  double tolerance = 1e-4;  ///< stop when a pass lowers the time by <= this (relative), (0, 1)
  int band_nodes = 17;      ///< nodes per row in a band pass (the incumbent's node is added)
  /** First band's half-width in the coarse mesh's node spacings; it halves every pass. */
  double initial_band_spacings = 4;
  bool polish = true;  ///< continuous polish (NLopt SLSQP) after the discrete search
  /** The polish also moves the y of rows between key rows (after the x polish; kept only when
   *  faster). Eq. 29 only: the radius model's answer does not move by it. */
  bool polish_rows = true;
  /** The finer-mesh check behind `converged` (rows and columns of about half the spacing). */
  bool check = true;
  /** Relative agreement of the check's time with the answer's for `converged`, (0, 1). */
  double check_tolerance = 2e-3;
  /** Escalations at most (carve model and no elimination): while the check disagrees, its finer
   *  mesh's answer becomes the answer and is checked one step finer, up to this many times
   *  (src/ski/README.md §Honest convergence); 0 keeps the first check's verdict. */
  int max_escalations = 2;
};

/** How to solve a course; unset optionals take the course file's values. */
struct SolveOptions {
  std::optional<int> columns;               ///< nodes per row (>= 2)
  std::optional<int> rows_between;          ///< rows between key rows (>= 0)
  bool no_elimination = false;              ///< main answer without the turn penalty
  bool exact = false;                       ///< Pareto-label exact mode
  std::optional<SegmentModelKind> model;    ///< segment model (default: the course's)
  std::optional<TurnModelKind> turn_model;  ///< turn model (default: the course's)
  std::optional<double> min_radius_m;       ///< carve, radius models: minimum radius, m (> 0)
  std::optional<double> max_lateral_g;      ///< carve, radius models: lateral limit, g (> 0)
  model::Backend backend = model::Backend::kAuto;  ///< serial | opencl | auto
  OpenClOptions opencl;
  RefineOptions refine;          ///< successive refinement and polish
  std::vector<int> convergence;  ///< column counts to solve for the convergence table
  bool progress = true;          ///< progress on stderr when it is a terminal
};

/** Solves `course`: the main line and the no-elimination line (always), each on the coarse mesh,
 *  refined in bands and polished, plus the convergence sequence (single nested meshes). backend
 * kOpenCl propagates core::DeviceError; kAuto falls back to serial with one core::warn line and
 * records the reason. Throws core::InputError for bad options. No feasible line is not an error:
 * time_s is left empty. */
model::SkiResult solve_course(const Course& course, const SolveOptions& options);

}  // namespace optiline::ski
