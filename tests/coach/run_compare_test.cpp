// Runs per athlete and two runs head to head (coach/run_compare.hpp) on runs written here with
// round figures, so every expected value is worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "coach/run_compare.hpp"

namespace optiline::coach {
namespace {

model::SkiRun run(const char* athlete, const char* name, double time_s, int rank,
                  std::vector<int> missed = {}) {
  model::SkiRun r;
  r.athlete = athlete;
  r.name = name;
  r.time_s = time_s;
  r.rank = rank;
  r.missed_gates = std::move(missed);
  return r;
}

// Ada: 20.0 and 21.0 s (best 20.0, mean 20.5, spread 1.0); Ben: 19.5 s with a missed gate and
// 22.5 s (the best is the clean 22.5 although 19.5 is faster: a missed gate disqualifies);
// a run without an athlete stands alone under its name. Athletes ordered by their best time.
TEST(RunCompare, RunsGroupedPerAthleteWithBestMeanAndSpread) {
  model::SkiResult r;
  r.runs = {run("Ada", "run 2", 21.0, 3), run("Ben", "run 1", 19.5, 5, {3}),
            run("Ada", "run 1", 20.0, 1), run("", "solo", 20.5, 2), run("Ben", "run 2", 22.5, 4)};
  const auto a = group_by_athlete(r);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].athlete, "Ada");
  EXPECT_EQ(a[0].best_run, "Ada · run 1");
  EXPECT_DOUBLE_EQ(a[0].best_s, 20.0);
  EXPECT_DOUBLE_EQ(a[0].mean_s, 20.5);
  EXPECT_DOUBLE_EQ(a[0].spread_s, 1.0);
  EXPECT_EQ(a[0].runs, (std::vector<std::string>{"Ada · run 1", "Ada · run 2"}));
  EXPECT_EQ(a[1].athlete, "solo");
  EXPECT_DOUBLE_EQ(a[1].spread_s, 0);
  EXPECT_EQ(a[2].athlete, "Ben");
  EXPECT_EQ(a[2].best_run, "Ben · run 2");
  EXPECT_DOUBLE_EQ(a[2].best_s, 22.5);
  EXPECT_DOUBLE_EQ(a[2].mean_s, 21.0);
  EXPECT_DOUBLE_EQ(a[2].spread_s, 3.0);
  EXPECT_EQ(a[2].missed, 1);
}

TEST(RunCompare, RunsFoundByNameLabelOrPlace) {
  model::SkiResult r;
  r.runs = {run("Ada", "run 1", 20, 1), run("Ben", "run 1", 21, 2), run("", "3", 22, 3)};
  EXPECT_EQ(find_run(r, "Ben · run 1"), 1u);
  EXPECT_EQ(find_run(r, "2"), 1u);     // a place in the --run order
  EXPECT_EQ(find_run(r, "3"), 2u);     // the name "3" before the place 3 (the same run here)
  EXPECT_FALSE(find_run(r, "run 1"));  // two runs answer to it
  EXPECT_FALSE(find_run(r, "4"));
  EXPECT_FALSE(find_run(r, "0"));
  EXPECT_FALSE(find_run(r, "Cleo"));
}

// B against A: per sector b - a, standard errors in quadrature (0.03 and 0.04 give 0.05), the
// gate's time from the sector ending there, the crossing's offset across the slope.
TEST(RunCompare, HeadToHeadIsBMinusAWithBothUncertainties) {
  model::SkiResult r;
  r.runs = {run("Ada", "a", 20.0, 1), run("Ben", "b", 20.7, 2)};
  auto& a = r.runs[0];
  auto& b = r.runs[1];
  a.time_sigma_s = 0.03;
  b.time_sigma_s = 0.04;
  for (int s = 0; s < 2; ++s) {
    model::SkiRunSector sa, sb;
    sa.sector = sb.sector = s + 1;
    sa.from = s == 0 ? "start" : "G1";
    sa.to = s == 0 ? "G1" : "finish";
    sa.t_s = 10;
    sb.t_s = s == 0 ? 10.5 : 10.2;
    sa.t_sigma_s = 0.03;
    sb.t_sigma_s = 0.04;
    sa.line_s = 0.1;
    sb.line_s = 0.4;
    sa.line_sigma_s = 0.06;
    sb.line_sigma_s = 0.08;
    a.sectors.push_back(sa);
    b.sectors.push_back(sb);
  }
  model::SkiRunGate ga, gb;
  ga.gate = gb.gate = 1;
  ga.t_s = 10;
  gb.t_s = 10.5;
  ga.x_m = 2.0;
  gb.x_m = 3.5;
  ga.pole_distance_m = 1.0;
  gb.pole_distance_m = 2.5;
  a.gates = {ga};
  b.gates = {gb};
  const auto c = compare_two(r, 0, 1);
  EXPECT_EQ(c.a_label, "Ada · a");
  EXPECT_EQ(c.b_label, "Ben · b");
  EXPECT_NEAR(c.time_s, 0.7, 1e-12);
  ASSERT_TRUE(c.time_sigma_s);
  EXPECT_NEAR(*c.time_sigma_s, 0.05, 1e-12);
  ASSERT_EQ(c.sectors.size(), 2u);
  EXPECT_NEAR(c.sectors[0].delta_s, 0.5, 1e-12);
  EXPECT_NEAR(c.sectors[1].delta_s, 0.2, 1e-12);
  EXPECT_NEAR(*c.sectors[1].line_s, 0.3, 1e-12);
  EXPECT_NEAR(*c.sectors[1].line_sigma_s, 0.1, 1e-12);
  EXPECT_FALSE(c.sectors[1].execution_s);  // neither run has one
  ASSERT_EQ(c.gates.size(), 1u);
  EXPECT_NEAR(c.gates[0].delta_s, 0.5, 1e-12);
  EXPECT_NEAR(*c.gates[0].sigma_s, 0.05, 1e-12);
  EXPECT_NEAR(c.gates[0].dx_m, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.gates[0].pole_b_m, 2.5);
  // The other way round: every difference changes sign, the uncertainties do not.
  const auto back = compare_two(r, 1, 0);
  EXPECT_NEAR(back.time_s, -0.7, 1e-12);
  EXPECT_NEAR(*back.time_sigma_s, 0.05, 1e-12);
  // Within noise: 0.7 s is 14 standard errors; 0.09 s (under 2 of 0.05) would be noise.
  EXPECT_FALSE(model::within_noise(c.time_s, c.time_sigma_s));
  EXPECT_TRUE(model::within_noise(0.09, c.time_sigma_s));
  EXPECT_FALSE(model::within_noise(0.11, c.time_sigma_s));
  EXPECT_FALSE(model::within_noise(0.01, std::nullopt));
}

}  // namespace
}  // namespace optiline::coach
