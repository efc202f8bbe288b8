// Segment models against the test vectors (src/ski/README.md §Test oracles) and a long-double RK45
// oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ski/segment_integrator.hpp"
#include "ski/segment_model.hpp"

namespace optiline::ski {
namespace {

constexpr double kDeg = M_PI / 180;

struct Vector {
  double beta_deg, mu, k, v0, l, t, v1;
};

double accel(double beta_deg, double mu) {
  return segment_acceleration(9.81, 15, mu, std::cos(beta_deg * kDeg));
}

TEST(SegmentModel, SpecTestVectorsTo1e12) {
  const Vector vs[] = {
      {0, 0, 0, 0, 10, 2.806612007123, 7.126029515033},
      {30, 0, 0, 5, 10, 1.503167068136, 8.305240930271},
      {0, 0.12, 0.05, 0, 10, 4.098240631464, 4.209956880805},
      {0, 0.12, 0.05, 10, 10, 1.179798710810, 7.383202628628},  // above terminal speed
      {75, 0.12, 0.05, 10, 10, 1.350915860579, 5.542590895901},
      {90, 0, 0.05, 6, 5, 0.946751388959, 4.672804698428},  // a = 0 (up to rounding of cos 90)
  };
  for (const Vector& v : vs) {
    const SegmentResult r = simulate_closed(v.l, accel(v.beta_deg, v.mu), v.k, v.v0);
    ASSERT_TRUE(r.feasible) << v.beta_deg << " " << v.v0;
    EXPECT_NEAR(r.t_s, v.t, 1e-12 * v.t) << "beta " << v.beta_deg << " v0 " << v.v0;
    EXPECT_NEAR(r.v1_mps, v.v1, 1e-12 * v.v1) << "beta " << v.beta_deg << " v0 " << v.v0;
  }
}

TEST(SegmentModel, ExactZeroAccelerationMatchesTextbookForm) {
  const SegmentResult r = simulate_closed(5, 0.0, 0.05, 6);
  ASSERT_TRUE(r.feasible);
  EXPECT_NEAR(r.t_s, std::expm1(0.05 * 5) / (0.05 * 6), 1e-15);
  EXPECT_NEAR(r.v1_mps, 6 * std::exp(-0.05 * 5), 1e-14);
}

TEST(SegmentModel, StoppingCaseIsInfeasibleAndStopsAfter9_809041m) {
  const double a = accel(75, 0.12);
  ASSERT_LT(a, 0);
  const SegmentResult r = simulate_closed(10, a, 0.05, 4);
  EXPECT_FALSE(r.feasible);
  EXPECT_TRUE(std::isinf(r.t_s));
  // Stop distance from w(s) = 0: s = log(1 + k v0^2 / -a) / (2k).
  const double stop = std::log1p(0.05 * 16 / -a) / (2 * 0.05);
  EXPECT_NEAR(stop, 9.809041, 1e-6);
  EXPECT_TRUE(simulate_closed(stop - 1e-6, a, 0.05, 4).feasible);
  EXPECT_FALSE(simulate_closed(stop + 1e-6, a, 0.05, 4).feasible);
  EXPECT_FALSE(simulate_numeric(10, a, 0.05, 4).feasible);
  EXPECT_TRUE(simulate_numeric(stop - 1e-4, a, 0.05, 4).feasible);
  // From rest, a <= 0 never starts moving.
  EXPECT_FALSE(simulate_closed(1, 0.0, 0.0, 0.0).feasible);
  EXPECT_FALSE(simulate_closed(1, -0.1, 0.01, 0.0).feasible);
  EXPECT_FALSE(simulate_numeric(1, -0.1, 0.01, 0.0).feasible);
}

TEST(SegmentModel, ClosedSegmentMatchesFreeFunction) {
  const ClosedSegment cs = ClosedSegment::make(7.5, 1.3, 0.02);
  for (double v0 : {0.0, 0.5, 3.0, std::sqrt(1.3 / 0.02), 12.0}) {
    const SegmentResult a = cs.evaluate(v0), b = simulate_closed(7.5, 1.3, 0.02, v0);
    EXPECT_EQ(a.t_s, b.t_s);
    EXPECT_EQ(a.v1_mps, b.v1_mps);
    EXPECT_EQ(a.feasible, b.feasible);
  }
}

/** One grid of (a, k, l, v0) compared with the long-double oracle. */
void sweep(const std::vector<double>& as, const std::vector<double>& ks,
           const std::vector<double>& ls, const std::vector<double>& v0_fixed, int* compared) {
  for (double a : as) {
    for (double k : ks) {
      std::vector<double> v0s = v0_fixed;
      if (k > 0 && a != 0) {
        // Near and at terminal speed, where the textbook forms cancel.
        const double vt = std::sqrt(std::fabs(a) / k);
        for (double f : {1 - 1e-9, 1 - 1e-6, 1.0, 1 + 1e-6, 1 + 1e-9}) v0s.push_back(vt * f);
      }
      for (double l : ls) {
        for (double v0 : v0s) {
          const SegmentResult c = simulate_closed(l, a, k, v0);
          const auto o = detail::integrate_segment<long double>(l, a, k, v0, 1e-17L);
          // Skip only the razor's edge between stopping and arriving.
          const double l2 = k > 0 ? -std::expm1(-2 * k * l) / k : 2 * l;
          const double w1 = v0 * v0 * std::exp(-2 * k * l) + a * l2;
          if (std::fabs(w1) < 1e-6 * (v0 * v0 + std::fabs(a) * l2)) continue;
          ASSERT_EQ(c.feasible, o.feasible)
              << "a " << a << " k " << k << " l " << l << " v0 " << v0;
          if (!c.feasible) continue;
          const double t = static_cast<double>(o.t_s), v1 = static_cast<double>(o.v1_mps);
          EXPECT_NEAR(c.t_s, t, 1e-12 * t) << "a " << a << " k " << k << " l " << l << " v0 " << v0;
          EXPECT_NEAR(c.v1_mps, v1, 1e-12 * v1)
              << "a " << a << " k " << k << " l " << l << " v0 " << v0;
          ++*compared;
        }
      }
    }
  }
}

TEST(SegmentModel, ClosedFormWithin1e12OfHighPrecisionIntegration) {
  int compared = 0;
  sweep({-2.0, -1e-7, 0.0, 1e-9, 0.7, 2.5}, {0.0, 1e-12, 1e-5, 0.003, 0.05, 0.6}, {0.05, 3.0, 40.0},
        {0.0, 0.3, 4.0, 25.0}, &compared);
  EXPECT_GT(compared, 250);
  // Long segments (a 400 m schuss, a 150 m traverse).
  int long_compared = 0;
  sweep({-0.3, 0.05, 2.5}, {0.0, 0.003, 0.05}, {150.0, 400.0}, {0.0, 3.0, 30.0}, &long_compared);
  EXPECT_GT(long_compared, 20);
}

TEST(SegmentModel, NumericModelAgreesWithClosedForm) {
  for (double a : {-1.5, 0.0, 0.4, 2.5}) {
    for (double k : {0.0, 0.003, 0.05}) {
      for (double v0 : {0.0, 2.0, 9.0}) {
        for (double l : {1.0, 12.0}) {
          const SegmentResult c = simulate_closed(l, a, k, v0);
          const SegmentResult n = simulate_numeric(l, a, k, v0);
          ASSERT_EQ(c.feasible, n.feasible) << a << " " << k << " " << v0 << " " << l;
          if (!c.feasible) continue;
          EXPECT_NEAR(n.t_s, c.t_s, 1e-10 * c.t_s);
          EXPECT_NEAR(n.v1_mps, c.v1_mps, 1e-10 * c.v1_mps);
        }
      }
    }
  }
}

TEST(SegmentModel, ModelObjectsAreInterchangeable) {
  const auto closed = make_segment_model(SegmentModelKind::kClosed);
  const auto numeric = make_segment_model(SegmentModelKind::kNumeric);
  EXPECT_EQ(closed->kind(), SegmentModelKind::kClosed);
  EXPECT_EQ(numeric->kind(), SegmentModelKind::kNumeric);
  const SegmentResult a = closed->simulate(10, 1.2, 0.01, 3),
                      b = numeric->simulate(10, 1.2, 0.01, 3);
  EXPECT_NEAR(a.t_s, b.t_s, 1e-10 * a.t_s);
}

TEST(SegmentModel, ExitSpeedAndTimeAreMonotoneInEntrySpeed) {
  // The property exact mode's dominance relies on: faster in, never slower out or longer.
  for (double a : {-1.0, 0.0, 0.8}) {
    for (double k : {0.0, 0.01, 0.2}) {
      SegmentResult prev = simulate_closed(6, a, k, 0.5);
      for (double v0 = 0.6; v0 < 30; v0 *= 1.3) {
        const SegmentResult r = simulate_closed(6, a, k, v0);
        if (prev.feasible) {
          ASSERT_TRUE(r.feasible);
          EXPECT_LE(r.t_s, prev.t_s);
          EXPECT_GE(r.v1_mps, prev.v1_mps);
        }
        prev = r;
      }
    }
  }
}

}  // namespace
}  // namespace optiline::ski
