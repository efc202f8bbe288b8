#include "xc/flight_detect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <tuple>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geo/earth.hpp"
#include "xc/igc_parser.hpp"

namespace optiline::xc {
namespace {

using model::XcSeverity::kInfo;

// Durations below are for a fix every second or few; Scale stretches them for sparse tracks.
constexpr double kHalfWindowS = 10;         // centred speed window: 20 s
constexpr double kMovingSpeedMps = 4.0;     // ground speed above: moving
constexpr double kMovingVerticalMps = 1.2;  // |net vertical speed| above: moving
constexpr double kStillSpeedMps = 2.5;      // ground speed below: still (with the next two)
constexpr double kStillNetVerticalMps = 0.35;
constexpr double kStillAbsVerticalMps = 0.6;
constexpr double kTakeoffSustainS = 60;  // moving this long: a flight has started
constexpr double kLandingSustainS = 30;  // still this long: the flight has ended
constexpr std::int64_t kGapS = 120;      // no fix for longer: a gap in the track
constexpr std::int64_t kMaxBridgedGapS = 3600;
constexpr double kBridgeSpeedMps = 40;  // a gap bridged in flight must be flyable
constexpr double kCirclingDeg = 720;    // turned this far one way within kCirclingWindowS
constexpr std::int64_t kCirclingWindowS = 120;
constexpr double kCarMedianSpeedMps = 10;
constexpr double kCarLevelFraction = 0.5;
constexpr double kCarLevelVerticalMps = -0.3;  // net vertical speed above this: level or climbing
constexpr std::size_t kExtentSamples = 1000;
// Ride-ups (src/xc/README.md §Ride-ups): net climb from take-off to landing at least this ...
constexpr double kRideUpNetClimbMps = 2.0;
// ... climbing (window vertical speed over kRideUpClimbingMps) at least this share of the fixes
constexpr double kRideUpClimbingFraction = 0.8;
constexpr double kRideUpClimbingMps = 0.5;
// How many fix intervals each duration spans at least (src/xc/README.md §Flight detection; take-off
// and landing tests scale with the fix interval, so a track thinned to every 10th or 20th fix gives
// the same flights). A landing needs 6 intervals of stillness: with a fix every 20 s, two slow
// fixes of a glider soaring into wind are not a landing.
constexpr double kHalfWindowFixes = 1.5;
constexpr double kTakeoffSustainFixes = 3;
constexpr double kLandingSustainFixes = 6;
constexpr double kGapFixes = 5;
constexpr double kCirclingWindowFixes = 6;
constexpr double kOpenStartS = 30;
constexpr double kCirclingVisibleIntervalS = 6;  // sparser fixes alias a 20-30 s circle
constexpr double kThermalClimbMps = 1.5;

/** The durations of the tests for a track with a typical fix interval `interval_s`. */
struct Scale {
  double half_window_s, takeoff_s, landing_s, open_start_s;
  std::int64_t gap_s, circling_window_s;
  explicit Scale(double interval_s)
      : half_window_s(std::max(kHalfWindowS, kHalfWindowFixes * interval_s)),
        takeoff_s(std::max(kTakeoffSustainS, kTakeoffSustainFixes * interval_s)),
        landing_s(std::max(kLandingSustainS, kLandingSustainFixes * interval_s)),
        open_start_s(std::max(kOpenStartS, kHalfWindowFixes * interval_s)),
        gap_s(std::max<std::int64_t>(kGapS, std::llround(kGapFixes * interval_s))),
        circling_window_s(std::max<std::int64_t>(
            kCirclingWindowS, std::llround(kCirclingWindowFixes * interval_s))) {}
};

/** The typical fix interval: the median time step, s (at least 1). */
double median_interval_s(const std::vector<Fix>& f) {
  std::vector<std::int64_t> dt;
  dt.reserve(f.size());
  for (std::size_t i = 1; i < f.size(); ++i) dt.push_back(f[i].t_s - f[i - 1].t_s);
  if (dt.empty()) return 1;
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  return static_cast<double>(std::max<std::int64_t>(1, dt[dt.size() / 2]));
}

struct Window {
  double h_mps = 0;      // ground speed (path length / time)
  double v_mps = 0;      // net vertical speed
  double abs_v_mps = 0;  // mean absolute vertical speed
};

double step_m(const Fix& a, const Fix& b) {
  return geo::sphere_distance_km({a.lat_deg, a.lon_deg}, {b.lat_deg, b.lon_deg}) * 1000.0;
}

/** step_m with the latitudes' sines and cosines given (the same double). */
double step_m(const Fix& a, const Fix& b, const geo::LatTrig& ta, const geo::LatTrig& tb) {
  return geo::sphere_distance_km({a.lat_deg, a.lon_deg}, {b.lat_deg, b.lon_deg}, ta.cos_lat,
                                 tb.cos_lat) *
         1000.0;
}

class Detector {
 public:
  Detector(const std::vector<Fix>& fixes, bool use_pressure)
      : f_(fixes), n_(fixes.size()), interval_s_(median_interval_s(fixes)), k_(interval_s_) {
    alt_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      alt_[i] = use_pressure ? f_[i].pressure_alt_m : f_[i].gnss_alt_m;
    }
    cum_d_.assign(n_, 0);
    cum_dz_.assign(n_, 0);
    step_m_.assign(n_, 0);
    trig_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) trig_[i] = geo::lat_trig(f_[i].lat_deg);
    for (std::size_t i = 1; i < n_; ++i) {
      step_m_[i] = step_m(f_[i - 1], f_[i], trig_[i - 1], trig_[i]);
      cum_d_[i] = cum_d_[i - 1] + step_m_[i];
      cum_dz_[i] = cum_dz_[i - 1] + std::abs(alt_[i] - alt_[i - 1]);
    }
  }

