/** The IGC parser on the defect fixtures of tests/xc_input (made by make_fixtures.py; each named
 *  after its defect) and on small inline records. */
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "xc/flight.hpp"
#include "xc/igc_parser.hpp"

namespace fs = std::filesystem;
using optiline::core::InputError;
using optiline::xc::IgcFile;
using optiline::xc::parse_igc;

namespace {

const fs::path kDir = fs::path(OPTILINE_SOURCE_DIR) / "tests" / "xc_input";

IgcFile load(const std::string& name) { return optiline::xc::read_igc(kDir / name); }

/** Diagnostics whose message contains `needle`. */
std::vector<optiline::model::XcDiagnostic> diags(const IgcFile& f, const std::string& needle) {
  std::vector<optiline::model::XcDiagnostic> out;
  for (const auto& d : f.diagnostics) {
    if (d.message.find(needle) != std::string::npos) out.push_back(d);
  }
  return out;
}

std::size_t warnings(const IgcFile& f) {
  return static_cast<std::size_t>(std::count_if(
      f.diagnostics.begin(), f.diagnostics.end(),
      [](const auto& d) { return d.severity == optiline::model::XcSeverity::kWarning; }));
}

/** The InputError message parse_igc throws for `text` (fails the test when none is thrown). */
std::string refusal(std::string_view text, const std::string& path = "t.igc") {
  try {
    parse_igc(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

std::string refusal_of(const std::string& name) {
  try {
    load(name);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << ": no InputError";
  return {};
}

// Five fixes 1 s apart (a minimal valid file).
const std::string kFive =
    "AXXX\nHFDTE160722\n"
    "B1000004600000N00800000EA0150001550\n"
    "B1000014600010N00800000EA0150101551\n"
    "B1000024600020N00800000EA0150201552\n"
    "B1000034600030N00800000EA0150301553\n"
    "B1000044600040N00800000EA0150401554\n";

}  // namespace

TEST(IgcParser, DecodesBRecordFields) {
  const IgcFile f = parse_igc(kFive, "five.igc");
  ASSERT_EQ(f.fixes.size(), 5u);
  EXPECT_EQ(f.date, "2022-07-16");
  EXPECT_DOUBLE_EQ(f.fixes[1].lat_deg, 46.0 + 0.010 / 60.0);
  EXPECT_DOUBLE_EQ(f.fixes[1].lon_deg, 8.0);
  EXPECT_EQ(f.fixes[1].pressure_alt_m, 1501);
  EXPECT_EQ(f.fixes[1].gnss_alt_m, 1551);
  EXPECT_EQ(f.fixes[0].t_s, 36000);
  EXPECT_EQ(f.fixes[0].igc_line, 3);
  EXPECT_EQ(f.g_record, "absent");
  EXPECT_TRUE(f.has_pressure_alt);
  EXPECT_EQ(warnings(f), 0u);
  EXPECT_EQ(optiline::xc::fix_time_utc(f.date, f.fixes[4].t_s), "2022-07-16T10:00:04Z");
}

TEST(IgcParser, SouthWestHemispheres) {
  std::string t = kFive;
  for (std::size_t p = 0; (p = t.find("N008", p)) != std::string::npos;) t.replace(p, 4, "S008");
  for (std::size_t p = 0; (p = t.find("0000EA", p)) != std::string::npos;)
    t.replace(p, 6, "0000WA");
  const IgcFile f = parse_igc(t, "sw.igc");
  EXPECT_LT(f.fixes[0].lat_deg, 0);
  EXPECT_DOUBLE_EQ(f.fixes[0].lon_deg, -8.0);
}

TEST(IgcParser, BothDateForms) {
  EXPECT_EQ(parse_igc(kFive, "a").date, "2022-07-16");
  std::string t = kFive;
  t.replace(t.find("HFDTE160722"), 11, "HFDTEDATE:010199,03");
  const IgcFile f = parse_igc(t, "b");
  EXPECT_EQ(f.date, "1999-01-01");
  EXPECT_EQ(f.flight_of_day, 3);
  t = kFive;
  t.replace(t.find("HFDTE160722"), 11, "HFDTE310222");  // 31 February
  const IgcFile g = parse_igc(t, "c");
  EXPECT_EQ(g.date, "");
  EXPECT_EQ(diags(g, "not a calendar date").size(), 1u);
}

TEST(IgcParser, OddDateHeaderSources) {
  std::string t = kFive;
  t.replace(t.find("HFDTE160722"), 11, "HPDTE: 160722");  // pilot-entered, with a colon
  EXPECT_EQ(parse_igc(t, "p").date, "2022-07-16");
}

TEST(IgcParser, EnlAndMissingExtensions) {
  std::string t = "AXXX\nHFDTE160722\nI033638ENL3940SIU4142TDS\n";
  t += "B1000004600000N00800000EA0150001550123071\n";  // ENL 123, SIU 07, TDS 1
  t += "B1000014600010N00800000EA015010155145608\n";
  t += "B1000024600020N00800000EA01502015520\n";  // extensions cut short: ENL absent
  t += "B1000034600030N00800000EA01503015530\n";
  t += "B1000044600040N00800000EA01504015540\n";
  const IgcFile f = parse_igc(t, "enl.igc");
  ASSERT_EQ(f.fixes.size(), 5u);
  EXPECT_EQ(f.fixes[0].enl, 123);
  EXPECT_EQ(f.fixes[0].siu, 7);
  EXPECT_EQ(f.fixes[1].enl, 456);
  EXPECT_EQ(f.fixes[2].enl, -1);
  EXPECT_EQ(f.fixes[2].fxa_m, -1);
  EXPECT_EQ(warnings(f), 0u);
}

TEST(IgcParser, OverwideExtensionIsIgnoredNotOverflowed) {
  std::string t = "AXXX\nHFDTE160722\nI013699LAD\n";
  const std::string digits(64, '9');  // would overflow an int (undefined behaviour)
  for (int s = 0; s < 5; ++s) {
    t += "B10000" + std::to_string(s) + "4600000N00800000EA0150001550" + digits + "\n";
  }
  const IgcFile f = parse_igc(t, "wide.igc");
  ASSERT_EQ(f.fixes.size(), 5u);
  EXPECT_DOUBLE_EQ(f.fixes[0].lat_deg, 46.0);
}

TEST(IgcParser, DiagnosticsAreUtf8WhateverTheFileHolds) {
  // Raw bytes from the file reach messages only escaped (found by fuzzing: an I-record code).
  std::string t = kFive;
  t.insert(t.find("B1"), "I013618F\xFD}\nH\xFE\xFD\xFCX\xE9\n");
  const IgcFile f = parse_igc(t, "bytes.igc");
  ASSERT_FALSE(f.diagnostics.empty());
  for (const auto& d : f.diagnostics)
    EXPECT_TRUE(optiline::xc::is_valid_utf8(d.message)) << d.message;
  EXPECT_EQ(diags(f, "extension F\\xFD} at bytes 36-18").size(), 1u);
}

TEST(IgcParser, MalformedIRecordIsIgnored) {
  std::string t = kFive;
  t.insert(t.find("B1"), "I02363\n");
  const IgcFile f = parse_igc(t, "i.igc");
  EXPECT_EQ(f.fixes.size(), 5u);
  EXPECT_EQ(diags(f, "I record declares 2 extensions but is too short").size(), 1u);
}

TEST(IgcParser, HeaderFields) {
  std::string t = kFive;
  t.insert(t.find("B1"),
           "HFPLTPILOTINCHARGE: Ann Example \nHFGTYGLIDERTYPE:Advance Sigma\nHFGIDGLIDERID:CH-7\n"
           "HFCIDCOMPETITIONID:77\nHOPLTPILOT:second ignored\n");
  const IgcFile f = parse_igc(t, "h");
  EXPECT_EQ(f.pilot, "Ann Example");
  EXPECT_EQ(f.glider, "Advance Sigma (CH-7)");
  EXPECT_EQ(f.competition_id, "77");
  EXPECT_EQ(f.logger, "XXX");
}

TEST(IgcParser, MixedLineEndingsGiveTheSameFixesAndLineNumbers) {
  const IgcFile mixed = load("crlf-mixed.igc");
  const IgcFile spike_free = load("g-record.igc");  // same fixes, CRLF only
  ASSERT_EQ(mixed.fixes.size(), 400u);
  ASSERT_EQ(mixed.fixes.size(), spike_free.fixes.size());
  for (std::size_t i = 0; i < mixed.fixes.size(); ++i) {
    EXPECT_EQ(mixed.fixes[i].t_s, spike_free.fixes[i].t_s);
    EXPECT_EQ(mixed.fixes[i].igc_line, spike_free.fixes[i].igc_line);
    EXPECT_DOUBLE_EQ(mixed.fixes[i].lat_deg, spike_free.fixes[i].lat_deg);
  }
  EXPECT_EQ(mixed.fixes[0].igc_line, 6);
  EXPECT_EQ(mixed.diagnostics.size(), spike_free.diagnostics.size());
}

TEST(IgcParser, MidnightRolloverAddsADay) {
  const IgcFile f = load("midnight-rollover.igc");
  ASSERT_EQ(f.fixes.size(), 400u);
  EXPECT_EQ(f.fixes.front().t_s, 86400 - 120);
  EXPECT_EQ(f.fixes.back().t_s, 86400 - 120 + 399);
  const auto r = diags(f, "midnight rollover");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].line, 6 + 120);  // the 00:00:00 fix
  EXPECT_EQ(warnings(f), 0u);
  EXPECT_EQ(optiline::xc::fix_time_utc(f.date, f.fixes.back().t_s), "2022-07-17T00:04:39Z");
}

// 30 morning fixes 300 km away after late-evening ones: no rollover (out of reach), so a segment
// written out of time order: ordered before the evening ones, on the same day, named once.
TEST(IgcParser, FalseRolloverIsReorderedNotANewDay) {
  const IgcFile f = load("false-rollover.igc");
  EXPECT_EQ(f.fixes.size(), 380u);
  EXPECT_LT(f.fixes.back().t_s, 86400);
  EXPECT_EQ(f.fixes.front().t_s, 600);
  EXPECT_TRUE(diags(f, "midnight rollover").empty());
  EXPECT_EQ(diags(f, "is before the previous fix").size(), 1u);  // one line for the run
  EXPECT_EQ(diags(f, "segments written out of time order").size(), 1u);
}

TEST(IgcParser, BackwardJumpDropsTheFixWithAWarning) {
  const IgcFile f = load("backward-jump.igc");
  EXPECT_EQ(f.fixes.size(), 400u);
  const auto d = diags(f, "is before the previous fix");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].severity, optiline::model::XcSeverity::kWarning);
  EXPECT_EQ(d[0].line, 6 + 200);
  for (std::size_t i = 1; i < f.fixes.size(); ++i) EXPECT_GT(f.fixes[i].t_s, f.fixes[i - 1].t_s);
}

