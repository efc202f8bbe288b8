// The README's exit-code table asserted on the real executable, one code per test, each with
// "no partial output file": 2 input, 3 device (OpenCL demanded while the ICD loader sees no
// platform: OCL_ICD_VENDORS points at an empty folder), 4 output, 5 internal (an allocation
// that fails under an address-space limit). Plus `--backend auto` falling back to serial with
// one warning when no platform is visible, and the back-pointer limit refused before
// allocating (it answers 2 under an address-space limit far below the mesh's needs).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define OPTILINE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OPTILINE_ASAN 1
#endif
#endif

namespace {

namespace fs = std::filesystem;
using optiline::test::CliRun;
using optiline::test::out_dir;
using optiline::test::run_cli;
using optiline::test::slurp;

/** The environment switch that hides every OpenCL platform: an ICD vendor folder with none. */
std::string no_opencl(const fs::path& dir) {
  fs::create_directories(dir / "no-icd");
  return "OCL_ICD_VENDORS='" + (dir / "no-icd").string() + "'";
}

const char* kCourse = "embedded:cycloid";

TEST(ExitCodes, InputErrorIsTwoAndNamesTheFile) {
  const fs::path d = out_dir("input");
  const CliRun r =
      run_cli(d, "xc '" + (d / "missing.igc").string() + "' -o '" + (d / "s.json").string() + "'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("missing.igc"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "s.json"));
}

TEST(ExitCodes, DeviceErrorIsThreeWhenOpenClIsDemandedAndNoneIsThere) {
  const fs::path d = out_dir("device");
  const CliRun r = run_cli(
      d, std::string("ski ") + kCourse + " --backend opencl -o '" + (d / "r.json").string() + "'",
      no_opencl(d));
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_NE(r.err.find("OpenCL"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "r.json"));
}

TEST(ExitCodes, AutoFallsBackToSerialWithOneWarningWhenNoPlatformIsVisible) {
  const fs::path d = out_dir("auto");
  const CliRun r = run_cli(
      d, std::string("ski ") + kCourse + " --backend auto -o '" + (d / "r.json").string() + "'",
      no_opencl(d));
  ASSERT_EQ(r.rc, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "r.json"));
  EXPECT_EQ(j["backend"]["requested"], "auto");
  EXPECT_EQ(j["backend"]["used"], "serial");
  EXPECT_FALSE(j["backend"]["fallback_reason"].get<std::string>().empty());
  std::size_t warnings = 0;
  for (std::size_t p = r.err.find("warning"); p != std::string::npos;
       p = r.err.find("warning", p + 1)) {
    ++warnings;
  }
  EXPECT_EQ(warnings, 1u) << r.err;
  // the same line as the serial backend chose
  const CliRun s = run_cli(
      d, std::string("ski ") + kCourse + " --backend serial -o '" + (d / "s.json").string() + "'");
  ASSERT_EQ(s.rc, 0);
  const nlohmann::json js = nlohmann::json::parse(slurp(d / "s.json"));
  EXPECT_EQ(j["time_s"], js["time_s"]);
}

TEST(ExitCodes, OutputErrorIsFourAndWritesNothing) {
  const fs::path d = out_dir("output");
  std::ofstream(d / "a-file") << "not a folder";
  const CliRun r = run_cli(
      d, std::string("ski ") + kCourse + " -o '" + (d / "a-file" / "r.json").string() + "'");
  EXPECT_EQ(r.rc, 4) << r.err;
  EXPECT_NE(r.err.find("r.json"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "a-file"), "not a folder");
}

#ifndef OPTILINE_ASAN
/** `ulimit -v` for these tests: 32 MB more than the smallest address space the executable
 *  starts in (found by bisection on `--list-rules`; it moves with the libraries it maps, e.g.
 *  OSMesa is loaded lazily), so what needs more than that fails. */
std::string ulimit_prefix(const fs::path& dir) {
  long lo = 1 << 14, hi = 1 << 22;  // KiB: 16 MB fails, 4 GB works
  while (hi - lo > 1024) {
    const long mid = (lo + hi) / 2;
    (run_cli(dir, "xc --list-rules", "ulimit -v " + std::to_string(mid) + ";").rc == 0 ? hi : lo) =
        mid;
  }
  return "ulimit -v " + std::to_string(hi + 32 * 1024) + ";";
}

TEST(ExitCodes, InternalErrorIsFiveWhenMemoryRunsOut) {
  // A 62 MB IGC file (under the 64 MiB limit, so not an input error) of records the parser
  // skips: reading it needs more than 32 MB beyond start-up: out of memory, exit 5. Without
  // the limit the same file is an ordinary input (exit 0).
  const fs::path d = out_dir("internal");
  {
    std::ofstream f(d / "big.igc", std::ios::binary);
    f << "AXXX001\nHFDTE160722\n";
    for (int i = 0; i < 10; ++i)
      f << "B1000" << i / 10 << i % 10 << "4600000N00800000EA0150001550\n";
    const std::string skipped = "L" + std::string(98, 'x') + "\n";
    for (int i = 0; i < 620000; ++i) f << skipped;
  }
  const std::string args =
      "xc '" + (d / "big.igc").string() + "' -o '" + (d / "s.json").string() + "'";
  const CliRun r = run_cli(d, args, ulimit_prefix(d));
  EXPECT_EQ(r.rc, 5) << r.err;
  EXPECT_NE(r.err.find("out of memory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "s.json"));
  EXPECT_EQ(run_cli(d, args).rc, 0);
  EXPECT_TRUE(fs::exists(d / "s.json"));
  fs::remove(d / "big.igc");
}

TEST(ExitCodes, BackPointerLimitIsRefusedBeforeAllocating) {
  // 4096 columns x 200 rows would need 13 GB of back-pointers (limit 8 GB): refused with exit 2
  // and the limit named, even with 32 MB of address space beyond start-up (nothing was
  // allocated).
  const fs::path d = out_dir("limit");
  const CliRun r = run_cli(d,
                           std::string("ski ") + kCourse +
                               " --backend serial --columns 4096 --rows-between 200 -o '" +
                               (d / "r.json").string() + "'",
                           ulimit_prefix(d));
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("back-pointers need 14 GB, over the limit of 8 GB"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d / "r.json"));
}
#else
TEST(ExitCodes, InternalErrorIsFiveWhenMemoryRunsOut) {
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no ulimit -v under ASan";
}
#endif

}  // namespace
