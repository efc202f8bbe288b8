#include "core/text.hpp"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace optiline::core {

bool is_valid_utf8(std::string_view text) noexcept {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2, cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3, cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF)) {
      return false;
    }
    i += len;
  }
  return true;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 16);
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += "&quot;";
          break;
        case '\'':
          out += "&apos;";
          break;
        default:
          // XML 1.0 allows no control characters but tab, newline and carriage return.
          if (c >= 0x20 || c == '\t' || c == '\n') out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // Copy one well-formed UTF-8 sequence, or write U+FFFD for a bad byte.
    std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (len != 0 && i + len <= n && is_valid_utf8(text.substr(i, len))) {
      out.append(text, i, len);
      i += len;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

std::string format_fixed(double v, int decimals) {
  decimals = std::clamp(decimals, 0, 30);
  // The longest fixed text of a double: sign, 309 integer digits, point, decimals.
  std::string s(312 + static_cast<std::size_t>(decimals), '\0');
  const auto r =
      std::to_chars(s.data(), s.data() + s.size(), v, std::chars_format::fixed, decimals);
  s.resize(static_cast<std::size_t>(r.ptr - s.data()));
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string clock_text(long long seconds_of_day, bool seconds) {
  constexpr long long kDay = 86400;
  const long long t = (seconds_of_day % kDay + kDay) % kDay;
  char buf[16];
  if (seconds) {
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", t / 3600, t / 60 % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%02lld:%02lld", t / 3600, t / 60 % 60);
  }
  return buf;
}

std::optional<int> seconds_of_day(std::string_view iso) {
  const auto t = iso.find('T');
  const std::string hms(t == std::string_view::npos ? iso : iso.substr(t + 1));
  int h = 0, m = 0, s = 0;
  if (hms.size() < 8 || std::sscanf(hms.c_str(), "%2d:%2d:%2d", &h, &m, &s) != 3) return {};
  if (h < 0 || m < 0 || s < 0 || h > 23 || m > 59 || s > 60) return {};
  return h * 3600 + m * 60 + s;
}

}  // namespace optiline::core