TEST(IgcParser, TimeLeapingAheadOnceIsTheOutlier) {
  std::string t = kFive;
  t.insert(t.find("B100002"), "B1300014600015N00800000EA0150001550\n");  // 13:00:01, bogus
  const IgcFile f = parse_igc(t, "leap.igc");
  EXPECT_EQ(f.fixes.size(), 5u);
  EXPECT_EQ(diags(f, "s ahead and the next fix goes back").size(), 1u);
}

TEST(IgcParser, DuplicateTimesKeepTheFirst) {
  const IgcFile f = load("dup-fixes.igc");
  const IgcFile ref = load("g-record.igc");
  ASSERT_EQ(f.fixes.size(), 400u);
  for (std::size_t i = 0; i < f.fixes.size(); ++i) {
    EXPECT_DOUBLE_EQ(f.fixes[i].lat_deg, ref.fixes[i].lat_deg);  // not the moved copy
    EXPECT_EQ(f.fixes[i].igc_line, 6 + 3 * static_cast<std::int64_t>(i));
  }
  // 800 duplicates: 20 listed, one summary for the other 780.
  EXPECT_EQ(diags(f, "the first one, line").size(), 20u);
  const auto s = diags(f, "780 more \"duplicate time\" lines");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NE(s[0].message.find("lines 37-1205"), std::string::npos) << s[0].message;
}

