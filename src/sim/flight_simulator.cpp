/** Paraglider flight simulator. The model is deliberately simple but shaped like real tracks:
 *  trim airspeed 10 m/s sinking about 1.15 m/s (a typical EN-B polar), thermals giving a net
 *  climb of 1.2-3.2 m/s climbed in 24 s circles of 35 m radius while the air mass drifts with the
 * wind, wind-triangle heading correction on glides, GNSS errors as a first-order autoregressive
 * process (real receivers drift smoothly rather than jump), 1 s fixes written as IGC B records with
 * FXA/SIU. */
#include "sim/flight_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "core/local_projection.hpp"
#include "core/text.hpp"
#include "sim/sim_option.hpp"

namespace optiline::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAirspeedMps = 10.0;
constexpr double kGlideSinkMps = 1.15;
constexpr double kCircleRadiusM = 35.0;
constexpr double kCirclePeriodS = 24.0;
constexpr double kTurnpointReachM = 80.0;
constexpr std::int64_t kMaxFlightS = 10 * 3600;

/** Deterministic variates: std::mt19937_64's sequence is fixed by the standard, but the
 *  standard distributions are not, so uniform and normal are computed here. */
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /** Uniform in [0, 1). */
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /** Standard normal (Box-Muller, both values used). */
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    double u1 = 0;
    while (u1 <= 0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2 * std::log(u1));
    spare_ = r * std::sin(2 * kPi * u2);
    have_spare_ = true;
    return r * std::cos(2 * kPi * u2);
  }

 private:
  std::mt19937_64 g_;
  double spare_ = 0;
  bool have_spare_ = false;
};

/** First-order autoregressive noise with stationary standard deviation `sd`. */
class ArNoise {
 public:
  ArNoise(double sd, double rho) : sd_(sd), rho_(rho) {}
  double next(Rng& rng) {
    v_ = rho_ * v_ + sd_ * std::sqrt(1 - rho_ * rho_) * rng.normal();
    return v_;
  }

 private:
  double sd_, rho_, v_ = 0;
};

struct Vec {
  double x = 0, y = 0;  // m, east and north
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
Vec operator*(double k, Vec a) { return {k * a.x, k * a.y}; }
double norm(Vec a) { return std::hypot(a.x, a.y); }
Vec rotate(Vec a, double rad) {
  return {a.x * std::cos(rad) - a.y * std::sin(rad), a.x * std::sin(rad) + a.y * std::cos(rad)};
}
/** Unit vector along a compass bearing (degrees clockwise from north). */
Vec bearing(double deg) { return {std::sin(deg * kPi / 180), std::cos(deg * kPi / 180)}; }

struct Sample {
  std::int64_t t_s;
  Vec p;
  double alt_m;
};

/** The planned course in the launch-centred plane: the targets flown to in order. */
std::vector<Vec> plan_course(const SimConfig& c, double size_m, double wind_to_deg, Rng& rng) {
  const double rot = rng.uniform(0, 2 * kPi);
  auto triangle = [&](double f1, double f2) {
    const double f3 = 1 - f1 - f2;
    const double l1 = f1 * size_m, l2 = f2 * size_m, l3 = f3 * size_m;
    const double cos_a = (l1 * l1 + l3 * l3 - l2 * l2) / (2 * l1 * l3);
    const double side = rng.uniform() < 0.5 ? 1 : -1;  // clockwise or not
    Vec t1{0, 0}, t2{l1, 0};
    Vec t3{l3 * cos_a, side * l3 * std::sqrt(std::max(0.0, 1 - cos_a * cos_a))};
    // Launch somewhere on the closing leg T3 -> T1.
    const double u = rng.uniform(0.3, 0.7);
    const Vec launch = t3 + u * (t1 - t3);
    std::vector<Vec> tps{rotate(t1 - launch, rot), rotate(t2 - launch, rot),
                         rotate(t3 - launch, rot)};
    tps.push_back({0, 0});
    return tps;
  };
  switch (c.course) {
    case CourseKind::kFaiTriangle: {
      const double f1 = rng.uniform(0.31, 0.35), f2 = rng.uniform(0.31, 0.35);
      return triangle(f1, f2);
    }
    case CourseKind::kFlatTriangle: {
      const double f1 = rng.uniform(0.42, 0.46), f2 = rng.uniform(0.36, 0.40);
      return triangle(f1, f2);
    }
    case CourseKind::kOutAndReturn:
      return {size_m * bearing(rng.uniform(0, 360)), {0, 0}};
    case CourseKind::kFreeDistance: {
      const double dog = rng.uniform(15, 25);
      return {size_m / 3 * bearing(wind_to_deg + dog),
              size_m / 3 * bearing(wind_to_deg + dog) + size_m / 3 * bearing(wind_to_deg - dog),
              size_m * bearing(wind_to_deg)};
    }
  }
  return {};
}

class Simulator {
 public:
  Simulator(const SimConfig& c, Rng& rng, Vec wind) : c_(c), rng_(rng), wind_(wind) {}

