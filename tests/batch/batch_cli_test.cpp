// `optiline batch` end to end: summaries byte-identical whatever --jobs, every row equal to the
// single-file command's answer (an independent run), bad files as rows, resuming, manifests,
// bad arguments, and shards merged back into exactly the one-process summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace fs = std::filesystem;
using optiline::test::out_dir;
using optiline::test::run_optiline;
using optiline::test::slurp;

namespace {

const fs::path kExamples = fs::path(OPTILINE_SOURCE_DIR) / "examples";

void spit(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

/** A small season: the four example flights in two pilot folders, and one file that is not IGC. */
fs::path make_season(const fs::path& dir) {
  const fs::path season = dir / "season";
  fs::create_directories(season / "anna");
  fs::create_directories(season / "ben");
  fs::copy_file(kExamples / "sim-free-distance-seed5.igc", season / "anna/free.igc");
  fs::copy_file(kExamples / "sim-fai-triangle-seed7.igc", season / "anna/fai.IGC");
  fs::copy_file(kExamples / "sim-flat-triangle-seed3.igc", season / "ben/flat.igc");
  fs::copy_file(kExamples / "sim-out-and-return-seed11.igc", season / "ben/oar.igc");
  spit(season / "ben/broken.igc", "this is not a flight\n");
  spit(season / "ben/readme.txt", "not an input\n");
  return season;
}

nlohmann::json summary(const fs::path& out) {
  return nlohmann::json::parse(slurp(out / "summary.json"));
}

/** The best solution `optiline xc FILE --rules RULES` finds on its own. */
nlohmann::json single_best(const fs::path& dir, const std::string& file, const std::string& rules) {
  const fs::path score = dir / "single.json";
  EXPECT_EQ(run_optiline({"xc", file, "--rules", rules, "-o", score.string()}, dir / "single.txt"),
            0);
  return nlohmann::json::parse(slurp(score)).at("best");
}

}  // namespace

TEST(BatchXc, SummaryIsTheSameForOneAndTwoWorkersAndEachRowIsTheSingleFileScore) {
  const fs::path dir = out_dir("jobs");
  const fs::path season = make_season(dir);
  const fs::path one = dir / "one", two = dir / "two";
  EXPECT_EQ(run_optiline(
                {"batch", "xc", season.string(), "-o", one.string(), "--jobs", "1", "--no-timings"},
                dir / "one.txt"),
            1)
      << slurp(dir / "one.txt");
  EXPECT_EQ(run_optiline(
                {"batch", "xc", season.string(), "-o", two.string(), "--jobs", "2", "--no-timings"},
                dir / "two.txt"),
            1);
  for (const char* f : {"summary.csv", "summary.json", "index.html"}) {
    EXPECT_FALSE(slurp(one / f).empty()) << f;
    EXPECT_EQ(slurp(one / f), slurp(two / f)) << f << " differs between --jobs 1 and 2";
  }
  const auto s = summary(one);
  ASSERT_EQ(s.at("rows").size(), 5u) << "four flights and the broken file; readme.txt ignored";
  EXPECT_EQ(s.at("failed"), 1);
  const std::string html = slurp(one / "index.html");
  int scored = 0;
  for (const auto& row : s.at("rows")) {
    const std::string file = row.at("file");
    if (file.find("broken") != std::string::npos) {
      EXPECT_EQ(row.at("status"), "error");
      EXPECT_NE(row.at("error").get<std::string>().find(file + ":1"), std::string::npos)
          << row.at("error");
      EXPECT_FALSE(fs::exists(one / "flights" / (row.at("id").get<std::string>() + ".json")));
      continue;
    }
    ++scored;
    const auto best = single_best(dir, file, "xcontest");
    EXPECT_EQ(row.at("best_type"), best.at("type")) << file;
    EXPECT_EQ(row.at("score"), best.at("score")) << file;
    EXPECT_EQ(row.at("status"), "optimal");
    EXPECT_EQ(row.at("pilot"), "Simulated Pilot");
    EXPECT_TRUE(row.at("ms").is_null()) << "--no-timings";
    const fs::path result = one / "flights" / (row.at("id").get<std::string>() + ".json");
    EXPECT_EQ(nlohmann::json::parse(slurp(result)).at("best"), best) << file;
    EXPECT_NE(html.find("href=\"flights/" + row.at("id").get<std::string>() + ".json\""),
              std::string::npos);
  }
  EXPECT_EQ(scored, 4);
  const std::string csv = slurp(one / "summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "file,pilot,rules,best_type,score,status,claim,diagnostics,ms,error");
}

TEST(BatchXc, UpToDateOutputsAreReusedAndChangedInputsRecomputed) {
  const fs::path dir = out_dir("resume");
  const fs::path season = make_season(dir);
  fs::remove(season / "ben/broken.igc");
  const fs::path out = dir / "out";
  const std::vector<std::string> args = {"batch", "xc", season.string(), "-o", out.string()};
  ASSERT_EQ(run_optiline(args, dir / "1.txt"), 0) << slurp(dir / "1.txt");
  EXPECT_NE(slurp(dir / "1.txt").find("4 flights (0 up to date, 0 failed)"), std::string::npos);
  const std::string first = slurp(out / "summary.json");
  ASSERT_EQ(run_optiline(args, dir / "2.txt"), 0);
  EXPECT_NE(slurp(dir / "2.txt").find("4 flights (4 up to date, 0 failed)"), std::string::npos)
      << slurp(dir / "2.txt");
  EXPECT_EQ(slurp(out / "summary.json"), first) << "a resumed row keeps its recorded ms too";
  // One changed byte of one flight (its pilot's name): only that flight is scored again.
  std::string igc = slurp(season / "ben/flat.igc");
  const auto at = igc.find("Simulated Pilot");
  ASSERT_NE(at, std::string::npos);
  igc.replace(at, 9, "Simulatee");
  spit(season / "ben/flat.igc", igc);
  ASSERT_EQ(run_optiline(args, dir / "3.txt"), 0);
  EXPECT_NE(slurp(dir / "3.txt").find("4 flights (3 up to date, 0 failed)"), std::string::npos)
      << slurp(dir / "3.txt");
  EXPECT_NE(slurp(out / "summary.csv").find("Simulatee Pilot"), std::string::npos);
  // Other rules are other outputs; --force recomputes everything.
  auto with = [&](std::vector<std::string> extra) {
    auto a = args;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(run_optiline(with({"--rules", "ffvl"}), dir / "4.txt"), 0);
  EXPECT_NE(slurp(dir / "4.txt").find("(0 up to date"), std::string::npos) << slurp(dir / "4.txt");
  ASSERT_EQ(run_optiline(with({"--rules", "ffvl", "--force"}), dir / "5.txt"), 0);
  EXPECT_NE(slurp(dir / "5.txt").find("(0 up to date"), std::string::npos);
}

TEST(BatchXc, ManifestRowsCarryPilotAndRulesAndBadRowsAreErrors) {
  const fs::path dir = out_dir("manifest");
  const fs::path season = make_season(dir);
  // Claims: the optimum as `optiline xc` writes it, with its score (valid), and with ten
  // points more (not valid); paths relative to the manifest like the files.
  auto claimed = single_best(dir, (season / "ben/oar.igc").string(), "xcontest");
  spit(dir / "lists/claims/good.json", claimed.dump());
  claimed["score"] = claimed["score"].get<double>() + 10;
  spit(dir / "lists/claims/greedy.json", claimed.dump());
  spit(dir / "lists/league.csv",
       "file,pilot,rules,claim\n"
       "../season/anna/free.igc,\"Doe, Jane\",ffvl,\n"
       "../season/ben/oar.igc,,,claims/good.json\n"
       "../season/ben/missing.igc,Nobody,,\n"
       "../season/anna/fai.IGC,,nosuch,\n"
       "../season/ben/oar.igc,,,claims/greedy.json\n"
       "../season/ben/flat.igc,,,\n");
  const fs::path out = dir / "out";
  EXPECT_EQ(run_optiline({"batch", "xc", (dir / "lists/league.csv").string(), "-o", out.string()},
                         dir / "o.txt"),
            1)
      << slurp(dir / "o.txt");
  const auto rows = summary(out).at("rows");
  ASSERT_EQ(rows.size(), 6u);
  const std::string free_igc = (dir / "lists/../season/anna/free.igc").string();
  EXPECT_EQ(rows[0].at("file"), free_igc);
  EXPECT_EQ(rows[0].at("pilot"), "Doe, Jane");
  EXPECT_EQ(rows[0].at("rules"), "ffvl");
  EXPECT_EQ(rows[0].at("score"), single_best(dir, free_igc, "ffvl").at("score"));
  EXPECT_EQ(rows[1].at("rules"), "xcontest") << "an empty rules field takes --rules";
  EXPECT_EQ(rows[1].at("pilot"), "Simulated Pilot") << "an empty pilot field takes the file's";
  EXPECT_EQ(rows[1].at("claim"), "valid");
  EXPECT_EQ(rows[4].at("claim"), "not valid");
  EXPECT_EQ(rows[4].at("score"), rows[1].at("score")) << "the same flight, the same optimum";
  EXPECT_TRUE(rows[5].at("claim").is_null()) << "no claim, no verdict";
  const auto scored = nlohmann::json::parse(
      slurp(out / "flights" / (rows[4].at("id").get<std::string>() + ".json")));
  EXPECT_EQ(scored.at("claim").at("valid"), false) << "the score JSON carries the check";
  EXPECT_EQ(rows[2].at("status"), "error");
  EXPECT_NE(rows[2].at("error").get<std::string>().find("missing.igc"), std::string::npos);
  EXPECT_EQ(rows[2].at("pilot"), "Nobody");
  EXPECT_EQ(rows[3].at("status"), "error");
  EXPECT_NE(rows[3].at("error").get<std::string>().find("nosuch"), std::string::npos);
  const std::string csv = slurp(out / "summary.csv");
  EXPECT_NE(csv.find(",\"Doe, Jane\",ffvl,"), std::string::npos) << csv;
}

TEST(BatchXc, BadArgumentsExitTwoBeforeAnyOutput) {
  const fs::path dir = out_dir("badargs");
  const fs::path season = make_season(dir);
  spit(dir / "empty/readme.txt", "x");
  spit(dir / "bad-header.csv", "path,pilot\nx.igc,a\n");
  const std::vector<std::vector<std::string>> cases = {
      {(dir / "nosuch").string()},         {season.string(), "--shard", "4/3"},
      {season.string(), "--shard", "0/3"}, {season.string(), "--rules", "nosuch"},
      {season.string(), "--jobs", "0"},    {(dir / "empty").string()},
      {(dir / "bad-header.csv").string()},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path out = dir / ("out" + std::to_string(i));
    std::vector<std::string> args = {"batch", "xc", "-o", out.string()};
    args.insert(args.end(), cases[i].begin(), cases[i].end());
    EXPECT_EQ(run_optiline(args, dir / "o.txt"), 2) << i << ": " << slurp(dir / "o.txt");
    EXPECT_FALSE(fs::exists(out / "summary.csv")) << i;
  }
}

TEST(BatchShards, ThreeShardsMergedAreTheOneProcessSummary) {
  const fs::path dir = out_dir("shards");
  const fs::path season = make_season(dir);
  const fs::path whole = dir / "whole";
  EXPECT_EQ(run_optiline({"batch", "xc", season.string(), "-o", whole.string(), "--no-timings"},
                         dir / "w.txt"),
            1);
  std::vector<std::string> merge = {"batch", "merge"};
  std::size_t rows = 0;
  for (int i = 1; i <= 3; ++i) {
    const fs::path part = dir / ("shard-" + std::to_string(i));
    run_optiline({"batch", "xc", season.string(), "-o", part.string(), "--no-timings", "--shard",
                  std::to_string(i) + "/3"},
                 dir / "s.txt");
    const auto s = summary(part);
    EXPECT_EQ(s.at("shard"), std::to_string(i) + "/3");
    EXPECT_GE(s.at("rows").size(), 1u);
    EXPECT_LE(s.at("rows").size(), 2u) << "5 inputs in 3 shards: 2, 2, 1";
    rows += s.at("rows").size();
    merge.push_back(part.string());
  }
  EXPECT_EQ(rows, 5u);
  const fs::path merged = dir / "merged";
  merge.insert(merge.end(), {"-o", merged.string()});
  EXPECT_EQ(run_optiline(merge, dir / "m.txt"), 1) << "one input failed" << slurp(dir / "m.txt");
  EXPECT_EQ(slurp(merged / "summary.csv"), slurp(whole / "summary.csv"));
  EXPECT_EQ(slurp(merged / "summary.json"), slurp(whole / "summary.json"));
  // The merged index links each flight in its shard's folder, and the link resolves.
  const std::string html = slurp(merged / "index.html");
  int links = 0;
  for (std::size_t at = html.find("href=\""); at != std::string::npos;
       at = html.find("href=\"", at + 1)) {
    const std::string link = html.substr(at + 6, html.find('"', at + 6) - at - 6);
    EXPECT_EQ(link.rfind("../shard-", 0), 0u) << link;
    EXPECT_TRUE(fs::exists(merged / link)) << link;
    ++links;
  }
  EXPECT_EQ(links, 4);
  // Two of three shards: rows missing, exit 1 with a warning.
  EXPECT_EQ(run_optiline({"batch", "merge", merge[2], merge[3], "-o", (dir / "partial").string()},
                         dir / "p.txt"),
            1);
  EXPECT_NE(slurp(dir / "p.txt").find("have no row"), std::string::npos) << slurp(dir / "p.txt");
  // A folder given twice is a bad argument.
  EXPECT_EQ(run_optiline({"batch", "merge", merge[2], merge[2], "-o", (dir / "twice").string()},
                         dir / "t.txt"),
            2);
}

TEST(BatchSki, EachCourseRowIsTheSingleCourseSolve) {
  const fs::path dir = out_dir("ski");
  auto course = nlohmann::json::parse(slurp(kExamples / "gs-symmetric.json"));
  course["mesh"]["columns"] = 8;
  spit(dir / "courses/gs8.json", course.dump());
  course["gates"][0]["x"] = 1e6;  // outside the corridor: a bad course
  spit(dir / "courses/bad.json", course.dump());
  const fs::path out = dir / "out";
  EXPECT_EQ(run_optiline({"batch", "ski", (dir / "courses").string(), "embedded:cycloid", "-o",
                          out.string(), "--backend", "serial", "--no-timings"},
                         dir / "o.txt"),
            1)
      << slurp(dir / "o.txt");
  const auto rows = summary(out).at("rows");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("status"), "error");
  EXPECT_NE(rows[0].at("error").get<std::string>().find("bad.json"), std::string::npos);
  for (int k : {1, 2}) {
    const std::string file = rows[k].at("file");
    ASSERT_EQ(run_optiline({"ski", file, "--backend", "serial", "-o", (dir / "one.json").string()},
                           dir / "s.txt"),
              0);
    const auto single = nlohmann::json::parse(slurp(dir / "one.json"));
    EXPECT_EQ(rows[k].at("time_s"), single.at("time_s")) << file;
    EXPECT_EQ(rows[k].at("status"), "solved");
    double v = 0;
    for (const auto& n : single.at("line")) {
      v = std::max({v, n.at("v_mps").get<double>(), n.at("v_in_mps").get<double>()});
    }
    EXPECT_EQ(rows[k].at("max_speed_mps").get<double>(), v) << file;
  }
}

TEST(BatchSki, TurnModelOptionsReachEveryCourseAndTheResumeKey) {
  const fs::path dir = out_dir("ski-turn");
  auto course = nlohmann::json::parse(slurp(kExamples / "gs-symmetric.json"));
  course["mesh"]["columns"] = 8;
  course["mesh"]["rows_between"] = 3;
  spit(dir / "courses/gs8.json", course.dump());
  const fs::path out = dir / "out";
  const std::vector<std::string> base = {"batch",  "ski",         (dir / "courses").string(),
                                         "-o",     out.string(),  "--backend",
                                         "serial", "--no-timings"};
  ASSERT_EQ(run_optiline(base, dir / "p.txt"), 0) << slurp(dir / "p.txt");
  const auto penalty_time = summary(out).at("rows").at(0).at("time_s");
  // The same folder again with the radius model: the stored eq. 29 row must not be resumed.
  std::vector<std::string> radius = base;
  for (const char* a : {"--turn-model", "radius", "--min-radius", "12", "--max-lateral-g", "3"})
    radius.emplace_back(a);
  ASSERT_EQ(run_optiline(radius, dir / "r.txt"), 0) << slurp(dir / "r.txt");
  const auto row = summary(out).at("rows").at(0);
  ASSERT_EQ(run_optiline({"ski", (dir / "courses/gs8.json").string(), "--backend", "serial",
                          "--turn-model", "radius", "--min-radius", "12", "--max-lateral-g", "3",
                          "-o", (dir / "one.json").string()},
                         dir / "s.txt"),
            0)
      << slurp(dir / "s.txt");
  const auto single = nlohmann::json::parse(slurp(dir / "one.json"));
  EXPECT_EQ(single.at("course").at("turn_model"), "radius");
  EXPECT_EQ(single.at("course").at("min_radius_m"), 12.0);
  EXPECT_EQ(single.at("course").at("max_lateral_g"), 3.0);
  EXPECT_EQ(row.at("time_s"), single.at("time_s"));
  EXPECT_NE(row.at("time_s"), penalty_time);
  // Only --min-radius changed: solved again, not resumed.
  radius[radius.size() - 3] = "14";
  ASSERT_EQ(run_optiline(radius, dir / "r2.txt"), 0) << slurp(dir / "r2.txt");
  EXPECT_NE(summary(out).at("rows").at(0).at("time_s"), row.at("time_s"));
  // A bad model name is a bad argument (exit 2) before any course is solved.
  std::vector<std::string> bad = base;
  bad.back() = "--turn-model";
  bad.emplace_back("carving");  // "carve" is the default model now
  EXPECT_EQ(run_optiline(bad, dir / "b.txt"), 2);
  EXPECT_NE(slurp(dir / "b.txt").find("--turn-model"), std::string::npos) << slurp(dir / "b.txt");
}

TEST(SkiSweep, EveryVariantIsTheSolveOfThatEditedCourse) {
  const fs::path dir = out_dir("sweep");
  auto course = nlohmann::json::parse(slurp(kExamples / "gs-symmetric.json"));
  course["mesh"]["columns"] = 8;
  const fs::path file = dir / "gs8.json";
  spit(file, course.dump());
  // gates/3 passes left with an 8 m line: below x = -7 the line leaves the corridor (-15).
  const fs::path sweep = dir / "sweep.json", png = dir / "sweep.png", svg = dir / "sweep.svg";
  ASSERT_EQ(run_optiline({"ski", file.string(), "--backend", "serial", "--sweep",
                          "gates/3/x=-7.5:-3.5:2", "--sweep", "/skier/mu=0.02:0.04:0.02", "-o",
                          sweep.string(), "--sweep-plate", png.string()},
                         dir / "table.txt"),
            0)
      << slurp(dir / "table.txt");
  const auto j = nlohmann::json::parse(slurp(sweep));
  EXPECT_EQ(j.at("format"), "optiline-ski-sweep/1");
  ASSERT_EQ(j.at("axes").size(), 2u);
  EXPECT_EQ(j.at("axes")[0].at("values"), nlohmann::json({-7.5, -5.5, -3.5}));
  EXPECT_EQ(j.at("axes")[1].at("pointer"), "/skier/mu");
  const auto& variants = j.at("variants");
  ASSERT_EQ(variants.size(), 6u) << "3 x 2, the last axis fastest";
  EXPECT_EQ(variants[1].at("values"), nlohmann::json({-7.5, 0.04}));
  for (int k : {0, 1}) {
    EXPECT_NE(variants[k].at("error").get<std::string>().find("gates/3"), std::string::npos)
        << variants[k];
    EXPECT_TRUE(variants[k].at("time_s").is_null());
  }
  for (int k = 2; k < 6; ++k) {
    auto edited = course;
    edited["gates"][3]["x"] = variants[k].at("values")[0];
    edited["skier"]["mu"] = variants[k].at("values")[1];
    spit(dir / "edited.json", edited.dump());
    ASSERT_EQ(run_optiline({"ski", (dir / "edited.json").string(), "--backend", "serial", "-o",
                            (dir / "one.json").string()},
                           dir / "one.txt"),
              0);
    const auto single = nlohmann::json::parse(slurp(dir / "one.json"));
    EXPECT_EQ(variants[k].at("time_s"), single.at("time_s")) << variants[k].at("values");
  }
  // More friction, slower: the sweep sees the course change, not the same course six times.
  EXPECT_GT(variants[3].at("time_s").get<double>(), variants[2].at("time_s").get<double>());
  const std::string table = slurp(dir / "table.txt");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 7) << table;
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
  ASSERT_EQ(run_optiline({"ski", file.string(), "--backend", "serial", "--sweep",
                          "gates/3/x=-5:-3:1", "--sweep-plate", svg.string()},
                         dir / "t2.txt"),
            0);
  EXPECT_NE(slurp(svg).find("<svg"), std::string::npos);
  // A pointer that names no number, a bad range: exit 2.
  for (const char* bad :
       {"gates/9/x=0:1:1", "name=0:1:1", "gates/3/x=0:1:0", "gates/3/x=1:0:1", "gates/3/x"}) {
    EXPECT_EQ(run_optiline({"ski", file.string(), "--backend", "serial", "--sweep", bad},
                           dir / "bad.txt"),
              2)
        << bad << ": " << slurp(dir / "bad.txt");
  }
}

TEST(BatchXc, ReportsAreWrittenPerFlightAndLinkedFromTheIndex) {
  const fs::path dir = out_dir("reports");
  fs::create_directories(dir / "in");
  fs::copy_file(kExamples / "sim-free-distance-seed5.igc", dir / "in/free.igc");
  const fs::path out = dir / "out";
  ASSERT_EQ(run_optiline({"batch", "xc", (dir / "in").string(), "-o", out.string(), "--reports"},
                         dir / "o.txt"),
            0)
      << slurp(dir / "o.txt");
  const auto row = summary(out).at("rows").at(0);
  EXPECT_EQ(row.at("report"), true);
  const std::string link = "reports/" + row.at("id").get<std::string>() + "/report.html";
  EXPECT_TRUE(fs::exists(out / link));
  EXPECT_NE(slurp(out / link).find("<html"), std::string::npos);
  EXPECT_NE(slurp(out / "index.html").find("href=\"" + link + "\""), std::string::npos);
}

namespace {

/** The shared libraries the dynamic loader opened while running `optiline ARGS`. */
std::string loaded_libraries(const fs::path& dir, const std::string& args) {
  const fs::path log = dir / "ld.txt";
  const std::string cmd = "LD_DEBUG=libs '" + std::string(OPTILINE_BINARY) + "' " + args +
                          " >/dev/null 2>'" + log.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return slurp(log);
}

}  // namespace

TEST(StartUp, CairoOsMesaLibrsvgAndGdalLoadOnlyWhenTheyAreUsed) {
  const fs::path dir = out_dir("startup");
  const std::string version = loaded_libraries(dir, "--version");
  EXPECT_NE(version.find("libc.so"), std::string::npos) << "LD_DEBUG=libs shows the loader's work";
  EXPECT_EQ(version.find("libOSMesa"), std::string::npos);
  EXPECT_EQ(version.find("libLLVM"), std::string::npos);
  const std::string xc = loaded_libraries(
      dir, "xc '" + (kExamples / "sim-free-distance-seed5.igc").string() + "' -o /dev/null");
  EXPECT_EQ(xc.find("libOSMesa"), std::string::npos) << "scoring a flight draws no 3-D plate";
  // A report has 3-D plates: there the library is opened, and the plate is drawn by it.
  const std::string report =
      loaded_libraries(dir, "report embedded:cycloid -o '" + (dir / "rep").string() + "'");
  EXPECT_NE(report.find("libOSMesa"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "rep/plates/1-ski-slope-3d.png"));
  // librsvg (GLib, Pango, ICU) likewise: only rasterising an SVG in `optiline diff` opens it.
  EXPECT_EQ(version.find("librsvg"), std::string::npos);
  EXPECT_EQ(xc.find("librsvg"), std::string::npos);
  EXPECT_EQ(report.find("librsvg"), std::string::npos) << "writing SVG plates needs only Cairo";
  const std::string svg = (dir / "rep/plates/1-ski-course.svg").string();
  ASSERT_TRUE(fs::exists(svg));
  const std::string diff = loaded_libraries(dir, "diff '" + svg + "' '" + svg + "'");
  EXPECT_NE(diff.find("librsvg"), std::string::npos);
  // Cairo (18 libraries with pixman, fontconfig, FreeType and X11's) only for plates and PNGs:
  // scoring a flight to JSON draws none.
  const std::string best =
      loaded_libraries(dir, "xc '" + (kExamples / "sim-free-distance-seed5.igc").string() +
                                "' --best-only -o '" + (dir / "best.json").string() + "'");
  ASSERT_TRUE(fs::exists(dir / "best.json"));
  for (const std::string* run : {&version, &xc, &best}) {
    EXPECT_EQ(run->find("libcairo"), std::string::npos) << "no plate drawn";
    EXPECT_EQ(run->find("libfreetype"), std::string::npos);
  }
  EXPECT_NE(report.find("libcairo"), std::string::npos);
  EXPECT_NE(diff.find("libcairo"), std::string::npos) << "librsvg draws on Cairo's surfaces";
  // libgdal (about 110 libraries of its own, 50 ms) only under a terrain (tests/xc's and
  // tests/terrain's rasters show it opened there).
  for (const std::string* run : {&version, &xc, &best, &report, &diff}) {
    EXPECT_EQ(run->find("libgdal"), std::string::npos) << "no terrain asked for";
  }
}
