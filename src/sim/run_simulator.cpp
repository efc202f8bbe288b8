// Simulated athlete runs (data for examples and tests). The athlete's line is the optimal line
// moved by a smooth random offset: at each gate a draw |N(0, error)| towards the passing side
// (athletes lose time mostly by going wide), none at the start, cosine-blended between gates.
// The athlete skis the fastest line within 0.3 m of that one (coach::best_line_near, the DP's own
// rules, refined in narrowing bands), timed by the skier model, stretched by the
// execution factor and the sector loss, and sampled with uniform acceleration inside each
// segment; noise is added per fix. std::mt19937 with a fixed seed and our own Box-Muller keep
// the output identical on every platform (std::normal_distribution is implementation-defined).
#include "sim/run_simulator.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "coach/run_analysis.hpp"
#include "coach/surface_check.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "ski/course_geo.hpp"

namespace optiline::sim {
namespace {

/** Platform-independent standard normal draws. */
class Normal {
 public:
  explicit Normal(unsigned seed) : rng_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967297.0;
    const double u2 = static_cast<double>(rng_()) / 4294967296.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }

 private:
  std::mt19937 rng_;
};

std::string describe(const RunSimConfig& c) {
  std::string s = "Simulated run by optiline simulate-run (seed " + std::to_string(c.seed) +
                  ", line error " + core::format_fixed(c.line_error_m, 2) + " m, execution +" +
                  core::format_fixed(100 * c.execution, 1) + "%, GNSS noise " +
                  core::format_fixed(c.noise_m, 2) + " m, " + core::format_fixed(c.rate_hz, 0) +
                  " Hz";
  if (c.slow_sector > 0)
    s += ", " + core::format_fixed(c.slow_s, 2) + " s lost in sector " +
         std::to_string(c.slow_sector);
  if (c.miss_gate > 0) s += ", gate " + std::to_string(c.miss_gate) + " on the wrong side";
  return s + "): not a real athlete's recording";
}

/** Refuses a configuration out of its ranges, or a course without an optimal line to follow. */
void check_run_config(const ski::Course& course, const model::SkiResult& opt,
                      const RunSimConfig& cfg) {
  if (!(cfg.rate_hz >= 1 && cfg.rate_hz <= 20))
    throw core::InputError("rate",
                           "must be in [1, 20] Hz, got " + core::format_fixed(cfg.rate_hz, 3));
  if (!(cfg.noise_m >= 0 && cfg.noise_m <= 20))
    throw core::InputError("noise",
                           "must be in [0, 20] m, got " + core::format_fixed(cfg.noise_m, 3));
  if (!(cfg.line_error_m >= 0 && cfg.line_error_m <= 10))
    throw core::InputError("line error",
                           "must be in [0, 10] m, got " + core::format_fixed(cfg.line_error_m, 3));
  if (!(cfg.execution >= 0 && cfg.execution <= 1))
    throw core::InputError("execution",
                           "must be in [0, 1], got " + core::format_fixed(cfg.execution, 3));
  const int gates = static_cast<int>(course.gates.size());
  if (cfg.slow_sector < 0 || cfg.slow_sector > gates + 1)
    throw core::InputError("slow sector", "must be in [0, " + std::to_string(gates + 1) + "]");
  if (!(cfg.slow_s >= 0 && cfg.slow_s <= 60))
    throw core::InputError("slow time", "must be in [0, 60] s");
  if (cfg.miss_gate < 0 || cfg.miss_gate > gates)
    throw core::InputError("missed gate", "must be in [0, " + std::to_string(gates) + "]");
  if (!opt.time_s || opt.line.size() < 2)
    throw core::InputError(course.source, "the course has no feasible optimal line to follow");
}

/** The line the athlete means to ski: the optimal line shifted at each gate towards its passing
 *  side by a random |normal| x line_error (1.5 m on the wrong side of the missed gate), the
 *  shift blended smoothly between key rows; draws one number per gate from `normal`. */
void intended_line(const ski::Course& course, const model::SkiResult& opt, const RunSimConfig& cfg,
                   Normal& normal, std::vector<double>& xs, std::vector<double>& ys) {
  const int gates = static_cast<int>(course.gates.size());
  // Offsets at the key rows (start, gates, finish), towards each gate's passing side.
  std::vector<double> key_y{course.start_y_m}, key_off{0};
  for (int g = 0; g < gates; ++g) {
    const ski::Gate& gate = course.gates[static_cast<std::size_t>(g)];
    const double side = gate.pass == ski::GatePass::kLeft ? -1 : 1;
    double off = side * std::abs(normal()) * cfg.line_error_m;
    if (g + 1 == cfg.miss_gate) {
      // On the wrong side of the pole by 1.5 m, wherever the optimal line passed it.
      double x_opt = gate.x_m;
      for (const auto& n : opt.line)
        if (std::abs(n.y - gate.y_m) < 1e-9) x_opt = n.x;
      off = gate.x_m - side * 1.5 - x_opt;
    }
    key_y.push_back(gate.y_m);
    key_off.push_back(off);
  }
  key_y.push_back(course.finish_y_m);
  key_off.push_back(gates > 0 ? 0.5 * key_off.back() : 0);
  for (const auto& n : opt.line) {
    std::size_t k = 0;
    while (k + 2 < key_y.size() && n.y > key_y[k + 1]) ++k;
    const double f = std::clamp((n.y - key_y[k]) / (key_y[k + 1] - key_y[k]), 0.0, 1.0);
    const double w = 0.5 - 0.5 * std::cos(M_PI * f);
    const double x = n.x + (1 - w) * key_off[k] + w * key_off[k + 1];
    xs.push_back(std::clamp(x, course.corridor_x_min_m, course.corridor_x_max_m));
    ys.push_back(n.y);
  }
}

}  // namespace

