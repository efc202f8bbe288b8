/** Bounding boxes: box distance bounds checked against brute force over the box. */
#include "geo/bounding_box.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using optiline::geo::BoundingBox;
using optiline::geo::LatLon;

TEST(BoundingBox, ExtendContainsIntersects) {
  BoundingBox b;
  EXPECT_TRUE(b.empty());
  b.extend(LatLon{46, 7});
  b.extend(LatLon{45, 8});
  EXPECT_FALSE(b.empty());
  EXPECT_TRUE(b.contains({45.5, 7.5}));
  EXPECT_FALSE(b.contains({44.9, 7.5}));
  BoundingBox c;
  c.extend(LatLon{45.9, 7.9});
  c.extend(LatLon{47, 9});
  EXPECT_TRUE(b.intersects(c));
  c = BoundingBox{};
  c.extend(LatLon{47, 9});
  EXPECT_FALSE(b.intersects(c));
  EXPECT_DOUBLE_EQ(b.centre().lat_deg, 45.5);
  const BoundingBox e = b.expanded_km(10);
  EXPECT_NEAR((e.lat_max_deg - b.lat_max_deg) * 111.19492664455873, 10, 1e-9);
  EXPECT_TRUE(e.contains({46.05, 8.1}));
}

TEST(BoundingBox, DistanceBoundsMatchBruteForce) {
  std::mt19937_64 rng(20260712);
  std::uniform_real_distribution<double> lat(-70, 70), lon(-170, 170), size(0.01, 30);
  for (int trial = 0; trial < 200; ++trial) {
    BoundingBox b;
    const double la = lat(rng), lo = lon(rng);
    b.extend(LatLon{la, lo});
    b.extend(LatLon{std::min(89.0, la + size(rng)), lo + size(rng)});
    const LatLon p{lat(rng), lon(rng)};
    double lo_km = 1e300, hi_km = 0;
    constexpr int kN = 120;  // a grid over the box, edges included
    for (int i = 0; i <= kN; ++i) {
      for (int j = 0; j <= kN; ++j) {
        const LatLon q{b.lat_min_deg + (b.lat_max_deg - b.lat_min_deg) * i / kN,
                       b.lon_min_deg + (b.lon_max_deg - b.lon_min_deg) * j / kN};
        const double d = optiline::geo::sphere_distance_km(p, q);
        lo_km = std::min(lo_km, d);
        hi_km = std::max(hi_km, d);
      }
    }
    const double min_b = b.min_sphere_distance_km(p), max_b = b.max_sphere_distance_km(p);
    // Bounds: never above the sampled minimum, never below the sampled maximum, and tight (the
    // grid spacing bounds how far the samples can be from the true extremes).
    const double cell_km =
        111.2 * std::max(b.lat_max_deg - b.lat_min_deg, b.lon_max_deg - b.lon_min_deg) / kN;
    EXPECT_LE(min_b, lo_km + 1e-9);
    EXPECT_GE(max_b, hi_km - 1e-9);
    EXPECT_GE(min_b, lo_km - cell_km);
    EXPECT_LE(max_b, hi_km + cell_km);
  }
  BoundingBox b;
  b.extend(LatLon{1, 1});
  b.extend(LatLon{2, 2});
  EXPECT_EQ(b.min_sphere_distance_km({1.5, 1.5}), 0.0);
  // A box holding p's antipode reaches the maximum distance pi R.
  BoundingBox far;
  far.extend(LatLon{-2, 178});
  far.extend(LatLon{2, 182});
  EXPECT_NEAR(far.max_sphere_distance_km({0, 0}), 20015.086796020572, 1e-9);
}