  FlightDetection run() {
    FlightDetection out;
    std::vector<std::pair<std::size_t, std::size_t>> pieces;
    const std::vector<Found> found = find_per_piece(pieces);
    classify(bridge_gaps(found, pieces, out), out);
    keep_a_flight(out);
    describe_flights(out);
    return out;
  }

 private:
  struct Found;

  /** The pieces of track without a gap (`pieces`) and the flights found in each. */
  std::vector<Found> find_per_piece(std::vector<std::pair<std::size_t, std::size_t>>& pieces) {
    // Pieces of track without a gap; flights are found per piece, then bridged across gaps.
    std::vector<Found> found;
    std::size_t p0 = 0;
    for (std::size_t i = 1; i <= n_; ++i) {
      if (i == n_ || f_[i].t_s - f_[i - 1].t_s > k_.gap_s) {
        pieces.emplace_back(p0, i - 1);
        piece(pieces.size() - 1, p0, i - 1, found);
        p0 = i;
      }
    }
    return found;
  }

  /** Flights cut by a gap, bridged where the gap is within flying reach (the diagnostics say
   *  which). */
  std::vector<Found> bridge_gaps(const std::vector<Found>& found,
                                 const std::vector<std::pair<std::size_t, std::size_t>>& pieces,
                                 FlightDetection& out) {
    // A flight cut by a gap goes on across it when the first fix after the gap is within flying
    // reach: into the next piece's flight if that one was already under way, else to that first
    // fix (the logger came back after the landing).
    std::vector<Found> merged;
    for (std::size_t k = 0; k < found.size(); ++k) {
      Found s = found[k];
      while (s.open_end && s.end_moving && s.piece + 1 < pieces.size()) {
        const Fix& a = f_[s.seg.last];
        const std::size_t next0 = pieces[s.piece + 1].first;
        const Fix& b = f_[next0];
        const std::int64_t gap = b.t_s - a.t_s;
        if (gap > kMaxBridgedGapS || step_m(a, b) > kBridgeSpeedMps * static_cast<double>(gap))
          break;
        const bool joins =
            k + 1 < found.size() && found[k + 1].piece == s.piece + 1 && found[k + 1].open_start;
        out.diagnostics.push_back({b.igc_line, kInfo,
                                   "no fixes for " + std::to_string(gap) + " s (" + hms(a.t_s) +
                                       " to " + hms(b.t_s) + ") while flying, " +
                                       format_fixed(step_m(a, b) / 1000.0, 1) + " km apart: " +
                                       (joins ? "taken as signal loss, one flight"
                                              : "the flight ends at the first fix after the gap")});
        if (joins) {
          ++k;
          s.seg.last = found[k].seg.last;
          s.open_end = found[k].open_end;
          s.end_moving = found[k].end_moving;
          s.piece = found[k].piece;
        } else {
          s.seg.last = next0;
          s.open_end = false;
        }
      }
      merged.push_back(s);
    }
    return merged;
  }

