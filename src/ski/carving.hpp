#pragma once
/** The carved-turn check of a line (src/ski/README.md §Carved-turn check; paper eqs. 11-14 model a
 *  purely carved turn): at each node the discrete curvature of the polyline, the Menger curvature
 *  kappa = 4 area(ABC) / (|AB| |BC| |CA|), against the ski's carving radius R_carve = R_sidecut
 *  cos(edge angle) (D. Howe, "The New Skiing Mechanics", 2001). FIS fixes the minimum sidecut
 *  radius of giant-slalom skis at 30 m (FIS Specifications for Alpine Competition Equipment,
 *  edition 2023/24, section on GS skis); tighter turns are skidded. */
#include <vector>

#include "model/ski_result.hpp"
#include "ski/mesh.hpp"
#include "ski/turn_model.hpp"

namespace optiline::ski {

class Surface;

/** The ground a terrain course's check measures its turns on (none: a plane course), and g for
 *  the carve rule's load g nz. On the ground a node's turn is the DP's (surface_turn on the 3-D
 *  chords to its neighbours, B's normal): curvature 2 |s| / |AC| in the tangent plane, where a
 *  change of pitch alone is no turn. */
struct CarvingGround {
  const Surface* surface = nullptr;
  double g_mps2 = 9.81;  ///< m/s^2
};

/** Menger curvature of the polyline's corner at B (1/m; 0 when A, B, C are collinear). */
double menger_curvature(double ax, double ay, double bx, double by, double cx, double cy) noexcept;

/** The check of `line` (one node per row of `mesh`): per gate, the tightest radius over the
 *  nodes whose row is nearer that gate's row than any other key row, against
 *  `carving_radius_m` (the course's minimum radius; by default the FIS GS ski's 15 m). The
 *  result's sidecut radius is the one that carves that radius at kCarveEdgeAngleDeg. */
model::SkiCarving check_carving(const Mesh& mesh, const std::vector<model::SkiNode>& line,
                                double carving_radius_m = kDefaultMinRadiusM,
                                const CarvingGround& ground = {});

/** The check under the carve model: the same tightest radius per gate, but whether a gate skids,
 *  and what the skid costs, is the model's own decision (CarveRule::turn at every node near the
 *  gate, entered at carry times the line's arrival speed): `carvable` is false exactly when the
 *  model skids some node there by more than 1 cm/s in all (less is a turn the polish left on the
 *  carving limit), `skid_loss_mps` sums the speed its skids remove. */
model::SkiCarving check_carving(const Mesh& mesh, const std::vector<model::SkiNode>& line,
                                const CarveRule& rule, double carving_radius_m, double carry,
                                const CarvingGround& ground = {});

}  // namespace optiline::ski
