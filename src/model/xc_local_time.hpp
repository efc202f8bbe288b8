#pragma once
/** Local time beside UTC where the IGC file gives a time zone (HFTZN): the one conversion the
 *  report, the plates and the terminal summary use. The score JSON keeps UTC only. */
#include <optional>
#include <string>

namespace optiline::model {

/** "UTC+2", "UTC-3:30", "UTC+0" for an offset east of UTC in minutes. */
std::string utc_offset_text(int offset_min);

/** Local time of day "hh:mm:ss" of an ISO 8601 UTC time ("2022-07-16T12:34:56Z" or
 *  "12:34:56Z") shifted by `offset_min`; empty when the time cannot be read. */
std::string local_time_of_day(const std::string& iso_utc, int offset_min);

/** "12:34:56 UTC" or, with an offset, "12:34:56 UTC (14:34:56 local, UTC+2)". */
std::string utc_and_local(const std::string& iso_utc, const std::optional<int>& offset_min);

}  // namespace optiline::model
