// Every number the report shows is traced to the result it was made from: the HTML report's
// tables (and the PDF's text, and the xc command's terminal summary) are read back and each cell
// that shows a value of the result JSON is compared with that value, formatted here
// independently (printf's %.*f, "+" on a non-negative signed figure), for a ski result, a ski
// result with athletes' runs, and a flight whose best solution has a deducted closing gap, with
// a claim. The results are made by the executable as a user makes them and read back as raw
// JSON, not through the report's own model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "core/atomic_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using optiline::test::q;
using optiline::test::run;

namespace {

const std::string kBin = OPTILINE_BINARY;
const fs::path kExamples = fs::path(OPTILINE_SOURCE_DIR) / "examples";
const fs::path kOut = fs::path(OPTILINE_TEST_OUT) / "report-values";

/** printf's fixed notation, with no sign on a value that rounds to zero. */
std::string f(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

/** A signed figure: "+" unless the formatted value is negative. */
std::string sf(double v, int decimals) {
  const std::string s = f(v, decimals);
  return s[0] == '-' ? s : "+" + s;
}

std::string read(const fs::path& p) { return optiline::core::read_file(p, 256u << 20); }

/** One HTML table as text: its header cells and its body rows of cells. */
struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
  /** The column whose header is `name` (fails the test when absent). */
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    ADD_FAILURE() << "no column \"" << name << "\"";
    return 0;
  }
  /** The cell of row r under header `name`. */
  std::string at(std::size_t r, const std::string& name) const {
    const std::size_t c = col(name);
    return r < rows.size() && c < rows[r].size() ? rows[r][c] : "<no cell>";
  }
};

