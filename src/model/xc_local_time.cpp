#include "model/xc_local_time.hpp"

#include <cstdio>
#include <cstdlib>

namespace optiline::model {
namespace {

/** Seconds of the day of "...Thh:mm:ss..." or "hh:mm:ss...", or -1. */
int seconds_of_day(const std::string& iso) {
  const auto t = iso.find('T');
  const std::string hms = t == std::string::npos ? iso : iso.substr(t + 1);
  int h = 0, m = 0, s = 0;
  if (hms.size() < 8 || std::sscanf(hms.c_str(), "%2d:%2d:%2d", &h, &m, &s) != 3) return -1;
  if (h > 23 || m > 59 || s > 60) return -1;
  return h * 3600 + m * 60 + s;
}

std::string hhmmss(int sec) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", sec / 3600, sec / 60 % 60, sec % 60);
  return buf;
}

}  // namespace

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
  const int s = seconds_of_day(iso_utc);
  if (s < 0) return "";
  constexpr int kDay = 86400;
  return hhmmss(((s + offset_min * 60) % kDay + kDay) % kDay);
}

std::string utc_and_local(const std::string& iso_utc, const std::optional<int>& offset_min) {
  const int s = seconds_of_day(iso_utc);
  if (s < 0) return iso_utc;
  std::string out = hhmmss(s) + " UTC";
  if (offset_min) {
    out += " (" + local_time_of_day(iso_utc, *offset_min) + " local, " +
           utc_offset_text(*offset_min) + ")";
  }
  return out;
}

}  // namespace optiline::model
