// Mesh construction, src/ski/README.md §Mesh.
#include "ski/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "ski/limits.hpp"
#include "ski/solve_option.hpp"

namespace optiline::ski {
namespace {

MeshRow make_row(RowKind kind, int gate, double y, double x0, double x1, int n) {
  MeshRow row;
  row.kind = kind;
  row.gate = gate;
  row.y_m = y;
  row.x_min_m = x0;
  row.x_max_m = x1;
  if (x0 == x1) n = 1;
  row.x_m.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    row.x_m[static_cast<std::size_t>(i)] =
        n == 1 ? x0 : (i == n - 1 ? x1 : x0 + (x1 - x0) * i / (n - 1));
  }
  return row;
}

}  // namespace

void check_mesh_options(int columns, int rows_between) {
  if (columns < kMinColumns || columns > kMaxColumns) {
    throw OptionError(SolveOption::kColumns, "must be in [" + std::to_string(kMinColumns) + ", " +
                                                 std::to_string(kMaxColumns) + "], got " +
                                                 std::to_string(columns));
  }
  if (rows_between < 0 || rows_between > kMaxRowsBetween)
    throw OptionError(SolveOption::kRowsBetween, "must be in [0, " +
                                                     std::to_string(kMaxRowsBetween) + "], got " +
                                                     std::to_string(rows_between));
}

Mesh build_mesh(const Course& course, int columns, int rows_between) {
  check_mesh_options(columns, rows_between);
  Mesh mesh;
  mesh.columns = columns;
  mesh.rows_between = rows_between;
  struct Key {
    RowKind kind;
    int gate;
    double y, x0, x1;
  };
  std::vector<Key> keys;
  keys.push_back({RowKind::kStart, -1, course.start_y_m, course.start_x_m, course.start_x_m});
  for (std::size_t g = 0; g < course.gates.size(); ++g) {
    const Gate& gate = course.gates[g];
    keys.push_back(
        {RowKind::kGate, static_cast<int>(g), gate.y_m, gate.line_x_min_m, gate.line_x_max_m});
  }
  keys.push_back(
      {RowKind::kFinish, -1, course.finish_y_m, course.finish_x_min_m, course.finish_x_max_m});
  const double rows =
      static_cast<double>(keys.size()) + static_cast<double>(keys.size() - 1) * rows_between;
  if (rows * columns * columns * 4.0 > kMaxBackPointerBytes) {
    throw OptionError(SolveOption::kColumns,
                      "mesh of " + std::to_string(static_cast<long long>(rows)) + " rows x " +
                          std::to_string(columns) +
                          " columns is too large to solve: its back-pointers need " +
                          std::to_string(std::llround(rows * columns * columns * 4.0 / 1e9)) +
                          " GB, over the limit of " +
                          std::to_string(std::llround(kMaxBackPointerBytes / 1e9)) + " GB");
  }
  for (std::size_t kidx = 0; kidx < keys.size(); ++kidx) {
    const Key& key = keys[kidx];
    if (kidx > 0) {
      const double ya = keys[kidx - 1].y, yb = key.y;
      for (int i = 1; i <= rows_between; ++i) {
        const double y = ya + (yb - ya) * i / (rows_between + 1);
        mesh.rows.push_back(make_row(RowKind::kBetween, -1, y, course.corridor_x_min_m,
                                     course.corridor_x_max_m, columns));
      }
    }
    mesh.rows.push_back(make_row(key.kind, key.gate, key.y, key.x0, key.x1,
                                 key.kind == RowKind::kStart ? 1 : columns));
  }
  return mesh;
}

std::vector<double> row_spacings(const Mesh& mesh) {
  std::vector<double> s;
  for (const MeshRow& r : mesh.rows)
    s.push_back(r.x_m.size() > 1 ? (r.x_max_m - r.x_min_m) / static_cast<double>(r.x_m.size() - 1)
                                 : 0.0);
  return s;
}

namespace {

void sort_unique(std::vector<double>& x) {
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
}

}  // namespace

Mesh build_band_mesh(const Mesh& base, const std::vector<double>& through_x,
                     const std::vector<double>& half_width_m, int nodes) {
  Mesh m = base;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    MeshRow& row = m.rows[r];
    if (row.x_m.size() <= 1) continue;
    const double x = through_x[r], h = half_width_m[r];
    const double lo = std::max(row.x_min_m, x - h), hi = std::min(row.x_max_m, x + h);
    std::vector<double> xs = make_row(row.kind, row.gate, row.y_m, lo, hi, nodes).x_m;
    xs.push_back(x);
    sort_unique(xs);
    row.x_m = std::move(xs);
  }
  return m;
}

Mesh merge_meshes(const Mesh& a, const Mesh& b) {
  Mesh m = b;
  for (std::size_t r = 0; r < m.rows.size(); ++r) {
    std::vector<double>& xs = m.rows[r].x_m;
    xs.insert(xs.end(), a.rows[r].x_m.begin(), a.rows[r].x_m.end());
    sort_unique(xs);
  }
  return m;
}

ColumnId find_node(const Mesh& mesh, RowId r, double x_m) {
  const auto& xs = mesh.rows[r.at()].x_m;
  const auto it = std::lower_bound(xs.begin(), xs.end(), x_m);
  return ColumnId(it != xs.end() && *it == x_m ? static_cast<int>(it - xs.begin()) : -1);
}

}  // namespace optiline::ski