TEST(IgcParser, VFixesAreDropped) {
  const IgcFile f = load("v-fixes.igc");
  EXPECT_EQ(f.fixes.size(), 400u - 16u);
  EXPECT_EQ(diags(f, "fix marked V").size(), 16u);
  EXPECT_EQ(warnings(f), 0u);
}

TEST(IgcParser, ZeroZeroPositionsAreDropped) {
  const IgcFile f = load("zero-zero.igc");
  EXPECT_EQ(f.fixes.size(), 399u);
  EXPECT_EQ(diags(f, "position 0/0").size(), 11u);
  for (const auto& x : f.fixes) EXPECT_GT(x.lat_deg, 40);
}

TEST(IgcParser, SpikesAreDroppedFromScoring) {
  const IgcFile f = load("spike.igc");
  EXPECT_EQ(f.fixes.size(), 396u);
  ASSERT_EQ(f.spikes.size(), 4u);
  for (const auto& s : f.spikes) EXPECT_TRUE(s.spike);
  EXPECT_EQ(f.spikes[0].igc_line, 6 + 150);
  EXPECT_EQ(f.spikes[1].igc_line, 6 + 250);
  EXPECT_EQ(f.spikes[3].igc_line, 6 + 252);
  const auto d = diags(f, "speed spike");
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NE(d[0].message.find("50.04 km"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("dropped from scoring"), std::string::npos);
  for (const auto& x : f.fixes) EXPECT_FALSE(x.spike);
  for (std::size_t i = 1; i < f.fixes.size(); ++i) {
    EXPECT_LT(std::abs(f.fixes[i].lat_deg - f.fixes[i - 1].lat_deg), 0.01);
  }
}

TEST(IgcParser, StaleFirstFixesAreDropped) {
  const IgcFile f = load("stale-first-fixes.igc");
  EXPECT_EQ(f.fixes.size(), 400u);
  EXPECT_EQ(f.spikes.size(), 2u);
  EXPECT_NEAR(f.fixes[0].lat_deg, 46.0, 1e-9);
}

TEST(IgcParser, TrackDiscontinuityIsKept) {
  // A 30 km jump after which the track carries on from the new place.
  std::string t = kFive;
  for (int s = 5; s < 12; ++s) {
    t += "B1000" + std::string(s < 10 ? "0" : "") + std::to_string(s) +
         "4616000N00800000EA0150001550\n";
  }
  const IgcFile f = parse_igc(t, "jump.igc");
  EXPECT_EQ(f.fixes.size(), 12u);
  EXPECT_TRUE(f.spikes.empty());
  EXPECT_EQ(diags(f, "kept as a track discontinuity").size(), 1u);
}

TEST(IgcParser, LadLodExtraDecimalsAndExtensions) {
  const IgcFile f = load("lad-lod.igc");
  ASSERT_EQ(f.fixes.size(), 400u);
  // Fix 1: LAD 07, LOD 03 -> minutes 00.00007 and 00.00003 added.
  EXPECT_NEAR(f.fixes[1].lat_deg, 46.0 + 0.00007 / 60.0, 1e-12);
  EXPECT_NEAR(f.fixes[1].lon_deg, 8.0 + 0.00003 / 60.0, 1e-12);
  EXPECT_EQ(f.fixes[1].fxa_m, 1);
  EXPECT_EQ(f.fixes[1].siu, 1);
  EXPECT_EQ(f.fixes[13].fxa_m, 13);
  EXPECT_EQ(f.fixes[13].siu, 1);
  EXPECT_EQ(f.fixes[13].enl, -1);
  EXPECT_EQ(warnings(f), 0u);
}

TEST(IgcParser, NegativeAltitudes) {
  const IgcFile f = load("negative-alt.igc");
  ASSERT_EQ(f.fixes.size(), 400u);
  EXPECT_EQ(f.fixes[0].pressure_alt_m, -100);
  EXPECT_EQ(f.fixes[0].gnss_alt_m, -50);
  EXPECT_EQ(f.fixes.back().pressure_alt_m, -190);
  EXPECT_EQ(warnings(f), 0u);
}

TEST(IgcParser, Windows1252HeaderBecomesUtf8) {
  const IgcFile f = load("windows-1252-header.igc");
  EXPECT_EQ(f.pilot, "J\xC3\xBCrgen M\xC3\xBCller");
  EXPECT_EQ(f.glider,
            "Ozone \xC5\xA0iva \xE2\x82\xAC \xC3\xA9"
            "dition");
  EXPECT_EQ(f.competition_id, "<b>42</b>");  // kept verbatim; writers escape it
  EXPECT_EQ(f.date, "2022-07-16");
  EXPECT_EQ(f.flight_of_day, 2);
  EXPECT_EQ(diags(f, "decoded as Windows-1252").size(), 2u);
  nlohmann::json j = {{"pilot", f.pilot}, {"glider", f.glider}};
  EXPECT_NO_THROW((void)j.dump());
}

TEST(IgcParser, UnknownRecordsAndOverlongLines) {
  const IgcFile f = load("unknown-records.igc");
  EXPECT_EQ(f.fixes.size(), 400u);
  EXPECT_EQ(diags(f, "unknown record type 'X'").size(), 1u);
  EXPECT_EQ(diags(f, "unknown record type 'b'").size(), 1u);
  const auto d = diags(f, "bytes (IGC lines are at most 76): skipped");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].line, 6 + 20);
  EXPECT_EQ(f.b_records, 401);
}

