// The renderer and the report read only result structs: render/ and src/report/ never include
// engine headers (xc/, ski/, cl/, geo/). render/README.md: the renderer never includes an engine.
// src/export (track writers) reads only the score; batch reaches templates through src/templating,
// never the report. The data generators of src/sim (simulated flights and runs) serve only the CLI
// and the tests: no engine, model, report, batch or render code includes them. The coaching
// analysis (src/coach/README.md) uses the ski engine, which never includes it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::regex kEngineInclude(R"(^\s*#\s*include\s*[<"]((xc|ski|coach|cl|geo)/[^>"]+)[>"])");
const std::regex kSimInclude(R"(^\s*#\s*include\s*[<"](sim/[^>"]+)[>"])");

std::vector<std::string> forbidden_includes(const fs::path& dir,
                                            const std::regex& include = kEngineInclude) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h")) continue;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (std::regex_search(line, m, include)) {
        found.push_back(e.path().string() + ":" + std::to_string(n) + ": " + m[1].str());
      }
    }
  }
  return found;
}

std::string join(const std::vector<std::string>& v) {
  std::ostringstream s;
  for (const auto& x : v) s << "\n  " << x;
  return s.str();
}

TEST(Layering, RenderIncludesNoEngineHeaders) {
  const auto found = forbidden_includes(fs::path(OPTILINE_SOURCE_DIR) / "render");
  EXPECT_TRUE(found.empty()) << "render/ must read only model structs:" << join(found);
}

TEST(Layering, ReportIncludesNoEngineHeaders) {
  const auto found = forbidden_includes(fs::path(OPTILINE_SOURCE_DIR) / "src" / "report");
  EXPECT_TRUE(found.empty()) << "src/report/ must read only model structs:" << join(found);
}

TEST(Layering, OnlyTheCliAndTestsUseTheSimulators) {
  const fs::path root(OPTILINE_SOURCE_DIR);
  for (const fs::path& dir :
       {root / "src" / "core", root / "src" / "model", root / "src" / "geo", root / "src" / "xc",
        root / "src" / "ski", root / "src" / "coach", root / "src" / "cl", root / "src" / "report",
        root / "src" / "batch", root / "render"}) {
    const auto found = forbidden_includes(dir, kSimInclude);
    EXPECT_TRUE(found.empty()) << dir
                               << " must not use the data generators of src/sim:" << join(found);
  }
  // Not vacuous: the CLI's simulate-flight and simulate-run do include them.
  EXPECT_FALSE(forbidden_includes(root / "src" / "cli", kSimInclude).empty());
}

TEST(Layering, ExportWritersReadOnlyTheScore) {
  // src/export writes what model::XcScore holds; it may name the IGC time helper of xc/ but no
  // other engine, and nothing above it (report, render, batch, cli).
  const std::regex above(
      R"(^\s*#\s*include\s*[<"]((ski|cl|geo|report|render|batch|cli|sim)/[^>"]+)[>"])");
  const auto found = forbidden_includes(fs::path(OPTILINE_SOURCE_DIR) / "src" / "export", above);
  EXPECT_TRUE(found.empty()) << "src/export/ must read only the score:" << join(found);
  // Not vacuous: the CLI, which calls the writers, includes such headers.
  EXPECT_FALSE(forbidden_includes(fs::path(OPTILINE_SOURCE_DIR) / "src" / "cli", above).empty());
}

TEST(Layering, BatchTakesTemplatesWithoutTheReport) {
  // Batch's index page reads its template through src/templating, which is core-level: neither
  // includes the report or the renderer, and templating includes no module but core.
  const std::regex report(R"(^\s*#\s*include\s*[<"]((report|render)/[^>"]+)[>"])");
  const fs::path src = fs::path(OPTILINE_SOURCE_DIR) / "src";
  const auto in_batch = forbidden_includes(src / "batch", report);
  EXPECT_TRUE(in_batch.empty()) << "src/batch/ must not depend on the report:" << join(in_batch);
  const std::regex above_core(
      R"re(^\s*#\s*include\s*[<"]((model|geo|xc|ski|cl|sim|export|report|render|batch|cli)/[^>"]+)[>"])re");
  const auto in_templating = forbidden_includes(src / "templating", above_core);
  EXPECT_TRUE(in_templating.empty()) << "src/templating/ uses core only:" << join(in_templating);
  EXPECT_FALSE(forbidden_includes(src / "cli", report).empty());  // the check sees includes
}