  std::vector<Sample> run(const std::vector<Vec>& targets, std::int64_t t0) {
    t_ = t0;
    alt_ = c_.launch_alt_m;
    // Standing on launch, laying out and checking the wing.
    for (int k = 0; k < 90; ++k) emit();
    // Take-off run into the wind.
    const Vec into_wind = norm(wind_) > 0.1 ? (-1.0 / norm(wind_)) * wind_ : Vec{1, 0};
    for (int k = 1; k <= 6; ++k) step(static_cast<double>(k) * 1.2 * into_wind, 0);
    top_ = c_.launch_alt_m + rng_.uniform(900, 1300);
    thermal();  // the house thermal
    for (const Vec& target : targets) {
      while (norm(target - pos_) > kTurnpointReachM && t_ - t0 < kMaxFlightS) {
        const bool low = alt_ < c_.landing_alt_m + 500;
        // Pilots pass weak lift when high and take what comes when low.
        const double p = alt_ > top_ - 400              ? 0
                         : alt_ > c_.launch_alt_m + 400 ? 1.0 / 300
                                                        : 1.0 / 120;
        if (low || rng_.uniform() < p) {
          thermal();
          continue;
        }
        glide_towards(target);
      }
    }
    land();
    return std::move(samples_);
  }

 private:
  void emit() { samples_.push_back({t_++, pos_, alt_}); }

  void step(Vec ground_velocity, double climb_mps) {
    pos_ = pos_ + ground_velocity;
    alt_ += climb_mps;
    emit();
  }

  /** Ground velocity flying at trim airspeed with the track pointing at `target` (wind
   *  triangle: the crosswind is cancelled, the headwind or tailwind adds). */
  void glide_towards(Vec target) {
    // The pilot re-aims every second but wanders a few degrees off the line (sd 8 degrees) and
    // varies the speed to fly (sd 0.8 m/s around trim).
    const Vec d = rotate((1.0 / norm(target - pos_)) * (target - pos_), wander_.next(rng_));
    const double airspeed = kAirspeedMps + speed_.next(rng_);
    const Vec n{-d.y, d.x};
    const double cross = wind_.x * n.x + wind_.y * n.y;
    const double along = wind_.x * d.x + wind_.y * d.y;
    const double air_along = std::sqrt(std::max(1.0, airspeed * airspeed - cross * cross));
    const double gs = std::max(1.0, air_along + along);
    const double remaining = norm(target - pos_);
    // Faster than trim sinks more (the polar's slope near trim, about 0.15 m/s per m/s).
    const double sink = kGlideSinkMps + 0.15 * (airspeed - kAirspeedMps) + 0.35 * air_.next(rng_);
    step(std::min(gs, remaining) * d, -sink);
  }

