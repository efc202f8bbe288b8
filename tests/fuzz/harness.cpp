#include "fuzz/harness.hpp"

#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/errors.hpp"
#include "model/json.hpp"
#include "model/xc_score.hpp"
#include "ski/course.hpp"
#include "ski/mesh.hpp"
#include "xc/flight.hpp"
#include "xc/flight_detect.hpp"
#include "xc/rules.hpp"

namespace optiline::fuzz {
namespace {

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken invariant is a bug the fuzzer must report: abort, so it keeps the input.
void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

void igc_one(const std::uint8_t* data, std::size_t size) {
  try {
    auto file = xc::parse_igc(as_text(data, size), "fuzz.igc");
    require(file.fixes.size() >= 5);
    const xc::FlightDetection detected = xc::detect_flights(file);
    require(!detected.flights.empty() && detected.default_flight < detected.flights.size());
    for (std::size_t i = 0; i < file.fixes.size(); ++i) {
      const auto& f = file.fixes[i];
      require(std::isfinite(f.lat_deg) && std::abs(f.lat_deg) <= 90);
      require(std::isfinite(f.lon_deg) && std::abs(f.lon_deg) <= 180);
      if (i > 0) require(f.t_s > file.fixes[i - 1].t_s);
    }
    for (const auto& s : detected.flights) {
      require(s.first <= s.last && s.last < file.fixes.size());
    }
    // Whatever the header held, it must serialise as valid JSON (dump throws on bad UTF-8).
    model::XcScore score;
    score.pilot = file.pilot;
    score.glider = file.glider;
    score.diagnostics = file.diagnostics;
    (void)nlohmann::json(score).dump();
  } catch (const core::InputError&) {
  }
}

void course_one(const std::uint8_t* data, std::size_t size) {
  try {
    auto course = ski::parse_course(as_text(data, size), "fuzz.json");
    // Keep the mesh small: the fuzzer explores the reader, not the allocator.
    auto mesh =
        ski::build_mesh(course, std::min(course.columns, 8), std::min(course.rows_between, 2));
    (void)mesh;
  } catch (const core::InputError&) {
  }
}

void rules_one(const std::uint8_t* data, std::size_t size) {
  try {
    (void)xc::parse_rules(as_text(data, size), "fuzz-rules.json");
  } catch (const core::InputError&) {
  }
}

}  // namespace optiline::fuzz