coach::RunTrack simulate_run(const ski::Course& course, const model::SkiResult& opt,
                             const RunSimConfig& cfg) {
  check_run_config(course, opt, cfg);
  const int gates = static_cast<int>(course.gates.size());
  Normal normal(cfg.seed);
  std::vector<double> xs, ys;
  intended_line(course, opt, cfg, normal, xs, ys);
  ski::Course athlete = course;
  if (cfg.mu) athlete.skier.mu = *cfg.mu;
  if (cfg.k) athlete.skier.k_per_m = *cfg.k;
  // The athlete skis smoothly: the fastest line within 0.3 m of the intended one (the model
  // charges eq. 29's turn losses per node, which a carving skier does not pay).
  // Then bands narrowing to 1 cm around it (each holds the previous line): eq. 29 charges a
  // node that turns a little past its free angle an 8% step loss that a few cm avoid, and an
  // athlete who skis smoothly does not pay it.
  coach::ModelLine skied = coach::best_line_near(athlete, xs, ys, 0.3);
  for (const double band_m : {0.1, 0.03, 0.01}) {
    if (!skied.feasible) break;
    skied = coach::best_line_near(athlete, skied.x_m, ys, band_m);
  }
  xs = skied.x_m;
  const std::vector<double>& t_model = skied.t_s;
  const std::vector<double>& v_in = skied.v_in_mps;
  if (!skied.feasible)
    throw core::InputError(course.source,
                           "the simulated athlete stops on this line: lower friction or drag");
  // The athlete's clock against the model's: slower by the execution factor, plus the sector
  // loss spread evenly over that sector's model time.
  std::vector<std::size_t> key_row{0};
  for (int g = 0; g < gates; ++g) {
    for (std::size_t i = 0; i < ys.size(); ++i)
      if (std::abs(ys[i] - course.gates[static_cast<std::size_t>(g)].y_m) < 1e-9)
        key_row.push_back(i);
  }
  key_row.push_back(ys.size() - 1);
  double slow_a = 0, slow_b = 0;
  if (cfg.slow_sector > 0 && static_cast<std::size_t>(cfg.slow_sector) < key_row.size()) {
    slow_a = t_model[key_row[static_cast<std::size_t>(cfg.slow_sector) - 1]];
    slow_b = t_model[key_row[static_cast<std::size_t>(cfg.slow_sector)]];
  }
  auto athlete_time = [&](double t) {
    double extra = 0;
    if (slow_b > slow_a)
      extra = cfg.slow_s * std::clamp((t - slow_a) / (slow_b - slow_a), 0.0, 1.0);
    return t * (1 + cfg.execution) + extra;
  };
  auto model_time = [&](double tau) {  // inverse of athlete_time (increasing)
    double lo = 0, hi = t_model.back();
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (athlete_time(mid) < tau ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double total = athlete_time(t_model.back());
  // Leaving node i at its speed after the turn (the model's), arriving at i + 1 at v_in.
  auto position = [&](double t, double& x, double& y) {
    std::size_t i = 0;
    while (i + 2 < t_model.size() && t > t_model[i + 1]) ++i;
    const double h = t_model[i + 1] - t_model[i];
    const double v0 = skied.v_out_mps[i], v1 = v_in[i + 1];
    const double s = std::clamp((t - t_model[i]) / h, 0.0, 1.0);
    const double f = (v0 + v1) > 0 ? (v0 * s + 0.5 * (v1 - v0) * s * s) / (0.5 * (v0 + v1)) : s;
    x = xs[i] + f * (xs[i + 1] - xs[i]);
    y = ys[i] + f * (ys[i + 1] - ys[i]);
  };
  coach::RunTrack run;
  run.source = "simulated";
  run.format = "gpx";
  run.name = cfg.name.empty() ? "simulated run, seed " + std::to_string(cfg.seed) : cfg.name;
  run.athlete = cfg.athlete;
  run.simulated = true;
  const double end = cfg.before_s + total + cfg.after_s;
  const double dir_x = xs.back() - xs[xs.size() - 2], dir_y = ys.back() - ys[ys.size() - 2];
  const double dir_l = std::hypot(dir_x, dir_y);
  for (int i = 0;; ++i) {
    const double rec = i / cfg.rate_hz;
    if (rec > end + 1e-9) break;
    const double tau = rec - cfg.before_s;
    double x = xs.front(), y = ys.front();
    if (tau > total) {  // past the finish: straight on at the finish speed
      const double d = v_in.back() * (tau - total);
      x = xs.back() + dir_x / dir_l * d;
      y = ys.back() + dir_y / dir_l * d;
    } else if (tau > 0) {
      position(model_time(tau), x, y);
    }
    run.fixes.push_back({rec, x + cfg.noise_m * normal(), y + cfg.noise_m * normal(), 0});
  }
  return run;
}

std::string run_gpx(const ski::Course& course, const coach::RunTrack& run,
                    const RunSimConfig& config) {
  if (!course.geo) {
    throw core::InputError(course.source,
                           "GPX needs the course placed on the earth (\"geo\"); write CSV instead");
  }
  // A terrain course's y is horizontal and its heights are the ground's (src/ski/README.md
  // §Terrain).
  const ski::CourseProjection proj(*course.geo, course.surface ? 0.0 : course.slope_deg);
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto gpx = doc.append_child("gpx");
  gpx.append_attribute("version") = "1.1";
  gpx.append_attribute("creator") = "optiline simulate-run";
  gpx.append_attribute("xmlns") = "http://www.topografix.com/GPX/1/1";
  auto md = gpx.append_child("metadata");
  md.append_child("name").text() = run.name.c_str();
  md.append_child("desc").text() = describe(config).c_str();
  md.append_child("author").append_child("name").text() = run.athlete.c_str();
  auto trk = gpx.append_child("trk");
  trk.append_child("name").text() = run.name.c_str();
  auto seg = trk.append_child("trkseg");
  for (const auto& f : run.fixes) {
    double lat, lon, alt;
    proj.to_geo(f.x_m, f.y_m, lat, lon, alt);
    if (course.surface) alt = *coach::ground_height_m(course, f.x_m, f.y_m);
    auto pt = seg.append_child("trkpt");
    pt.append_attribute("lat") = core::format_fixed(lat, 8).c_str();
    pt.append_attribute("lon") = core::format_fixed(lon, 8).c_str();
    pt.append_child("ele").text() = core::format_fixed(alt, 2).c_str();
    const long long ms = std::llround(f.t_s * 1000) + 36000LL * 1000;  // from 10:00:00
    char ts[40];
    std::snprintf(ts, sizeof ts, "2026-01-31T%02lld:%02lld:%02lld.%03lldZ", ms / 3600000,
                  ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
    pt.append_child("time").text() = ts;
  }
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

std::string run_csv(const coach::RunTrack& run, const RunSimConfig& config) {
  std::string out = "# " + describe(config) + "\n# athlete: " + run.athlete +
                    "\n# name: " + run.name + "\nt_s,x_m,y_m\n";
  for (const auto& f : run.fixes)
    out += core::format_fixed(f.t_s, 3) + "," + core::format_fixed(f.x_m, 3) + "," +
           core::format_fixed(f.y_m, 3) + "\n";
  return out;
}

}  // namespace optiline::sim
