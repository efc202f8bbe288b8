#pragma once
/** Text helpers shared by every writer and reader: UTF-8 validation (IGC headers, JSON inputs)
 *  and XML escaping (KML, GPX, the folder-diff page). */
#include <string>
#include <string_view>

namespace optiline::core {

/** True when `text` is well-formed UTF-8 (no overlongs, surrogates or values past U+10FFFF). */
bool is_valid_utf8(std::string_view text) noexcept;

/** Text made safe for XML and HTML character data and attributes: & < > " ' escaped, control
 *  characters other than tab and newline dropped, invalid UTF-8 bytes replaced by U+FFFD. */
std::string xml_escape(const std::string& text);

}  // namespace optiline::core