TEST(Layering, TheSkiEngineDoesNotIncludeTheCoach) {
  // The coach sits on the ski engine: nothing below it (the engines, model, geo, terrain, cl,
  // core, templating, export) includes coach/, and the coach includes nothing above it.
  const std::regex coach(R"(^\s*#\s*include\s*[<"](coach/[^>"]+)[>"])");
  const fs::path src = fs::path(OPTILINE_SOURCE_DIR) / "src";
  for (const char* below :
       {"core", "model", "geo", "terrain", "cl", "ski", "xc", "export", "templating"}) {
    const auto found = forbidden_includes(src / below, coach);
    EXPECT_TRUE(found.empty()) << "src/" << below << " must not include the coach:" << join(found);
  }
  const std::regex above(
      R"(^\s*#\s*include\s*[<"]((sim|report|render|batch|cli|export|xc)/[^>"]+)[>"])");
  const auto in_coach = forbidden_includes(src / "coach", above);
  EXPECT_TRUE(in_coach.empty()) << "src/coach/ uses the ski engine only:" << join(in_coach);
  // Not vacuous: the CLI and the run simulator use the coach, and the coach uses the engine.
  EXPECT_FALSE(forbidden_includes(src / "cli", coach).empty());
  EXPECT_FALSE(forbidden_includes(src / "sim", coach).empty());
  EXPECT_FALSE(forbidden_includes(src / "coach", kEngineInclude).empty());
}

// Every module's includes against the one table of what it may use (STYLE's direction: cli ->
// report, render, batch, export, sim -> xc, ski, coach -> geo, cl, terrain -> model -> core).
// Every directory under src/ must have a row, so a new module cannot go unchecked.
const std::map<std::string, std::set<std::string>>& allowed_modules() {
  static const std::map<std::string, std::set<std::string>> table = {
      {"core", {}},
      {"model", {"core"}},
      {"geo", {"core", "model"}},
      {"cl", {"core", "model"}},
      {"terrain", {"core", "model", "geo"}},
      {"templating", {"core"}},
      {"xc", {"core", "model", "geo", "terrain"}},
      {"ski", {"core", "model", "geo", "cl", "terrain"}},
      {"coach", {"core", "model", "geo", "ski", "terrain"}},
      {"export", {"core", "model", "xc"}},
      {"sim", {"core", "model", "geo", "ski", "coach"}},
      {"render", {"core", "model"}},
      {"report", {"core", "model", "render", "templating"}},
      {"batch", {"core", "model", "xc", "ski", "coach", "templating"}},
      {"cli",
       {"core", "model", "geo", "cl", "terrain", "templating", "xc", "ski", "coach", "export",
        "sim", "render", "report", "batch"}},
  };
  return table;
}

/** The modules `dir`'s sources include other than `self` (path:line: module). */
std::vector<std::string> includes_outside(const fs::path& dir, const std::string& self,
                                          const std::set<std::string>& allowed) {
  static const std::regex any_module(R"(^\s*#\s*include\s*"([a-z_]+)/[^"]+")");
  std::vector<std::string> found;
  for (const std::string& hit : forbidden_includes(dir, any_module)) {
    const std::string module = hit.substr(hit.rfind(' ') + 1);
    if (module != self && !allowed.count(module)) found.push_back(hit);
  }
  return found;
}

TEST(Layering, EveryModuleIncludesOnlyWhatItsRowAllows) {
  const fs::path root(OPTILINE_SOURCE_DIR);
  std::vector<std::pair<std::string, fs::path>> modules;
  for (const auto& e : fs::directory_iterator(root / "src")) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(allowed_modules().count(name))
        << "src/" << name << " has no row in the layering table (tests/render/layering_test.cpp)";
    modules.emplace_back(name, e.path());
  }
  modules.emplace_back("render", root / "render");
  EXPECT_GE(modules.size(), 14u);  // the scan found the modules
  for (const auto& [name, dir] : modules) {
    const auto row = allowed_modules().find(name);
    if (row == allowed_modules().end()) continue;
    const auto found = includes_outside(dir, name, row->second);
    EXPECT_TRUE(found.empty()) << name << "/ includes modules outside its row:" << join(found);
  }
  // Not vacuous: the engines' own includes are seen, and with the rows of core the scan refuses
  // what the CLI includes.
  EXPECT_FALSE(includes_outside(root / "src" / "cli", "cli", {}).empty());
  EXPECT_FALSE(includes_outside(root / "src" / "ski", "ski", {"core"}).empty());
}

TEST(Layering, TheCheckSeesAnEngineInclude) {
  // The scan must not be vacuous: src/cli does include engine headers.
  EXPECT_FALSE(forbidden_includes(fs::path(OPTILINE_SOURCE_DIR) / "src" / "cli").empty());
}

}  // namespace
