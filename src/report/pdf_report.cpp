#include "report/pdf_report.hpp"

#include <cairo-pdf.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <ctime>

#include "core/errors.hpp"
#include "model/xc_arithmetic.hpp"
#include "render/cairo/cairo_handles.hpp"
#include "render/cairo/draw.hpp"
#include "render/ski_plates.hpp"
#include "report/html_report.hpp"
#include "report/run_data.hpp"
#include "report/ski_tables.hpp"
#include "report/xc_tables.hpp"

namespace optiline::report {
namespace {

using core::format_fixed;
using render::draw_text;
using render::HAlign;
using render::TextStyle;
namespace palette = render::palette;

/** A4 landscape, PDF points; the footer (source, page number) sits in the bottom margin. */
constexpr double kPageW = 842, kPageH = 595, kMargin = 36, kFooterY = kPageH - 16;
constexpr double kTextW = kPageW - 2 * kMargin;
/** Gap between table columns, pt. */
constexpr double kColumnGap = 12;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

cairo_status_t discard(void*, const unsigned char*, unsigned int) { return CAIRO_STATUS_SUCCESS; }

/** Bytes of the UTF-8 character starting at `s[i]`. */
std::size_t char_bytes(const std::string& s, std::size_t i) {
  std::size_t n = 1;
  while (i + n < s.size() && (static_cast<unsigned char>(s[i + n]) & 0xC0) == 0x80) ++n;
  return n;
}

/** `text` broken into lines no wider than `max_w`: at spaces, and inside a word (between
 *  characters) only where the word alone is wider than a line. Never cut short. */
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, const TextStyle& style,
                              double max_w) {
  std::vector<std::string> lines;
  std::string line;
  auto fits = [&](const std::string& s) { return render::text_width(cr, s, style) <= max_w; };
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t sp = std::min(text.find(' ', i), text.size());
    std::string word = text.substr(i, sp - i);
    i = sp + 1;
    if (word.empty()) continue;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (fits(joined)) {
      line = joined;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    // A word wider than the line: as many characters as fit on each line.
    while (!fits(word)) {
      std::size_t cut = 0;
      while (cut < word.size()) {
        const std::size_t n = char_bytes(word, cut);
        if (cut > 0 && !fits(word.substr(0, cut + n))) break;
        cut += n;
      }
      if (cut >= word.size()) break;
      lines.push_back(word.substr(0, cut));
      word = word.substr(cut);
    }
    line = word;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

/** Writes wrapped text and tables down the pages, a footer on each (the sources of what the
 *  page shows and "page N of M"), starting a new page when one is full. */
class PageWriter {
 public:
  /** `total_pages` 0: a counting pass (the footers say "page N"). */
  PageWriter(cairo_t* cr, int total_pages) : cr_(cr), total_(total_pages) {}

  /** What the following pages show comes from `source` (named in their footers). */
  void source(const std::string& source) {
    source_ = source;
    if (y_ <= kMargin) page_sources_.clear();  // nothing on this page yet: only the new source
    if (std::find(page_sources_.begin(), page_sources_.end(), source) == page_sources_.end())
      page_sources_.push_back(source);
  }
  /** Room for `h` more points on this page, else a new page; true when a page began. */
  bool need(double h) {
    if (y_ + h <= kPageH - kMargin) return false;
    end_page();
    return true;
  }
  /** Ends the page: its footer, then a fresh page for the source being written. */
  void end_page() {
    footer();
    cairo_show_page(cr_);
    ++page_;
    y_ = kMargin;
    page_sources_ = {source_};
  }
  /** Wrapped text in `style`, then `gap_after` points. */
  void text(const std::string& text, const TextStyle& style, double gap_after = 4) {
    const double lh = style.size_px * 1.3;
    for (const auto& l : wrap(cr_, text, style, kTextW)) {
      need(lh);
      y_ += lh;
      draw_text(cr_, kMargin, y_ - 0.3 * style.size_px, l, style);
    }
    y_ += gap_after;
  }
  /** A heading, kept with at least `keep` points of what follows. */
  void heading(const std::string& text_, const TextStyle& style, double keep = 60) {
    need(style.size_px * 1.3 + keep);
    text(text_, style, 2);
  }
  void space(double h) { y_ += h; }
  double y() const { return y_; }
  int page() const { return page_; }

  /** A table: columns as wide as their widest cell, narrowed (cells and headers wrapping at
   *  spaces, then a smaller type) until it fits the page; numbers right-aligned; the header
   *  row repeated on each page the table runs onto. */
  void table(const TextTable& t) {
    if (t.rows.empty()) return;
    TextStyle hs{8.5, true, palette::kMuted}, cs{8.5, false, palette::kInk};
    std::vector<double> w;
    for (double size : {8.5, 7.5, 6.5}) {
      hs.size_px = cs.size_px = size;
      w = column_widths(t, hs, cs);
      if (total(w) <= kTextW) break;
    }
    const double lh = cs.size_px * 1.25;
    auto cell_lines = [&](const std::vector<std::string>& cells, const TextStyle& st) {
      std::vector<std::vector<std::string>> out;
      for (std::size_t c = 0; c < cells.size(); ++c) out.push_back(wrap(cr_, cells[c], st, w[c]));
      return out;
    };
    auto height = [&](const std::vector<std::vector<std::string>>& lines) {
      std::size_t n = 1;
      for (const auto& l : lines) n = std::max(n, l.size());
      return static_cast<double>(n) * lh + 3;
    };
    const auto head = cell_lines(t.head, hs);
    const double head_h = height(head);
    auto draw_row = [&](const std::vector<std::vector<std::string>>& lines, const TextStyle& st,
                        bool bottom_align) {
      const double h = height(lines);
      double x = kMargin;
      for (std::size_t c = 0; c < lines.size(); ++c) {
        // Headers sit on the row's bottom line, as the HTML's do.
        double ly = y_ + (bottom_align ? h - 3 - lh * static_cast<double>(lines[c].size()) : 0);
        for (const auto& l : lines[c]) {
          ly += lh;
          if (t.numeric[c])
            draw_text(cr_, x + w[c], ly - 0.25 * st.size_px, l, st, HAlign::kRight);
          else
            draw_text(cr_, x, ly - 0.25 * st.size_px, l, st);
        }
        x += w[c] + kColumnGap;
      }
      y_ += h;
    };
    auto draw_head = [&] {
      draw_row(head, hs, true);
      render::set_color(cr_, palette::kGrid);
      cairo_set_line_width(cr_, 0.8);
      cairo_move_to(cr_, kMargin, y_);
      cairo_line_to(cr_, kMargin + total(w), y_);
      cairo_stroke(cr_);
      y_ += 2;
    };
    need(head_h + 2 + lh + 3);
    draw_head();
    for (const auto& r : t.rows) {
      const auto lines = cell_lines(r, cs);
      if (need(height(lines))) draw_head();
      draw_row(lines, cs, false);
    }
    y_ += 8;
  }

  /** Ends the last page. */
  void finish() { footer(); }

 private:
  static double total(const std::vector<double>& w) {
    double s = 0;
    for (double c : w) s += c;
    return s + kColumnGap * static_cast<double>(w.empty() ? 0 : w.size() - 1);
  }
  /** Each column's width: its widest cell on one line, or less where the table is too wide,
   *  taken from the columns with the most room above their longest word. */
  std::vector<double> column_widths(const TextTable& t, const TextStyle& hs, const TextStyle& cs) {
    const std::size_t n = t.head.size();
    std::vector<double> full(n, 0), least(n, 0);
    auto measure = [&](std::size_t c, const std::string& s, const TextStyle& st) {
      full[c] = std::max(full[c], render::text_width(cr_, s, st));
      std::size_t i = 0;
      while (i <= s.size()) {
        const std::size_t sp = std::min(s.find(' ', i), s.size());
        least[c] = std::max(least[c], render::text_width(cr_, s.substr(i, sp - i), st));
        i = sp + 1;
      }
    };
    for (std::size_t c = 0; c < n; ++c) {
      measure(c, t.head[c], hs);
      for (const auto& r : t.rows) measure(c, r[c], cs);
    }
    std::vector<double> w = full;
    const double over = total(full) - kTextW;
    if (over <= 0) return w;
    double slack = 0;
    for (std::size_t c = 0; c < n; ++c) slack += full[c] - least[c];
    if (slack <= 0) return w;
    const double k = std::min(1.0, over / slack);
    for (std::size_t c = 0; c < n; ++c) w[c] = full[c] - k * (full[c] - least[c]);
    return w;
  }
  void footer() {
    const TextStyle fs{7.5, false, palette::kMuted};
    const std::string number =
        "page " + std::to_string(page_) + (total_ > 0 ? " of " + std::to_string(total_) : "");
    draw_text(cr_, kPageW - kMargin, kFooterY, number, fs, HAlign::kRight);
    std::string from;
    for (const auto& s : page_sources_) {
      if (!s.empty()) from += (from.empty() ? "from " : "; ") + s;
    }
    const auto lines = wrap(cr_, from, fs, kTextW - 80);
    double y = kFooterY - 9.5 * static_cast<double>(lines.size() - 1);
    for (const auto& l : lines) {
      draw_text(cr_, kMargin, y, l, fs);
      y += 9.5;
    }
  }

  cairo_t* cr_;
  int total_ = 0;
  int page_ = 1;
  double y_ = kMargin;
  std::string source_;
  std::vector<std::string> page_sources_;
};

const TextStyle kBody{10, false, palette::kInk};
const TextStyle kNote{8.5, false, palette::kMuted};
const TextStyle kH3{11, true, palette::kInk};
const TextStyle kH4{9.5, true, palette::kInk};

void ski_runs(PageWriter& w, const model::SkiResult& r) {
  w.heading("Athletes' runs against the optimal line", kH3);
  w.text(runs_note(r), kNote, 6);
  w.table(run_ranking_table(r));
  if (!r.athletes.empty()) {
    w.heading("Runs per athlete", kH4);
    w.table(athlete_table(r));
  }
  if (r.comparison) {
    w.heading(comparison_title(r), kH4);
    w.table(comparison_table(r));
  }
  if (const std::string ideal = ideal_run_text(r); !ideal.empty()) {
    w.text("Ideal run from the best sectors: " + ideal + ".", kBody, 8);
  }
  for (const auto* run : ranked_runs(r)) {
    w.heading(std::to_string(run->rank) + ". " + model::run_label(*run), kH4);
    const std::string fit = run_fit_text(*run);
    w.text(run->source + (fit.empty() ? "" : ". Fitted skier: " + fit) + ".", kNote, 4);
    w.table(run_gate_table(*run));
    w.table(run_sector_table(*run));
  }
}

void ski_summary(PageWriter& w, const model::SkiResult& r) {
  const std::string ideal = r.no_elimination.time_s
                                ? format_fixed(*r.no_elimination.time_s, 2) + " s"
                                : std::string("n/a");
  if (r.time_s) {
    w.text("Fastest feasible line " + format_fixed(*r.time_s, 2) +
               " s; ideal line ignoring turn losses (a lower bound, not skiable) " + ideal + ".",
           kBody);
  } else {
    w.text("No feasible line: on every line of this " + std::to_string(r.mesh.columns) +
               "-column mesh the skier's speed falls to zero before the finish line at y " +
               format_fixed(r.course.finish_y, 1) +
               " m. Ideal line ignoring turn losses: " + ideal + ".",
           kBody);
  }
  w.text("Mesh " + std::to_string(r.mesh.columns) + " columns × " + std::to_string(r.mesh.rows) +
             " rows; backend " + model::json_name(r.backend.used) + "; slope " +
             format_fixed(r.course.slope_deg, 1) + "°, μ " + format_fixed(r.course.mu, 3) + ".",
         kBody, 8);
  if (!r.splits.empty()) {
    w.heading("Gate splits", kH3);
    w.table(ski_splits_table(r));
    w.text(
        "Ideal line: the line ignoring turn losses, a lower bound, not skiable; Δ is the time "
        "lost to it by each gate.",
        kNote, 6);
  }
  if (!r.runs.empty()) ski_runs(w, r);
}

/** The airspace check: a sentence, the violations and the skipped airspaces. */
void xc_airspace_pdf(PageWriter& w, const model::XcScore& s) {
  w.heading("Airspace", kH3);
  w.text(xc_airspace_text(s), kBody);
  if (!s.airspace->violations.empty()) w.table(xc_airspace_table(s));
  if (!s.airspace->skipped.empty()) w.table(xc_airspace_skipped_table(s));
}

void xc_summary(PageWriter& w, const model::XcScore& s) {
  const auto& b = s.best;
  w.text(b.found ? "Best: " + (b.name.empty() ? b.type : b.name) + ", " + model::score_formula(b) +
                       " points."
                 : std::string("No valid solution of any flight type."),
         kBody);
  if (const std::string closing = xc_closing_text(b); !closing.empty()) {
    w.text("Closing gap " + closing + ".", kBody);
  }
  w.text("Search status " + model::json_name(s.status) + ", upper bound " +
             format_fixed(s.upper_bound, 2) + " points; rules " + s.rules.name + " " +
             s.rules.version + " (" + model::json_name(s.rules.earth_model) + ")" +
             (s.glider.empty() ? "" : "; glider " + s.glider) + ".",
         kBody, 8);
  TextTable types{{"flight type", "found", "distance (km)", "multiplier", "score",
                   "closing / limit (km)", "status", "upper bound"},
                  {false, false, true, true, true, true, false, true},
                  {}};
  for (const auto& sol : s.solutions) {
    types.rows.push_back(
        {sol.name.empty() ? sol.type : sol.name, sol.found ? "yes" : "no",
         sol.found ? format_fixed(sol.distance_km, 2) : "—", format_fixed(sol.multiplier, 2),
         sol.found ? format_fixed(sol.score, 2) : "—",
         sol.closing_limit_km > 0 || sol.closing_km > 0
             ? format_fixed(sol.closing_km, 2) + " / " + format_fixed(sol.closing_limit_km, 2)
             : "—",
         model::json_name(sol.status) +
             (sol.status != model::XcStatus::kOptimal ? " (not proven)" : ""),
         format_fixed(sol.upper_bound, 2)});
  }
  w.heading("Flight types", kH3);
  w.table(types);
  w.table(xc_status_key_table(s));
  if (!b.legs.empty()) {
    w.heading("Legs of the best solution", kH3);
    w.table(xc_legs_table(b));
  }
  w.heading("Turnpoints and times", kH3);
  w.table(xc_points_table(s));
  if (s.terrain) {
    w.heading("Terrain", kH3);
    w.text(xc_terrain_text(s), kBody);
  }
  if (s.airspace) xc_airspace_pdf(w, s);
  w.heading("Verification", kH3);
  for (const VerifyBox& box : xc_verification_boxes(s)) {
    w.heading(box.title + ": " + box.formula + " (" + box.status + ")", kH4, 40);
    TextTable steps{{"step", "figures"}, {false, false}, {}};
    for (const auto& st : box.steps) steps.rows.push_back({st.step, st.detail});
    w.table(steps);
  }
}

void plate_page(PageWriter& w, cairo_t* cr, const render::Plate& p, std::size_t number, bool draw) {
  w.text("Plate " + std::to_string(number) + ": " + p.title, {12, true, palette::kInk}, 1);
  w.text(p.description, {9, false, palette::kMuted}, 6);
  const double box_y = w.y(), box_w = kTextW, box_h = kPageH - kMargin - box_y;
  if (!draw || box_h <= 0) return;
  const double k = std::min(box_w / p.width_px, box_h / p.height_px);
  render::SavedState saved(cr);
  cairo_translate(cr, kMargin + (box_w - k * p.width_px) / 2, box_y);
  cairo_scale(cr, k, k);
  cairo_rectangle(cr, 0, 0, p.width_px, p.height_px);
  cairo_clip(cr);
  p.draw(cr);
}

/** Draws the whole document on `cr` and returns its page count. `total_pages` 0 and
 *  `draw_plates` false: a pass that only counts the pages. */
int draw_document(cairo_t* cr, const std::vector<ReportEntry>& entries,
                  const std::vector<PdfPlate>& plates, const std::string& title,
                  const std::string& provenance, int total_pages, bool draw_plates) {
  PageWriter w(cr, total_pages);
  w.text(title, {17, true, palette::kInk}, 4);
  w.text(std::to_string(entries.size()) + " result(s) · " + provenance, kNote, 12);
  for (const auto& e : entries) {
    w.source(e.source);
    const bool ski = std::holds_alternative<model::SkiResult>(e.result);
    w.heading(entry_title(e), {13, true, ski ? palette::kReference : palette::kAccentText}, 80);
    w.text("from " + e.source, kNote, 6);
    if (const auto* r = std::get_if<model::SkiResult>(&e.result)) {
      ski_summary(w, *r);
    } else {
      xc_summary(w, std::get<model::XcScore>(e.result));
    }
    w.space(8);
  }
  for (std::size_t i = 0; i < plates.size(); ++i) {
    w.end_page();
    w.source(entries[plates[i].entry].source);
    plate_page(w, cr, *plates[i].plate, i + 1, draw_plates);
  }
  w.finish();
  return w.page();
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
  // "page N of M" needs M: a first pass lays the pages out on a surface that keeps nothing
  // (same fonts, same measures) without drawing the plates.
  int pages = 0;
  {
    auto counting =
        render::own_surface(cairo_pdf_surface_create_for_stream(discard, nullptr, kPageW, kPageH),
                            "cairo_pdf_surface_create_for_stream");
    auto cr = render::own_context(cairo_create(counting.get()), "cairo_create (PDF)");
    pages = draw_document(cr.get(), entries, plates, title, provenance, 0, false);
    render::check_context(cr.get(), "laying out the PDF report");
  }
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
    draw_document(cr.get(), entries, plates, title, provenance, pages, true);
    render::check_context(cr.get(), "drawing the PDF report");
    cr.reset();
    cairo_surface_finish(surface.get());
    render::check_cairo(cairo_surface_status(surface.get()), "finishing the PDF report");
  }
  return out;
}

}  // namespace optiline::report
