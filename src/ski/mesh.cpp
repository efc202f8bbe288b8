// Mesh construction, SKI.md section 3.
#include "ski/mesh.hpp"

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

std::string_view row_kind_name(RowKind kind) {
  switch (kind) {
    case RowKind::kStart:
      return "start";
    case RowKind::kGate:
      return "gate";
    case RowKind::kBetween:
      return "between";
    case RowKind::kFinish:
      return "finish";
  }
  return "between";
}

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
                          std::to_string(columns) + " columns is too large to solve");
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

}  // namespace optiline::ski
