#pragma once
/** The precompiled header of every test program (tests/CMakeLists.txt): GoogleTest, JSON and the
 *  standard headers most tests include, parsed once per build instead of once per test file
 *  (each took about 3 s of a 2-core CI machine's compile per file). Test files still include
 *  what they use; this only makes those includes cheap. */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "test_out.hpp"
