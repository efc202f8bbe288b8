/** The IGC parser's threshold rules, each on both sides of its boundary (README "IGC input"):
 *  the midnight rollover (the gap at most an hour, the evening and morning windows, the position
 *  within reach) and the speed-spike rule (more than 200 m + 100 m/s x dt from the last good
 *  fix), and the altitude-outlier rule (more than 100 m + 50 m/s x dt from the last good fix's
 *  altitude, coming back). Inline tracks, so a changed constant fails here whatever the fixtures
 * hold. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "model/xc_local_time.hpp"
#include "xc/flight.hpp"
#include "xc/igc_parser.hpp"

namespace {

using optiline::xc::IgcFile;
using optiline::xc::parse_igc;

/** A B record at time of day `t` (s), `north_m` metres north of 46N 8E (0.001-minute grid). */
std::string b_record(long t, double north_m = 0) {
  const long mmm = std::lround(north_m / 1852.0 * 1000.0);  // 1' of latitude = 1852 m
  char buf[64];
  std::snprintf(buf, sizeof buf, "B%02ld%02ld%02ld%02ld%05ldN00800000EA0150001550\n", t / 3600 % 24,
                t / 60 % 60, t % 60, 46 + mmm / 60000, mmm % 60000);
  return buf;
}

const std::string kHead = "AXXX001\nHFDTE160722\n";

/** Five fixes a second apart ending at `t_end`, then five starting at `t_next`. */
std::string rollover(long t_end, long t_next, double jump_m = 0) {
  std::string s = kHead;
  for (long k = 4; k >= 0; --k) s += b_record(t_end - k);
  for (long k = 0; k < 5; ++k) s += b_record(t_next + k, jump_m);
  return s;
}

bool rolled(const IgcFile& f) {
  for (const auto& d : f.diagnostics) {
    if (d.message.find("midnight rollover") != std::string::npos) return true;
  }
  return false;
}

constexpr long kH = 3600;

TEST(IgcBoundary, RolloverGapAtMostAnHour) {
  // 23:30:00 -> 00:30:00 is exactly an hour: accepted, the later fixes are on the next day.
  const IgcFile in = parse_igc(rollover(23 * kH + 30 * 60, 30 * 60), "in.igc");
  EXPECT_TRUE(rolled(in));
  ASSERT_EQ(in.fixes.size(), 10u);
  EXPECT_EQ(in.fixes.back().t_s, 86400 + 30 * 60 + 4);
  // one second more is not a rollover: the five morning fixes are a segment written out of time
  // order, put before the evening ones on the same day
  const IgcFile out = parse_igc(rollover(23 * kH + 30 * 60, 30 * 60 + 1), "out.igc");
  EXPECT_FALSE(rolled(out));
  EXPECT_EQ(out.fixes.size(), 10u);
  EXPECT_EQ(out.fixes.front().t_s, 30 * 60 + 1);
  EXPECT_LT(out.fixes.back().t_s, 86400);
}

TEST(IgcBoundary, RolloverOnlyFromTheEveningIntoTheEarlyMorning) {
  // Inside both windows, seconds either side of midnight: a rollover.
  EXPECT_TRUE(rolled(parse_igc(rollover(86400 - 1, 0), "a.igc")));
  // The evening window starts at 22:00 and the morning one ends before 02:00: a 4-hour
  // backward step from 21:59:59 or to 02:00:00 is never a rollover, whatever the gap rule says.
  EXPECT_FALSE(rolled(parse_igc(rollover(21 * kH + 59 * 60 + 59, 1 * kH + 59 * 60), "b.igc")));
  EXPECT_FALSE(rolled(parse_igc(rollover(22 * kH + 30 * 60, 2 * kH), "c.igc")));
  // A small backward step in the afternoon is not a new day: the five fixes are reordered.
  const IgcFile back = parse_igc(rollover(15 * kH, 14 * kH + 59 * 60), "d.igc");
  EXPECT_FALSE(rolled(back));
  EXPECT_EQ(back.fixes.size(), 10u);
  EXPECT_EQ(back.fixes.front().t_s, 14 * kH + 59 * 60);
}

