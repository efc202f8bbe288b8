// The oracles of SKI.md section 6 on fine meshes (label slow: excluded from the ASan run).
#include <gtest/gtest.h>

#include "ski/dp.hpp"
#include "ski/mesh.hpp"
#include "ski_test_support.hpp"

namespace optiline::ski {
namespace {

using test::options_for;

TEST(SlowOracles, CycloidWithinPointTwoPercentAt256Columns) {
  const Course c = load_course("embedded:cycloid");
  const double exact = test::cycloid_time(30, 20, 15);
  const DpSolution s = solve_dp_serial(build_mesh(c, 256, 16), options_for(c, true));
  ASSERT_TRUE(s.feasible);
  EXPECT_GT(s.time_s, exact);
  EXPECT_LT(s.time_s, exact * 1.002);
  EXPECT_NEAR(s.time_s, 6.1001, 2e-3);
}

TEST(SlowOracles, ChainOfCycloidsFine) {
  const Course c = load_course("embedded:chain-of-cycloids");
  double prev = 1e9;
  for (int cols : {64, 128}) {
    const DpSolution s = solve_dp_serial(build_mesh(c, cols, 12), options_for(c, true));
    ASSERT_TRUE(s.feasible);
    EXPECT_GT(s.time_s, 6.786456271);
    EXPECT_LT(s.time_s, prev);
    prev = s.time_s;
  }
  EXPECT_LT(prev, 6.786456271 * 1.003);
}

TEST(SlowOracles, FrictionBrachistochroneFine) {
  const Course c = load_course("embedded:friction-brachistochrone");
  const DpSolution s = solve_dp_serial(build_mesh(c, 192, 16), options_for(c, true));
  ASSERT_TRUE(s.feasible);
  EXPECT_GT(s.time_s, 6.8561801);
  EXPECT_LT(s.time_s, 6.8561801 * 1.001);
}

}  // namespace
}  // namespace optiline::ski
