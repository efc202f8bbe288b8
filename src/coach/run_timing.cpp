// Timing tables (run_timing.hpp). The CSV itself is split by libcsv in the CLI (batch
// parse_csv); this checks and converts its cells.
#include "coach/run_timing.hpp"

#include <charconv>
#include <cmath>

#include "coach/run_track.hpp"
#include "core/errors.hpp"

namespace optiline::coach {
namespace {

/** A time cell: a dateTime, else a finite number of seconds. */
std::optional<double> parse_cell(const std::string& s) {
  if (const auto t = parse_datetime_s(s)) return t;
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

/** Column of each field: run, start, finish, then the split columns' gates (0: none). */
struct Columns {
  int run = -1, start = -1, finish = -1;
  std::vector<std::size_t> split_gate;  ///< per column, the gate of a split_N_utc (0: other)
};

Columns columns(const std::vector<std::string>& header, const std::string& source,
                std::size_t gates) {
  const std::string where = core::where(source, 1);
  Columns c;
  c.split_gate.assign(header.size(), 0);
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& h = header[i];
    const int col = static_cast<int>(i);
    if (h == "run") {
      c.run = col;
    } else if (h == "start_utc") {
      c.start = col;
    } else if (h == "finish_utc") {
      c.finish = col;
    } else if (h.size() > 10 && h.rfind("split_", 0) == 0 && h.ends_with("_utc")) {
      std::size_t n = 0;
      const std::string num = h.substr(6, h.size() - 10);
      const auto [p, ec] = std::from_chars(num.data(), num.data() + num.size(), n);
      if (ec != std::errc() || p != num.data() + num.size() || n < 1 || n > gates) {
        throw core::InputError(
            where, "column \"" + h + "\": the course has gates 1 to " + std::to_string(gates));
      }
      c.split_gate[i] = n;
    } else {
      throw core::InputError(where, "unknown column \"" + h +
                                        "\": expected run, start_utc, finish_utc and "
                                        "split_N_utc (gate N)");
    }
  }
  if (c.run < 0 || c.start < 0 || c.finish < 0) {
    throw core::InputError(where, "expected the header run,start_utc,finish_utc[,split_N_utc...]");
  }
  return c;
}

}  // namespace

std::vector<TimingRow> parse_timing(const std::vector<std::vector<std::string>>& rows,
                                    const std::string& source, std::size_t gates) {
  if (rows.empty()) {
    throw core::InputError(source,
                           "empty timing file: expected the header "
                           "run,start_utc,finish_utc[,split_N_utc...]");
  }
  const Columns c = columns(rows[0], source, gates);
  std::vector<TimingRow> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const std::string where = core::where(source, r + 1);
    if (row.size() != rows[0].size()) {
      throw core::InputError(where, std::to_string(row.size()) + " fields, the header has " +
                                        std::to_string(rows[0].size()));
    }
    TimingRow t;
    t.run = row[static_cast<std::size_t>(c.run)];
    t.anchors.where = where;
    t.anchors.split_s.assign(gates, std::nullopt);
    if (t.run.empty()) throw core::InputError(where, "empty run name");
    for (const auto& prev : out)
      if (prev.run == t.run) throw core::InputError(where, "run \"" + t.run + "\" given twice");
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (static_cast<int>(i) == c.run || (row[i].empty() && c.split_gate[i] > 0)) continue;
      const auto v = parse_cell(row[i]);
      if (!v) {
        throw core::InputError(where, "column \"" + rows[0][i] + "\": expected a UTC time " +
                                          "YYYY-MM-DDThh:mm:ss[.f]Z or seconds, got \"" +
                                          row[i].substr(0, 40) + "\"");
      }
      if (static_cast<int>(i) == c.start)
        t.anchors.start_s = *v;
      else if (static_cast<int>(i) == c.finish)
        t.anchors.finish_s = *v;
      else
        t.anchors.split_s[c.split_gate[i] - 1] = *v;
    }
    if (!(t.anchors.finish_s > t.anchors.start_s))
      throw core::InputError(where, "the finish time is not after the start time");
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace optiline::coach
