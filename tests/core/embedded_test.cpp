#include "core/embedded.hpp"

#include <gtest/gtest.h>

#include <array>

using optiline::core::EmbeddedFile;

TEST(Embedded, FindsByName) {
  std::array<EmbeddedFile, 2> set{{{"a.cl", "kernel", "00"}, {"b.css", "body{}", "11"}}};
  ASSERT_TRUE(optiline::core::find_embedded(set, "b.css"));
  EXPECT_EQ(optiline::core::find_embedded(set, "b.css")->data, "body{}");
  EXPECT_FALSE(optiline::core::find_embedded(set, "c"));
}