  /** Climbs in a thermal drifting with the wind, circling one way, to near its top. */
  void thermal() {
    const double strength = rng_.uniform(1.0, 3.2);  // net climb rate, m/s
    // Weak thermals are left early, as a pilot does when better lift is likely ahead.
    const double exit_alt = strength < 1.6 ? std::min(top_, alt_ + rng_.uniform(150, 400))
                                           : top_ - rng_.uniform(0, 150);
    const double dir = rng_.uniform() < 0.5 ? 1 : -1;
    const double radius = rng_.uniform(28, 45);
    const double omega = dir * 2 * kPi / (kCirclePeriodS * radius / kCircleRadiusM);
    Vec centre = pos_ + Vec{radius * 0.7, radius * 0.7};
    double theta = std::atan2(pos_.y - centre.y, pos_.x - centre.x);
    ArNoise lean_x(0.4, 0.99), lean_y(0.4, 0.99);  // the core wanders as the pilot re-centres
    const std::int64_t max_s = 1800;
    for (std::int64_t k = 0; k < max_s && alt_ < exit_alt; ++k) {
      centre = centre + wind_ + Vec{lean_x.next(rng_), lean_y.next(rng_)};
      theta += omega;
      const Vec next = centre + Vec{radius * std::cos(theta), radius * std::sin(theta)};
      const double climb = strength + 0.5 * air_.next(rng_);
      step(next - pos_, climb);
    }
    top_ = c_.launch_alt_m + rng_.uniform(700, 1300);
  }

  /** Spiral down over the landing field, a short final glide, the landing and standing. */
  void land() {
    const double final_alt = c_.landing_alt_m + 40;
    Vec centre = pos_ + Vec{kCircleRadiusM, 0};
    double theta = kPi;
    while (alt_ > final_alt) {
      centre = centre + wind_;
      theta += 2 * kPi / kCirclePeriodS;
      const Vec next =
          centre + Vec{kCircleRadiusM * std::cos(theta), kCircleRadiusM * std::sin(theta)};
      step(next - pos_, -std::min(2.5, alt_ - final_alt));
    }
    const Vec into_wind = norm(wind_) > 0.1 ? (-1.0 / norm(wind_)) * wind_ : Vec{1, 0};
    const double gs = std::max(2.0, kAirspeedMps - norm(wind_));
    for (int k = 0; k < 40; ++k) step(gs * into_wind, -1.0);
    alt_ = c_.landing_alt_m;
    for (int k = 8; k >= 1; --k) step(0.5 * k * into_wind, 0);  // touch-down run
    for (int k = 0; k < 120; ++k) emit();                       // packing up
  }

