#pragma once
/** A ski course (src/ski/README.md §Course file, format "optiline-course/1"): gates, corridor,
 *  finish, skier and turn-penalty parameters, parsed and fully validated. */
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/ski_kinds.hpp"
#include "ski/turn_model.hpp"

namespace optiline::ski {

/** How the line passes a gate's turning pole (the result's enum, so the course echo copies it). */
using GatePass = model::SkiGatePass;

/** Which segment simulation computes a segment's time and exit speed (the result's enum). */
using SegmentModelKind = model::SkiSegmentModel;

/** One gate: the turning pole, the passing side and the gate line the mesh spans. */
struct Gate {
  double x_m = 0;  ///< pole, across the slope, m
  double y_m = 0;  ///< pole, down the fall line, m
  GatePass pass = GatePass::kRight;
  std::optional<double> width_m;  ///< gate line length from the pole (absent: corridor edge)
  double line_x_min_m = 0;        ///< gate line extent (derived), m
  double line_x_max_m = 0;        ///< m (equal to line_x_min_m for "through")
};

/** The skier: friction, drag and how much speed survives a node (paper eq. 22, 27). */
struct Skier {
  double mu = 0;         ///< Coulomb friction coefficient
  double k_per_m = 0;    ///< drag over mass, 1/m
  double g_mps2 = 9.81;  ///< gravity, m/s^2
  double carry = 1;      ///< speed factor c kept across a node (paper eq. 27), in (0, 1]
};

/** The turn penalty f(cos delta) of paper eq. 29. */
struct TurnPenalty {
  double upper = 0.98;  ///< cos(delta) >= upper: no loss
  double lower = 0.5;   ///< cos(delta) <= lower: the skier stops (f = 0)
  double power = 4;     ///< in between: f = cos(delta)^power
};

/** Where the course lies on the earth (src/ski/README.md §On the earth): origin at the start, the
 *  fall line's bearing; +x is the skier's right (bearing + 90 deg). Fitted when the gates were
 *  surveyed. */
struct GeoFrame {
  double lat_deg = 0, lon_deg = 0;  ///< the start, degrees WGS84
  double alt_m = 0;                 ///< the start's altitude, m (0 when not given)
  bool alt_given = false;           ///< alt_m was given or fitted (a plane course's datum)
  double bearing_deg = 0;           ///< fall line, clockwise from north, degrees
  bool fitted = false;              ///< fitted to surveyed lat/lon(/alt) of start, gates, finish
  int points = 0;                   ///< surveyed points used
  std::optional<double> residual_rms_m;  ///< RMS altitude residual of the slope-plane fit, m
  std::vector<double> residuals_m;       ///< per surveyed point (start, gates..., finish), m
};

class Surface;  // ski/surface.hpp

/** The course's "terrain": the elevation raster its heights come from (src/ski/README.md
 *  §Terrain). */
struct TerrainSource {
  std::string file;  ///< the raster, resolved against the course file's folder
  int band = 1;      ///< the band holding heights, 1-based
};

/** A parsed, validated course. Coordinates on the slope plane, metres; on a terrain course x and
 *  y are horizontal metres in the geo frame and heights come from `surface`. */
struct Course {
  std::string name;
  std::string description;  ///< free text (e.g. where the geometry comes from)
  std::string source;       ///< file path or "embedded:NAME" it was read from
  double slope_deg = 15;    ///< slope angle alpha, degrees, in (0, 90) (terrain: the mean grade)
  double corridor_x_min_m = -15, corridor_x_max_m = 15;
  double start_x_m = 0, start_y_m = 0;
  std::vector<Gate> gates;
  double finish_x_min_m = 0, finish_x_max_m = 0, finish_y_m = 0;
  Skier skier;
  TurnPenalty penalty;
  /** "turn": carve (the default), penalty (eq. 29 with `penalty`) or radius. */
  TurnModel turn = TurnModel::defaults(TurnModelKind::kCarve);
  int columns = 64;        ///< nodes per gate / between / finish row (>= 2)
  int rows_between = 3;    ///< rows inserted between consecutive key rows (>= 0)
  double clearance_m = 0;  ///< gap between a pole and the first node of its gate line, m
  SegmentModelKind model = SegmentModelKind::kClosed;
  std::optional<GeoFrame> geo;             ///< placement on the earth ("geo" or surveyed gates)
  std::optional<TerrainSource> terrain;    ///< heights from an elevation model
  std::shared_ptr<const Surface> surface;  ///< the terrain sampled under the course (with terrain)
};

/** Parses and validates course JSON. `source_name` names the input in every error, which is an
 *  InputError at "source#/json/pointer" saying what was wrong. */
Course parse_course(std::string_view json_text, const std::string& source_name);

/** Reads a course from a file, or from the embedded examples when `path_or_embedded` is
 *  "embedded:NAME" (NAME with or without ".json"). Throws core::InputError. */
Course load_course(const std::string& path_or_embedded);

/** Names of the embedded example courses (file names, e.g. "gs-unsymmetric.json"). */
std::vector<std::string> embedded_course_names();

}  // namespace optiline::ski
