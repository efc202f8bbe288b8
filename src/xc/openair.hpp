#pragma once
/** The OpenAir airspace reader (design note src/xc/AIRSPACE.md): the original WinPilot format
 *  and Naviter's extended one (AY/AF/AG/AI records). An airspace keeps its boundary as the
 *  file wrote it (points and geodesic arcs); airspace_boundary() densifies it on demand, so a
 *  national file is read without computing the thousands of shapes a flight never meets. */
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "geo/bounding_box.hpp"
#include "geo/earth.hpp"

namespace optiline::xc {

/** Largest OpenAir file read, bytes. */
inline constexpr std::size_t kMaxOpenAirBytes = std::size_t{64} << 20;
/** Largest distance between an arc or circle and its densified chords (the sagitta), m. */
inline constexpr double kArcChordErrorM = 5.0;
/** Longest piece of a densified boundary (straight edges are split along their geodesic), m. */
inline constexpr double kMaxBoundaryPieceM = 1000.0;

/** What an altitude limit is measured from. */
enum class LimitRef {
  kGround,       ///< GND / SFC (or 0 AGL): the surface
  kUnlimited,    ///< UNL
  kAmsl,         ///< ft or m above mean sea level: compared with the GNSS altitude
  kFlightLevel,  ///< FL: compared with the pressure altitude (1013.25 hPa)
  kAgl,          ///< ft or m above the ground (AGL / ASFC): needs a terrain
};

/** An AL or AH limit. */
struct AltitudeLimit {
  LimitRef ref = LimitRef::kGround;
  double m = 0;      ///< metres above the reference (FL: the pressure altitude), m
  std::string text;  ///< the record as written, e.g. "FL 65", "2500ft AMSL"
};

/** One piece of a boundary: a point (DP), or a geodesic arc about `centre` (DA, DB, DC). */
struct BoundaryPiece {
  bool arc = false;
  geo::LatLon point;         ///< DP point (arc: unused)
  geo::LatLon centre;        ///< arc centre (V X=)
  double from_az_deg = 0;    ///< arc start azimuth, degrees clockwise from north
  double sweep_deg = 0;      ///< signed sweep (+ clockwise), degrees; 360 for a circle
  double from_radius_m = 0;  ///< radius at the start, m
  double to_radius_m = 0;    ///< radius at the end (DB end points off the start radius)
  bool exact_ends = false;   ///< DB: the arc starts at `point` and ends at `to_point`
  geo::LatLon to_point;      ///< DB end point
};

/** One airspace (AC ... up to the next AC). */
struct Airspace {
  std::string name;  ///< AN
  std::string cls;   ///< AC
  std::string type;  ///< AY (extended format; empty in the original)
  AltitudeLimit floor, ceiling;
  std::vector<BoundaryPiece> pieces;
  geo::BoundingBox box;  ///< contains the whole boundary (arcs by centre and radius)
  std::string file;      ///< where it was read
  std::size_t line = 0;  ///< line of its AC record
};

/** Parses OpenAir text. Throws core::InputError "path:line: ..." for a malformed record. */
std::vector<Airspace> parse_openair(std::string_view text, const std::string& path);

/** Reads and parses an OpenAir file (size-limited); throws core::InputError. */
std::vector<Airspace> read_openair(const std::string& path);

/** Parses one AL/AH limit text; throws core::InputError at `where` when it is none of GND, SFC,
 *  UNL, FL n, or a number with ft/m and AMSL/MSL/AGL/ASFC. */
AltitudeLimit parse_altitude_limit(std::string_view text, const std::string& where);

/** Parses an OpenAir coordinate pair ("45:30:15 N 006:10:20 E", "45:30.25N 6:10.333E", ...);
 *  throws core::InputError at `where`. */
geo::LatLon parse_openair_coordinate(std::string_view text, const std::string& where);

/** The boundary densified to a closed ring (first point not repeated): arcs geodesic on WGS84
 *  with at most kArcChordErrorM between arc and chord, every piece at most kMaxBoundaryPieceM. */
std::vector<geo::LatLon> airspace_boundary(const Airspace& a);

/** "D" or "D (CTR)": the class and, when given, the type. */
std::string airspace_class_label(const Airspace& a);

}  // namespace optiline::xc
