#pragma once
/** A paraglider flight simulator for examples and tests (no third-party flights ship with the
 *  project): launch from a hill, thermals that drift with the wind and are climbed by circling,
 *  wind-corrected glides between the turnpoints of a planned course, a spiral descent and
 *  landing; correlated GNSS noise; 1 s fixes; optional defects. Seeded and deterministic: the same
 *  config gives the same IGC bytes (own uniform and normal variates on std::mt19937_64, whose
 *  output sequence the C++ standard fixes; only a last-bit difference in another C library's
 *  sin/cos/log could move a rounded digit). */
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "geo/earth.hpp"

namespace optiline::sim {

/** The planned course shape. */
enum class CourseKind {
  kFaiTriangle,   ///< closed triangle, every leg 31-38% of the perimeter
  kFlatTriangle,  ///< closed triangle with one short leg (about 18%): not FAI
  kOutAndReturn,  ///< to one turnpoint and back
  kFreeDistance,  ///< downwind with two doglegs, landing far from launch
};

/** Parses "fai", "flat", "oar" or "free" (long names accepted too); throws core::InputError. */
CourseKind parse_course_kind(std::string_view name);

/** The short name of a course kind: fai, flat, oar, free. */
std::string_view course_kind_name(CourseKind kind) noexcept;

/** Defects written into the IGC on purpose, to exercise the parser. */
struct SimDefects {
  bool duplicate_fixes = false;    ///< every 250th B record written twice
  bool spike = false;              ///< one fix 30 km off the track at 40% of the flight
  bool v_fix = false;              ///< three fixes marked V (no 3-D fix)
  bool midnight_rollover = false;  ///< take-off at 23:20 UTC so the flight crosses 00:00
};

/** What to simulate. */
struct SimConfig {
  CourseKind course = CourseKind::kFaiTriangle;
  std::uint64_t seed = 1;
  geo::LatLon launch{46.0, 7.5};    ///< launch site, degrees
  double size_km = 0;               ///< triangles: perimeter; oar: out distance; free: distance;
                                    ///< 0: the course's default (40, 40, 15, 30)
  double wind_mps = 2.0;            ///< wind speed, m/s
  double wind_from_deg = -1;        ///< wind direction (from), degrees; < 0: drawn from the seed
  std::string date = "2022-07-16";  ///< flight date, yyyy-mm-dd
  std::string pilot = "Simulated Pilot";
  std::string glider = "Generic EN-B";
  double launch_alt_m = 1600;  ///< launch altitude, m
  double landing_alt_m = 700;  ///< valley floor (landing field) altitude, m
  SimDefects defects;
};

/** The simulated flight. */
struct SimFlight {
  std::string igc;                      ///< the IGC file text (CRLF line ends)
  std::vector<geo::LatLon> turnpoints;  ///< the planned turnpoints, in flight order
  std::int64_t fixes = 0;               ///< B records written (defects included)
  double planned_km = 0;                ///< planned course length on the FAI sphere, km
};

/** Simulates one flight; throws core::InputError for a config out of range. */
SimFlight simulate_flight(const SimConfig& config);

}  // namespace optiline::sim
