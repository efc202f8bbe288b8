// The fixed-precision formatter against printf("%.*f") (the C library's own conversion, an
// independent implementation of the same exact decimal rounding) and its negative-zero rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "core/text.hpp"

namespace optiline::core {
namespace {

std::string printf_fixed(double v, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

TEST(FormatFixed, EqualsPrintfOnRandomValuesAndDecimals) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> exp10(-8, 12), dec(0, 9);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, exp10(rng));
    const int d = dec(rng);
    std::string want = printf_fixed(v, d);
    if (want[0] == '-' && want.find_first_not_of("-0.") == std::string::npos) want.erase(0, 1);
    ASSERT_EQ(format_fixed(v, d), want) << v << " with " << d << " decimals";
  }
}

TEST(FormatFixed, RoundsTheExactBinaryValue) {
  EXPECT_EQ(format_fixed(2.345, 1), "2.3");
  EXPECT_EQ(format_fixed(2.675, 2),
            "2.67");  // 2.67499999999999982236431605997495353221893310546875
  EXPECT_EQ(format_fixed(0.125, 2), "0.12");  // an exact tie: to even, as printf
  EXPECT_EQ(format_fixed(189.655, 2), "189.66");
  EXPECT_EQ(format_fixed(7.0, 0), "7");
  EXPECT_EQ(format_fixed(-12.5, 3), "-12.500");
}

TEST(FormatFixed, NoSignOnAValueThatRoundsToZero) {
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(format_fixed(-0.0, 1), "0.0");
  EXPECT_EQ(format_fixed(-0.4, 0), "0");
  EXPECT_EQ(format_fixed(-0.005, 2), "-0.01");  // -0.005000000000000000104: rounds away from 0
  EXPECT_EQ(format_fixed(-0.0049, 2), "0.00");
}

TEST(FormatFixed, LargeAndNonFiniteValuesAreWrittenWhole) {
  const std::string big = format_fixed(1e300, 2);
  EXPECT_EQ(big.size(), 301u + 3u);
  EXPECT_EQ(big, printf_fixed(1e300, 2));
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::max(), 0),
            printf_fixed(-std::numeric_limits<double>::max(), 0));
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
}

}  // namespace
}  // namespace optiline::core