TEST(IgcParser, GRecordIsNeverValid) {
  EXPECT_EQ(load("g-record.igc").g_record, "present, not verified");
  EXPECT_EQ(load("v-fixes.igc").g_record, "absent");
}

TEST(IgcParser, MalformedBRecordsAreSkipped) {
  std::string t = kFive;
  t += "B10000X4600040N00800000EA0150401554\n";  // time
  t += "B1000064600040X00800000EA0150401554\n";  // hemisphere
  t += "B1000074660040N00800000EA0150401554\n";  // 60 minutes
  t += "B1000084600040N00800000EQ0150401554\n";  // validity
  t += "B1000094600040N00800000EA01X0401554\n";  // altitude
  t += "B1000104600040N00800000EA01504\n";       // short
  t += "B1000119100040N00800000EA0150401554\n";  // latitude 91
  const IgcFile f = parse_igc(t, "m.igc");
  EXPECT_EQ(f.fixes.size(), 5u);
  EXPECT_EQ(diags(f, "malformed B record").size(), 7u);
  EXPECT_EQ(diags(f, "malformed B record")[0].line, 8);
}

TEST(IgcParser, RefusesWhatIsNotAFlight) {
  EXPECT_NE(refusal_of("no-b-records.igc").find("no-b-records.igc:6: no B records"),
            std::string::npos)
      << refusal_of("no-b-records.igc");
  EXPECT_NE(refusal_of("too-few-fixes.igc").find(":10: only 4 usable fixes out of 5"),
            std::string::npos)
      << refusal_of("too-few-fixes.igc");
  EXPECT_NE(refusal_of("not-igc-json.igc").find(":1: not an IGC file: it looks like JSON"),
            std::string::npos);
  EXPECT_NE(refusal_of("binary.igc").find(":1: not an IGC file: binary data"), std::string::npos);
  EXPECT_NE(refusal("<?xml version=\"1.0\"?><gpx/>").find("looks like XML"), std::string::npos);
  EXPECT_NE(refusal("").find("empty"), std::string::npos);
  EXPECT_NE(refusal("hello world\nthis is text\n").find("t.igc:1: not an IGC file"),
            std::string::npos);
  EXPECT_NE(
      refusal(std::string(optiline::xc::kMaxIgcBytes + 1, 'L')).find("more than the IGC limit"),
      std::string::npos);
}

