/** Fixes out of time order (src/xc/igc_parser.cpp, order_segments): a file whose segments are
 *  written out of order (swapped halves, concatenated logs with overlap) is ordered by time and
 *  scores as the flight written in order; segments that interleave are refused. The flights
 *  are simulated here (src/sim, seeded), then their B records rearranged. */
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "sim/flight_simulator.hpp"
#include "test_seed.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

/** A simulated flight split into its header lines and its B records. */
struct Lines {
  std::string head;
  std::vector<std::string> b;
  std::string text(const std::vector<std::string>& records) const {
    std::string t = head;
    for (const auto& r : records) t += r + "\r\n";
    return t;
  }
};

Lines simulated() {
  sim::SimConfig c;
  c.course = sim::CourseKind::kFlatTriangle;
  c.size_km = 15;
  c.seed = test::test_seed();
  const std::string igc = sim::simulate_flight(c).igc;
  Lines l;
  std::size_t pos = 0;
  while (pos < igc.size()) {
    const std::size_t end = igc.find("\r\n", pos);
    const std::string line = igc.substr(pos, end - pos);
    (line[0] == 'B' ? l.b.push_back(line) : void(l.head += line + "\r\n"));
    pos = end == std::string::npos ? igc.size() : end + 2;
  }
  return l;
}

std::size_t head_lines(const Lines& l) {
  return static_cast<std::size_t>(std::count(l.head.begin(), l.head.end(), '\n'));
}

const model::XcDiagnostic* find(const IgcFile& f, const std::string& needle) {
  for (const auto& d : f.diagnostics) {
    if (d.message.find(needle) != std::string::npos) return &d;
  }
  return nullptr;
}

// Swapped halves (a public file scored 36.08 instead of 82.17 when the first half was dropped):
// ordered by time, the same fixes and the same score as the flight in order, with a warning
// naming the moved lines.
TEST(OutOfOrder, SwappedHalvesAreOrderedAndScoreAsTheFlight) {
  const Lines l = simulated();
  ASSERT_GT(l.b.size(), 200u);
  const std::size_t half = l.b.size() / 2;
  std::vector<std::string> swapped(l.b.begin() + static_cast<long>(half), l.b.end());
  swapped.insert(swapped.end(), l.b.begin(), l.b.begin() + static_cast<long>(half));
  const IgcFile in_order = parse_igc(l.text(l.b), "in-order.igc");
  const IgcFile f = parse_igc(l.text(swapped), "swapped.igc");
  ASSERT_EQ(f.fixes.size(), in_order.fixes.size());
  for (std::size_t i = 0; i < f.fixes.size(); ++i) {
    ASSERT_EQ(f.fixes[i].t_s, in_order.fixes[i].t_s) << i;
    ASSERT_EQ(f.fixes[i].lat_deg, in_order.fixes[i].lat_deg) << i;
  }
  const model::XcDiagnostic* d = find(f, "segments written out of time order");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->severity, model::XcSeverity::kWarning);
  const auto moved_from = static_cast<std::int64_t>(head_lines(l) + (l.b.size() - half) + 1);
  EXPECT_EQ(d->line, moved_from);
  EXPECT_NE(d->message.find("lines " + std::to_string(moved_from) + "-" +
                            std::to_string(head_lines(l) + l.b.size())),
            std::string::npos)
      << d->message;
  const RuleSet rules = load_rules("xcontest");
  EXPECT_EQ(score_flight(f, rules).best.score, score_flight(in_order, rules).best.score);
}

// Concatenated logs that overlap: the last 60 fixes of the first log written again at the start
// of the second. The copies are dropped as duplicates and the count is said (59: the copy of the
// last fix kept has its time, a duplicate time at once).
TEST(OutOfOrder, OverlappingLogsDropTheDuplicates) {
  const Lines l = simulated();
  const std::size_t half = l.b.size() / 2;
  std::vector<std::string> joined(l.b.begin(), l.b.begin() + static_cast<long>(half));
  joined.insert(joined.end(), l.b.begin() + static_cast<long>(half - 60), l.b.end());
  const IgcFile f = parse_igc(l.text(joined), "joined.igc");
  EXPECT_EQ(f.fixes.size(), parse_igc(l.text(l.b), "in-order.igc").fixes.size());
  const model::XcDiagnostic* d = find(f, "segments written out of time order");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->message.find("59 duplicate(s) dropped"), std::string::npos) << d->message;
}

// Every other fix of a stretch written at the end: the moved fixes interleave in time with the
// ones left in place, which no concatenation does. Refused, naming the line.
TEST(OutOfOrder, InterleavedFixesAreRefused) {
  const Lines l = simulated();
  std::vector<std::string> kept, moved;
  for (std::size_t i = 0; i < l.b.size(); ++i) {
    (i >= 100 && i < 140 && i % 2 == 1 ? moved : kept).push_back(l.b[i]);
  }
  kept.insert(kept.end(), moved.begin(), moved.end());
  try {
    parse_igc(l.text(kept), "interleaved.igc");
    ADD_FAILURE() << "not refused";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("interleaved.igc:"), std::string::npos) << m;
    EXPECT_NE(m.find("the segments interleave"), std::string::npos) << m;
  }
}

// Fewer than 5 fixes going back (a logger glitch) are no segment: dropped, each run named.
TEST(OutOfOrder, AShortRunBackIsAGlitchDropped) {
  const Lines l = simulated();
  std::vector<std::string> b = l.b;
  std::vector<std::string> glitch(b.begin() + 50, b.begin() + 53);  // 3 fixes, again at 150
  b.insert(b.begin() + 150, glitch.begin(), glitch.end());
  // ... and given new positions so they are no duplicates: 0.001' further north
  for (int k = 0; k < 3; ++k) b[150 + static_cast<std::size_t>(k)][13] = '9';
  const IgcFile f = parse_igc(l.text(b), "glitch.igc");
  EXPECT_EQ(f.fixes.size(), parse_igc(l.text(l.b), "in-order.igc").fixes.size());
  const model::XcDiagnostic* d = find(f, "too few to be a segment");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, static_cast<std::int64_t>(head_lines(l) + 151));
  EXPECT_NE(d->message.find("(3 fixes) are out of time order"), std::string::npos) << d->message;
  EXPECT_EQ(find(f, "segments written out of time order"), nullptr);
}

}  // namespace
}  // namespace optiline::xc