  /** Each found movement as a flight, a car ride or a ride up. */
  void classify(const std::vector<Found>& merged, FlightDetection& out) {
    for (const Found& s : merged) {
      if (s.seg.last - s.seg.first + 1 < 5) continue;
      FlightSegment seg = s.seg;
      const double turn_deg = max_turn_deg(seg);
      if (is_car_ride(seg, turn_deg, out.diagnostics)) {
        seg.ground_travel = true;
        seg.reason = "car ride: " + out.diagnostics.back().message;
        out.not_flights.push_back(seg);
      } else if (std::string why = ride_up(seg, turn_deg); !why.empty()) {
        seg.ride_up = true;
        seg.reason = "ride up: " + why;
        out.diagnostics.push_back({f_[seg.first].igc_line, kInfo,
                                   "fixes " + std::to_string(seg.first) + "-" +
                                       std::to_string(seg.last) + " (" + hms(f_[seg.first].t_s) +
                                       " to " + hms(f_[seg.last].t_s) + "): " + why +
                                       ": taken as a ride up, not a flight"});
        out.not_flights.push_back(seg);
      } else {
        seg.reason = flight_reason(seg, turn_deg);
        out.flights.push_back(seg);
      }
    }
  }

  /** At least one flight: the car-ride-like or ride-up movements, else the whole track. */
  void keep_a_flight(FlightDetection& out) {
    if (out.flights.empty() && !out.not_flights.empty()) {
      out.flights = std::move(out.not_flights);
      out.not_flights.clear();
      out.diagnostics.push_back({f_[out.flights.front().first].igc_line, kInfo,
                                 "only car-ride-like or ride-up movement found: kept as flights"});
    }
    if (out.flights.empty()) {
      out.flights.push_back({0, n_ - 1, false, false, "the whole track (no take-off found)"});
      out.diagnostics.push_back(
          {f_.front().igc_line, kInfo,
           "no take-off detected (never " + format_fixed(k_.takeoff_s, 0) +
               " s of sustained flying speed): the whole track is one flight"});
    }
  }

  /** One diagnostic per flight, and which one is scored by default. */
  void describe_flights(FlightDetection& out) {
    for (std::size_t k = 0; k < out.flights.size(); ++k) {
      const FlightSegment& s = out.flights[k];
      const Fix& a = f_[s.first];
      const Fix& b = f_[s.last];
      out.diagnostics.push_back({a.igc_line, kInfo,
                                 "flight " + std::to_string(k + 1) + ": take-off " + hms(a.t_s) +
                                     " (line " + std::to_string(a.igc_line) + "), landing " +
                                     hms(b.t_s) + " (line " + std::to_string(b.igc_line) + "), " +
                                     format_fixed(static_cast<double>(b.t_s - a.t_s) / 60.0, 0) +
                                     " min, fixes " + std::to_string(s.first) + "-" +
                                     std::to_string(s.last)});
    }
    out.default_flight = choose_default_flight(f_, out.flights);
    if (out.flights.size() > 1) {
      out.diagnostics.push_back({f_[out.flights[out.default_flight].first].igc_line, kInfo,
                                 std::to_string(out.flights.size()) + " flights detected; flight " +
                                     std::to_string(out.default_flight + 1) +
                                     " (the longest) is scored unless another is asked for"});
    }
  }

  struct Found {
    FlightSegment seg;
    std::size_t piece = 0;    // index of the gap-free piece it was found in
    bool open_start = false;  // the flight was already under way at the piece start
    bool open_end = false;    // the piece ended before a landing
    bool end_moving = false;  // ... and its last fix was still moving (airborne, not landing)
  };

  /** The centred window of every fix i of piece [p0, p1], in order: from the first fix at
   *  most half a window earlier to the last at most half a window later (within the piece), each
   *  end found by sliding it forward (the fixes are in time order, so neither end moves back;
   *  a scan from i each time read ~20 fixes a fix at 1 s fixes). */
  template <class Each>
  void each_window(std::size_t p0, std::size_t p1, Each&& each) const {
    std::size_t a = p0, b = p0;
    for (std::size_t i = p0; i <= p1; ++i) {
      const double t = static_cast<double>(f_[i].t_s);
      while (a < i && static_cast<double>(f_[a].t_s) < t - k_.half_window_s) ++a;
      b = std::max(b, i);
      while (b < p1 && static_cast<double>(f_[b + 1].t_s) <= t + k_.half_window_s) ++b;
      each(i, window_of(i, a, b, p0, p1));
    }
  }

