#include "model/xc_local_time.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/text.hpp"

namespace optiline::model {

std::string utc_offset_text(int offset_min) {
  const int a = std::abs(offset_min);
  std::string out = std::string("UTC") + (offset_min < 0 ? "-" : "+") + std::to_string(a / 60);
  if (a % 60 != 0) {
    char buf[8];
    std::snprintf(buf, sizeof buf, ":%02d", a % 60);
    out += buf;
  }
  return out;
}

std::string local_time_of_day(const std::string& iso_utc, int offset_min) {
  const auto s = core::seconds_of_day(iso_utc);
  if (!s) return "";
  return core::clock_text(*s + offset_min * 60LL);
}

std::string utc_and_local(const std::string& iso_utc, const std::optional<int>& offset_min) {
  const auto s = core::seconds_of_day(iso_utc);
  if (!s) return iso_utc;
  std::string out = core::clock_text(*s) + " UTC";
  if (offset_min) {
    out += " (" + local_time_of_day(iso_utc, *offset_min) + " local, " +
           utc_offset_text(*offset_min) + ")";
  }
  return out;
}

}  // namespace optiline::model