/** Text of an HTML fragment: tags removed, entities decoded, white space collapsed. */
std::string text_of(const std::string& html) {
  std::string t;
  bool in_tag = false;
  for (std::size_t i = 0; i < html.size(); ++i) {
    const char c = html[i];
    if (c == '<') {
      in_tag = true;
    } else if (c == '>') {
      in_tag = false;
    } else if (!in_tag) {
      if (c == '&') {
        const std::size_t e = html.find(';', i);
        const std::string ent = html.substr(i, e - i + 1);
        static const std::map<std::string, std::string> kEntities = {
            {"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}};
        const auto it = kEntities.find(ent);
        t += it != kEntities.end() ? it->second : ent;
        i = e;
      } else {
        t += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
      }
    }
  }
  std::string out;
  for (char c : t)
    if (!(c == ' ' && (out.empty() || out.back() == ' '))) out += c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

/** Every <table> of the page, in document order (the report's tables are not nested). */
std::vector<Table> tables_of(const std::string& html) {
  std::vector<Table> out;
  for (std::size_t a = html.find("<table"); a != std::string::npos;
       a = html.find("<table", a + 1)) {
    const std::size_t b = html.find("</table>", a);
    const std::string t = html.substr(a, b - a);
    Table tab;
    const std::size_t body = t.find("<tbody");
    for (std::size_t r = t.find("<tr"); r != std::string::npos; r = t.find("<tr", r + 1)) {
      const std::size_t r_end = std::min(t.find("</tr>", r), t.size());
      const std::string row = t.substr(r, r_end - r);
      std::vector<std::string> cells;
      for (std::size_t c = row.find("<t", 1); c != std::string::npos; c = row.find("<t", c + 1)) {
        if (row.compare(c, 3, "<td") != 0 && row.compare(c, 3, "<th") != 0) continue;
        const std::size_t open_end = row.find('>', c);
        const std::size_t close = row.find(row.compare(c, 3, "<td") == 0 ? "</td>" : "</th>", c);
        cells.push_back(text_of(row.substr(open_end + 1, close - open_end - 1)));
      }
      if (body != std::string::npos && r < body)
        tab.head = cells;
      else
        tab.rows.push_back(cells);
    }
    out.push_back(tab);
  }
  return out;
}

/** The tables whose header row starts with `first` and holds `also`, in document order. */
std::vector<Table> tables_headed(const std::vector<Table>& all, const std::string& first,
                                 const std::string& also) {
  std::vector<Table> out;
  for (const Table& t : all) {
    if (t.head.empty() || t.head[0] != first) continue;
    if (std::find(t.head.begin(), t.head.end(), also) != t.head.end()) out.push_back(t);
  }
  return out;
}

/** The value of key `key` in the first key/value table (rows of <th>key</th><td>value</td>)
 *  that has it. */
std::string fact(const std::vector<Table>& all, const std::string& key) {
  for (const Table& t : all) {
    if (!t.head.empty()) continue;
    for (const auto& r : t.rows)
      if (r.size() == 2 && r[0] == key) return r[1];
  }
  ADD_FAILURE() << "no fact \"" << key << "\"";
  return "";
}

/** The PDF's text as pdftotext lays it out (poppler-utils, a test package). */
std::string pdf_text(const fs::path& pdf) {
  const fs::path txt = fs::path(pdf).replace_extension(".txt");
  const auto r = run("pdftotext -layout " + q(pdf.string()) + " " + q(txt.string()));
  EXPECT_EQ(r.rc, 0) << "pdftotext: " << r.out;
  return r.rc == 0 ? read(txt) : "";
}

/** The report (HTML and PDF) of the result files `inputs`, written to a fresh kOut/name. */
fs::path report_of(const std::string& name, const std::string& inputs) {
  const fs::path dir = kOut / name;
  fs::remove_all(dir);
  const auto r =
      run("SOURCE_DATE_EPOCH=86400 " + q(kBin) + " report " + inputs + " --pdf -o " + q(dir));
  EXPECT_EQ(r.rc, 0) << r.out;
  return dir;
}

/** The time of the line `line` (the result's nodes) where it crosses row y, if it has a node
 *  there. */
std::optional<double> t_at_y(const json& line, double y) {
  for (const auto& n : line)
    if (std::abs(n["y"].get<double>() - y) < 1e-9) return n["t_s"].get<double>();
  return std::nullopt;
}

/** Checks the ski section's values: the lead, the gate splits (and the finish row), the course,
 *  solver and convergence tables. */
void expect_ski_values(const json& r, const std::vector<Table>& tables, const std::string& html,
                       const std::string& pdf) {
  const double time = r["time_s"].get<double>();
  const double ne_time = r["no_elimination"]["time_s"].get<double>();
  EXPECT_NE(html.find("<strong>" + f(time, 2) + " s</strong>"), std::string::npos);
  EXPECT_NE(html.find("takes " + f(ne_time, 2) + " s, a gap of " + sf(time - ne_time, 2) + " s (" +
                      sf(100 * (time - ne_time) / ne_time, 1) + "%)"),
            std::string::npos);
  const auto splits_tables = tables_headed(tables, "gate", "pass");
  ASSERT_EQ(splits_tables.size(), 1u);
  const Table& s = splits_tables[0];
  const json& splits = r["splits"];
  ASSERT_EQ(s.rows.size(), splits.size() + 1);
  double prev = 0;
  for (std::size_t k = 0; k < splits.size(); ++k) {
    const json& sp = splits[k];
    const int gate = sp["gate"].get<int>();
    const json& g = r["course"]["gates"][static_cast<std::size_t>(gate)];
    const double t = sp["t_s"].get<double>();
    SCOPED_TRACE("split " + std::to_string(k));
    EXPECT_EQ(s.at(k, "gate"), "G" + std::to_string(gate + 1));
    EXPECT_EQ(s.at(k, "pass"), g["pass"].get<std::string>());
    EXPECT_EQ(s.at(k, "pole (x, y) m"),
              "(" + f(g["x"].get<double>(), 1) + ", " + f(g["y"].get<double>(), 1) + ")");
    EXPECT_EQ(s.at(k, "elapsed (s)"), f(t, 2));
    EXPECT_EQ(s.at(k, "sector (s)"), f(t - prev, 2));
    EXPECT_EQ(s.at(k, "speed (km/h)"), f(sp["v_mps"].get<double>() * 3.6, 1));
    const auto ne = t_at_y(r["no_elimination"]["line"], g["y"].get<double>());
    ASSERT_TRUE(ne);
    EXPECT_EQ(s.at(k, "ideal line (s)"), f(*ne, 2));
    EXPECT_EQ(s.at(k, "Δ (s)"), sf(t - *ne, 2));
    prev = t;
  }
  const std::size_t fin = splits.size();
  EXPECT_EQ(s.at(fin, "gate"), "finish");
  EXPECT_EQ(s.at(fin, "elapsed (s)"), f(time, 2));
  EXPECT_EQ(s.at(fin, "sector (s)"), f(time - prev, 2));
  EXPECT_EQ(s.at(fin, "speed (km/h)"), f(r["line"].back()["v_mps"].get<double>() * 3.6, 1));
  EXPECT_EQ(s.at(fin, "Δ (s)"), sf(time - ne_time, 2));

  const json& c = r["course"];
  EXPECT_EQ(fact(tables, "slope"), f(c["slope_deg"].get<double>(), 2) + "°");
  EXPECT_EQ(fact(tables, "gates"), std::to_string(c["gates"].size()));
  EXPECT_EQ(fact(tables, "friction μ"), f(c["mu"].get<double>(), 4));
  EXPECT_EQ(fact(tables, "drag k"), f(c["k"].get<double>(), 5) + " 1/m");
  EXPECT_EQ(fact(tables, "gravity g"), f(c["g"].get<double>(), 3) + " m/s²");
  EXPECT_EQ(fact(tables, "speed carry c"), f(c["carry"].get<double>(), 3));
  // The turn model the solve used, with its own parameters: eq. 29's only for the penalty model.
  const std::string turn = c["turn_model"].get<std::string>();
  if (turn == "penalty") {
    EXPECT_EQ(fact(tables, "turn model"), "penalty (paper eq. 29): upper " +
                                              f(c["penalty_upper"].get<double>(), 3) + ", lower " +
                                              f(c["penalty_lower"].get<double>(), 3) + ", power " +
                                              f(c["penalty_power"].get<double>(), 2));
  } else if (turn == "carve") {
    EXPECT_EQ(fact(tables, "turn model"),
              "carve: ski radius " + f(c["min_radius_m"].get<double>(), 1) + " m, lateral limit " +
                  f(c["max_lateral_g"].get<double>(), 2) + " g, skid μ " +
                  f(c["skid_mu"].get<double>(), 3));
  } else {
    ADD_FAILURE() << "no expectation for turn model " << turn;
  }
  EXPECT_EQ(fact(tables, "start"), "(" + f(c["start_x"].get<double>(), 1) + ", " +
                                       f(c["start_y"].get<double>(), 1) + ") m");
  EXPECT_EQ(fact(tables, "finish"), "y " + f(c["finish_y"].get<double>(), 1) + " m, x [" +
                                        f(c["finish_x_min"].get<double>(), 1) + ", " +
                                        f(c["finish_x_max"].get<double>(), 1) + "] m");
  long long nodes = 0;
  for (const auto& row : r["mesh"]["row_list"]) nodes += row["nodes"].get<long long>();
  EXPECT_EQ(fact(tables, "mesh nodes"), std::to_string(nodes));
  EXPECT_EQ(fact(tables, "segment simulations"), std::to_string(r["simulations"].get<long long>()));
  EXPECT_EQ(fact(tables, "mesh"), std::to_string(r["mesh"]["columns"].get<int>()) + " columns, " +
                                      std::to_string(r["mesh"]["rows"].get<int>()) + " rows, " +
                                      std::to_string(r["mesh"]["rows_between"].get<int>()) +
                                      " between key rows");
  const auto conv = tables_headed(tables, "columns", "simulations");
  if (r.contains("convergence") && !r["convergence"].empty()) {
    ASSERT_EQ(conv.size(), 1u);
    ASSERT_EQ(conv[0].rows.size(), r["convergence"].size());
    for (std::size_t k = 0; k < conv[0].rows.size(); ++k) {
      const json& p = r["convergence"][k];
      EXPECT_EQ(conv[0].at(k, "columns"), std::to_string(p["columns"].get<int>()));
      EXPECT_EQ(conv[0].at(k, "time (s)"), f(p["time_s"].get<double>(), 3));
      EXPECT_EQ(conv[0].at(k, "simulations"), std::to_string(p["simulations"].get<long long>()));
    }
  }
  // The PDF carries the split times and the total.
  EXPECT_NE(pdf.find(f(time, 2)), std::string::npos) << "PDF";
  for (const auto& sp : splits)
    EXPECT_NE(pdf.find(f(sp["t_s"].get<double>(), 2)), std::string::npos) << "PDF";
}

TEST(ReportValues, SkiResultEveryCellIsTheResultsValue) {
  fs::create_directories(kOut);
  const fs::path result = kOut / "ski.json";
  const auto s =
      run(q(kBin) + " ski embedded:gs-unsymmetric.json --convergence 12,24 -o " + q(result));
  ASSERT_EQ(s.rc, 0) << s.out;
  const json r = json::parse(read(result));
  const fs::path dir = report_of("ski", q(result));
  const std::string html = read(dir / "report.html");
  expect_ski_values(r, tables_of(html), html, pdf_text(dir / "report.pdf"));
}

TEST(ReportValues, PenaltySolveShowsEq29AndARadiusSolveDoesNot) {
  fs::create_directories(kOut);
  const fs::path result = kOut / "ski-penalty.json";
  const auto s = run(q(kBin) + " ski embedded:gs-unsymmetric.json --turn-model penalty " +
                     "--columns 12 --rows-between 1 -o " + q(result));
  ASSERT_EQ(s.rc, 0) << s.out;
  const json r = json::parse(read(result));
  ASSERT_EQ(r["course"]["turn_model"], "penalty");
  const fs::path dir = report_of("ski-penalty", q(result));
  const std::string html = read(dir / "report.html");
  expect_ski_values(r, tables_of(html), html, pdf_text(dir / "report.pdf"));

  const fs::path radius = kOut / "ski-radius.json";
  const auto sr = run(q(kBin) + " ski embedded:gs-unsymmetric.json --turn-model radius " +
                      "--min-radius 12 --columns 12 --rows-between 1 -o " + q(radius));
  ASSERT_EQ(sr.rc, 0) << sr.out;
  const json rr = json::parse(read(radius));
  const json& c = rr["course"];
  ASSERT_EQ(c["turn_model"], "radius");
  const auto tables = tables_of(read(report_of("ski-radius", q(radius)) / "report.html"));
  const double lateral = c["max_lateral_g"].get<double>(), skid = c["skid_lateral_g"].get<double>();
  EXPECT_EQ(fact(tables, "turn model"),
            "radius: minimum radius " + f(c["min_radius_m"].get<double>(), 1) +
                " m, lateral limit " + (lateral > 0 ? f(lateral, 2) + " g" : "none") +
                ", a tighter turn " +
                (skid > 0 ? "skids at " + f(skid, 2) + " g" : std::string("stops the skier")));
  EXPECT_EQ(f(c["min_radius_m"].get<double>(), 1), "12.0");
}

TEST(ReportValues, SkiResultWithRunsEveryCellIsTheResultsValue) {
  fs::create_directories(kOut);
  const fs::path result = kOut / "ski-runs.json";
  const auto s = run(q(kBin) + " ski embedded:gs-unsymmetric-realistic.json --run " +
                     q(kExamples / "gs-unsymmetric-realistic-run-ada.gpx") + " --run " +
                     q(kExamples / "gs-unsymmetric-realistic-run-ben.gpx") + " --run " +
                     q(kExamples / "gs-unsymmetric-realistic-run-cleo.csv") +
                     " --athlete Ada --athlete Ben --athlete Cleo -o " + q(result));
  ASSERT_EQ(s.rc, 0) << s.out;
  const json r = json::parse(read(result));
  ASSERT_EQ(r["runs"].size(), 3u);
  const fs::path dir = report_of("ski-runs", q(result));
  const std::string html = read(dir / "report.html");
  const auto tables = tables_of(html);
  const std::string pdf = pdf_text(dir / "report.pdf");
  expect_ski_values(r, tables, html, pdf);

  // The ranking, in rank order.
  std::vector<json> ranked(r["runs"].begin(), r["runs"].end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const json& a, const json& b) {
    return a["rank"].get<int>() < b["rank"].get<int>();
  });
  const auto ranking = tables_headed(tables, "rank", "lost to the skiing (s)");
  ASSERT_EQ(ranking.size(), 1u);
  const Table& rk = ranking[0];
  ASSERT_EQ(rk.rows.size(), ranked.size());
  auto has = [](const json& j, const char* key) { return j.contains(key) && !j[key].is_null(); };
  // A figure with its standard error: "v ± s"; a loss within two of them "..., within noise".
  auto pm = [&](const std::string& v, const json& j, const char* sigma) {
    return has(j, sigma) ? v + " ± " + f(j[sigma].get<double>(), 2) : v;
  };
  auto opt_signed = [&](const json& j, const char* key, const char* sigma) -> std::string {
    if (!has(j, key)) return "—";
    const double v = j[key].get<double>();
    const bool noise = has(j, sigma) && std::abs(v) <= 2 * j[sigma].get<double>();
    return pm(sf(v, 2), j, sigma) + (noise ? ", within noise" : "");
  };
  const auto gates =
      tables_headed(tables, "gate", "from the pole (m; + clear on the passing side)");
  const auto sectors = tables_headed(tables, "sector", "path / optimal (m)");
  ASSERT_EQ(gates.size(), ranked.size());
  ASSERT_EQ(sectors.size(), ranked.size());
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    const json& run = ranked[k];
    SCOPED_TRACE("run " + std::to_string(k));
    const double t = run["time_s"].get<double>();
    EXPECT_EQ(rk.at(k, "rank"), std::to_string(run["rank"].get<int>()));
    EXPECT_EQ(rk.at(k, "time (s)"), pm(f(t, 2), run, "time_sigma_s"));
    EXPECT_EQ(rk.at(k, "behind optimal (s)"), sf(t - run["optimal_time_s"].get<double>(), 2));
    EXPECT_EQ(rk.at(k, "model time of its line (s)"),
              run["model_time_s"].is_null() ? "—" : f(run["model_time_s"].get<double>(), 2));
    EXPECT_EQ(rk.at(k, "lost to the line (s)"), opt_signed(run, "line_s", "line_sigma_s"));
    EXPECT_EQ(rk.at(k, "lost to the skiing (s)"),
              opt_signed(run, "execution_s", "execution_sigma_s"));
    EXPECT_EQ(rk.at(k, "path (m)"), f(run["path_length_m"].get<double>(), 1));
    EXPECT_EQ(rk.at(k, "fixes").substr(0, rk.at(k, "fixes").find(" at ")),
              std::to_string(run["fixes"].get<int>()));
    std::string missed;
    for (const auto& g : run["missed_gates"])
      missed += (missed.empty() ? "G" : ", G") + std::to_string(g.get<int>());
    EXPECT_EQ(rk.at(k, "missed gates"), missed.empty() ? "none" : missed);
    // Its gates and sectors.
    const Table& gt = gates[k];
    ASSERT_EQ(gt.rows.size(), run["gates"].size());
    for (std::size_t i = 0; i < gt.rows.size(); ++i) {
      const json& g = run["gates"][i];
      SCOPED_TRACE("gate row " + std::to_string(i));
      const std::string status = g["status"].get<std::string>();
      EXPECT_EQ(gt.at(i, "gate"), "G" + std::to_string(g["gate"].get<int>()) +
                                      (status == "passed" ? "" : " " + status));
      EXPECT_EQ(gt.at(i, "time (s)"), f(g["t_s"].get<double>(), 2));
      EXPECT_EQ(gt.at(i, "optimal (s)"), f(g["optimal_t_s"].get<double>(), 2));
      EXPECT_EQ(gt.at(i, "behind (s)"), sf(g["delta_s"].get<double>(), 2));
      const double sigma = g["pole_distance_sigma_m"].get<double>();
      EXPECT_EQ(gt.at(i, "from the pole (m; + clear on the passing side)"),
                f(g["pole_distance_m"].get<double>(), 2) + (sigma > 0 ? " ± " + f(sigma, 2) : ""));
      EXPECT_EQ(gt.at(i, "speed (km/h)"), f(g["speed_mps"].get<double>() * 3.6, 1));
      EXPECT_EQ(gt.at(i, "radius at apex (m)"),
                g.contains("apex_radius_m") && !g["apex_radius_m"].is_null()
                    ? f(g["apex_radius_m"].get<double>(), 1)
                    : "—");
      EXPECT_NE(pdf.find(f(g["t_s"].get<double>(), 2)), std::string::npos) << "PDF";
    }
    const Table& st = sectors[k];
    ASSERT_EQ(st.rows.size(), run["sectors"].size());
    for (std::size_t i = 0; i < st.rows.size(); ++i) {
      const json& sc = run["sectors"][i];
      SCOPED_TRACE("sector row " + std::to_string(i));
      EXPECT_EQ(st.at(i, "time (s)"), pm(f(sc["t_s"].get<double>(), 2), sc, "t_sigma_s"));
      EXPECT_EQ(st.at(i, "optimal (s)"), f(sc["optimal_t_s"].get<double>(), 2));
      EXPECT_EQ(st.at(i, "lost to the line (s)"), opt_signed(sc, "line_s", "line_sigma_s"));
      EXPECT_EQ(st.at(i, "lost to the skiing (s)"),
                opt_signed(sc, "execution_s", "execution_sigma_s"));
      EXPECT_EQ(st.at(i, "path / optimal (m)"),
                f(sc["path_length_m"].get<double>(), 1) + " / " +
                    f(sc["optimal_path_length_m"].get<double>(), 1));
    }
  }
  ASSERT_TRUE(r.contains("ideal_run") && !r["ideal_run"].is_null());
  EXPECT_NE(
      html.find("Ideal run from the best sectors: <strong>" +
                pm(f(r["ideal_run"]["time_s"].get<double>(), 2), r["ideal_run"], "time_sigma_s") +
                " s"),
      std::string::npos);
}

/** A claim file (the best solution's points by time and its score) from a score JSON. */
json claim_of(const json& best) {
  json c = {{"type", best["type"]}, {"score", best["score"]}};
  for (const char* key : {"turnpoints", "closing", "endpoints"}) {
    if (!best.contains(key) || best[key].empty()) continue;
    for (const auto& p : best[key])
      c[key].push_back({{"lat", p["lat"]}, {"lon", p["lon"]}, {"time_utc", p["time_utc"]}});
  }
  return c;
}

TEST(ReportValues, FlightWithADeductedGapAndAClaimEveryCellIsTheScoresValue) {
  fs::create_directories(kOut);
  const std::string igc = q(kExamples / "sim-out-and-return-seed11.igc") + " --rules xcontest";
  const fs::path first = kOut / "xc-first.json";
  ASSERT_EQ(run(q(kBin) + " xc " + igc + " -o " + q(first)).rc, 0);
  const json best = json::parse(read(first))["best"];
  ASSERT_GT(best["deducted_km"].get<double>(), 0) << "the flight must deduct a closing gap";
  ASSERT_GT(best["closing_limit_km"].get<double>(), best["closing_km"].get<double>());
  const fs::path claim = kOut / "claim.json";
  optiline::core::write_file_atomic(claim, claim_of(best).dump(1));
  const fs::path result = kOut / "xc.json";
  const auto s =
      run(q(kBin) + " xc " + igc + " --claim " + q(claim) + " --summary -o " + q(result));
  ASSERT_EQ(s.rc, 0) << s.out;
  const json r = json::parse(read(result));
  ASSERT_TRUE(r.contains("claim"));
  const json& b = r["best"];
  const fs::path dir = report_of("xc", q(result));
  const std::string html = read(dir / "report.html");
  const auto tables = tables_of(html);
  const std::string pdf = pdf_text(dir / "report.pdf");

  // Flight types: distance, multiplier, score, closing gap / limit, upper bound.
  const auto types = tables_headed(tables, "type", "closing / limit (km)");
  ASSERT_EQ(types.size(), 1u);
  const Table& ty = types[0];
  ASSERT_EQ(ty.rows.size(), r["solutions"].size());
  bool gap_row = false;
  for (std::size_t k = 0; k < ty.rows.size(); ++k) {
    const json& sol = r["solutions"][k];
    SCOPED_TRACE(sol["type"].get<std::string>());
    const bool found = sol["found"].get<bool>();
    EXPECT_EQ(ty.at(k, "found"), found ? "yes" : "no");
    EXPECT_EQ(ty.at(k, "distance (km)"), found ? f(sol["distance_km"].get<double>(), 2) : "—");
    EXPECT_EQ(ty.at(k, "multiplier"), f(sol["multiplier"].get<double>(), 2));
    EXPECT_EQ(ty.at(k, "score"), found ? f(sol["score"].get<double>(), 2) : "—");
    const double gap = sol["closing_km"].get<double>(),
                 limit = sol["closing_limit_km"].get<double>();
    EXPECT_EQ(ty.at(k, "closing / limit (km)"),
              gap > 0 || limit > 0 ? f(gap, 2) + " / " + f(limit, 2) : "—");
    gap_row |= found && gap > 0 && limit > gap;
    EXPECT_EQ(ty.at(k, "upper bound"), f(sol["upper_bound"].get<double>(), 2));
  }
  EXPECT_TRUE(gap_row) << "a row must show a gap below its limit";
  // The lead: best formula with the gap of the allowed limit.
  EXPECT_NE(html.find("(closing gap " + f(b["closing_km"].get<double>(), 2) + " km of " +
                      f(b["closing_limit_km"].get<double>(), 2) + " km allowed)"),
            std::string::npos);
  const std::string formula = "(" + f(b["perimeter_km"].get<double>(), 2) + " km - " +
                              f(b["deducted_km"].get<double>(), 2) + " km) x " +
                              f(b["multiplier"].get<double>(), 2) + " = " +
                              f(b["score"].get<double>(), 2);
  EXPECT_NE(html.find(formula), std::string::npos) << formula;

  // Legs: length, share (rounded once from the exact share of the scored legs, beside the
  // rule's threshold), the times at its ends, its duration and speed, recomputed from the JSON.
  const auto legs = tables_headed(tables, "leg", "speed (km/h)");
  ASSERT_EQ(legs.size(), 1u);
  ASSERT_EQ(legs[0].rows.size(), b["legs"].size());
  double sum_km = 0;
  for (const auto& leg : b["legs"]) sum_km += leg["km"].get<double>();
  double min_share = 0;
  for (const auto& rule : r["rules"]["types"]) {
    if (rule["type"] == b["type"]) min_share = 100 * rule["min_leg_fraction"].get<double>();
  }
  // Flight order: TP1, TP2, ...; the last leg, back to TP1, is flown to the closing end and from
  // the closing start (closed types).
  const std::vector<json> ends(b["turnpoints"].begin(), b["turnpoints"].end());
  const auto seconds = [](const json& p) {
    const std::string t = p["time_utc"].get<std::string>();
    const std::string c = t.substr(t.find('T') + 1);
    return std::stoi(c.substr(0, 2)) * 3600 + std::stoi(c.substr(3, 2)) * 60 +
           std::stoi(c.substr(6, 2));
  };
  for (std::size_t k = 0; k < legs[0].rows.size(); ++k) {
    const double km = b["legs"][k]["km"].get<double>();
    EXPECT_EQ(legs[0].at(k, "length (km)"), f(km, 2));
    const double share = 100 * km / sum_km;
    EXPECT_EQ(
        legs[0].at(k, "share"),
        f(share, 2) + "%" +
            (min_share > 0 ? (share >= min_share ? " >= " : " < ") + f(min_share, 0) + "%" : ""));
    const bool back = k + 1 == ends.size();
    const int dt = back ? seconds(b["closing"].back()) - seconds(ends[k]) + seconds(ends[0]) -
                              seconds(b["closing"].front())
                        : seconds(ends[k + 1]) - seconds(ends[k]);
    ASSERT_GT(dt, 0);
    char hms[32];
    std::snprintf(hms, sizeof hms, "%d:%02d:%02d", dt / 3600, dt / 60 % 60, dt % 60);
    EXPECT_EQ(legs[0].at(k, "time"), hms);
    EXPECT_EQ(legs[0].at(k, "speed (km/h)"), f(km / (dt / 3600.0), 1));
    const std::string to = back ? std::string("T") : ends[k + 1]["time_utc"].get<std::string>();
    EXPECT_EQ(legs[0].at(k, "to"),
              back ? std::string("TP1 (via the closing points)")
                   : "TP" + std::to_string(k + 2) + " " + to.substr(to.find('T') + 1, 8));
  }
  const int route_s = seconds(b["closing"].back()) - seconds(b["closing"].front());
  EXPECT_NE(html.find("Route speed: " + f(b["distance_km"].get<double>() / (route_s / 3600.0), 1) +
                      " km/h average"),
            std::string::npos);
  // Flight facts: the maximum climb, and no glider line when the file names none.
  EXPECT_EQ(fact(tables, "maximum climb"),
            f(r["stats"]["max_climb_mps"].get<double>(), 1) + " m/s (over 20 s)");
  EXPECT_GT(r["stats"]["max_climb_mps"].get<double>(), 0.5);
  EXPECT_LT(r["stats"]["max_climb_mps"].get<double>(), 10);
  // Turnpoints: altitude, fix and IGC line, in flight order.
  const auto points = tables_headed(tables, "point", "IGC line");
  ASSERT_EQ(points.size(), 1u);
  std::vector<json> pts;
  for (const auto& p : b["closing"]) pts.push_back(p);
  pts.insert(pts.begin() + 1, b["turnpoints"].begin(), b["turnpoints"].end());
  ASSERT_EQ(points[0].rows.size(), pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_EQ(points[0].at(k, "alt (m)"), f(pts[k]["alt_m"].get<double>(), 0));
    EXPECT_EQ(points[0].at(k, "fix"), std::to_string(pts[k]["fix"].get<long long>()));
    EXPECT_EQ(points[0].at(k, "IGC line"), std::to_string(pts[k]["igc_line"].get<long long>()));
  }
  // The claim's box: claimed, computed, optimum.
  const json& c = r["claim"];
  const std::string claimed = "claimed " + f(c["claimed_score"].get<double>(), 2) +
                              " points, computed " + f(c["computed_score"].get<double>(), 2) +
                              " under the rules from the matched fixes; optimum " +
                              f(c["optimum_score"].get<double>(), 2);
  EXPECT_NE(text_of(html).find(claimed), std::string::npos) << claimed;
  EXPECT_TRUE(c["valid"].get<bool>());

  // The terminal summary: the best's formula, the status, the claim's figures, the fixes.
  EXPECT_NE(s.out.find("score    " + formula + " points"), std::string::npos) << s.out;
  EXPECT_NE(
      s.out.find("claim    VALID: " + c["type"].get<std::string>() + ", claimed " +
                 f(c["claimed_score"].get<double>(), 2) + ", computed from the matched fixes " +
                 f(c["computed_score"].get<double>(), 2)),
      std::string::npos)
      << s.out;
  EXPECT_NE(s.out.find(std::to_string(r["stats"]["fixes"].get<long long>()) + " fixes"),
            std::string::npos)
      << s.out;
  // ... and the duration, maximum altitude and climb, and the first leg with its time and speed.
  char dur[32];
  const auto flown = std::llround(r["stats"]["duration_s"].get<double>());
  std::snprintf(dur, sizeof dur, "%lld:%02lld:%02lld", flown / 3600, flown / 60 % 60, flown % 60);
  EXPECT_NE(s.out.find("duration " + std::string(dur) + ", maximum altitude " +
                       f(r["stats"]["max_alt_m"].get<double>(), 0) + " m, maximum climb " +
                       f(r["stats"]["max_climb_mps"].get<double>(), 1) + " m/s"),
            std::string::npos)
      << s.out;
  EXPECT_NE(s.out.find("legs     1. TP1 "), std::string::npos) << s.out;
  EXPECT_NE(s.out.find(f(b["legs"][0]["km"].get<double>(), 2) + " km in "), std::string::npos)
      << s.out;
  // The PDF carries the best's figures, its legs and the closing gap of its limit.
  EXPECT_NE(pdf.find(formula), std::string::npos) << "PDF";
  for (const auto& leg : b["legs"])
    EXPECT_NE(pdf.find(f(leg["km"].get<double>(), 2)), std::string::npos) << "PDF";
  EXPECT_NE(pdf.find(f(b["closing_km"].get<double>(), 2) + " / " +
                     f(b["closing_limit_km"].get<double>(), 2)),
            std::string::npos)
      << "PDF";
}

}  // namespace