  const SimConfig& c_;
  Rng& rng_;
  Vec wind_;
  Vec pos_;
  double alt_ = 0, top_ = 0;
  std::int64_t t_ = 0;
  ArNoise air_{1.0, 0.9};
  ArNoise wander_{8.0 * kPi / 180, 0.97};  // glide heading offset, rad
  ArNoise speed_{0.8, 0.98};               // speed-to-fly offset, m/s
  std::vector<Sample> samples_;
};

std::string igc_coord(double v, int deg_width, char pos, char neg) {
  const char hemi = v >= 0 ? pos : neg;
  v = std::abs(v);
  int deg = static_cast<int>(v);
  long mmm = std::lround((v - deg) * 60000.0);
  if (mmm >= 60000) ++deg, mmm -= 60000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%0*d%05ld%c", deg_width, deg, mmm, hemi);
  return buf;
}

std::string igc_alt(double a) {
  const long v = std::lround(a);
  char buf[16];
  if (v < 0) {
    std::snprintf(buf, sizeof buf, "-%04ld", std::min(9999L, -v));
  } else {
    std::snprintf(buf, sizeof buf, "%05ld", std::min(99999L, v));
  }
  return buf;
}

/** Header text on one line: no CR/LF or other control characters. */
std::string header_text(const std::string& s) {
  std::string out;
  for (char ch : s) out += static_cast<unsigned char>(ch) < 0x20 ? ' ' : ch;
  return out;
}

/** The IGC file's A, H, I and L records: the simulator, the date, pilot and glider, the B-record
 *  extensions, and the course as planned (its kind, seed, size, wind and turnpoints). */
std::string igc_header(const SimConfig& c, double size_km, double wind_from,
                       const std::vector<geo::LatLon>& turnpoints) {
  std::string igc;
  auto line = [&](const std::string& s) { igc += s + "\r\n"; };
  line("AXOLSIM optiline flight simulator");
  line("HFDTEDATE:" + c.date.substr(8, 2) + c.date.substr(5, 2) + c.date.substr(2, 2) + ",01");
  line("HFFXA010");
  line("HFPLTPILOTINCHARGE:" + header_text(c.pilot));
  line("HFCM2CREW2:NIL");
  line("HFGTYGLIDERTYPE:" + header_text(c.glider));
  line("HFGIDGLIDERID:SIM-" + std::to_string(c.seed));
  line("HFDTMGPSDATUM:WGS84");
  line("HFRFWFIRMWAREVERSION:optiline-sim-1");
  line("HFRHWHARDWAREVERSION:simulator");
  line("HFFTYFRTYPE:optiline,simulate-flight");
  line("HFGPSRECEIVER:simulated,12ch,max10000m");
  line("HFPRSPRESSALTSENSOR:simulated,ISA,9999m");
  line("HFALGALTGPS:GEO");
  line("HFALPALTPRESSURE:ISA");
  line("HFCIDCOMPETITIONID:SIM");
  line("HFCCLCOMPETITIONCLASS:Paraglider");
  line("I023638FXA3940SIU");
  line("LXOLSIM course=" + std::string(course_kind_name(c.course)) +
       " seed=" + std::to_string(c.seed) + " size_km=" + core::format_fixed(size_km, 1) + " wind=" +
       core::format_fixed(c.wind_mps, 1) + "m/s from " + core::format_fixed(wind_from, 0) + "deg");
  for (std::size_t k = 0; k < turnpoints.size(); ++k) {
    line("LXOLSIM planned TP" + std::to_string(k + 1) + " " +
         core::format_fixed(turnpoints[k].lat_deg, 5) + " " +
         core::format_fixed(turnpoints[k].lon_deg, 5));
  }
  return igc;
}

}  // namespace

CourseKind parse_course_kind(std::string_view name) {
  if (name == "fai" || name == "fai-triangle") return CourseKind::kFaiTriangle;
  if (name == "flat" || name == "flat-triangle") return CourseKind::kFlatTriangle;
  if (name == "oar" || name == "out-and-return") return CourseKind::kOutAndReturn;
  if (name == "free" || name == "free-distance") return CourseKind::kFreeDistance;
  throw OptionError(SimOption::kCourse, "unknown course \"" + std::string(name) +
                                            "\" (expected fai, flat, oar or free)");
}

std::string_view course_kind_name(CourseKind kind) noexcept {
  switch (kind) {
    case CourseKind::kFaiTriangle:
      return "fai";
    case CourseKind::kFlatTriangle:
      return "flat";
    case CourseKind::kOutAndReturn:
      return "oar";
    case CourseKind::kFreeDistance:
      return "free";
  }
  return "fai";
}

