#include "report/pdf_report.hpp"

#include <cairo-pdf.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <ctime>

#include "core/errors.hpp"
#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/draw.hpp"
#include "render/ski_plates.hpp"
#include "report/html_report.hpp"

namespace optiline::report {
namespace {

using core::format_fixed;
using render::draw_text;
using render::fit_text;
using render::HAlign;
using render::TextStyle;
namespace palette = render::palette;

/** A4 landscape, PDF points. */
constexpr double kPageW = 842, kPageH = 595, kMargin = 36;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/** Writes lines and tables down the page, starting a new page when one is full. */
class PageWriter {
 public:
  explicit PageWriter(cairo_t* cr) : cr_(cr) {}
  /** Room for `h` more points on this page, else a new page. */
  void need(double h) {
    if (y_ + h > kPageH - kMargin) {
      cairo_show_page(cr_);
      y_ = kMargin + 14;
    }
  }
  void line(const std::string& text, const TextStyle& style, double gap_after = 4) {
    need(style.size_px + gap_after);
    y_ += style.size_px;
    draw_text(cr_, kMargin, y_, fit_text(cr_, text, style, kPageW - 2 * kMargin), style);
    y_ += gap_after;
  }
  void space(double h) { y_ += h; }
  /** A table: header row, rows, column widths from the widest cell; numbers right-aligned. */
  void table(const std::vector<std::string>& head,
             const std::vector<std::vector<std::string>>& rows, const std::vector<bool>& numeric) {
    const TextStyle hs{9, true, palette::kMuted}, cs{9, false, palette::kInk};
    std::vector<double> w(head.size());
    for (std::size_t c = 0; c < head.size(); ++c) {
      w[c] = render::text_width(cr_, head[c], hs);
      for (const auto& r : rows) w[c] = std::max(w[c], render::text_width(cr_, r[c], cs));
    }
    auto row_out = [&](const std::vector<std::string>& cells, const TextStyle& st) {
      need(14);
      y_ += 12;
      double x = kMargin;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (numeric[c])
          draw_text(cr_, x + w[c], y_, cells[c], st, HAlign::kRight);
        else
          draw_text(cr_, x, y_, cells[c], st);
        x += w[c] + 14;
      }
    };
    row_out(head, hs);
    render::set_color(cr_, palette::kGrid);
    cairo_set_line_width(cr_, 0.8);
    cairo_move_to(cr_, kMargin, y_ + 3);
    double total = 0;
    for (double c : w) total += c + 14;
    cairo_line_to(cr_, kMargin + total - 14, y_ + 3);
    cairo_stroke(cr_);
    y_ += 2;
    for (const auto& r : rows) row_out(r, cs);
    y_ += 8;
  }