TEST(IgcBoundary, RolloverNeedsTheTrackWithinReach) {
  // 10 s across midnight: reachable within 200 m + 100 m/s x 10 s = 1200 m. 1150 m away: the
  // first morning fix is on the next day.
  const IgcFile near = parse_igc(rollover(86400 - 5, 5, 1150), "near.igc");
  EXPECT_TRUE(rolled(near));
  EXPECT_EQ(near.fixes.size(), 10u);
  // 1300 m: not within reach after 10 s or 11 s (dropped as going backward); the fix 12 s
  // after the last evening fix is (1400 m) and starts the next day
  const IgcFile far = parse_igc(rollover(86400 - 5, 5, 1300), "far.igc");
  EXPECT_EQ(far.fixes.size(), 8u);
  ASSERT_TRUE(rolled(far));
  for (const auto& d : far.diagnostics) {
    if (d.message.find("midnight rollover") != std::string::npos) {
      EXPECT_EQ(d.line, 3 + 5 + 2);
    }
  }
}

/** Twenty still fixes at 10:00:00.., the 11th moved `north_m` away and back. */
IgcFile one_outlier(double north_m) {
  std::string s = kHead;
  for (long k = 0; k < 20; ++k) s += b_record(10 * kH + k, k == 10 ? north_m : 0);
  return parse_igc(s, "spike.igc");
}

TEST(IgcBoundary, SpikeIsMoreThan200mPlus100mpsTimesDt) {
  // dt = 1 s: the limit is 300 m (positions on the 0.001' grid, about 1.85 m).
  const IgcFile kept = one_outlier(292);
  EXPECT_EQ(kept.fixes.size(), 20u);
  EXPECT_TRUE(kept.spikes.empty());
  const IgcFile dropped = one_outlier(308);
  EXPECT_EQ(dropped.fixes.size(), 19u);
  ASSERT_EQ(dropped.spikes.size(), 1u);
  EXPECT_EQ(dropped.spikes[0].igc_line, 3 + 10);
}

TEST(IgcBoundary, SpikeLimitGrowsWithTheTimeStep) {
  // Fixes 5 s apart: the limit is 200 + 500 = 700 m.
  const auto track = [](double north_m) {
    std::string s = kHead;
    for (long k = 0; k < 20; ++k) s += b_record(10 * kH + 5 * k, k == 10 ? north_m : 0);
    return parse_igc(s, "spike5.igc");
  };
  EXPECT_TRUE(track(690).spikes.empty());
  EXPECT_EQ(track(710).spikes.size(), 1u);
}

/** Fixes at 10:00:00..04, one `leap_s` after the last, then 10:00:05..09. */
IgcFile leap(long leap_s) {
  std::string s = kHead;
  for (long k = 0; k < 5; ++k) s += b_record(10 * kH + k);
  s += b_record(10 * kH + 4 + leap_s);
  for (long k = 5; k < 10; ++k) s += b_record(10 * kH + k);
  return parse_igc(s, "leap.igc");
}

std::size_t count(const IgcFile& f, const std::string& needle) {
  std::size_t n = 0;
  for (const auto& d : f.diagnostics) n += d.message.find(needle) != std::string::npos;
  return n;
}

TEST(IgcBoundary, OneFixLeapingOver300sAheadIsTheOutlier) {
  // over 300 s: that one fix is dropped and the ten others are kept
  const IgcFile over = leap(301);
  EXPECT_EQ(count(over, "s ahead and the next fix goes back"), 1u);
  EXPECT_EQ(over.fixes.size(), 10u);
  // 300 s is an ordinary step: it is kept and the five later fixes, going back, are a segment
  // written out of time order, put back before it
  const IgcFile at = leap(300);
  EXPECT_EQ(count(at, "s ahead and the next fix goes back"), 0u);
  EXPECT_EQ(at.fixes.size(), 11u);
  EXPECT_EQ(count(at, "is before the previous fix"), 1u);
  EXPECT_EQ(count(at, "segments written out of time order"), 1u);
  EXPECT_EQ(at.fixes.back().t_s, 10 * kH + 4 + 300);
}

}  // namespace

