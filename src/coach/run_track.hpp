#pragma once
/** An athlete's run as recorded (src/coach/README.md §Athlete runs): GPX 1.0/1.1 tracks or Garmin
 * TCX activities with times (read with pugixml; every track and segment in file order, extensions
 *  ignored), or FIT converted to GPX by GPSBabel, placed on the course through its geo frame;
 *  or CSV `t_s,x_m,y_m` already in course coordinates. */
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ski/course.hpp"

namespace optiline::coach {

/** One fix in course coordinates. */
struct RunFix {
  double t_s = 0;                                           ///< since the first fix, s
  double x_m = 0;                                           ///< across the slope, m
  double y_m = 0;                                           ///< down the fall line, m
  int line = 0;                                             ///< line in the file (for errors)
  double alt_m = std::numeric_limits<double>::quiet_NaN();  ///< altitude, m (NaN: not recorded)
};

/** A run as read, before analysis. */
struct RunTrack {
  std::string source;         ///< file path (or "embedded:NAME")
  std::string format;         ///< "gpx" | "tcx" | "fit" | "csv"
  std::string name;           ///< track name from the file, else the file's stem
  std::string athlete;        ///< author from the file's metadata, else empty
  bool simulated = false;     ///< written by optiline simulate-run (its desc says so)
  std::vector<RunFix> fixes;  ///< strictly increasing times (repeated times dropped)
  int skipped_points = 0;     ///< TCX trackpoints without a position (no satellite fix)
  /** The first fix's time on the file's clock: seconds since 1970 UTC (GPX), the file's own
   *  t_s (CSV). A fix's time on that clock is t0_s + t_s. */
  double t0_s = 0;
};

/** Largest run file read, bytes. */
inline constexpr std::size_t kMaxRunBytes = 64u << 20;
/** Most fixes in one run (a 20 Hz recording of 14 hours). */
inline constexpr std::size_t kMaxRunFixes = 1000000;
/** Largest horizontal distance of a run fix from the course origin before it is "far away", m. */
inline constexpr double kMaxRunDistanceM = 5000;
/** Largest GPX that GPSBabel's conversion of a FIT file may give, bytes (about 200 bytes a fix
 *  for kMaxRunFixes). */
inline constexpr std::size_t kMaxConvertedBytes = 256u << 20;

/** Seconds since 1970 UTC of an XML Schema dateTime, as GPX <time> is read:
 *  YYYY-MM-DDThh:mm:ss[.f][Z|+hh:mm]; nullopt when it is not one. */
std::optional<double> parse_datetime_s(std::string_view s);

/** Parses a GPX 1.0 or 1.1 track (every <trk>/<trkseg>/<trkpt> in order) and projects it with the
 *  course's geo frame. Throws core::InputError at "source:line" for: not XML, KML instead of
 *  GPX, no track points, a point without time or lat/lon, times going backward, more than
 *  kMaxRunFixes points, a fix farther than kMaxRunDistanceM from the course origin, or a course
 *  without a geo frame. */
RunTrack parse_gpx_run(std::string_view text, const std::string& source, const ski::Course& course);

/** Parses a Garmin TCX activity (TrainingCenterDatabase/Activities/Activity/Lap/Track/
 *  Trackpoint with Time, Position and AltitudeMeters) and projects it with the course's geo
 *  frame; the name is the Activity's Notes, else its Id, else the file's stem. Trackpoints
 *  without a Position are skipped (counted in skipped_points, with a warning). Throws
 *  core::InputError at "source:line" for: not XML, not TCX, no or several activities, a bad
 *  Time or Position, no trackpoint with a position, and the GPX reader's fix and time checks. */
RunTrack parse_tcx_run(std::string_view text, const std::string& source, const ski::Course& course);

/** Parses CSV with the header `t_s,x_m,y_m` (course coordinates; '#' lines are comments).
 *  Throws core::InputError at "source:line" for a bad header or row, or times going backward. */
RunTrack parse_csv_run(std::string_view text, const std::string& source);

/** Reads a run file (or embedded:NAME) by content: FIT (".FIT" in its header, or the extension
 *  .fit) through `gpsbabel -i garmin_fit` (InputError "FIT files need GPSBabel" when it is not
 *  on PATH), XML as TCX (root <TrainingCenterDatabase>) or GPX, anything else as CSV. */
RunTrack load_run(const std::string& path_or_embedded, const ski::Course& course);

}  // namespace optiline::coach
