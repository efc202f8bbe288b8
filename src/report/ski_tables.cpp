// Gate splits of a ski result for the HTML section and the PDF (ski_tables.hpp).
#include "report/ski_tables.hpp"

#include <cmath>
#include <optional>

#include "core/text.hpp"
#include "model/json.hpp"
#include "render/ski_plates.hpp"

namespace optiline::report {
namespace {}  // namespace

TextTable ski_splits_table(const model::SkiResult& r) {
  TextTable t{{"gate", "pass", "pole (x, y) m", "elapsed (s)", "sector (s)", "speed (km/h)",
               "ideal line (s)", "Δ (s)"},
              {false, false, false, true, true, true, true, true},
              {}};
  const auto& c = r.course;
  double prev_t = 0;
  for (const auto& sp : r.splits) {
    std::string pass, pole;
    std::optional<double> ne_t;
    if (sp.gate >= 0 && sp.gate < static_cast<int>(c.gates.size())) {
      const auto& g = c.gates[static_cast<std::size_t>(sp.gate)];
      pass = model::json_name(g.pass);
      pole = "(" + num(g.x, 1) + ", " + num(g.y, 1) + ")";
      if (const auto* best = render::node_at_y(r.no_elimination.line, g.y)) ne_t = best->t_s;
    }
    t.rows.push_back({"G" + std::to_string(sp.gate + 1), pass, pole, num(sp.t_s, 2),
                      num(sp.t_s - prev_t, 2), num(sp.v_mps * 3.6, 1), ne_t ? num(*ne_t, 2) : "—",
                      ne_t ? signed_num(sp.t_s - *ne_t, 2) : "—"});
    prev_t = sp.t_s;
  }
  if (r.time_s) {
    t.rows.push_back(
        {"finish", "", "", num(*r.time_s, 2), num(*r.time_s - prev_t, 2),
         r.line.empty() ? "—" : num(r.line.back().v_mps * 3.6, 1), "",
         r.no_elimination.time_s ? signed_num(*r.time_s - *r.no_elimination.time_s, 2) : "—"});
  }
  return t;
}

}  // namespace optiline::report
