// The carved-turn check (carving.hpp).
#include "ski/carving.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "ski/surface.hpp"

namespace optiline::ski {

double menger_curvature(double ax, double ay, double bx, double by, double cx, double cy) noexcept {
  const double abx = bx - ax, aby = by - ay, bcx = cx - bx, bcy = cy - by;
  const double cross = abx * bcy - aby * bcx;  // twice the signed area of ABC
  const double ab = std::hypot(abx, aby), bc = std::hypot(bcx, bcy);
  const double ca = std::hypot(cx - ax, cy - ay);
  const double d = ab * bc * ca;
  return d > 0 ? 2 * std::fabs(cross) / d : 0.0;
}

namespace {

/** Speed a gate's skids must cost to read as a skid, m/s (1 cm/s). */
constexpr double kNegligibleSkidMps = 0.01;

/** The rows of `mesh` nearer gate row `row` than any other key row: [lo, hi] in y. */
std::pair<double, double> gate_reach(const Mesh& mesh, const MeshRow& row) {
  std::vector<double> key_y;
  for (const MeshRow& r : mesh.rows)
    if (r.kind != RowKind::kBetween) key_y.push_back(r.y_m);
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < key_y.size(); ++k) {
    if (key_y[k] != row.y_m) continue;
    if (k > 0) lo = 0.5 * (key_y[k - 1] + row.y_m);
    if (k + 1 < key_y.size()) hi = 0.5 * (key_y[k + 1] + row.y_m);
  }
  return {lo, hi};
}

/** The turn at line node r on the ground as the DP sees it: surface_turn on the 3-D chords from
 *  the ground at nodes r - 1, r, r + 1, and the normal's z at node r. */
struct GroundTurn {
  SurfaceTurn t;
  double nz = 1;
};
GroundTurn ground_turn(const Surface& ground, const std::vector<model::SkiNode>& line,
                       std::size_t r) {
  const model::SkiNode &a = line[r - 1], &b = line[r], &c = line[r + 1];
  const SurfacePoint pa = ground.at(a.x, a.y), pb = ground.at(b.x, b.y), pc = ground.at(c.x, c.y);
  // Only the chords' directions are read: g and mu do not matter.
  const SurfaceSegment ab = surface_segment(pa, pb, a.x, a.y, b.x, b.y, 0, 0);
  const SurfaceSegment bc = surface_segment(pb, pc, b.x, b.y, c.x, c.y, 0, 0);
  return {surface_turn(ab.ux, ab.uy, ab.uz, bc.ux, bc.uy, bc.uz, pb, c.x - a.x, c.y - a.y,
                       pc.z_m - pa.z_m),
          pb.nz};
}

/** Curvature of the line at node r, 1/m: the Menger curvature of the horizontal points on a
 *  plane course, 2 |s| / |AC| of the ground turn on a terrain course. */
double node_curvature(const std::vector<model::SkiNode>& line, std::size_t r,
                      const CarvingGround& ground) {
  if (!ground.surface)
    return menger_curvature(line[r - 1].x, line[r - 1].y, line[r].x, line[r].y, line[r + 1].x,
                            line[r + 1].y);
  const SurfaceTurn t = ground_turn(*ground.surface, line, r).t;
  return t.chord2 > 0 ? 2 * std::fabs(t.s) / std::sqrt(t.chord2) : 0.0;
}

}  // namespace

model::SkiCarving check_carving(const Mesh& mesh, const std::vector<model::SkiNode>& line,
                                const CarveRule& rule, double carving_radius_m, double carry,
                                const CarvingGround& ground) {
  model::SkiCarving out = check_carving(mesh, line, carving_radius_m, ground);
  for (model::SkiGateTurn& g : out.gates) {
    const MeshRow* row = nullptr;
    for (const MeshRow& r : mesh.rows)
      if (r.kind == RowKind::kGate && r.gate == g.gate) row = &r;
    if (!row) continue;
    const auto [lo, hi] = gate_reach(mesh, *row);
    double loss = 0, kappa_max = -1;
    bool skids = false;
    for (std::size_t r = 1; r + 1 < line.size(); ++r) {
      if (line[r].y < lo || line[r].y > hi) continue;
      const double cv = carry * line[r].v_in_mps;
      CarveRule::Turn t;
      if (ground.surface) {  // the DP's 3-D turn, the load g nz of the ground at the node
        const GroundTurn gt = ground_turn(*ground.surface, line, r);
        CarveRule at_node = rule;
        at_node.g_cos = ground.g_mps2 * gt.nz;
        t = at_node.turn(cv, gt.t.s, gt.t.c, gt.t.chord2);
      } else {
        const double dx0 = line[r].x - line[r - 1].x, dy0 = line[r].y - line[r - 1].y;
        const double dx1 = line[r + 1].x - line[r].x, dy1 = line[r + 1].y - line[r].y;
        const double l0 = std::sqrt(dx0 * dx0 + dy0 * dy0), l1 = std::sqrt(dx1 * dx1 + dy1 * dy1);
        const double ux0 = dx0 / l0, uy0 = dy0 / l0, ux1 = dx1 / l1, uy1 = dy1 / l1;
        const double ax = line[r + 1].x - line[r - 1].x, ay = line[r + 1].y - line[r - 1].y;
        t = rule.turn(cv, ux0 * uy1 - uy0 * ux1, ux0 * ux1 + uy0 * uy1, ax * ax + ay * ay);
      }
      if (t.carved < 1) {
        skids = true;
        loss += cv * (1 - std::exp(-t.skid_log_loss));
      }
      if (t.kappa > kappa_max) {
        kappa_max = t.kappa;
        g.carve_limit_m = 1 / t.kc;
      }
    }
    // A skid of under kNegligibleSkidMps is a turn the polish left on the carving limit (its
    // optimum lies on the kink): it reads as carved.
    skids = skids && loss >= kNegligibleSkidMps;
    g.carvable = !skids;
    if (skids) g.skid_loss_mps = loss;
  }
  return out;
}

model::SkiCarving check_carving(const Mesh& mesh, const std::vector<model::SkiNode>& line,
                                double carving_radius_m, const CarvingGround& ground) {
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
      const double kappa = node_curvature(line, r, ground);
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
