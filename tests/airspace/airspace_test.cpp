// The OpenAir reader and the airspace check against the hand-written corpus (tests/airspace/
// data). The oracle is independent of src/xc: it knows each corpus airspace from the literals
// below (not from the parser), builds its own rings with GeographicLib's Direct at a fine step
// and decides inside by the spherical winding number (great-circle edges), or, for circles and
// sectors, by the geodesic distance and azimuth from the centre. The production check uses the
// even-odd rule in (lon, lat) on its own densified boundary.
#include <gtest/gtest.h>
#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "test_seed.hpp"
#include "xc/airspace_check.hpp"
#include "xc/openair.hpp"

namespace {

using optiline::geo::LatLon;
namespace xc = optiline::xc;
namespace model = optiline::model;

const std::string kData = std::string(OPTILINE_SOURCE_DIR) + "/tests/airspace/data/";
constexpr double kNm = 1852.0, kFt = 0.3048;
constexpr double kInf = std::numeric_limits<double>::infinity();

double dm(double deg, double min, double sec = 0) { return deg + min / 60 + sec / 3600; }

void inverse(LatLon a, LatLon b, double& s_m, double& az_deg) {
  double az2 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s_m, az_deg,
                                           az2);
}

LatLon direct(LatLon c, double az, double s_m) {
  LatLon p;
  GeographicLib::Geodesic::WGS84().Direct(c.lat_deg, c.lon_deg, az, s_m, p.lat_deg, p.lon_deg);
  return p;
}

// ---- the oracle ----

struct V3 {
  double x, y, z;
};
V3 unit(LatLon p) {
  const double la = p.lat_deg * M_PI / 180, lo = p.lon_deg * M_PI / 180;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 tangent(V3 a, V3 p) {
  const double d = dot(a, p);
  return {a.x - d * p.x, a.y - d * p.y, a.z - d * p.z};
}

/** Spherical winding number of `ring` (great-circle edges) about `q`: inside when |sum| > pi. */
bool winding_inside(const std::vector<LatLon>& ring, LatLon q) {
  const V3 p = unit(q);
  double sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const V3 a = tangent(unit(ring[i]), p), b = tangent(unit(ring[(i + 1) % ring.size()]), p);
    sum += std::atan2(dot(cross(a, b), p), dot(a, b));
  }
  return std::abs(sum) > M_PI;
}

/** Appends an arc about `c` from `from` to `to` (exact ends), turning clockwise or not, radius
 *  interpolated between the ends' distances, at a 1 degree step (a sagitta of 0.35 m at the
 *  corpus' 9.3 km radii). */
void oracle_arc(std::vector<LatLon>& ring, LatLon c, LatLon from, LatLon to, bool clockwise) {
  double r0 = 0, a0 = 0, r1 = 0, a1 = 0;
  inverse(c, from, r0, a0);
  inverse(c, to, r1, a1);
  double sweep = std::fmod(clockwise ? a1 - a0 : a0 - a1, 360.0);
  if (sweep <= 0) sweep += 360;
  const int n = static_cast<int>(std::ceil(sweep / 1.0));
  ring.push_back(from);
  for (int k = 1; k < n; ++k) {
    const double f = static_cast<double>(k) / n;
    ring.push_back(direct(c, a0 + (clockwise ? 1 : -1) * sweep * f, r0 + (r1 - r0) * f));
  }
  ring.push_back(to);
}

/** The TMA of both corpus files: NW-NE edge, clockwise bulge about the east centre, SE-SW edge,
 *  anticlockwise bite about the west centre. */
std::vector<LatLon> tma_ring() {
  const LatLon nw{dm(46, 20), dm(6, 50)}, ne{dm(46, 20), dm(7, 10)};
  const LatLon se{dm(46, 10), dm(7, 10)}, sw{dm(46, 10), dm(6, 50)};
  std::vector<LatLon> ring{nw};
  oracle_arc(ring, {dm(46, 15), dm(7, 10)}, ne, se, true);
  oracle_arc(ring, {dm(46, 15), dm(6, 50)}, sw, nw, false);
  ring.pop_back();  // nw again
  return ring;
}

