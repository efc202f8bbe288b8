#pragma once
/** The node mesh (src/ski/README.md §Mesh): key rows (start, gates, finish) with `rows_between`
 *  rows between consecutive key rows; consecutive rows are fully connected. */
#include <vector>

#include "core/strong_id.hpp"
#include "ski/course.hpp"

namespace optiline::ski {

/** A mesh row's index (0: the start row), and a node's index within its row: distinct types
 *  where both meet in one signature (find_node, trace_back's predecessor). */
using RowId = core::StrongId<struct RowTag>;
using ColumnId = core::StrongId<struct ColumnTag>;

/** What a mesh row is (the result's enum). */
using RowKind = model::SkiRowKind;

/** One row: all nodes share y; x ascending, evenly spaced over [x_min, x_max], ends included. */
struct MeshRow {
  RowKind kind = RowKind::kBetween;
  int gate = -1;            ///< gate index for gate rows, else -1
  double y_m = 0;           ///< m
  double x_min_m = 0;       ///< m
  double x_max_m = 0;       ///< m
  std::vector<double> x_m;  ///< node x, m, ascending (one node when x_min == x_max)
};

/** The whole mesh, rows in downhill order (row 0 is the start, the last row the finish). */
struct Mesh {
  std::vector<MeshRow> rows;
  int columns = 0;       ///< nodes per non-point row
  int rows_between = 0;  ///< rows between consecutive key rows
  /** Number of nodes in row r. */
  int size(int r) const { return static_cast<int>(rows[static_cast<std::size_t>(r)].x_m.size()); }
  /** Number of rows (the paper's R). */
  int row_count() const { return static_cast<int>(rows.size()); }
};

/** Throws OptionError unless columns is in [kMinColumns, kMaxColumns] and rows_between in
 *  [0, kMaxRowsBetween] (limits.hpp). */
void check_mesh_options(int columns, int rows_between);

/** Builds the mesh for `course` with `columns` (>= 2) and `rows_between` (>= 0); throws
 *  core::InputError for values out of range. Node i of a row of n nodes over [x0, x1] is at
 *  x0 + (x1 - x0) * i / (n - 1), and the last node is exactly x1. */
Mesh build_mesh(const Course& course, int columns, int rows_between);

/** Node spacing of each row of `mesh` (row width / (nodes - 1); 0 for one-node rows), m. */
std::vector<double> row_spacings(const Mesh& mesh);

/** The band mesh of successive refinement (paper section 4.3): every row of `base` with more
 *  than one node re-meshed with `nodes` nodes evenly over [x - h, x + h] clipped to the row's
 *  interval, where x = through_x[r] and h = half_width_m[r], plus x itself, so that the line
 *  through `through_x` is a line of the new mesh (nested: its time can only fall). Rows keep
 *  kind, y and interval [x_min, x_max]. */
Mesh build_band_mesh(const Mesh& base, const std::vector<double>& through_x,
                     const std::vector<double>& half_width_m, int nodes);

/** Row by row union of the nodes of `a` and `b` (same rows), ascending and without repeats: a
 *  mesh that contains both, so a table over such meshes is nested. */
Mesh merge_meshes(const Mesh& a, const Mesh& b);

/** The node at x in row r of `mesh`, or ColumnId(-1) when no node is exactly there. */
ColumnId find_node(const Mesh& mesh, RowId r, double x_m);

}  // namespace optiline::ski