  /** The window of fix i from its ends a <= i <= b (within the half window). */
  Window window_of(std::size_t i, std::size_t a, std::size_t b, std::size_t p0,
                   std::size_t p1) const {
    if (a == i && a > p0) --a;  // sparse logging: use at least the neighbouring steps
    if (b == i && b < p1) ++b;
    Window w;
    const double span = static_cast<double>(f_[b].t_s - f_[a].t_s);
    if (span <= 0) return w;
    w.h_mps = (cum_d_[b] - cum_d_[a]) / span;
    w.v_mps = (alt_[b] - alt_[a]) / span;
    w.abs_v_mps = (cum_dz_[b] - cum_dz_[a]) / span;
    return w;
  }

  /** The time fixes [a, b] of piece [p0, p1] stand for: from midway between a and the fix
   *  before it to midway between b and the fix after it (a piece's ends stand for themselves). */
  double held_s(std::size_t a, std::size_t b, std::size_t p0, std::size_t p1) const {
    const auto t = [&](std::size_t i) { return static_cast<double>(f_[i].t_s); };
    const double from = a > p0 ? 0.5 * (t(a - 1) + t(a)) : t(a);
    const double to = b < p1 ? 0.5 * (t(b) + t(b + 1)) : t(b);
    return to - from;
  }

  void piece(std::size_t index, std::size_t p0, std::size_t p1, std::vector<Found>& found) {
    const std::size_t m = p1 - p0 + 1;
    std::vector<char> moving(m), still(m);
    each_window(p0, p1, [&](std::size_t i, const Window& w) {
      moving[i - p0] = w.h_mps > kMovingSpeedMps || std::abs(w.v_mps) > kMovingVerticalMps;
      still[i - p0] = w.h_mps < kStillSpeedMps && std::abs(w.v_mps) < kStillNetVerticalMps &&
                      w.abs_v_mps < kStillAbsVerticalMps;
      if (m == 1) still[0] = 1;
    });
    // A run of flagged fixes lasts `need_s` from its first fix to the current one, or, where
    // `held`, from midway to the fix before its first to midway to the fix after the current
    // one: each fix stands for the time nearer to it than to its neighbours.
    auto sustained = [&](const std::vector<char>& flag, std::size_t from, double need_s, bool held,
                         std::size_t& run_start) {
      std::size_t start = from;
      bool in = false;
      for (std::size_t i = from; i <= p1; ++i) {
        if (!flag[i - p0]) {
          in = false;
          continue;
        }
        if (!in) start = i, in = true;
        const double lasted_s =
            held ? held_s(start, i, p0, p1) : static_cast<double>(f_[i].t_s - f_[start].t_s);
        if (lasted_s >= need_s) {
          run_start = start;
          return true;
        }
      }
      return false;
    };
    std::size_t i = p0;
    while (i <= p1) {
      std::size_t run = 0;
      // Take-off counts the time each moving fix holds: on a sparse track a glider's first
      // glide is only a few fixes long (hiking-up.igc thinned to every 20th fix: 4 moving fixes
      // over 74 s, 25 s intervals, hold 96 s of the 75 s needed). Landing counts only the time
      // between still fixes: at 20 s fixes weak thermalling looks still for 142 s (the same
      // track at 10:26), 8 s short of the 6 intervals a landing needs, and holding would split it.
      if (!sustained(moving, i, k_.takeoff_s, true, run)) break;
      std::size_t takeoff = run;
      while (takeoff > i && !still[takeoff - p0]) --takeoff;
      Found s;
      s.piece = index;
      s.open_start = takeoff == p0 && !still[0] &&
                     static_cast<double>(f_[run].t_s - f_[p0].t_s) <= k_.open_start_s;
      std::size_t land = 0;
      if (sustained(still, run, k_.landing_s, false, land)) {
        s.seg = {takeoff, land, false, false, {}};
        found.push_back(s);
        i = land + 1;
      } else {
        // The piece ends on the ground before a full landing test's time passed (the logger
        // was switched off soon after landing): land at the start of that final still run.
        std::size_t tail = p1;
        while (tail > run && still[tail - p0] && still[tail - 1 - p0]) --tail;
        if (still[p1 - p0] && tail > run &&
            static_cast<double>(f_[p1].t_s - f_[tail].t_s) >= kLandingSustainS) {
          s.seg = {takeoff, tail, false, false, {}};
          found.push_back(s);
          break;
        }
        s.seg = {takeoff, p1, false, false, {}};
        s.open_end = true;
        s.end_moving = moving[p1 - p0] != 0;
        found.push_back(s);
        break;
      }
    }
  }