/** The azimuth of `q` from `c`, [0, 360), and its distance, m. */
void polar(LatLon c, LatLon q, double& s_m, double& az) {
  inverse(c, q, s_m, az);
  if (az < 0) az += 360;
}

/** One corpus airspace as the oracle knows it. */
struct Known {
  std::string name;
  std::function<bool(LatLon)> inside;
  double floor_m, ceiling_m;  // -inf: ground, +inf: unlimited
  bool floor_fl, ceiling_fl;  // compared with the pressure altitude
  bool agl;                   // to be skipped
};

std::vector<Known> known_airspaces(bool extended) {
  const LatLon ctr{46, 7};
  auto circle = [](LatLon c, double r) {
    return [c, r](LatLon q) {
      double s = 0, az = 0;
      polar(c, q, s, az);
      return s < r;
    };
  };
  const auto tma = tma_ring();
  const std::vector<LatLon> r_area{{45.75, dm(6, 40)},
                                   {45.75, dm(6, 55.5)},
                                   {dm(45, 35.25), dm(6, 55.5)},
                                   {dm(45, 35.25), dm(6, 40)}};
  auto ring = [](std::vector<LatLon> r) {
    double la0 = 90, la1 = -90, lo0 = 180, lo1 = -180;  // a quick reject well outside
    for (const LatLon& p : r) {
      la0 = std::min(la0, p.lat_deg - 0.01), la1 = std::max(la1, p.lat_deg + 0.01);
      lo0 = std::min(lo0, p.lon_deg - 0.01), lo1 = std::max(lo1, p.lon_deg + 0.01);
    }
    return [=](LatLon q) {
      if (q.lat_deg < la0 || q.lat_deg > la1 || q.lon_deg < lo0 || q.lon_deg > lo1) return false;
      return winding_inside(r, q);
    };
  };
  std::vector<Known> k;
  if (!extended) {
    k.push_back({"TEST CTR CIRCLE", circle(ctr, 5 * kNm), -kInf, 4500 * kFt, false, false, false});
    k.push_back({"TEST TMA ARCS", ring(tma), 4500 * kFt, 9500 * kFt, false, true, false});
    k.push_back({"TEST R FL65-FL125", ring(r_area), 6500 * kFt, 12500 * kFt, true, true, false});
    const LatLon sc{dm(45, 40), dm(7, 20)};
    k.push_back({"TEST AGL SECTOR",
                 [sc](LatLon q) {
                   double s = 0, az = 0;
                   polar(sc, q, s, az);
                   return s < 4 * kNm && az > 0 && az < 90;
                 },
                 0, 3000, false, false, true});
    const LatLon pc{dm(45, 50, 0.5), dm(7, 35, 0.25)};
    k.push_back({"TEST PROHIBITED 270",
                 [pc](LatLon q) {
                   double s = 0, az = 0;
                   polar(pc, q, s, az);
                   return s < 3 * kNm && az > 90;
                 },
                 1000, 2500, false, false, false});
  } else {
    k.push_back({"EXT CTR CIRCLE", circle(ctr, 5 * kNm), -kInf, 4500 * kFt, false, false, false});
    k.push_back({"EXT TMA ARCS", ring(tma), 4500 * kFt, 9500 * kFt, false, true, false});
    k.push_back({"EXT R FL65-UNL", ring(r_area), 6500 * kFt, kInf, true, false, false});
    k.push_back({"EXT DANGER GND-UNL", circle({45.5, dm(7, 10)}, 2.5 * kNm), -kInf, kInf, false,
                 false, false});
  }
  return k;
}

/** A seeded random flight over the corpus region, 1 s per fix: legs of 450 m steps towards
 *  random points near the corpus airspaces (with wander), GNSS and pressure altitudes (pressure
 *  40 m above GNSS, so a check that used the wrong one would show). */
