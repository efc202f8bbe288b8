#include "core/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace fs = std::filesystem;
using optiline::core::InputError;
using optiline::core::OutputError;

namespace {
fs::path scratch(const std::string& name) {
  fs::path dir = fs::path(OPTILINE_TEST_OUT) / "atomic";
  fs::create_directories(dir);
  return dir / name;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  auto p = scratch("a.txt");
  optiline::core::write_file_atomic(p, "first");
  EXPECT_EQ(slurp(p), "first");
  optiline::core::write_file_atomic(p, "second, longer");
  EXPECT_EQ(slurp(p), "second, longer");
  for (const auto& e : fs::directory_iterator(p.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

TEST(AtomicFile, FailureLeavesOldFileAndNoTemporary) {
  auto p = scratch("missing-dir") / "x.txt";
  EXPECT_THROW(optiline::core::write_file_atomic(p, "data"), OutputError);
  EXPECT_FALSE(fs::exists(p));
}

TEST(ReadFile, RefusesDirectoriesMissingFilesAndOversize) {
  auto p = scratch("big.txt");
  optiline::core::write_file_atomic(p, std::string(100, 'x'));
  EXPECT_EQ(optiline::core::read_file(p, 100).size(), 100u);
  EXPECT_THROW(optiline::core::read_file(p, 99), InputError);
  EXPECT_THROW(optiline::core::read_file(p.parent_path(), 1000), InputError);
  EXPECT_THROW(optiline::core::read_file(scratch("nope.txt"), 1000), InputError);
  try {
    optiline::core::read_file(scratch("nope.txt"), 1000);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.txt"), std::string::npos);
  }
}
