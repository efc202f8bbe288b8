#include "core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

namespace {
/** Names in `dir` that look like a writer's temporary (".NAME.tmp.PID"). */
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) {
      out.push_back(e.path().filename().string());
    }
  }
  return out;
}
}  // namespace

TEST(AtomicFile, FailureLeavesOldFileAndNoTemporary) {
  {  // no folder: nothing is created
    auto p = scratch("missing-dir") / "x.txt";
    EXPECT_THROW(optiline::core::write_file_atomic(p, "data"), OutputError);
    EXPECT_FALSE(fs::exists(p));
    EXPECT_FALSE(fs::exists(p.parent_path()));
  }
  {  // the write itself fails half way (file size limit, as a full disk would): the old file
     // keeps its bytes and the half-written temporary is gone (works as root, unlike chmod)
    const fs::path dir = scratch("fsize");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path p = dir / "out.json";
    optiline::core::write_file_atomic(p, "old contents");
    rlimit old_limit{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    rlimit small = old_limit;
    small.rlim_cur = 4096;
    auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    bool threw = false;
    try {
      optiline::core::write_file_atomic(p, std::string(100000, 'n'));
    } catch (const OutputError& e) {
      threw = true;
      EXPECT_NE(std::string(e.what()).find("out.json"), std::string::npos) << e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old_limit);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_TRUE(threw);
    EXPECT_EQ(slurp(p), "old contents");
    EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  }
  {  // the rename fails (a non-empty folder of that name is in the way): it survives, no temporary
    const fs::path dir = scratch("rename");
    fs::remove_all(dir);
    fs::create_directories(dir / "out.json");
    std::ofstream(dir / "out.json" / "keep.txt") << "kept";
    EXPECT_THROW(optiline::core::write_file_atomic(dir / "out.json", "new"), OutputError);
    EXPECT_EQ(slurp(dir / "out.json" / "keep.txt"), "kept");
    EXPECT_TRUE(temporaries(dir).empty());
  }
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