 private:
  cairo_t* cr_;
  double y_ = kMargin + 14;
};

void ski_summary(PageWriter& w, const model::SkiResult& r) {
  const TextStyle body{10.5, false, palette::kInk};
  const std::string ideal = r.no_elimination.time_s
                                ? format_fixed(*r.no_elimination.time_s, 2) + " s"
                                : std::string("n/a");
  if (r.time_s) {
    w.line("Fastest feasible line " + format_fixed(*r.time_s, 2) +
               " s; ideal line ignoring turn losses (a lower bound, not skiable) " + ideal + ".",
           body);
  } else {
    w.line("No feasible line: on every line of this " + std::to_string(r.mesh.columns) +
               "-column mesh the skier's speed falls to zero before the finish line at y " +
               format_fixed(r.course.finish_y, 1) +
               " m. Ideal line ignoring turn losses: " + ideal + ".",
           body);
  }
  w.line("Mesh " + std::to_string(r.mesh.columns) + " columns × " + std::to_string(r.mesh.rows) +
             " rows; backend " + r.backend.used + "; slope " + format_fixed(r.course.slope_deg, 1) +
             "°, μ " + format_fixed(r.course.mu, 3) + ".",
         body, 8);
  if (r.splits.empty()) return;
  std::vector<std::vector<std::string>> rows;
  for (const auto& sp : r.splits) {
    std::string pass, delta = "—";
    if (sp.gate >= 0 && sp.gate < static_cast<int>(r.course.gates.size())) {
      const auto& g = r.course.gates[static_cast<std::size_t>(sp.gate)];
      pass = model::json_name(g.pass);
      if (const auto* n = render::node_at_y(r.no_elimination.line, g.y)) {
        delta = (sp.t_s >= n->t_s ? "+" : "") + format_fixed(sp.t_s - n->t_s, 2);
      }
    }
    rows.push_back({"G" + std::to_string(sp.gate + 1), pass, format_fixed(sp.t_s, 2),
                    format_fixed(sp.v_mps * 3.6, 1), delta});
  }
  if (r.time_s) {
    rows.push_back({"finish", "", format_fixed(*r.time_s, 2),
                    r.line.empty() ? "" : format_fixed(r.line.back().v_mps * 3.6, 1),
                    r.no_elimination.time_s
                        ? "+" + format_fixed(*r.time_s - *r.no_elimination.time_s, 2)
                        : "—"});
  }
  w.table({"gate", "pass", "elapsed (s)", "speed (km/h)", "Δ ideal line (s)"}, rows,
          {false, false, true, true, true});
}

void xc_summary(PageWriter& w, const model::XcScore& s) {
  const TextStyle body{10.5, false, palette::kInk};
  const auto& b = s.best;
  w.line(b.found ? "Best: " + (b.name.empty() ? b.type : b.name) + ", " +
                       format_fixed(b.distance_km, 2) + " km × " + format_fixed(b.multiplier, 2) +
                       " = " + format_fixed(b.score, 2) + " points."
                 : std::string("No valid solution of any flight type."),
         body);
  w.line("Search status " + model::json_name(s.status) + ", upper bound " +
             format_fixed(s.upper_bound, 2) + " points; rules " + s.rules.name + " " +
             s.rules.version + " (" + s.rules.earth_model + "); glider " +
             (s.glider.empty() ? "—" : s.glider) + ".",
         body, 8);
  std::vector<std::vector<std::string>> rows;
  for (const auto& sol : s.solutions) {
    rows.push_back({sol.name.empty() ? sol.type : sol.name, sol.found ? "yes" : "no",
                    sol.found ? format_fixed(sol.distance_km, 2) : "—",
                    format_fixed(sol.multiplier, 2), sol.found ? format_fixed(sol.score, 2) : "—",
                    model::json_name(sol.status)});
  }
  w.table({"flight type", "found", "distance (km)", "multiplier", "score", "status"}, rows,
          {false, false, true, true, true, false});
  rows.clear();
  auto point = [&](const std::string& label, const model::XcPoint& p) {
    rows.push_back({label, format_fixed(p.lat, 5) + ", " + format_fixed(p.lon, 5),
                    format_fixed(p.alt_m, 0), render::time_of_day(p.time_utc)});
  };
  for (std::size_t i = 0; i < b.turnpoints.size(); ++i) {
    point("TP" + std::to_string(i + 1), b.turnpoints[i]);
  }
  if (!rows.empty()) {
    w.table({"point", "lat, lon (°)", "alt (m)", "UTC"}, rows, {false, false, true, false});
  }
}

void plate_page(cairo_t* cr, const render::Plate& p, std::size_t number) {
  draw_text(cr, kMargin, kMargin + 10, "Plate " + std::to_string(number) + ": " + p.title,
            {12, true, palette::kInk});
  const TextStyle ds{9, false, palette::kMuted};
  draw_text(cr, kMargin, kMargin + 25, fit_text(cr, p.description, ds, kPageW - 2 * kMargin), ds);
  const double box_y = kMargin + 34, box_w = kPageW - 2 * kMargin, box_h = kPageH - kMargin - box_y;
  const double k = std::min(box_w / p.width_px, box_h / p.height_px);
  render::SavedState saved(cr);
  cairo_translate(cr, kMargin + (box_w - k * p.width_px) / 2, box_y);
  cairo_scale(cr, k, k);
  cairo_rectangle(cr, 0, 0, p.width_px, p.height_px);
  cairo_clip(cr);
  p.draw(cr);
}

}  // namespace

std::string pdf_date() {
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  std::time_t t = 0;
  if (env && *env) {
    const std::string s(env);
    if (s.find_first_not_of("0123456789") == std::string::npos && s.size() <= 15) {
      t = static_cast<std::time_t>(std::stoll(s));
    }
  }
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string render_pdf(const std::vector<ReportEntry>& entries, const std::vector<PdfPlate>& plates,
                       const std::string& title, const std::string& provenance,
                       const std::string& date_iso) {
  std::string out;
  {
    auto surface =
        render::own_surface(cairo_pdf_surface_create_for_stream(append, &out, kPageW, kPageH),
                            "cairo_pdf_surface_create_for_stream");
    // Fixed dates: otherwise Cairo writes the clock into /CreationDate.
    const std::string date = date_iso.empty() ? "1970-01-01T00:00:00" : date_iso;
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR,
                                   "optiline " OPTILINE_VERSION);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
    auto cr = render::own_context(cairo_create(surface.get()), "cairo_create (PDF)");
    PageWriter w(cr.get());
    w.line(title, {17, true, palette::kInk}, 6);
    w.line(std::to_string(entries.size()) + " result(s) · " + provenance,
           {9.5, false, palette::kMuted}, 14);
    for (const auto& e : entries) {
      w.need(80);
      const bool ski = std::holds_alternative<model::SkiResult>(e.result);
      w.line(entry_title(e), {13, true, ski ? palette::kReference : palette::kAccentText}, 2);
      w.line("from " + e.source, {9, false, palette::kMuted}, 6);
      if (const auto* r = std::get_if<model::SkiResult>(&e.result)) {
        ski_summary(w, *r);
      } else {
        xc_summary(w, std::get<model::XcScore>(e.result));
      }
      w.space(8);
    }
    cairo_show_page(cr.get());
    for (std::size_t i = 0; i < plates.size(); ++i) {
      plate_page(cr.get(), *plates[i].plate, i + 1);
      cairo_show_page(cr.get());
    }
    render::check_context(cr.get(), "drawing the PDF report");
    cr.reset();
    cairo_surface_finish(surface.get());
    render::check_cairo(cairo_surface_status(surface.get()), "finishing the PDF report");
  }
  return out;
}

}  // namespace optiline::report