model::XcTrack random_walk(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wander(-25, 25), climb(-60, 60), off(-0.12, 0.12);
  const LatLon near[] = {{46, 7},       {46.25, 7.0},  {46.25, 7.25}, {45.66, 6.8},
                         {45.70, 7.37}, {45.82, 7.55}, {45.5, 7.17}};
  model::XcTrack t;
  LatLon p{45.95, 7.05}, target = p;
  double alt = 1500;
  for (std::size_t i = 0; i < n; ++i) {
    double to_target = 0, az = 0;
    inverse(p, target, to_target, az);
    if (to_target < 1000) {
      const LatLon c = near[rng() % std::size(near)];
      target = {c.lat_deg + off(rng), c.lon_deg + off(rng)};
      inverse(p, target, to_target, az);
    }
    p = direct(p, az + wander(rng), 450);
    alt = std::clamp(alt + climb(rng), 600.0, 4200.0);
    t.lat.push_back(p.lat_deg);
    t.lon.push_back(p.lon_deg);
    t.alt_m.push_back(alt);
    t.pressure_alt_m.push_back(alt + 40);
    t.t_s.push_back(36000 + static_cast<std::int64_t>(i));
  }
  return t;
}

/** Drops the fixes within about 20 m of a boundary or 0.5 m of a limit, where the oracle and the
 *  check may honestly disagree (the stated tolerances are centimetres). */
model::XcTrack unambiguous(const model::XcTrack& in, const std::vector<Known>& k) {
  model::XcTrack t;
  for (std::size_t i = 0; i < in.lat.size(); ++i) {
    const LatLon q{in.lat[i], in.lon[i]};
    bool ok = true;
    for (const Known& a : k) {
      const bool here = a.inside(q);
      for (double az : {0.0, 90.0, 180.0, 270.0}) ok = ok && a.inside(direct(q, az, 20)) == here;
      for (double lim : {a.floor_m, a.ceiling_m}) {
        ok = ok && std::abs(in.alt_m[i] - lim) > 0.5 && std::abs(in.pressure_alt_m[i] - lim) > 0.5;
      }
    }
    if (!ok) continue;
    t.lat.push_back(in.lat[i]);
    t.lon.push_back(in.lon[i]);
    t.alt_m.push_back(in.alt_m[i]);
    t.pressure_alt_m.push_back(in.pressure_alt_m[i]);
    t.t_s.push_back(in.t_s[i]);
  }
  return t;
}

std::string iso(std::int64_t t_s) {
  char b[32];
  std::snprintf(b, sizeof b, "2022-07-16T%02d:%02d:%02dZ", static_cast<int>(t_s / 3600),
                static_cast<int>(t_s / 60 % 60), static_cast<int>(t_s % 60));
  return b;
}

/** What the oracle expects of one airspace. */
struct Expected {
  std::int64_t inside = 0, entries = 0, horizontal = 0;
  std::string enter, exit;
  double deepest = -kInf;
};

Expected expect(const Known& a, const model::XcTrack& t) {
  Expected e;
  bool prev = false;
  for (std::size_t i = 0; i < t.lat.size(); ++i) {
    bool in = a.inside({t.lat[i], t.lon[i]});
    e.horizontal += in;
    const double fa = a.floor_fl ? t.pressure_alt_m[i] : t.alt_m[i];
    const double ca = a.ceiling_fl ? t.pressure_alt_m[i] : t.alt_m[i];
    in = in && fa > a.floor_m && ca < a.ceiling_m;
    if (in) {
      if (!prev) ++e.entries;
      if (e.inside++ == 0) e.enter = iso(t.t_s[i]);
      e.exit = iso(t.t_s[i]);
      e.deepest = std::max(e.deepest, std::min(fa - a.floor_m, a.ceiling_m - ca));
    }
    prev = in;
  }
  return e;
}