  /** Circling: the largest one-way turn within any circling window, degrees. */
  double max_turn_deg(const FlightSegment& s) const {
    std::vector<double> cum_turn(s.last - s.first + 1, 0);
    std::vector<std::int64_t> t(cum_turn.size());
    double prev_heading = -1;
    for (std::size_t i = s.first; i <= s.last; ++i) {
      const std::size_t k = i - s.first;
      t[k] = f_[i].t_s;
      cum_turn[k] = k > 0 ? cum_turn[k - 1] : 0;
      if (i == s.first || step_m_[i] < 3.0) continue;  // heading is noise
      const double h =
          geo::sphere_bearing_deg({f_[i - 1].lat_deg, f_[i - 1].lon_deg},
                                  {f_[i].lat_deg, f_[i].lon_deg}, trig_[i - 1], trig_[i]);
      if (prev_heading >= 0) cum_turn[k] += std::remainder(h - prev_heading, 360.0);
      prev_heading = h;
    }
    double max_turn = 0;
    for (std::size_t a = 0, b = 0; b < cum_turn.size(); ++b) {
      while (t[b] - t[a] > k_.circling_window_s) ++a;
      max_turn = std::max(max_turn, std::abs(cum_turn[b] - cum_turn[a]));
    }
    return max_turn;
  }

  /** Why a segment that is no car ride and no ride-up counts as a flight, in words. */
  std::string flight_reason(const FlightSegment& s, double turn_deg) const {
    const double min = static_cast<double>(f_[s.last].t_s - f_[s.first].t_s) / 60.0;
    return "a flight: " + format_fixed(min, 0) + " min airborne" +
           (turn_deg >= kCirclingDeg ? ", circling (thermals)"
                                     : ", neither vehicle speed nor a steady climb");
  }

  /** A ride up (src/xc/README.md §Ride-ups): the figures that make it one, or "" when it is
   *  not one. */
  std::string ride_up(const FlightSegment& s, double turn_deg) const {
    const auto dt = static_cast<double>(f_[s.last].t_s - f_[s.first].t_s);
    if (dt <= 0 || turn_deg >= kCirclingDeg) return "";
    const double net_mps = (alt_[s.last] - alt_[s.first]) / dt;
    if (net_mps < kRideUpNetClimbMps) return "";
    std::size_t climbing = 0;
    each_window(s.first, s.last,
                [&](std::size_t, const Window& w) { climbing += w.v_mps > kRideUpClimbingMps; });
    const double share = static_cast<double>(climbing) / static_cast<double>(s.last - s.first + 1);
    if (share < kRideUpClimbingFraction) return "";
    return "climbing " + format_fixed(alt_[s.last] - alt_[s.first], 0) + " m at " +
           format_fixed(net_mps, 1) + " m/s net, climbing " + format_fixed(100 * share, 0) +
           "% of the time, never circling";
  }

  bool is_car_ride(const FlightSegment& s, double max_turn,
                   std::vector<model::XcDiagnostic>& diags) const {
    if (max_turn >= kCirclingDeg) return false;
    // With a fix every few seconds or less a thermal circle is not visible in the headings;
    // there a sustained climb no car makes (1.5 m/s net over 3 intervals, at least 60 s) marks a
    // glider in a thermal.
    if (interval_s_ > kCirclingVisibleIntervalS) {
      const double span_s = std::max(60.0, 3 * interval_s_);
      for (std::size_t a = s.first, b = s.first; b <= s.last; ++b) {
        while (static_cast<double>(f_[b].t_s - f_[a].t_s) > span_s) ++a;
        const auto dt = static_cast<double>(f_[b].t_s - f_[a].t_s);
        if (dt >= span_s * 0.5 && (alt_[b] - alt_[a]) / dt >= kThermalClimbMps) return false;
      }
    }
    std::vector<double> speeds;
    std::size_t level = 0;
    each_window(s.first, s.last, [&](std::size_t i, const Window& w) {
      if (i == s.first) return;
      const auto dt = static_cast<double>(f_[i].t_s - f_[i - 1].t_s);
      speeds.push_back((cum_d_[i] - cum_d_[i - 1]) / dt);
      if (w.v_mps >= kCarLevelVerticalMps) ++level;
    });
    if (speeds.empty()) return false;
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(speeds.size() / 2),
                     speeds.end());
    const double median = speeds[speeds.size() / 2];
    const double level_fraction = static_cast<double>(level) / static_cast<double>(speeds.size());
    if (median < kCarMedianSpeedMps || level_fraction < kCarLevelFraction) return false;
    diags.push_back({f_[s.first].igc_line, kInfo,
                     "fixes " + std::to_string(s.first) + "-" + std::to_string(s.last) + " (" +
                         hms(f_[s.first].t_s) + " to " + hms(f_[s.last].t_s) + "): moving at " +
                         format_fixed(median, 0) + " m/s median, level or climbing " +
                         format_fixed(100 * level_fraction, 0) +
                         "% of the time, never circling: taken as a car ride, not a flight"});
    return true;
  }

  const std::vector<Fix>& f_;
  std::size_t n_;
  double interval_s_;  // typical fix interval, s
  Scale k_;
  std::vector<double> alt_, cum_d_, cum_dz_;
  std::vector<double> step_m_;      // step_m(fix i - 1, fix i), m (measured once, read twice)
  std::vector<geo::LatTrig> trig_;  // each fix's latitude's sine and cosine (steps share fixes)
};

}  // namespace

