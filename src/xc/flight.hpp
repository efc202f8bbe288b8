#pragma once
/** A parsed IGC file: usable fixes, header facts and diagnostics (src/xc/README.md §IGC input).
 *  Written by the IGC parser, read by the scorer, which detects the flights in it
 *  (flight_detect.hpp). */
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/xc_score.hpp"

namespace optiline::xc {

/** One usable B-record fix. */
struct Fix {
  double lat_deg = 0;         ///< WGS84 latitude, degrees (south negative)
  double lon_deg = 0;         ///< WGS84 longitude, degrees (west negative)
  double gnss_alt_m = 0;      ///< GNSS altitude, m (may be negative); an outlier is replaced
                              ///< by interpolation in time between its good neighbours
  double pressure_alt_m = 0;  ///< pressure altitude, m (may be negative); outliers as above
  std::int64_t t_s = 0;       ///< seconds since 00:00 UTC of the file date; strictly increasing
                              ///< (a midnight rollover adds 86400)
  std::int64_t igc_line = 0;  ///< 1-based line number of the B record
  bool spike = false;         ///< implied speed from the previous fix was impossible (such fixes
                              ///< are kept out of `fixes` and listed in IgcFile::spikes)
  bool gnss_alt_outlier = false;      ///< GNSS altitude as recorded was an outlier
                                      ///< (src/xc/README.md §Altitude outliers)
  bool pressure_alt_outlier = false;  ///< pressure altitude as recorded was an outlier
  int fxa_m = -1;                     ///< FXA extension: fix accuracy, m (-1: not recorded)
  int siu = -1;                       ///< SIU extension: satellites in use (-1: not recorded)
  int enl = -1;  ///< ENL extension: engine noise level 0-999 (-1: not recorded)
};

/** One flight detected in a file: fixes [first, last] (inclusive indices into `fixes`). */
struct FlightSegment {
  std::size_t first = 0;       ///< take-off fix (index into IgcFile::fixes)
  std::size_t last = 0;        ///< landing fix (index into IgcFile::fixes), >= first
  bool ground_travel = false;  ///< moving but not flying (car ride); only kept when nothing
                               ///< else was detected
  bool ride_up = false;        ///< a climb without lift (cable car, chairlift, car up a road)
  std::string reason = {};     ///< why it counts as a flight or not, in words
};

/** Everything the parser learned from one IGC file. */
struct IgcFile {
  std::string path;
  std::string pilot, glider, competition_id;
  std::string site;        ///< HFSITSITE: the take-off site's name (empty if the file has none)
  std::string date;        ///< ISO yyyy-mm-dd (empty if the file has none)
  std::string g_record;    ///< "absent" or "present, not verified" (never "valid")
  std::vector<Fix> fixes;  ///< usable fixes in time order (V, 0/0, duplicate, backward dropped)
  std::vector<model::XcDiagnostic> diagnostics;  ///< every dropped or repaired line
  std::vector<Fix> spikes;  ///< fixes dropped as speed spikes (spike = true), for display
  std::string logger;       ///< A record: manufacturer code and logger id, e.g. "XCT 5bad19"
  std::optional<int> utc_offset_min;  ///< HFTZN: local time = UTC + this, min (none: not given)
  int flight_of_day = 0;              ///< flight number from HFDTEDATE:ddmmyy,nn (0: none given)
  bool has_pressure_alt = false;      ///< pressure altitudes recorded (not all 00000)
  bool has_gnss_alt = false;          ///< GNSS altitudes recorded (not all 00000)
  std::int64_t b_records = 0;         ///< B records in the file, usable or not
};

/** Parses IGC text. Throws core::InputError ("path:line: ...") when no usable flight remains. */
IgcFile parse_igc(std::string_view text, const std::string& path);

/** Reads and parses an IGC file (size-limited); throws core::InputError. */
IgcFile read_igc(const std::filesystem::path& path);

}  // namespace optiline::xc
