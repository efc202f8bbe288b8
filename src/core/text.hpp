#pragma once
/** Text helpers shared by every writer and reader: UTF-8 validation (IGC headers, JSON inputs),
 *  XML escaping (KML, GPX, the folder-diff page) and the fixed-precision number formatter. */
#include <optional>
#include <string>
#include <string_view>

namespace optiline::core {

/** True when `text` is well-formed UTF-8 (no overlongs, surrogates or values past U+10FFFF). */
bool is_valid_utf8(std::string_view text) noexcept;

/** Text made safe for XML and HTML character data and attributes: & < > " ' escaped, control
 *  characters other than tab and newline dropped, invalid UTF-8 bytes replaced by U+FFFD. */
std::string xml_escape(const std::string& text);

/** `v` with `decimals` digits after the point (0 to 30), as printf("%.*f") writes it in the C
 *  locale whatever the process locale (std::to_chars), with no sign on a value that rounds to
 *  zero ("0.00", not "-0.00"): the one fixed-precision formatter of reports, plates, exports,
 *  diagnostics and the score arithmetic. */
std::string format_fixed(double v, int decimals);

/** "HH:MM:SS" (or "HH:MM" without `seconds`) of a time of day in whole seconds, wrapped to one
 *  day: the one clock formatter of plates, reports and the local-time text. */
std::string clock_text(long long seconds_of_day, bool seconds = true);

/** Seconds of the day of an ISO 8601 time "...Thh:mm:ss..." or of a time alone "hh:mm:ss...",
 *  or nothing when the text holds no valid time. */
std::optional<int> seconds_of_day(std::string_view iso);

}  // namespace optiline::core
