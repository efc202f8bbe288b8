#include "batch/ski_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "batch/batch_option.hpp"
#include "batch/worker_pool.hpp"
#include "core/errors.hpp"
#include "core/text.hpp"
#include "ski/course.hpp"

namespace optiline::batch {
namespace {

double number(const std::string& s, const std::string& where, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
    throw core::InputError(where,
                           "expected POINTER=FROM:TO:STEP with numbers (e.g. "
                           "gates/3/x=-2:2:0.5), got \"" +
                               text + "\"");
  }
  return v;
}

}  // namespace

SweepSpec parse_sweep(const std::string& text, const std::string& where) {
  const auto eq = text.rfind('=');
  const auto c1 = text.find(':', eq == std::string::npos ? 0 : eq);
  const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (eq == std::string::npos || eq == 0 || c1 == std::string::npos || c2 == std::string::npos) {
    throw core::InputError(
        where, "expected POINTER=FROM:TO:STEP (e.g. gates/3/x=-2:2:0.5), got \"" + text + "\"");
  }
  SweepSpec s;
  s.pointer = text.substr(0, eq);
  if (s.pointer[0] != '/') s.pointer.insert(s.pointer.begin(), '/');
  s.from = number(text.substr(eq + 1, c1 - eq - 1), where, text);
  s.to = number(text.substr(c1 + 1, c2 - c1 - 1), where, text);
  s.step = number(text.substr(c2 + 1), where, text);
  if (s.step == 0 || (s.to - s.from) / s.step < -1e-9) {
    throw core::InputError(
        where, "the step must be non-zero and lead from FROM to TO, got \"" + text + "\"");
  }
  if ((s.to - s.from) / s.step + 1 > static_cast<double>(kMaxSweepVariants)) {
    throw core::InputError(
        where, "more than " + std::to_string(kMaxSweepVariants) + " values in \"" + text + "\"");
  }
  return s;
}

std::vector<double> sweep_values(const SweepSpec& spec) {
  const auto n = static_cast<std::size_t>(std::floor((spec.to - spec.from) / spec.step + 1e-9)) + 1;
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = spec.from + static_cast<double>(k) * spec.step;
  return v;
}

model::SkiSweep run_sweep(const std::string& course_json, const std::string& source,
                          const std::vector<SweepSpec>& specs, const SolveCourse& solve, int jobs) {
  const ski::Course base = ski::parse_course(course_json, source);  // the unswept course is valid
  const nlohmann::json doc = nlohmann::json::parse(course_json);
  model::SkiSweep sweep;
  sweep.version = OPTILINE_VERSION;
  sweep.course = base.name;
  sweep.source = source;
  std::size_t total = 1;
  for (const SweepSpec& s : specs) {
    nlohmann::json::json_pointer ptr;
    try {
      ptr = nlohmann::json::json_pointer(s.pointer);
    } catch (const nlohmann::json::exception&) {
      throw core::InputError(core::where_json(source, s.pointer), "not a JSON pointer");
    }
    if (!doc.contains(ptr) || !doc.at(ptr).is_number()) {
      throw core::InputError(core::where_json(source, s.pointer),
                             "the sweep needs a number in the course here");
    }
    sweep.axes.push_back({s.pointer, sweep_values(s)});
    total *= sweep.axes.back().values.size();
    if (total > kMaxSweepVariants) {
      throw OptionError(BatchOption::kSweep,
                        "more than " + std::to_string(kMaxSweepVariants) + " variants in all");
    }
  }
  sweep.variants.resize(total);
  for (std::size_t i = 0; i < total; ++i) {
    std::size_t rest = i;
    auto& values = sweep.variants[i].values;
    values.resize(sweep.axes.size());
    for (std::size_t a = sweep.axes.size(); a-- > 0;) {
      const auto& axis = sweep.axes[a].values;
      values[a] = axis[rest % axis.size()];
      rest /= axis.size();
    }
  }
  auto work = [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    model::SkiSweepVariant v = sweep.variants[i];
    nlohmann::json variant = doc;
    std::string label;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      variant[nlohmann::json::json_pointer(sweep.axes[a].pointer)] = v.values[a];
      label += (a ? ", " : "") + sweep.axes[a].pointer + "=" + nlohmann::json(v.values[a]).dump();
    }
    try {
      const ski::Course course = ski::parse_course(variant.dump(), source + " [" + label + "]");
      const model::SkiResult r = solve(course);
      v.time_s = r.time_s;
      if (r.time_s) {
        double vmax = 0;
        for (const auto& n : r.line) vmax = std::max({vmax, n.v_mps, n.v_in_mps});
        v.max_speed_mps = vmax;
      }
    } catch (const core::InputError& e) {
      v.error = e.what();
    }
    v.compute_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return nlohmann::json(v).dump();
  };
  run_workers(total, jobs, work, [&](std::size_t i, const TaskOutcome& out) {
    if (out.ok) {
      sweep.variants[i] = nlohmann::json::parse(out.output).get<model::SkiSweepVariant>();
    } else {
      sweep.variants[i].error = out.output;
    }
  });
  return sweep;
}

std::string sweep_table(const model::SkiSweep& sweep) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head;
  for (const auto& a : sweep.axes) head.push_back(a.pointer);
  head.insert(head.end(), {"time (s)", "max speed (m/s)", "note"});
  cells.push_back(head);
  for (const auto& v : sweep.variants) {
    std::vector<std::string> row;
    for (double x : v.values) row.push_back(core::format_fixed(x, 3));
    row.push_back(v.time_s ? core::format_fixed(*v.time_s, 4) : "-");
    row.push_back(v.max_speed_mps ? core::format_fixed(*v.max_speed_mps, 3) : "-");
    row.push_back(!v.error.empty() ? v.error : v.time_s ? "" : "no feasible line");
    cells.push_back(row);
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& r : cells) {
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  std::string out;
  for (const auto& r : cells) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      const bool last = c + 1 == r.size();
      const std::string pad(width[c] - r[c].size(), ' ');
      line += last ? r[c] : pad + r[c] + "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

}  // namespace optiline::batch
