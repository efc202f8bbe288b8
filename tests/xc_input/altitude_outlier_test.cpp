// Altitude outliers and pressure altitude through the scorer into the barogram (src/xc/README.md
// §Altitude outliers, issue 12): an outlier stays out of the maximum altitude, the track's
// altitudes and the barogram (read through its draw data: the texts it draws), and the pressure
// altitude is carried beside the GNSS one. A synthetic flight written here, so the expected figures
// follow from its text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/plate.hpp"
#include "render/xc_plates.hpp"
#include "xc/flight_detect.hpp"
#include "xc/igc_parser.hpp"
#include "xc/rules.hpp"
#include "xc/scorer.hpp"

namespace optiline::xc {
namespace {

constexpr int kFixes = 400;
constexpr int kGnssSpikeAt = 200, kPressureSpikeAt = 300;

int gnss_alt(int i) { return 1500 + i; }      // climbing 0.5 m/s
int pressure_alt(int i) { return 1450 + i; }  // 50 m below GNSS

/** 400 fixes 2 s apart flying north at 10 m/s, one GNSS altitude outlier (+3000 m) and one
 *  pressure altitude outlier (-1400 m); `with_gnss` false writes 00000 GNSS altitudes. */
std::string flight(bool with_gnss = true, bool spikes = true) {
  std::string o = "AXXX001\nHFDTE030619\n";
  for (int i = 0; i < kFixes; ++i) {
    const int t = 11 * 3600 + 2 * i;
    const int mmm = i * 20 * 1000 / 1852;  // 20 m per fix, in 0.001' of latitude
    const int g = !with_gnss ? 0 : gnss_alt(i) + (spikes && i == kGnssSpikeAt ? 3000 : 0);
    const int p = pressure_alt(i) + (spikes && i == kPressureSpikeAt ? -1400 : 0);
    char b[80];
    std::snprintf(b, sizeof b, "B%02d%02d%02d%02d%05dN00700000EA%05d%05d\n", t / 3600, t / 60 % 60,
                  t % 60, 46 + mmm / 60000, mmm % 60000, p, g);
    o += b;
  }
  return o;
}

/** Scores `igc` with a node limit: only the statistics and the track are looked at here, and a
 *  straight climb has no triangle, which the full proof takes a minute to rule out. */
model::XcScore score(const IgcFile& igc) {
  ScoreOptions o;
  o.max_nodes = 2000;
  return score_flight(igc, load_rules("xcontest"), o);
}

/** Texts the barogram plate draws (render::TextRecorder). */
std::vector<std::string> barogram_texts(const model::XcScore& s) {
  for (const render::Plate& plate : render::xc_plates(s, "t-")) {
    if (plate.id != "t-barogram") continue;
    render::TextRecorder rec;
    const render::SurfacePtr surface = render::render_image(plate);
    std::vector<std::string> out;
    for (const auto& t : rec.texts()) out.push_back(t.text);
    return out;
  }
  ADD_FAILURE() << "no barogram plate";
  return {};
}

bool has(const std::vector<std::string>& texts, const std::string& needle) {
  return std::any_of(texts.begin(), texts.end(),
                     [&](const std::string& t) { return t.find(needle) != std::string::npos; });
}

TEST(AltitudeOutlier, LeftOutOfStatisticsTrackAndBarogram) {
  const IgcFile igc = parse_igc(flight(), "outlier.igc");
  const model::XcScore s = score(igc);
  const FlightDetection detected = detect_flights(igc);
  const auto& seg = detected.flights[detected.default_flight];
  ASSERT_LE(seg.first, static_cast<std::size_t>(kGnssSpikeAt));
  ASSERT_GE(seg.last, static_cast<std::size_t>(kPressureSpikeAt));
  const auto g_local = static_cast<std::int64_t>(kGnssSpikeAt - static_cast<int>(seg.first));
  const auto p_local = static_cast<std::int64_t>(kPressureSpikeAt - static_cast<int>(seg.first));
  // Highest good fix: the last one, 1500 + 399 m (the 4700 m outlier is not it).
  EXPECT_DOUBLE_EQ(s.stats.max_alt_m, gnss_alt(static_cast<int>(seg.last)));
  EXPECT_DOUBLE_EQ(s.stats.min_alt_m, gnss_alt(static_cast<int>(seg.first)));
  EXPECT_EQ(s.track.alt_source, model::XcAltitudeSource::kGnss);
  EXPECT_EQ(s.track.alt_outliers, std::vector<std::int64_t>{g_local});
  EXPECT_EQ(s.track.pressure_alt_outliers, std::vector<std::int64_t>{p_local});
  ASSERT_EQ(s.track.pressure_alt_m.size(), s.track.alt_m.size());
  // Interpolated between the neighbours: on the straight climb, exactly the climb's value.
  EXPECT_DOUBLE_EQ(s.track.alt_m[static_cast<std::size_t>(g_local)], gnss_alt(kGnssSpikeAt));
  EXPECT_DOUBLE_EQ(s.track.pressure_alt_m[static_cast<std::size_t>(p_local)],
                   pressure_alt(kPressureSpikeAt));
  EXPECT_DOUBLE_EQ(*std::max_element(s.track.alt_m.begin(), s.track.alt_m.end()),
                   s.stats.max_alt_m);
  std::size_t diagnosed = 0;
  for (const auto& d : s.diagnostics) {
    if (d.message.find("altitude outlier") == std::string::npos) continue;
    ++diagnosed;
    EXPECT_EQ(d.severity, optiline::model::XcSeverity::kWarning);
  }
  EXPECT_EQ(diagnosed, 2u);

  // The barogram: no 4700 m maximum, its altitude axis not stretched to it, both altitudes and
  // the outliers in the legend.
  const auto texts = barogram_texts(s);
  EXPECT_TRUE(has(texts, "max " + std::to_string(gnss_alt(static_cast<int>(seg.last))) + " m"));
  EXPECT_FALSE(has(texts, "4700"));
  EXPECT_FALSE(has(texts, "3000"));  // the axis stays near the flight (1500-1900 m)
  EXPECT_TRUE(has(texts, "altitude (GNSS)"));
  EXPECT_TRUE(has(texts, "altitude (pressure)"));
  EXPECT_TRUE(has(texts, "altitude outlier, interpolated (2 fixes)"));
}

TEST(AltitudeOutlier, CleanFlightHasNoneAndPressureOnlyFilesSayPressure) {
  const model::XcScore clean = score(parse_igc(flight(true, false), "clean.igc"));
  EXPECT_TRUE(clean.track.alt_outliers.empty());
  EXPECT_TRUE(clean.track.pressure_alt_outliers.empty());
  EXPECT_FALSE(has(barogram_texts(clean), "outlier"));
  // No GNSS altitude: alt_m is the pressure altitude, with no second series.
  const IgcFile baro_igc = parse_igc(flight(false, false), "baro.igc");
  const model::XcScore baro = score(baro_igc);
  EXPECT_EQ(baro.track.alt_source, model::XcAltitudeSource::kPressure);
  EXPECT_TRUE(baro.track.pressure_alt_m.empty());
  const FlightDetection baro_flights = detect_flights(baro_igc);
  const auto first = static_cast<int>(baro_flights.flights[baro_flights.default_flight].first);
  EXPECT_DOUBLE_EQ(baro.track.alt_m.front(), pressure_alt(first));
  const auto texts = barogram_texts(baro);
  EXPECT_TRUE(has(texts, "altitude (pressure)"));
  EXPECT_FALSE(has(texts, "altitude (GNSS)"));
}

}  // namespace
}  // namespace optiline::xc