TEST(IgcParser, RefusesMoreThanTheFixLimit) {
  std::string t = "AXXX\nHFDTE160722\n";
  const std::size_t n = optiline::xc::kMaxIgcFixes + 1;
  t.reserve(n * 36 + 64);
  char buf[64];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = i % 86400;  // times wrap: every rollover accepted, still increasing
    std::snprintf(buf, sizeof buf, "B%02zu%02zu%02zu4600000N00800000EA0150001550\n", s / 3600,
                  s / 60 % 60, s % 60);
    t += buf;
  }
  const std::string msg = refusal(t);
  EXPECT_NE(msg.find("more than 500000 usable fixes"), std::string::npos) << msg;
}

TEST(IgcParser, ReadIgcRefusesMissingFile) {
  EXPECT_THROW(optiline::xc::read_igc(kDir / "does-not-exist.igc"), InputError);
}

TEST(IgcText, Utf8Validation) {
  EXPECT_TRUE(optiline::xc::is_valid_utf8("plain"));
  EXPECT_TRUE(optiline::xc::is_valid_utf8("J\xC3\xBCrgen \xE2\x82\xAC \xF0\x9F\xAA\x82"));
  EXPECT_FALSE(optiline::xc::is_valid_utf8("J\xFCrgen"));
  EXPECT_FALSE(optiline::xc::is_valid_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(optiline::xc::is_valid_utf8("\xED\xA0\x80"));      // surrogate
  EXPECT_FALSE(optiline::xc::is_valid_utf8("\xF4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(optiline::xc::is_valid_utf8("\xE2\x82"));          // truncated
}

TEST(IgcText, Windows1252Decoding) {
  EXPECT_EQ(optiline::xc::windows1252_to_utf8("\x80\x8A\x9F\xFC\xE9 a"),
            "\xE2\x82\xAC\xC5\xA0\xC5\xB8\xC3\xBC\xC3\xA9 a");
  EXPECT_EQ(optiline::xc::windows1252_to_utf8("\x81"), "\xEF\xBF\xBD");
}

TEST(IgcText, FixTimeUtcCrossesMonthsAndYears) {
  EXPECT_EQ(optiline::xc::fix_time_utc("2022-12-31", 86400 + 5), "2023-01-01T00:00:05Z");
  EXPECT_EQ(optiline::xc::fix_time_utc("2024-02-28", 86400), "2024-02-29T00:00:00Z");
  EXPECT_EQ(optiline::xc::fix_time_utc("", 3661), "01:01:01Z");
}

// A logger stuck on one fix writes the same B record over and over (a 5 MB public file): the
// cause is named, not the duplicate times it implies.
TEST(IgcParser, EveryBRecordIdenticalIsTheNamedCause) {
  std::string t = "AXXX\nHFDTE160722\n";
  for (int i = 0; i < 1000; ++i) t += "B1000004600000N00800000EA0150001550\n";
  const std::string why = refusal(t, "stuck.igc");
  EXPECT_NE(why.find("stuck.igc:3:"), std::string::npos) << why;
  EXPECT_NE(why.find("every B record is identical: 1000 copies of line 3"), std::string::npos)
      << why;
  // One record differing is not that cause: the usable-fix count and its reasons are given.
  t += "B1000014600000N00800000EA0150001550\n";
  const std::string other = refusal(t, "stuck.igc");
  EXPECT_EQ(other.find("identical"), std::string::npos) << other;
  EXPECT_NE(other.find("only 2 usable fixes"), std::string::npos) << other;
}

// The message for too few usable fixes lists the dropped-line reasons it points to, counted,
// with the first line of each.
TEST(IgcParser, TooFewFixesNamesTheDroppedLineReasons) {
  std::string t = "AXXX\nHFDTE160722\n";
  for (int i = 0; i < 3; ++i) {
    t += "B10000" + std::to_string(i) + "4600000N00800000EA0150001550\n";
  }
  for (int i = 3; i < 10; ++i) {
    t += "B10000" + std::to_string(i) + "4600000N00800000EV0150001550\n";
  }
  const std::string why = refusal(t);
  EXPECT_NE(why.find("the dropped-line reasons: 7 x V fix (first on line 6)"), std::string::npos)
      << why;
}