const model::XcAirspaceViolation* find_violation(const model::XcAirspaceCheck& c,
                                                 const std::string& name) {
  for (const auto& v : c.violations) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

void check_against_oracle(const std::string& file, bool extended) {
  const xc::AirspaceSet set = xc::read_airspace_files({kData + file});
  const std::vector<Known> known = known_airspaces(extended);
  ASSERT_EQ(set.airspaces.size(), known.size());
  const model::XcTrack t = unambiguous(
      random_walk(12000, static_cast<unsigned>(optiline::test::test_seed(20260101))), known);
  ASSERT_GT(t.lat.size(), 9000u);
  std::vector<model::XcDiagnostic> diags;
  const model::XcAirspaceCheck c = xc::check_airspace(set, t, "2022-07-16", {}, diags);
  EXPECT_TRUE(diags.empty());
  int violated = 0;
  for (const Known& k : known) {
    SCOPED_TRACE(k.name);
    const Expected e = expect(k, t);
    ASSERT_GT(e.horizontal, 20) << "the walk must cross every corpus airspace";
    std::printf("%s: %lld fixes inside horizontally, %lld in 3-D, %lld entries\n", k.name.c_str(),
                static_cast<long long>(e.horizontal), static_cast<long long>(e.inside),
                static_cast<long long>(e.entries));
    const auto* v = find_violation(c, k.name);
    if (k.agl) {
      EXPECT_EQ(v, nullptr);
      ASSERT_EQ(c.skipped.size(), 1u);
      EXPECT_EQ(c.skipped[0].name, k.name);
      EXPECT_NE(c.skipped[0].reason.find("terrain"), std::string::npos);
      continue;
    }
    ASSERT_GT(e.inside, 0) << "the walk must violate every judged corpus airspace";
    ASSERT_NE(v, nullptr);
    ++violated;
    EXPECT_EQ(v->fixes_inside, e.inside);
    EXPECT_EQ(v->entries, e.entries);
    EXPECT_EQ(v->enter_utc, e.enter);
    EXPECT_EQ(v->exit_utc, e.exit);
    if (std::isinf(k.floor_m) && std::isinf(k.ceiling_m)) {
      EXPECT_FALSE(v->max_vertical_inside_m.has_value());
    } else {
      ASSERT_TRUE(v->max_vertical_inside_m.has_value());
      EXPECT_NEAR(*v->max_vertical_inside_m, e.deepest, 0.051);
    }
  }
  EXPECT_EQ(c.violations.size(), static_cast<std::size_t>(violated));
  EXPECT_EQ(c.shapes.size(), known.size());
}

TEST(Airspace, PlainCorpusEntriesMatchTheIndependentOracle) {
  check_against_oracle("plain.txt", false);
}

TEST(Airspace, ExtendedCorpusEntriesMatchTheIndependentOracle) {
  check_against_oracle("extended.txt", true);
}

TEST(Airspace, TmaTraversedBothWaysHasOneBoundary) {
  // plain.txt and extended.txt write the same TMA in opposite directions with the arc
  // directions swapped: the same fixes must be inside.
  const auto plain = xc::read_openair(kData + "plain.txt");
  const auto ext = xc::read_openair(kData + "extended.txt");
  const auto ring = tma_ring();
  const model::XcTrack t = random_walk(6000, static_cast<unsigned>(optiline::test::test_seed(77)));
  std::vector<model::XcDiagnostic> d;
  xc::AirspaceSet a{{"p"}, {plain[1]}}, b{{"e"}, {ext[1]}};
  model::XcTrack flat = t;  // altitudes inside 4500 ft .. FL 95 everywhere
  for (double& z : flat.alt_m) z = 2000;
  for (double& z : flat.pressure_alt_m) z = 2000;
  const auto ca = xc::check_airspace(a, flat, "2022-07-16", {}, d);
  const auto cb = xc::check_airspace(b, flat, "2022-07-16", {}, d);
  ASSERT_EQ(ca.violations.size(), 1u);
  ASSERT_EQ(cb.violations.size(), 1u);
  EXPECT_NEAR(static_cast<double>(ca.violations[0].fixes_inside),
              static_cast<double>(cb.violations[0].fixes_inside), 2);
  EXPECT_EQ(ca.violations[0].floor, "4500 ft");
  EXPECT_EQ(cb.violations[0].ceiling, "FL95");
}

// ---- the reader ----

TEST(OpenAir, ReadsEveryRecordOfBothFormats) {
  const auto p = xc::read_openair(kData + "plain.txt");
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0].name, "TEST CTR CIRCLE");
  EXPECT_EQ(p[0].cls, "D");
  EXPECT_EQ(p[0].line, 5u);
  EXPECT_EQ(p[2].cls, "R");
  EXPECT_EQ(p[3].floor.ref, xc::LimitRef::kAgl);
  const auto e = xc::read_openair(kData + "extended.txt");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].type, "CTR");
  EXPECT_EQ(xc::airspace_class_label(e[0]), "D (CTR)");
  EXPECT_EQ(e[2].cls, "UNCLASSIFIED");
  EXPECT_EQ(e[2].type, "RESTRICTED");
  EXPECT_EQ(e[2].ceiling.ref, xc::LimitRef::kUnlimited);
  EXPECT_EQ(e[3].floor.ref, xc::LimitRef::kGround);
}

