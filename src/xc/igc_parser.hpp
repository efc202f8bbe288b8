#pragma once
/** The lenient IGC parser (FAI IGC technical specification, Appendix A;
 *  src/xc/README.md §IGC input): its limits and the text helpers it is built from. parse_igc /
 *  read_igc are declared in xc/flight.hpp. */
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/text.hpp"
#include "xc/flight.hpp"

namespace optiline::xc {

/** Largest IGC file read, bytes (a day at 1 Hz is about 3 MB). */
inline constexpr std::size_t kMaxIgcBytes = std::size_t{64} << 20;
/** Most usable fixes accepted (over 5 days at 1 Hz); beyond it the file is refused. */
inline constexpr std::size_t kMaxIgcFixes = 500000;
/** Fewest usable fixes that make a flight. */
inline constexpr std::size_t kMinUsableFixes = 5;
/** Longest line read, bytes (IGC lines are at most 76 characters; longer ones are corrupt). */
inline constexpr std::size_t kMaxIgcLineBytes = 1000;
/** Fastest plausible ground speed between fixes, m/s (a sailplane with a tailwind stays below). */
inline constexpr double kSpikeSpeedMps = 100.0;
/** Position jitter allowed on top of kSpikeSpeedMps before a fix counts as a spike, m. */
inline constexpr double kSpikeSlackM = 200.0;
/** Longest run of consecutive fixes treated as one spike (longer excursions are kept). */
inline constexpr std::size_t kMaxSpikeRun = 10;
/** Fastest climb or sink a glider sustains between two fixes, m/s
 *  (src/xc/README.md §Altitude outliers). The fastest real vertical speeds are a paraglider's
 *  spiral dive (about 20-25 m/s, where pilots black out), a sailplane's dive with the airbrakes
 *  out (held under Vne by design, 30-40 m/s) and the strongest storm updrafts (30-40 m/s); a
 *  skydiver falls at about 55 m/s. More than these, sustained over a fix interval, is not a
 *  flight but a bad altitude. */
inline constexpr double kAltitudeOutlierRateMps = 50.0;
/** Altitude noise allowed on top of kAltitudeOutlierRateMps x dt, m (phone GNSS altitudes wander
 *  by tens of metres; a 1 s step therefore needs 150 m to count, a 20 s step 1100 m). */
inline constexpr double kAltitudeOutlierSlackM = 100.0;
/** Diagnostics listed per kind before the rest are summarised in one line. */
inline constexpr std::size_t kMaxDiagnosticsPerKind = 20;

using core::format_fixed;   // core/text.hpp
using core::is_valid_utf8;  // core/text.hpp

/** Decodes Windows-1252 bytes to UTF-8 (the five undefined bytes become U+FFFD). */
std::string windows1252_to_utf8(std::string_view text);

/** Appends `more` to `into` and orders all by IGC line, earlier entries first at equal lines
 *  (the parser's diagnostics, then the flight detector's): how a score lists its diagnostics. */
void merge_in_line_order(std::vector<model::XcDiagnostic>& into,
                         std::vector<model::XcDiagnostic> more);

/** "hh:mm:ss" of a time in seconds since 00:00 UTC (days wrap), for diagnostics. */
std::string hms(std::int64_t t_s);

/** ISO 8601 UTC time of a fix, e.g. "2022-07-16T12:34:56Z"; `date` is the file's yyyy-mm-dd (the
 *  day advances past 86400 s); without a date only the time is given, e.g. "12:34:56Z". */
std::string fix_time_utc(const std::string& date, std::int64_t t_s);

}  // namespace optiline::xc