namespace {

/** 20 fixes `dt_s` apart at 46N 8E with GNSS altitude 1550 m and pressure altitude 1500 m, fix
 *  10 (line 13) offset by `gnss_jump_m` / `pressure_jump_m`; `lasting` keeps the offset on every
 *  later fix too. */
IgcFile altitude_track(long dt_s, int gnss_jump_m, int pressure_jump_m = 0, bool lasting = false) {
  std::string s = kHead;
  for (long k = 0; k < 20; ++k) {
    const bool off = k == 10 || (lasting && k > 10);
    char buf[64];
    const long t = 10 * kH + dt_s * k;
    std::snprintf(buf, sizeof buf, "B%02ld%02ld%02ld4600000N00800000EA%05d%05d\n", t / 3600 % 24,
                  t / 60 % 60, t % 60, 1500 + (off ? pressure_jump_m : 0),
                  1550 + (off ? gnss_jump_m : 0));
    s += buf;
  }
  return parse_igc(s, "alt.igc");
}

std::size_t gnss_outliers(const IgcFile& f) {
  std::size_t n = 0;
  for (const auto& x : f.fixes) n += x.gnss_alt_outlier;
  return n;
}

}  // namespace

TEST(IgcBoundary, AltitudeOutlierIsMoreThan100mPlus50mpsTimesDt) {
  // dt = 1 s: the limit is 150 m, up or down.
  for (int sign : {1, -1}) {
    const IgcFile kept = altitude_track(1, sign * 150);
    EXPECT_EQ(gnss_outliers(kept), 0u);
    EXPECT_EQ(count(kept, "altitude outlier"), 0u);
    EXPECT_DOUBLE_EQ(kept.fixes[10].gnss_alt_m, 1550 + sign * 150);
    const IgcFile out = altitude_track(1, sign * 151);
    EXPECT_EQ(gnss_outliers(out), 1u);
    EXPECT_TRUE(out.fixes[10].gnss_alt_outlier);
    EXPECT_DOUBLE_EQ(out.fixes[10].gnss_alt_m, 1550);  // interpolated between its neighbours
    ASSERT_EQ(count(out, "GNSS altitude outlier on line 13 "), 1u);
    EXPECT_EQ(out.fixes.size(), 20u);  // the position stays
  }
}

TEST(IgcBoundary, AltitudeOutlierLimitScalesWithTheFixInterval) {
  // dt = 20 s (an old logger): the limit is 100 + 1000 = 1100 m.
  EXPECT_EQ(gnss_outliers(altitude_track(20, 1100)), 0u);
  EXPECT_EQ(gnss_outliers(altitude_track(20, 1101)), 1u);
  // and 2762 m in one interval (the peer's 465.33 outlier) is caught at 20 s too
  EXPECT_EQ(gnss_outliers(altitude_track(20, 2762)), 1u);
}

TEST(IgcBoundary, AltitudeOutlierPerChannelAndOnlyWhenItComesBack) {
  // A pressure-only outlier flags the pressure altitude, not the GNSS one.
  const IgcFile p = altitude_track(1, 0, 3000);
  EXPECT_EQ(gnss_outliers(p), 0u);
  EXPECT_TRUE(p.fixes[10].pressure_alt_outlier);
  EXPECT_DOUBLE_EQ(p.fixes[10].pressure_alt_m, 1500);
  EXPECT_EQ(count(p, "pressure altitude outlier on line 13 "), 1u);
  // A step the altitude stays at is not an outlier (kept as recorded).
  const IgcFile step = altitude_track(1, 3000, 0, true);
  EXPECT_EQ(gnss_outliers(step), 0u);
  EXPECT_DOUBLE_EQ(step.fixes[10].gnss_alt_m, 4550);
}