TEST(OpenAir, LimitsInEveryForm) {
  struct Case {
    const char* text;
    xc::LimitRef ref;
    double m;
  };
  const Case cases[] = {
      {"GND", xc::LimitRef::kGround, 0},
      {"SFC", xc::LimitRef::kGround, 0},
      {"0 AGL", xc::LimitRef::kGround, 0},
      {"UNL", xc::LimitRef::kUnlimited, 0},
      {"unlimited", xc::LimitRef::kUnlimited, 0},
      {"FL95", xc::LimitRef::kFlightLevel, 2895.6},
      {"FL 65", xc::LimitRef::kFlightLevel, 1981.2},
      {"4500ft", xc::LimitRef::kAmsl, 1371.6},
      {"4500 ft AMSL", xc::LimitRef::kAmsl, 1371.6},
      {"4500", xc::LimitRef::kAmsl, 1371.6},
      {"1500m MSL", xc::LimitRef::kAmsl, 1500},
      {"2500M", xc::LimitRef::kAmsl, 2500},
      {"3500F", xc::LimitRef::kAmsl, 1066.8},
      {"1000ft AGL", xc::LimitRef::kAgl, 304.8},
      {"300 m ASFC", xc::LimitRef::kAgl, 300},
      {"2000 ft SFC", xc::LimitRef::kAgl, 609.6},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const xc::AltitudeLimit l = xc::parse_altitude_limit(c.text, "t:1");
    EXPECT_EQ(l.ref, c.ref);
    EXPECT_NEAR(l.m, c.m, 1e-9);
    EXPECT_EQ(l.text, c.text);
  }
  for (const char* bad : {"4500 yards", "FL", "FLX", "ft", "12 AGL ASFC", ""}) {
    EXPECT_THROW(xc::parse_altitude_limit(bad, "t:1"), optiline::core::InputError) << bad;
  }
}