double segment_extent_km(const std::vector<Fix>& fixes, std::size_t first, std::size_t last) {
  if (fixes.empty() || last <= first) return 0;
  last = std::min(last, fixes.size() - 1);
  const std::size_t n = last - first + 1;
  const std::size_t m = std::min(n, kExtentSamples);
  // Unit vectors: the largest chord is the smallest dot product, far cheaper than haversines.
  // Kept as three columns so that two pairs are taken at once (SSE2): the same products and
  // sums in the same order, and a minimum does not depend on the order it is taken in.
  std::vector<double> x(m), y(m), z(m);
  constexpr double kRad = std::numbers::pi / 180.0;
  for (std::size_t k = 0; k < m; ++k) {
    const Fix& f = fixes[first + (m == 1 ? 0 : k * (n - 1) / (m - 1))];
    const double la = f.lat_deg * kRad, lo = f.lon_deg * kRad;
    x[k] = std::cos(la) * std::cos(lo);
    y[k] = std::cos(la) * std::sin(lo);
    z[k] = std::sin(la);
  }
  double min_dot = 1;
  for (std::size_t a = 0; a < m; ++a) {
    std::size_t b = a + 1;
#if defined(__SSE2__)
    const __m128d ax = _mm_set1_pd(x[a]), ay = _mm_set1_pd(y[a]), az = _mm_set1_pd(z[a]);
    __m128d lane_min = _mm_set1_pd(min_dot);
    for (; b + 1 < m; b += 2) {
      const __m128d dot = _mm_add_pd(
          _mm_add_pd(_mm_mul_pd(ax, _mm_loadu_pd(&x[b])), _mm_mul_pd(ay, _mm_loadu_pd(&y[b]))),
          _mm_mul_pd(az, _mm_loadu_pd(&z[b])));
      lane_min = _mm_min_pd(lane_min, dot);
    }
    alignas(16) double lanes[2];
    _mm_store_pd(lanes, lane_min);
    min_dot = std::min({min_dot, lanes[0], lanes[1]});
#endif
    for (; b < m; ++b) min_dot = std::min(min_dot, x[a] * x[b] + y[a] * y[b] + z[a] * z[b]);
  }
  return geo::kFaiEarthRadiusKm * std::acos(std::clamp(min_dot, -1.0, 1.0));
}

std::size_t choose_default_flight(const std::vector<Fix>& fixes,
                                  const std::vector<FlightSegment>& flights) {
  if (flights.size() <= 1) return 0;
  std::size_t best = 0;
  double best_km = -1;
  std::int64_t best_s = -1;
  bool best_genuine = false;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const bool genuine = !flights[k].ride_up && !flights[k].ground_travel;
    const double km = segment_extent_km(fixes, flights[k].first, flights[k].last);
    const std::int64_t s = fixes[flights[k].last].t_s - fixes[flights[k].first].t_s;
    // 10 m resolution so sampling noise does not decide between equal flights.
    const double km_r = std::round(km * 100) / 100;
    const auto key = std::make_tuple(genuine, s, km_r);
    if (key > std::make_tuple(best_genuine, best_s, best_km)) {
      best = k, best_km = km_r, best_s = s, best_genuine = genuine;
    }
  }
  return best;
}

FlightDetection detect_flights(const std::vector<Fix>& fixes, bool use_pressure_alt) {
  if (fixes.empty()) return {};
  return Detector(fixes, use_pressure_alt).run();
}

FlightDetection detect_flights(const IgcFile& igc) {
  return detect_flights(igc.fixes, igc.has_pressure_alt);
}

}  // namespace optiline::xc