namespace {

std::optional<int> zone(const std::string& header) {
  return parse_igc("AXXX001\nHFDTE160722\n" + header + "\n" + b_record(10 * kH) +
                       b_record(10 * kH + 1) + b_record(10 * kH + 2) + b_record(10 * kH + 3) +
                       b_record(10 * kH + 4),
                   "tz.igc")
      .utc_offset_min;
}

}  // namespace

TEST(IgcBoundary, TimeZoneHoursFromUtcAtMost14) {
  // The forms in the peer's files and the spec's: +1.00, 0, 1, 2.00; halves and hh:mm.
  EXPECT_EQ(zone("HFTZNTIMEZONE:+1.00"), 60);
  EXPECT_EQ(zone("HFTZNTIMEZONE:0"), 0);
  EXPECT_EQ(zone("HFTZNTIMEZONE:2.00"), 120);
  EXPECT_EQ(zone("HFTZNTIMEZONE:-3.5"), -210);
  EXPECT_EQ(zone("HFTZNTIMEZONE:5:30"), 330);
  EXPECT_EQ(zone("HFTZNTIMEZONE:+14"), 14 * 60);
  EXPECT_EQ(zone("HFTZNTIMEZONE:-14.00"), -14 * 60);
  EXPECT_FALSE(zone("HFTZNTIMEZONE:+14.5"));  // past the limit: ignored with a warning
  EXPECT_FALSE(zone("HFTZNTIMEZONE:CET"));
  EXPECT_FALSE(zone("HFTZNTIMEZONE:5:60"));
  EXPECT_FALSE(zone("HFDTE160722"));  // no HFTZN
  // Flytec's UTC offset in decimal hours with a unit (4 of 73 public files), and its site name.
  EXPECT_EQ(zone("HFTZNUTCOFFSET:  8.00h"), 480);
  EXPECT_EQ(zone("HFTZNUTCOFFSET: -3.50h"), -210);
  EXPECT_EQ(zone("HFTZNTIMEZONE:+2"), 120);
  EXPECT_FALSE(zone("HFTZNUTCOFFSET: 8.00hh"));
}

TEST(IgcBoundary, SiteNameAndMissingGlider) {
  const std::string fixes = b_record(10 * kH) + b_record(10 * kH + 1) + b_record(10 * kH + 2) +
                            b_record(10 * kH + 3) + b_record(10 * kH + 4);
  const IgcFile f = parse_igc(kHead + "HFSITSITE:Annecy Forclaz\n" + fixes, "site.igc");
  EXPECT_EQ(f.site, "Annecy Forclaz");
  EXPECT_TRUE(f.glider.empty());  // no HFGTY/HFGID: nothing, not "" printed as a value
  EXPECT_TRUE(parse_igc(kHead + fixes, "nosite.igc").site.empty());
}

TEST(LocalTime, ShiftedWithTheDayWrapped) {
  using optiline::model::local_time_of_day;
  using optiline::model::utc_and_local;
  using optiline::model::utc_offset_text;
  EXPECT_EQ(utc_offset_text(120), "UTC+2");
  EXPECT_EQ(utc_offset_text(-210), "UTC-3:30");
  EXPECT_EQ(utc_offset_text(0), "UTC+0");
  EXPECT_EQ(local_time_of_day("2022-07-16T23:30:00Z", 120), "01:30:00");
  EXPECT_EQ(local_time_of_day("00:10:05Z", -30), "23:40:05");
  EXPECT_EQ(utc_and_local("2022-07-16T12:34:56Z", 330), "12:34:56 UTC (18:04:56 local, UTC+5:30)");
  EXPECT_EQ(utc_and_local("2022-07-16T12:34:56Z", std::nullopt), "12:34:56 UTC");
}
