// `optiline ski` end to end: exit codes, no output file on failure, stdout, every example.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "ski/course.hpp"

namespace optiline::ski {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int rc = -1;
  std::string out;
};

/** Runs optiline with `args`; out is its stdout, or its stderr when `stderr_only`. */
CliRun run(const std::string& args, bool stderr_only = false) {
  const std::string cmd = std::string(OPTILINE_BINARY) + " " + args +
                          (stderr_only ? " 2>&1 >/dev/null" : " 2>/dev/null");
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path out_dir() {
  const fs::path d = fs::path(OPTILINE_TEST_OUT) / "cli";
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SkiCli, WritesTheResultFile) {
  const fs::path out = out_dir() / "unsym.json";
  fs::remove(out);
  const CliRun r = run(
      "ski embedded:gs-unsymmetric-realistic --columns 12 --rows-between 1 --backend serial -o " +
      out.string());
  ASSERT_EQ(r.rc, 0);
  EXPECT_TRUE(r.out.empty());
  std::ifstream in(out);
  const auto res = nlohmann::json::parse(in).get<model::SkiResult>();
  ASSERT_TRUE(res.time_s.has_value());
  EXPECT_EQ(res.mesh.columns, 12);
  EXPECT_EQ(res.splits.size(), 7u);
  EXPECT_TRUE(res.no_elimination.time_s.has_value());
}

TEST(SkiCli, StdoutWithoutOutputOptionAndOptions) {
  const CliRun r =
      run("ski embedded:cycloid --columns 8 --rows-between 2 --backend serial --no-elimination "
          "--model numeric --convergence 4,8");
  ASSERT_EQ(r.rc, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["model"], "numeric");
  EXPECT_EQ(j["parameters"]["no_elimination"], true);
  EXPECT_EQ(j["convergence"].size(), 2u);
  const CliRun e =
      run("ski embedded:cycloid --columns 5 --rows-between 1 --backend serial --exact");
  ASSERT_EQ(e.rc, 0);
  EXPECT_EQ(nlohmann::json::parse(e.out)["parameters"]["exact"], true);
}

TEST(SkiCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = out_dir();
  const fs::path bad = dir / "bad.json";
  write(bad,
        R"({"format": "optiline-course/1", "slope_deg": 15, "corridor": {"x_min": -5, "x_max": 5},
    "start": {"x": 0, "y": 0}, "finish": {"x_min": 0, "x_max": 0, "y": 10}, "gates": [{"x": 1, "y": 5, "pass": "right", "width": -1}]})");
  const fs::path out = dir / "must-not-exist.json";
  fs::remove(out);
  const std::vector<std::string> cases = {"ski " + bad.string(),
                                          "ski /nonexistent.json",
                                          "ski embedded:nope",
                                          "ski embedded:cycloid --columns 1",
                                          "ski embedded:cycloid --columns 0",
                                          "ski embedded:cycloid --model euler",
                                          "ski embedded:cycloid --backend cuda",
                                          "ski embedded:cycloid --rows-between -2",
                                          "ski embedded:cycloid --convergence 8,1",
                                          "ski embedded:cycloid --exact --backend opencl",
                                          "ski embedded:cycloid --columns abc"};
  for (const std::string& args : cases) {
    const CliRun r = run(args + " -o " + out.string());
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

// A bad run is an input error like a bad course: exit 2, the file (and line) named, no result.
TEST(SkiCli, BadRunExitsTwoNamingTheFileAndWritesNothing) {
  const fs::path dir = out_dir();
  const fs::path kml = dir / "really-kml.gpx";
  write(kml, "<?xml version=\"1.0\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\"/>\n");
  const fs::path backward = dir / "backward.csv";
  write(backward, "t_s,x_m,y_m\n0,0,0\n0.1,0,0.2\n0.05,0,0.4\n");
  const fs::path huge = dir / "huge.gpx";  // sparse: one byte over the 64 MiB limit
  fs::remove(huge);
  write(huge, "");
  fs::resize_file(huge, (64u << 20) + 1);
  const fs::path out = dir / "run-must-not-exist.json";
  fs::remove(out);
  const std::string ski =
      "ski embedded:gs-unsymmetric-realistic --columns 12 --rows-between 1 --no-refine --run ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {ski + kml.string(), kml.string() + ":2: this is KML"},
      {ski + backward.string(), backward.string() + ":4: time goes backward"},
      {ski + huge.string(), huge.string() + ": file is larger than the limit of 67108864 bytes"},
      {ski + (dir / "absent.gpx").string(), "absent.gpx: cannot open file"},
      {"ski embedded:gs-unsymmetric-realistic --athlete Ada",
       "--athlete: needs at least one --run"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun r = run(args + " -o " + out.string(), true);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  fs::remove(huge);
}

// --timing: official times anchor a run (its time is finish - start of the table); a row that
// names no run, a bad time or a missing column exits 2 at the file and line, writing nothing.
TEST(SkiCli, TimingTableAnchorsRunsAndBadRowsExitTwo) {
  const fs::path dir = out_dir();
  const fs::path out = dir / "timing-out.json";
  const std::string ski =
      "ski embedded:gs-unsymmetric-realistic --columns 12 --rows-between 1 --no-refine --run "
      "embedded:gs-unsymmetric-realistic-run-ada.gpx --timing ";
  const fs::path good = dir / "timing-good.csv";
  write(good,
        "run,start_utc,finish_utc\nrun 1,2026-01-31T10:00:01.500Z,2026-01-31T10:00:16.250Z\n");
  fs::remove(out);
  const CliRun ok = run(ski + good.string() + " -o " + out.string(), true);
  ASSERT_EQ(ok.rc, 0) << ok.out;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_NEAR(j["runs"][0]["time_s"].get<double>(), 14.75, 1e-6);
  EXPECT_EQ(j["runs"][0]["timing"], good.string() + ":2");
  EXPECT_EQ(j["runs"][0]["anchors"].size(), 2u);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run,start_utc,finish_utc\nrun 1,2026-01-31T10:00:01Z,2026-01-31T10:00:16Z\n"
       "run 9,2026-01-31T10:00:01Z,2026-01-31T10:00:16Z\n",
       ":3: no run named \"run 9\" (the runs: run 1)"},
      {"run,start_utc,finish_utc\nrun 1,2026-01-31T10:00:01Z,10 o'clock\n",
       ":2: column \"finish_utc\": expected a UTC time"},
      {"run,start_utc\nrun 1,2026-01-31T10:00:01Z\n", ":1: expected the header"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path bad = dir / ("timing-bad-" + std::to_string(i) + ".csv");
    write(bad, cases[i].first);
    fs::remove(out);
    const CliRun r = run(ski + bad.string() + " -o " + out.string(), true);
    EXPECT_EQ(r.rc, 2) << cases[i].second;
    EXPECT_NE(r.out.find(bad.string() + cases[i].second), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

// --compare A,B: run B against run A in the result (b minus a, by name, label or place), the
// runs per athlete on stdout beside the written file; a run it cannot find, one run twice, a
// value that is not a pair, or --compare without --run exits 2 writing nothing.
TEST(SkiCli, CompareTwoRunsAndRunsPerAthlete) {
  const fs::path dir = out_dir();
  const fs::path out = dir / "compare-out.json";
  const std::string ski =
      "ski embedded:gs-unsymmetric-realistic --columns 12 --rows-between 1 --no-refine --run "
      "embedded:gs-unsymmetric-realistic-run-ada.gpx --run "
      "embedded:gs-unsymmetric-realistic-run-cleo.csv --athlete Ada --athlete Cleo";
  fs::remove(out);
  const CliRun ok = run(ski + " --compare 'Cleo · run 1,1' -o " + out.string());
  ASSERT_EQ(ok.rc, 0) << ok.out;
  EXPECT_NE(ok.out.find("runs per athlete"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("Ada · run 1 against Cleo · run 1: +"), std::string::npos) << ok.out;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 2u);
  ASSERT_TRUE(j.contains("comparison"));
  EXPECT_EQ(j["comparison"]["a"], 1);
  EXPECT_EQ(j["comparison"]["b"], 0);
  EXPECT_NEAR(j["comparison"]["time_s"].get<double>(),
              j["runs"][0]["time_s"].get<double>() - j["runs"][1]["time_s"].get<double>(), 1e-9);
  ASSERT_EQ(j["athletes"].size(), 2u);
  EXPECT_EQ(j["athletes"][0]["runs"].size(), 1u);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {ski + " --compare 1,5", "--compare: no single run named \"5\""},
      {ski + " --compare 2,2", "names one run twice"},
      {ski + " --compare 1", "--compare: expected two runs A,B, got \"1\""},
      {"ski embedded:gs-unsymmetric-realistic --compare 1,2",
       "--compare: needs at least one --run"},
  };
  for (const auto& [args, message] : cases) {
    fs::remove(out);
    const CliRun r = run(args + " -o " + out.string(), true);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

// The engine names what an option means; the CLI reports the flag that set it.
TEST(SkiCli, OptionErrorsNameTheFlag) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--columns 1", "--columns: must be in [2, 4096], got 1"},
      {"--rows-between 1001", "--rows-between: must be in [0, 1000], got 1001"},
      {"--convergence 8,5000", "--convergence: column counts must be in [2, 4096], got 5000"},
      {"--backend cuda", "--backend: expected serial, opencl or auto"},
      {"--cl-precision half", "--cl-precision: expected double or float, got \"half\""},
      {"--exact --backend opencl", "--backend: opencl: exact mode runs on the serial backend"},
      {"--refine-tol 0", "--refine-tol: must be a relative change in (0, 1), got 0"},
      {"--refine-passes -1", "--refine-passes: must be in [0, 50], got -1"}};
  for (const auto& [args, expected] : cases) {
    const CliRun r = run("ski embedded:cycloid " + args, true);
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_NE(r.out.find(expected), std::string::npos) << args << ": " << r.out;
  }
}

TEST(SkiCli, NoFeasibleLineIsNotAnError) {
  const fs::path dir = out_dir();
  const fs::path stuck = dir / "stuck.json";
  write(stuck,
        R"({"format": "optiline-course/1", "slope_deg": 5, "corridor": {"x_min": -5, "x_max": 5},
    "start": {"x": 0, "y": 0}, "finish": {"x_min": -1, "x_max": 1, "y": 20}, "skier": {"mu": 0.5}})");
  const CliRun r = run("ski " + stuck.string() + " --columns 4 --backend serial");
  ASSERT_EQ(r.rc, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["time_s"].is_null());
}

// TCX and FIT errors end the same way (README "Runs"); FIT without GPSBabel on PATH says what to
// install.
TEST(SkiCli, BadTcxAndFitWithoutGpsbabelExitTwo) {
  const fs::path dir = out_dir();
  const fs::path tcx = dir / "bad-time.tcx";
  write(tcx,
        "<?xml version=\"1.0\"?>\n<TrainingCenterDatabase>\n<Activities>\n<Activity>\n<Lap>"
        "<Track>\n<Trackpoint><Time>10:00</Time></Trackpoint>\n</Track></Lap>\n</Activity>\n"
        "</Activities>\n</TrainingCenterDatabase>\n");
  const fs::path fit = dir / "run.fit";
  write(fit, std::string("\x0e\x10\x00\x00\x10\x00\x00\x00.FIT\x00\x00", 14));
  const fs::path empty = dir / "empty-path";
  fs::create_directories(empty);
  const fs::path out = dir / "fit-must-not-exist.json";
  fs::remove(out);
  const std::string ski =
      "ski embedded:gs-unsymmetric-realistic --columns 12 --rows-between 1 --no-refine --run ";
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", empty.c_str(), 1);  // /bin/sh and build/optiline are run by absolute path
  const CliRun r_fit = run(ski + fit.string() + " -o " + out.string(), true);
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r_fit.rc, 2);
  EXPECT_NE(r_fit.out.find(fit.string() + ": FIT files need GPSBabel: apt-get install gpsbabel"),
            std::string::npos)
      << r_fit.out;
  const CliRun r_tcx = run(ski + tcx.string() + " -o " + out.string(), true);
  EXPECT_EQ(r_tcx.rc, 2);
  EXPECT_NE(r_tcx.out.find(tcx.string() + ":6: expected <Time>"), std::string::npos) << r_tcx.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SkiCli, EveryExampleRuns) {
  for (const auto& name : embedded_course_names()) {
    const std::string path = (fs::path(OPTILINE_SOURCE_DIR) / "examples" / name).string();
    const CliRun r = run("ski " + path + " --columns 10 --backend serial");
    ASSERT_EQ(r.rc, 0) << name;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["time_s"].is_number()) << name;
  }
}

}  // namespace
}  // namespace optiline::ski
