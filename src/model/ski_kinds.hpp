#pragma once
/** The ski engine's kinds, as the result records them (JSON names in one place): the engine uses
 *  these enums itself, so the result copies them and the renderer never compares strings. */
#include "model/json.hpp"

namespace optiline::model {

/** How the line passes a gate's turning pole. */
enum class SkiGatePass {
  kLeft,     ///< the line passes with x < pole.x
  kRight,    ///< the line passes with x > pole.x
  kThrough,  ///< the gate is one point the line must pass through
};
OPTILINE_JSON_ENUM(SkiGatePass, {{SkiGatePass::kLeft, "left"},
                                 {SkiGatePass::kRight, "right"},
                                 {SkiGatePass::kThrough, "through"}})

/** Which turn model applies at every node (src/ski/README.md §Turn models, turn_model.hpp). */
enum class SkiTurnModel {
  kPenalty,  ///< paper eq. 29 (the paper's reproduction mode)
  kRadius,   ///< minimum carving radius (Menger radius), optional lateral-acceleration limit
  kCarve,    ///< physical carved and skidded turns (default; src/ski/turn_model.hpp CarveRule)
};
OPTILINE_JSON_ENUM(SkiTurnModel, {{SkiTurnModel::kPenalty, "penalty"},
                                  {SkiTurnModel::kRadius, "radius"},
                                  {SkiTurnModel::kCarve, "carve"}})

/** Which segment simulation computes a segment's time and exit speed. */
enum class SkiSegmentModel {
  kClosed,   ///< cancellation-free closed form (default; exact)
  kNumeric,  ///< adaptive RK45 integration of the same ODE
};
OPTILINE_JSON_ENUM(SkiSegmentModel,
                   {{SkiSegmentModel::kClosed, "closed"}, {SkiSegmentModel::kNumeric, "numeric"}})

/** What a mesh row is. */
enum class SkiRowKind { kStart, kGate, kBetween, kFinish };
OPTILINE_JSON_ENUM(SkiRowKind, {{SkiRowKind::kStart, "start"},
                                {SkiRowKind::kGate, "gate"},
                                {SkiRowKind::kBetween, "between"},
                                {SkiRowKind::kFinish, "finish"}})

/** One step of the solve. */
enum class SkiPassKind {
  kCoarse,  ///< the discrete search on the coarse mesh
  kBand,    ///< a band-refinement pass
  kPolish,  ///< the continuous polish
  kRows,    ///< the radius model's line put onto the mesh's rows
};
OPTILINE_JSON_ENUM(SkiPassKind, {{SkiPassKind::kCoarse, "coarse"},
                                 {SkiPassKind::kBand, "band"},
                                 {SkiPassKind::kPolish, "polish"},
                                 {SkiPassKind::kRows, "rows"}})

}  // namespace optiline::model