TEST(OpenAir, CoordinatesInEveryForm) {
  struct Case {
    const char* text;
    double lat, lon;
  };
  const Case cases[] = {
      {"46:00:30 N 007:00:15 E", dm(46, 0, 30), dm(7, 0, 15)},
      {"46:00:30N 007:00:15E", dm(46, 0, 30), dm(7, 0, 15)},
      {"45:50:00.5 N 007:35:00.25 E", dm(45, 50, 0.5), dm(7, 35, 0.25)},
      {"45:35.250N 006:55.500E", dm(45, 35.25), dm(6, 55.5)},
      {"45:35.25 S 006:55.5 W", -dm(45, 35.25), -dm(6, 55.5)},
      {"33:56:00 S, 151:10:00 E", -dm(33, 56), dm(151, 10)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const LatLon p = xc::parse_openair_coordinate(c.text, "t:1");
    EXPECT_NEAR(p.lat_deg, c.lat, 1e-12);
    EXPECT_NEAR(p.lon_deg, c.lon, 1e-12);
  }
  for (const char* bad :
       {"46:60:00 N 007:00:00 E", "46:00:00 E 007:00:00 E", "46:00 N", "46:00:00 N 007:00:00 E x",
        "91:00:00 N 007:00:00 E", "46:00.5:10 N 007:00:00 E"}) {
    EXPECT_THROW(xc::parse_openair_coordinate(bad, "t:1"), optiline::core::InputError) << bad;
  }
}

TEST(OpenAir, CircleDensifiedWithinTheStatedChordError) {
  const auto p = xc::read_openair(kData + "plain.txt");
  const auto ring = xc::airspace_boundary(p[0]);
  const LatLon c{46, 7};
  double worst_sagitta = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    double s = 0, az = 0;
    inverse(c, ring[i], s, az);
    EXPECT_NEAR(s, 5 * kNm, 1e-6);
    // The chord's midpoint (its great-circle midpoint, within mm of the geodesic's here).
    const LatLon& a = ring[i];
    const LatLon& b = ring[(i + 1) % ring.size()];
    const V3 ua = unit(a), ub = unit(b);
    const V3 m{ua.x + ub.x, ua.y + ub.y, ua.z + ub.z};
    const double n = std::sqrt(dot(m, m));
    const LatLon mid{std::asin(m.z / n) * 180 / M_PI, std::atan2(m.y, m.x) * 180 / M_PI};
    double sm = 0;
    inverse(c, mid, sm, az);
    worst_sagitta = std::max(worst_sagitta, 5 * kNm - sm);
  }
  EXPECT_LE(worst_sagitta, xc::kArcChordErrorM + 0.05);
  EXPECT_GE(worst_sagitta, 0.6 * xc::kArcChordErrorM);  // not needlessly dense
}

TEST(OpenAir, ArcsTurnTheWayVdSays) {
  const auto p = xc::read_openair(kData + "plain.txt");
  // AGL sector: clockwise DA 0 -> 90; prohibited: anticlockwise DA 0 -> 90 (270 degrees).
  const LatLon sc{dm(45, 40), dm(7, 20)}, pc{dm(45, 50, 0.5), dm(7, 35, 0.25)};
  auto azimuths = [](const xc::Airspace& a, LatLon c, double r) {
    std::vector<double> az;
    for (const LatLon& q : xc::airspace_boundary(a)) {
      double s = 0, z = 0;
      polar(c, q, s, z);
      if (std::abs(s - r) < 1) az.push_back(z);
    }
    return az;
  };
  const auto cw = azimuths(p[3], sc, 4 * kNm);
  ASSERT_GT(cw.size(), 10u);
  for (double z : cw) EXPECT_TRUE(z < 90 + 1e-6 || z > 360 - 1e-6) << z;
  const auto ccw = azimuths(p[4], pc, 3 * kNm);
  ASSERT_GT(ccw.size(), 30u);
  for (double z : ccw) EXPECT_TRUE(z > 90 - 1e-6 || z < 1e-6) << z;
  // DB: the boundary passes through the exact end points and bulges east of the east side.
  const auto tma = xc::airspace_boundary(p[1]);
  double east = 0;
  for (const LatLon& q : tma) east = std::max(east, q.lon_deg);
  double s = 0, az = 0;
  inverse({dm(46, 15), dm(7, 10)}, {dm(46, 20), dm(7, 10)}, s, az);
  double se = 0, aze = 0;
  inverse({dm(46, 15), dm(7, 10)}, {dm(46, 15), east}, se, aze);
  EXPECT_NEAR(se, s, 6.0);
}

