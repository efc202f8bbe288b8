// Every output file is written atomically: killing optiline while it writes leaves the old
// file (or none), never a partial one. OPTILINE_TEST_WRITE_DELAY_MS (core/atomic_file.cpp)
// slows the write down so the kill lands mid-write.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

using optiline::test::out_dir;
using optiline::test::slurp;

pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& extra_env) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> env_store(extra_env);
  for (char** e = environ; *e; ++e) env_store.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  }
  return false;
}

// Runs `args` with a slow write, kills it with SIGKILL once the temporary exists, and checks
// the destination still holds its old content.
void kill_mid_write(const fs::path& dir, const fs::path& dest, std::vector<std::string> args) {
  const std::string old_content = "previous result, must survive\n";
  { std::ofstream(dest) << old_content; }
  pid_t pid = spawn(args, {"OPTILINE_TEST_WRITE_DELAY_MS=300"});
  ASSERT_GT(pid, 0);
  bool seen = false;
  for (int i = 0; i < 600 && !seen; ++i) {  // up to 60 s for the solve before the write
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    seen = has_temporary(dir);
  }
  ASSERT_TRUE(seen) << "optiline never started writing its temporary file";
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // a chunk or two is written
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "optiline finished before the kill; the test proved nothing";
  EXPECT_EQ(slurp(dest), old_content) << "a killed write replaced or damaged the old file";
}

}  // namespace

TEST(AtomicOutput, KilledSkiWriteLeavesOldFile) {
  auto dir = out_dir("ski-kill");
  auto dest = dir / "result.json";
  kill_mid_write(dir, dest,
                 {OPTILINE_BINARY, "ski", "embedded:gs-unsymmetric.json", "--columns", "8",
                  "--backend", "serial", "-o", dest.string()});
  // Without the kill the same command replaces the file with a complete, valid result.
  pid_t pid = spawn({OPTILINE_BINARY, "ski", "embedded:gs-unsymmetric.json", "--columns", "8",
                     "--backend", "serial", "-o", dest.string()},
                    {});
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  auto j = nlohmann::json::parse(slurp(dest));
  EXPECT_EQ(j.at("format"), "optiline-ski-result/1");
}

TEST(AtomicOutput, KilledWriteOfNewFileLeavesNoFile) {
  auto dir = out_dir("ski-kill-new");
  auto dest = dir / "new.json";
  pid_t pid = spawn({OPTILINE_BINARY, "ski", "embedded:gs-unsymmetric.json", "--columns", "8",
                     "--backend", "serial", "-o", dest.string()},
                    {"OPTILINE_TEST_WRITE_DELAY_MS=300"});
  ASSERT_GT(pid, 0);
  bool seen = false;
  for (int i = 0; i < 600 && !seen; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    seen = has_temporary(dir);
  }
  ASSERT_TRUE(seen);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_FALSE(fs::exists(dest)) << "a killed write left a (partial) destination file";
}
