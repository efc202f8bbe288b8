// The carved-turn check (carving.hpp).
#include "ski/carving.hpp"

#include <cmath>
#include <limits>

namespace optiline::ski {

double menger_curvature(double ax, double ay, double bx, double by, double cx, double cy) noexcept {
  const double abx = bx - ax, aby = by - ay, bcx = cx - bx, bcy = cy - by;
  const double cross = abx * bcy - aby * bcx;  // twice the signed area of ABC
  const double ab = std::hypot(abx, aby), bc = std::hypot(bcx, bcy);
  const double ca = std::hypot(cx - ax, cy - ay);
  const double d = ab * bc * ca;
  return d > 0 ? 2 * std::fabs(cross) / d : 0.0;
}

model::SkiCarving check_carving(const Mesh& mesh, const std::vector<model::SkiNode>& line,
                                double carving_radius_m) {
  model::SkiCarving out;
  out.sidecut_radius_m = carving_radius_m / kCarveEdgeAngleCos;
  out.edge_angle_deg = kCarveEdgeAngleDeg;
  out.carving_radius_m = carving_radius_m;
  if (line.size() != mesh.rows.size() || line.size() < 3) return out;
  std::vector<double> key_y;
  for (const MeshRow& row : mesh.rows)
    if (row.kind != RowKind::kBetween) key_y.push_back(row.y_m);
  for (const MeshRow& row : mesh.rows) {
    if (row.kind != RowKind::kGate) continue;
    model::SkiGateTurn g;
    g.gate = row.gate;
    g.y_m = row.y_m;
    // The gate's reach: halfway to the neighbouring key rows.
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < key_y.size(); ++k) {
      if (key_y[k] != row.y_m) continue;
      if (k > 0) lo = 0.5 * (key_y[k - 1] + row.y_m);
      if (k + 1 < key_y.size()) hi = 0.5 * (key_y[k + 1] + row.y_m);
    }
    double kappa_max = 0;
    for (std::size_t r = 1; r + 1 < line.size(); ++r) {
      if (line[r].y < lo || line[r].y > hi) continue;
      const double kappa = menger_curvature(line[r - 1].x, line[r - 1].y, line[r].x, line[r].y,
                                            line[r + 1].x, line[r + 1].y);
      if (kappa > kappa_max) {
        kappa_max = kappa;
        g.y_m = line[r].y;
      }
    }
    if (kappa_max > 0) g.radius_m = 1 / kappa_max;
    g.carvable = !g.radius_m || *g.radius_m >= out.carving_radius_m;
    out.gates.push_back(g);
  }
  return out;
}

}  // namespace optiline::ski