TEST(OpenAir, MalformedRecordsNameFileAndLine) {
  const std::map<std::string, std::string> where = {
      {"bad-minutes.txt", ":5:"},    {"bad-limit.txt", ":5:"},      {"bad-record.txt", ":5:"},
      {"bad-no-centre.txt", ":5:"},  {"bad-da.txt", ":6:"},         {"bad-direction.txt", ":5:"},
      {"bad-no-floor.txt", ":1:"},   {"bad-before-ac.txt", ":1:"},  {"bad-db.txt", ":6:"},
      {"bad-two-points.txt", ":1:"}, {"bad-hemisphere.txt", ":5:"},
  };
  for (const auto& [file, at] : where) {
    SCOPED_TRACE(file);
    try {
      xc::read_openair(kData + "bad/" + file);
      ADD_FAILURE() << "accepted";
    } catch (const optiline::core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file + at), std::string::npos) << e.what();
    }
  }
}

TEST(Airspace, ClassFilterMatchesClassOrType) {
  const xc::AirspaceSet set = xc::read_airspace_files({kData + "extended.txt"});
  const model::XcTrack t = random_walk(12000, static_cast<unsigned>(optiline::test::test_seed(5)));
  std::vector<model::XcDiagnostic> d;
  xc::AirspaceCheckOptions o;
  o.classes = {"ctr", "Restricted"};
  const auto c = xc::check_airspace(set, t, "2022-07-16", o, d);
  ASSERT_EQ(c.shapes.size(), 2u);
  EXPECT_EQ(c.shapes[0].name, "EXT CTR CIRCLE");
  EXPECT_EQ(c.shapes[1].name, "EXT R FL65-UNL");
  for (const auto& v : c.violations)
    EXPECT_TRUE(v.name == "EXT CTR CIRCLE" || v.name == "EXT R FL65-UNL");
  EXPECT_EQ(c.airspaces_read, 4);
  o.classes = {"Q"};
  EXPECT_EQ(xc::check_airspace(set, t, "2022-07-16", o, d).shapes.size(), 1u);
}

TEST(Airspace, AllZeroPressureAltitudeFallsBackToGnssWithADiagnostic) {
  const xc::AirspaceSet set = xc::read_airspace_files({kData + "plain.txt"});
  model::XcTrack t = random_walk(12000, static_cast<unsigned>(optiline::test::test_seed(9)));
  t.pressure_alt_m.clear();  // as a score carries a file whose pressure altitude is all zero
  std::vector<model::XcDiagnostic> d;
  const auto c = xc::check_airspace(set, t, "2022-07-16", {}, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].message.find("pressure altitude is all zero"), std::string::npos);
  // The FL area is now judged on the GNSS altitude: count the fixes the same way.
  Known r = known_airspaces(false)[2];
  r.floor_fl = r.ceiling_fl = false;
  model::XcTrack same = t;
  same.pressure_alt_m = t.alt_m;
  const auto* v = find_violation(c, r.name);
  ASSERT_NE(v, nullptr);
  const Expected e = expect(r, same);
  EXPECT_NEAR(static_cast<double>(v->fixes_inside), static_cast<double>(e.inside), 3);
  EXPECT_GT(e.inside, 0);
}

TEST(Airspace, TrackAwayFromEveryAirspaceMeetsNone) {
  const xc::AirspaceSet set = xc::read_airspace_files({kData + "plain.txt"});
  model::XcTrack t;
  for (int i = 0; i < 100; ++i) {
    t.lat.push_back(47 + i * 1e-4);
    t.lon.push_back(8);
    t.alt_m.push_back(1000);
    t.t_s.push_back(i);
  }
  std::vector<model::XcDiagnostic> d;
  const auto c = xc::check_airspace(set, t, "2022-07-16", {}, d);
  EXPECT_TRUE(c.violations.empty());
  EXPECT_TRUE(c.skipped.empty());
  EXPECT_TRUE(c.shapes.empty());
  EXPECT_EQ(c.airspaces_read, 5);
}

}  // namespace
