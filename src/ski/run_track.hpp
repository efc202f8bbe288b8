#pragma once
/** An athlete's run as recorded (SKI.md section 10): GPX 1.1 tracks with times (read with
 *  pugixml; every track and segment in file order, extensions ignored), placed on the course
 *  through its geo frame, or CSV `t_s,x_m,y_m` already in course coordinates. */
#include <string>
#include <string_view>
#include <vector>

#include "ski/course.hpp"

namespace optiline::ski {

/** One fix in course coordinates. */
struct RunFix {
  double t_s = 0;  ///< since the first fix, s
  double x_m = 0;  ///< across the slope, m
  double y_m = 0;  ///< down the fall line, m
  int line = 0;    ///< line in the file (for errors)
};

/** A run as read, before analysis. */
struct RunTrack {
  std::string source;         ///< file path (or "embedded:NAME")
  std::string format;         ///< "gpx" | "csv"
  std::string name;           ///< track name from the file, else the file's stem
  std::string athlete;        ///< author from the file's metadata, else empty
  bool simulated = false;     ///< written by optiline simulate-run (its desc says so)
  std::vector<RunFix> fixes;  ///< strictly increasing times (repeated times dropped)
};

/** Largest run file read, bytes. */
inline constexpr std::size_t kMaxRunBytes = 64u << 20;
/** Most fixes in one run (a 20 Hz recording of 14 hours). */
inline constexpr std::size_t kMaxRunFixes = 1000000;

/** Parses a GPX 1.1 track (every <trk>/<trkseg>/<trkpt> in order) and projects it with the
 *  course's geo frame. Throws core::InputError at "source:line" for: not XML, KML instead of
 *  GPX, no track points, a point without time or lat/lon, times going backward, more than
 *  kMaxRunFixes points, a fix farther than kMaxRunDistanceM from the course origin, or a course
 *  without a geo frame. */
RunTrack parse_gpx_run(std::string_view text, const std::string& source, const Course& course);

/** Parses CSV with the header `t_s,x_m,y_m` (course coordinates; '#' lines are comments).
 *  Throws core::InputError at "source:line" for a bad header or row, or times going backward. */
RunTrack parse_csv_run(std::string_view text, const std::string& source);

/** Reads a run file (or embedded:NAME), GPX or CSV by content (XML or not). */
RunTrack load_run(const std::string& path_or_embedded, const Course& course);

}  // namespace optiline::ski