SimFlight simulate_flight(const SimConfig& c) {
  double size_km = c.size_km;
  if (size_km == 0) {
    size_km = c.course == CourseKind::kOutAndReturn   ? 15
              : c.course == CourseKind::kFreeDistance ? 30
                                                      : 40;
  }
  if (!(size_km >= 1 && size_km <= 300)) {
    throw OptionError(SimOption::kSize,
                      "course size " + core::format_fixed(size_km, 1) + " km is outside 1-300 km");
  }
  if (!(c.wind_mps >= 0 && c.wind_mps <= 7)) {
    throw OptionError(SimOption::kWind, "wind " + core::format_fixed(c.wind_mps, 1) +
                                            " m/s is outside 0-7 m/s (the glider flies at 10 m/s)");
  }
  if (!(std::abs(c.launch.lat_deg) <= 80 && std::abs(c.launch.lon_deg) <= 180)) {
    throw OptionError(SimOption::kLaunch, "launch must lie within 80 S-80 N, 180 W-180 E");
  }
  if (!(c.launch_alt_m > c.landing_alt_m + 200 && c.launch_alt_m < 5000 &&
        c.landing_alt_m > -400)) {
    throw OptionError(SimOption::kLaunchAltitude,
                      "launch must be at least 200 m above the landing, below 5000 m");
  }
  int yy = 0, mo = 0, dd = 0;
  if (c.date.size() != 10 || std::sscanf(c.date.c_str(), "%4d-%2d-%2d", &yy, &mo, &dd) != 3 ||
      mo < 1 || mo > 12 || dd < 1 || dd > 31) {
    throw OptionError(SimOption::kDate, "date \"" + c.date + "\" is not yyyy-mm-dd");
  }

  Rng rng(c.seed);
  const double wind_from =
      c.wind_from_deg >= 0 ? std::fmod(c.wind_from_deg, 360.0) : rng.uniform(0, 360);
  const Vec wind = c.wind_mps * bearing(wind_from + 180);
  const std::vector<Vec> targets = plan_course(c, size_km * 1000, wind_from + 180, rng);
  const std::int64_t t0 = c.defects.midnight_rollover ? 23 * 3600 + 20 * 60 : 10 * 3600 + 30 * 60;
  Simulator sim(c, rng, wind);
  const std::vector<Sample> samples = sim.run(targets, t0);

  const core::LocalProjection proj(c.launch.lat_deg, c.launch.lon_deg);
  const auto to_latlon = [&proj](double x_m, double y_m) {
    geo::LatLon ll;
    proj.inverse(x_m / 1000, y_m / 1000, ll.lat_deg, ll.lon_deg);
    return ll;
  };
  SimFlight out;
  geo::LatLon prev = c.launch;
  for (const Vec& v : targets) {
    const geo::LatLon ll = to_latlon(v.x, v.y);
    out.planned_km += geo::sphere_distance_km(prev, ll);
    prev = ll;
    if (&v != &targets.back() || c.course == CourseKind::kFreeDistance)
      out.turnpoints.push_back(ll);
  }

  std::string igc = igc_header(c, size_km, wind_from, out.turnpoints);
  auto line = [&](const std::string& s) { igc += s + "\r\n"; };
  ArNoise nx(2.5, 0.97), ny(2.5, 0.97), nz(4.0, 0.98), np(0.5, 0.95);
  const double baro_offset_m = rng.uniform(-40, 40);
  const std::size_t n = samples.size();
  const std::size_t spike_at = n * 4 / 10;
  const std::size_t v_at[] = {n * 3 / 10, n * 5 / 10, n * 7 / 10};
  for (std::size_t k = 0; k < n; ++k) {
    const Sample& s = samples[k];
    Vec p = s.p + Vec{nx.next(rng), ny.next(rng)};
    if (c.defects.spike && k == spike_at) p = p + Vec{0, 30000};
    const geo::LatLon ll = to_latlon(p.x, p.y);
    const double gnss_alt = s.alt_m + nz.next(rng);
    const double baro_alt = s.alt_m + baro_offset_m + np.next(rng);
    const int fxa = 4 + static_cast<int>(rng.uniform(0, 8));
    const int siu = 7 + static_cast<int>(rng.uniform(0, 6));
    const bool v =
        c.defects.v_fix && std::find(std::begin(v_at), std::end(v_at), k) != std::end(v_at);
    const std::int64_t tod = s.t_s % 86400;
    char head[32], ext[32];
    std::snprintf(head, sizeof head, "B%02d%02d%02d", static_cast<int>(tod / 3600),
                  static_cast<int>(tod / 60 % 60), static_cast<int>(tod % 60));
    std::snprintf(ext, sizeof ext, "%03d%02d", fxa, siu);
    const std::string rec = head + igc_coord(ll.lat_deg, 2, 'N', 'S') +
                            igc_coord(ll.lon_deg, 3, 'E', 'W') + (v ? "V" : "A") +
                            igc_alt(baro_alt) + igc_alt(gnss_alt) + ext;
    line(rec);
    ++out.fixes;
    if (c.defects.duplicate_fixes && k % 250 == 249) {
      line(rec);
      ++out.fixes;
    }
  }
  out.igc = std::move(igc);
  return out;
}

}  // namespace optiline::sim
