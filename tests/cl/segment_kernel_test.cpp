// The kernel's segment simulation (kernels/ski_dp.cl, segment_time) against the test vectors
// (src/ski/README.md §Test oracles) and against a long-double Gauss-Legendre quadrature of
// t = int ds / v(s) over the whole parameter range (required accuracy: 1e-12 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "cl/kernel_source.hpp"
#include "cl_test_support.hpp"
#include "core/errors.hpp"

namespace optiline::cl {
namespace {

struct Case {
  double l, a, k, v0;
};
struct Out {
  double t, v1;
};

// Evaluates the cases on the device, VW lanes per work item (the DP kernel's vector width).
std::vector<Out> eval_on_device(Runtime& rt, std::vector<Case> cases, int vw = 8) {
  const std::size_t n = cases.size();
  while (cases.size() % static_cast<std::size_t>(vw) != 0) cases.push_back({1, 1, 0, 1});
  const auto src = load_kernel("ski_dp.cl");
  const std::vector<Define> defs = {{"VW", std::to_string(vw)}, {"SKI_DRAG", "1"}};
  cl_program program = rt.program(assemble_source(defs, src), "-cl-std=CL1.2");
  Kernel kernel(OPTILINE_CL_CHECK_ERR(err, clCreateKernel(program, "ski_segment_eval", &err)));
  std::vector<double> cols[4];
  for (const auto& c : cases) {
    cols[0].push_back(c.l);
    cols[1].push_back(c.a);
    cols[2].push_back(c.k);
    cols[3].push_back(c.v0);
  }
  std::vector<Buffer> bufs;
  for (auto& col : cols) bufs.push_back(test::upload(rt, col));
  bufs.push_back(test::upload(rt, std::vector<double>(cases.size(), -1.0)));
  bufs.push_back(test::upload(rt, std::vector<double>(cases.size(), -1.0)));
  for (cl_uint a = 0; a < 6; ++a) {
    cl_mem m = bufs[a].get();
    OPTILINE_CL_CHECK(clSetKernelArg(kernel.get(), a, sizeof m, &m));
  }
  const std::size_t global = cases.size() / static_cast<std::size_t>(vw);
  OPTILINE_CL_CHECK(clEnqueueNDRangeKernel(rt.queue(), kernel.get(), 1, nullptr, &global, nullptr,
                                           0, nullptr, nullptr));
  const auto t = test::download<double>(rt, bufs[4], cases.size());
  const auto v1 = test::download<double>(rt, bufs[5], cases.size());
  std::vector<Out> out;
  for (std::size_t q = 0; q < n; ++q) out.push_back({t[q], v1[q]});
  return out;
}

constexpr double kG = 9.81;
const double kAlpha = 15.0 * M_PI / 180.0;

// a = g (sin(alpha) cos(beta) - mu cos(alpha)).
double accel(double beta_deg, double mu) {
  return kG * (std::sin(kAlpha) * std::cos(beta_deg * M_PI / 180.0) - mu * std::cos(kAlpha));
}

TEST(SegmentKernel, SkiMdTestVectors) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const std::vector<Case> cases = {{10, accel(0, 0), 0, 0},         {10, accel(30, 0), 0, 5},
                                   {10, accel(0, 0.12), 0.05, 0},   {10, accel(0, 0.12), 0.05, 10},
                                   {10, accel(75, 0.12), 0.05, 10}, {10, accel(75, 0.12), 0.05, 4},
                                   {5, accel(90, 0), 0.05, 6}};
  const std::vector<Out> expected = {
      {2.806612007123, 7.126029515033}, {1.503167068136, 8.305240930271},
      {4.098240631464, 4.209956880805}, {1.179798710810, 7.383202628628},
      {1.350915860579, 5.542590895901}, {INFINITY, 0},
      {0.946751388959, 4.672804698428}};
  for (int vw : {1, 8}) {
    const auto got = eval_on_device(*rt, cases, vw);
    for (std::size_t q = 0; q < cases.size(); ++q) {
      SCOPED_TRACE("vector " + std::to_string(q) + ", VW " + std::to_string(vw));
      if (std::isinf(expected[q].t)) {
        EXPECT_TRUE(std::isinf(got[q].t));
        continue;
      }
      EXPECT_NEAR(got[q].t, expected[q].t, 2e-12);
      EXPECT_NEAR(got[q].v1, expected[q].v1, 2e-12);
    }
  }
}

// w(s) = v^2 after arc length s, in long double, in the same cancellation-free shape.
long double speed_sq(long double s, long double a, long double k, long double v0) {
  if (k == 0) return v0 * v0 + 2 * a * s;
  const long double em = std::expm1(-2 * k * s);
  return v0 * v0 * (1 + em) + a * (-em / k);
}

// 20-point Gauss-Legendre nodes/weights on [-1, 1], by Newton iteration in long double.
struct Gauss {
  std::vector<long double> x, w;
  explicit Gauss(int n) {
    for (int i = 1; i <= n; ++i) {
      long double z = std::cos(M_PI * (i - 0.25L) / (n + 0.5L)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        long double p0 = 1, p1 = z;
        for (int m = 2; m <= n; ++m) {
          const long double p2 = ((2 * m - 1) * z * p1 - (m - 1) * p0) / m;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const long double dz = p1 / dp;
        z -= dz;
        if (std::fabs(dz) < 1e-19L) break;
      }
      x.push_back(z);
      w.push_back(2 / ((1 - z * z) * dp * dp));
    }
  }
};

// t = int_0^l ds / sqrt(w(s)) with s = l (3 tau^2 - 2 tau^3), which removes the 1/sqrt(s)
// singularity of a start from rest; composite Gauss-Legendre in long double on panels graded
// geometrically towards both ends, so a start at a tiny speed (a sharp peak near tau = 0) and a
// near-stop at the end are resolved too.
long double reference_time(long double l, long double a, long double k, long double v0) {
  static const Gauss gauss(20);
  std::vector<long double> cuts = {0};
  for (int m = 64; m >= 1; --m) cuts.push_back(std::ldexp(0.5L, -m));
  for (int q = 1; q <= 16; ++q) cuts.push_back(0.5L + q / 64.0L);  // [0.5, 0.75]
  for (int m = 2; m <= 64; ++m) cuts.push_back(1 - std::ldexp(1.0L, -m));
  cuts.push_back(1);
  long double total = 0;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const long double lo = cuts[p], hi = cuts[p + 1];
    for (std::size_t q = 0; q < gauss.x.size(); ++q) {
      const long double tau = 0.5L * (lo + hi) + 0.5L * (hi - lo) * gauss.x[q];
      const long double s = l * tau * tau * (3 - 2 * tau);
      const long double ds = 6 * l * tau * (1 - tau);
      total += 0.5L * (hi - lo) * gauss.w[q] * ds / std::sqrt(speed_sq(s, a, k, v0));
    }
  }
  return total;
}

TEST(SegmentKernel, MatchesQuadratureOverParameterRange) {
  OPTILINE_REQUIRE_OPENCL(rt);
  std::mt19937_64 rng(20140302);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Case> cases;
  while (cases.size() < 400) {
    Case c;
    c.l = 0.2 + 60 * u(rng);
    c.a = -6 + 12 * u(rng);
    const double kind = u(rng);
    c.k = kind < 0.2 ? 0 : kind < 0.3 ? 1e-9 * u(rng) : kind < 0.5 ? 0.004 * u(rng) : 0.3 * u(rng);
    c.v0 = u(rng) < 0.1 ? 0 : 30 * u(rng);
    if (u(rng) < 0.1) c.a = 0;
    if (u(rng) < 0.1 && c.k > 0 && c.a > 0) c.v0 = std::sqrt(c.a / c.k);  // at terminal speed
    if (c.a <= 0 && c.v0 == 0) continue;
    // Keep clear of stopping right at the end, where the integrand is singular.
    const long double w1 = speed_sq(c.l, c.a, c.k, c.v0);
    if (w1 < 0.05L * (c.v0 * c.v0 + std::fabs(c.a) * c.l)) continue;
    cases.push_back(c);
  }
  const auto got = eval_on_device(*rt, cases);
  double worst = 0;
  for (std::size_t q = 0; q < cases.size(); ++q) {
    const auto& c = cases[q];
    const long double t_ref = reference_time(c.l, c.a, c.k, c.v0);
    const long double v1_ref = std::sqrt(speed_sq(c.l, c.a, c.k, c.v0));
    const double rel_t = static_cast<double>(std::fabs(got[q].t - t_ref) / t_ref);
    const double rel_v = static_cast<double>(std::fabs(got[q].v1 - v1_ref) / v1_ref);
    worst = std::max(worst, rel_t);
    EXPECT_LT(rel_t, 1e-12) << "l=" << c.l << " a=" << c.a << " k=" << c.k << " v0=" << c.v0;
    EXPECT_LT(rel_v, 1e-13) << "l=" << c.l << " a=" << c.a << " k=" << c.k << " v0=" << c.v0;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(SegmentKernel, StopsAreInfeasible) {
  OPTILINE_REQUIRE_OPENCL(rt);
  // Uphill from rest, flat from rest, and braking to a stop before the end (with and without
  // drag): all +inf with v1 = 0.
  const std::vector<Case> cases = {{10, -1, 0, 0},    {10, 0, 0, 0},
                                   {10, 0, 0.05, 0},  {10, -2, 0, 5},
                                   {10, -2, 0.05, 5}, {9.82, accel(75, 0.12), 0.05, 4}};
  const auto got = eval_on_device(*rt, cases);
  for (std::size_t q = 0; q < cases.size(); ++q) {
    EXPECT_TRUE(std::isinf(got[q].t)) << q;
    EXPECT_EQ(got[q].v1, 0) << q;
  }
  // With v0 = 4 (src/ski/README.md §Test oracles) on the 75 deg segment the skier stops
  // after 9.809041 m.
  const auto just_short = eval_on_device(*rt, {{9.809, accel(75, 0.12), 0.05, 4}});
  EXPECT_TRUE(std::isfinite(just_short[0].t));
}

TEST(ProgramCache, BuildsOncePerSourceAndOptions) {
  OPTILINE_REQUIRE_OPENCL(rt);
  const std::string src = "__kernel void f(__global int* p) { p[0] = 1; }\n";
  const int before = rt->builds();
  cl_program a = rt->program(src, "-cl-std=CL1.2");
  cl_program b = rt->program(src, "-cl-std=CL1.2");
  EXPECT_EQ(a, b);
  EXPECT_EQ(rt->builds(), before + 1);
  cl_program c = rt->program(src, "-cl-std=CL1.2 -DX=1");
  EXPECT_NE(a, c);
  EXPECT_EQ(rt->builds(), before + 2);
}

TEST(ProgramCache, BuildFailureCarriesTheLog) {
  OPTILINE_REQUIRE_OPENCL(rt);
  try {
    rt->program("__kernel void broken(__global int* p) { p[0] = undeclared_name; }\n",
                "-cl-std=CL1.2");
    FAIL() << "a broken kernel built";
  } catch (const core::DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("clBuildProgram"), std::string::npos) << what;
    EXPECT_NE(what.find("CL_BUILD_PROGRAM_FAILURE"), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared_name"), std::string::npos) << what;  // from the build log
  }
}

TEST(Runtime, RecordsTheDeviceItRuns) {
  OPTILINE_REQUIRE_OPENCL(rt);
  EXPECT_FALSE(rt->device().name.empty());
  EXPECT_FALSE(rt->device().platform_name.empty());
  EXPECT_TRUE(rt->device().double_support);
  EXPECT_GT(rt->device().max_alloc_bytes, 0u);
}

}  // namespace
}  // namespace optiline::cl
