// The convergence plate: final time against mesh columns and the refinement passes.
#include "render/ski_plate_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"

namespace optiline::render::ski_parts {
namespace {

/** Width of the verdict's lines, px: the tables' column (kTablesW in draw_ski_convergence) less
 *  a margin, so a long reason wraps instead of running off the canvas. */
constexpr double kVerdictW = 525;

/** `text` word-wrapped to `max_w` px from (x, y), one line every `line_h` px; returns the y of
 *  its last line (a text that fits is the one draw_text call it was). */
double draw_wrapped(cairo_t* cr, double x, double y, const std::string& text,
                    const TextStyle& style, double max_w, double line_h) {
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t sp = text.find(' ', i);
    const std::string word = text.substr(i, sp == std::string::npos ? sp : sp - i);
    i = sp == std::string::npos ? text.size() : sp + 1;
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && text_width(cr, joined, style) > max_w) {
      draw_text(cr, x, y, line, style);
      y += line_h;
      line = word;
    } else {
      line = joined;
    }
  }
  draw_text(cr, x, y, line, style);
  return y;
}

/** The escalations (src/ski/README.md §Honest convergence): each check that disagreed, whose
 *  finer mesh's answer became the answer, as a table from `ty`; returns the y of its last row. */
double draw_escalations(cairo_t* cr, const std::vector<model::SkiConvergenceCheck>& steps,
                        double tx, double ty) {
  ty += 28;
  draw_text(cr, tx, ty, "Escalations: the finer mesh's answer became the answer",
            {12.5, true, palette::kInk});
  ty += 20;
  const TextStyle hs{12, true, palette::kMuted};
  const TextStyle cs{11.5, false, palette::kInk};
  const double cols[] = {tx + 100, tx + 200, tx + 300, tx + 410, tx + 500};
  draw_text(cr, cols[0], ty, "rows between", hs, HAlign::kRight);
  draw_text(cr, cols[1], ty, "columns", hs, HAlign::kRight);
  draw_text(cr, cols[2], ty, "answer (s)", hs, HAlign::kRight);
  draw_text(cr, cols[3], ty, "finer (s)", hs, HAlign::kRight);
  draw_text(cr, cols[4], ty, "apart", hs, HAlign::kRight);
  for (const model::SkiConvergenceCheck& e : steps) {
    ty += 17;
    draw_text(cr, cols[0], ty,
              std::to_string(e.rows_between) + " → " + std::to_string(e.fine_rows_between), cs,
              HAlign::kRight);
    draw_text(cr, cols[1], ty, std::to_string(e.columns) + " → " + std::to_string(e.fine_columns),
              cs, HAlign::kRight);
    draw_text(cr, cols[2], ty, e.time_s ? format_fixed(*e.time_s, 4) : "none", cs, HAlign::kRight);
    draw_text(cr, cols[3], ty, e.fine_time_s ? format_fixed(*e.fine_time_s, 4) : "none", cs,
              HAlign::kRight);
    draw_text(cr, cols[4], ty,
              e.fine_time_s && e.error_estimate_s
                  ? format_fixed(100 * *e.error_estimate_s / *e.fine_time_s, 3) + "%"
                  : "",
              cs, HAlign::kRight);
  }
  return ty;
}

/** The answer's passes (coarse mesh, band passes, polish), any escalations, and what they
 *  establish: converged only when the finer-mesh check agreed, never otherwise. */
void draw_refinement_table(cairo_t* cr, const SkiResult& r, double tx, double ty) {
  const model::SkiRefinement& rf = r.refinement;
  draw_text(cr, tx, ty, "The answer's passes", {14, true, palette::kInk});
  ty += 22;
  const TextStyle hs{12, true, palette::kMuted};
  const TextStyle cs{11.5, false, palette::kInk};
  const double cols[] = {tx + 20, tx + 110, tx + 220, tx + 330, tx + 450};
  draw_text(cr, cols[0], ty, "#", hs, HAlign::kRight);
  draw_text(cr, cols[1], ty, "step", hs, HAlign::kRight);
  draw_text(cr, cols[2], ty, "band (± m)", hs, HAlign::kRight);
  draw_text(cr, cols[3], ty, "time (s)", hs, HAlign::kRight);
  draw_text(cr, cols[4], ty, "ideal (s)", hs, HAlign::kRight);
  // Long runs of band passes show their first and last few, so the table fits the plate.
  const std::size_t n = rf.passes.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 11 && i >= 4 && i + 5 < n) {
      if (i == 4) {
        ty += 17;
        draw_text(cr, cols[1], ty, "… " + std::to_string(n - 9) + " more", cs, HAlign::kRight);
      }
      continue;
    }
    const model::SkiPass& p = rf.passes[i];
    ty += 17;
    draw_text(cr, cols[0], ty, std::to_string(i), cs, HAlign::kRight);
    draw_text(cr, cols[1], ty, model::json_name(p.kind), cs, HAlign::kRight);
    draw_text(cr, cols[2], ty,
              p.kind == model::SkiPassKind::kBand ? format_fixed(p.band_half_width_m, 3) : "", cs,
              HAlign::kRight);
    draw_text(cr, cols[3], ty, p.time_s ? format_fixed(*p.time_s, 4) : "none", cs, HAlign::kRight);
    draw_text(cr, cols[4], ty,
              p.no_elimination_time_s ? format_fixed(*p.no_elimination_time_s, 4) : "none", cs,
              HAlign::kRight);
  }
  if (rf.escalations && !rf.escalations->empty())
    ty = draw_escalations(cr, *rf.escalations, tx, ty);
  ty += 28;
  const TextStyle ns{11.5, true, palette::kInk};
  const TextStyle ms{11.5, false, palette::kMuted};
  if (!rf.enabled) {
    draw_text(cr, tx, ty, "Single mesh: no refinement ran, so convergence is not assessed.", ns);
    return;
  }
  const std::string tol = format_fixed(100 * rf.tolerance, 3) + "%";
  if (rf.converged && rf.check && rf.check->fine_time_s) {
    const model::SkiConvergenceCheck& ck = *rf.check;
    // Wrapped too: after escalations the meshes' numbers are longer (rows between 47, 253 columns).
    ty = draw_wrapped(cr, tx, ty,
                      "Converged: a finer mesh (rows between " +
                          std::to_string(ck.fine_rows_between) + ", " +
                          std::to_string(ck.fine_columns) + " columns) gives " +
                          format_fixed(*ck.fine_time_s, 4) + " s, within " +
                          format_fixed(100 * ck.tolerance, 2) + "%",
                      ns, kVerdictW, 17);
  } else if (rf.converged) {
    draw_text(cr, tx, ty, "Converged: the last band pass changed the time by at most " + tol, ns);
  } else {
    ty = draw_wrapped(cr, tx, ty,
                      "Not converged: " + (rf.not_converged.empty()
                                               ? "the pass limit came before a change below " + tol
                                               : rf.not_converged),
                      ns, kVerdictW, 17);
  }
  if (rf.error_estimate_s) {
    draw_text(cr, tx, ty + 17,
              "Estimated further fall from more band passes: " +
                  format_fixed(*rf.error_estimate_s, 4) + " s (before the polish).",
              ms);
  }
  draw_text(cr, tx, ty + 34,
            "The polish re-times its line with the true model and keeps it only if faster.", ms);
}

using Points = std::vector<model::SkiConvergencePoint>;

/** The time axis of the convergence plot: every solve's time, and the answer and its bound when
 *  refinement ran, with margins, widened to nice ticks. */
std::pair<double, double> time_range(const Points& pts, const std::optional<double>& answer,
                                     const std::optional<double>& bound, bool refined) {
  double t_lo = 1e300, t_hi = -1e300;
  for (const auto& p : pts) {
    for (const auto& t : {p.time_s, p.no_elimination_time_s}) {
      if (t) {
        t_lo = std::min(t_lo, *t);
        t_hi = std::max(t_hi, *t);
      }
    }
  }
  // The answer (refined and polished) and its no-elimination bound, as reference levels.
  for (const auto& t : {answer, bound}) {
    if (t && refined) {
      t_lo = std::min(t_lo, *t);
      t_hi = std::max(t_hi, *t);
    }
  }
  if (t_lo > t_hi) t_lo = 0, t_hi = 1;
  const double span = std::max(t_hi - t_lo, 0.01 * std::abs(t_hi));
  t_lo -= 0.08 * span;
  t_hi += 0.12 * span;
  nice_range(t_lo, t_hi, 6);
  return {t_lo, t_hi};
}

/** The plot's axes (columns on a log scale, one tick per solve), drawn. */
Axes draw_convergence_axes(cairo_t* cr, const Points& pts, double t_lo, double t_hi, double table_x,
                           int height_px) {
  // Margins for the tick labels and axis titles; the plot ends a gap left of the tables.
  constexpr double kLeft = 100, kTop = 100, kBottom = 80, kGap = 40;
  Axes a;
  a.frame = {kLeft, kTop, table_x - kGap - kLeft, height_px - kTop - kBottom};
  const double c_lo = pts.empty() ? 1 : std::log2(std::max(1, pts.front().columns));
  const double c_hi = pts.empty() ? 2 : std::log2(std::max(1, pts.back().columns));
  a.x_min = c_lo - 0.35;
  a.x_max = std::max(c_hi, c_lo + 1) + 0.35;
  a.y_min = t_lo;
  a.y_max = t_hi;
  AxesStyle st;
  st.x_label = "mesh columns m (log scale)";
  st.y_label = "final time (s)";
  for (const auto& p : pts) st.x_tick_values.push_back(std::log2(std::max(1, p.columns)));
  st.x_format = [](double v) { return format_fixed(std::exp2(v), 0); };
  draw_axes(cr, a, st);
  return a;
}

/** The answer (refined and polished) and its ideal line, as dashed reference levels with their
 *  labels. */
void draw_reference_levels(cairo_t* cr, const Axes& a, LabelPlacer& labels,
                           const std::optional<double>& answer,
                           const std::optional<double>& bound) {
  for (int level = 0; level < 2; ++level) {
    const auto& t = level == 0 ? answer : bound;
    if (!t) continue;
    {
      ClipTo clip(cr, a.frame);
      SavedState saved(cr);
      const double dash[] = {2, 3};
      cairo_set_dash(cr, dash, 2, 0);
      set_color(cr, level == 0 ? palette::kBest : palette::kReference);
      cairo_set_line_width(cr, 1.4);
      cairo_move_to(cr, a.frame.x, a.py(*t));
      cairo_line_to(cr, a.frame.x + a.frame.w, a.py(*t));
      cairo_stroke(cr);
    }
    labels.avoid_segment(a.frame.x, a.py(*t), a.frame.x + a.frame.w, a.py(*t), 1.5);
    labels.add((level == 0 ? "answer, refined and polished: " : "ideal line, refined: ") +
                   format_fixed(*t, 3) + " s",
               {11.5, level == 0, level == 0 ? palette::kBest : palette::kReference},
               a.frame.x + 0.7 * a.frame.w, a.py(*t), 10,
               level == 0 ? LabelPlacer::kNorth : LabelPlacer::kSouth);
  }
}

/** Both series (with and without turn losses) as lines and dots; the labels avoid them. */
void draw_convergence_series(cairo_t* cr, const Axes& a, LabelPlacer& labels, const Points& pts,
                             const MarkStyle (&series_style)[2]) {
  for (int series = 0; series < 2; ++series) {
    std::vector<double> xs, ys;
    for (const auto& p : pts) {
      const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
      if (!t) continue;
      xs.push_back(a.px(std::log2(std::max(1, p.columns))));
      ys.push_back(a.py(*t));
    }
    {
      ClipTo clip(cr, a.frame);
      SavedState saved(cr);
      bool open = false;
      for (const auto& p : pts) {
        const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
        if (!t) {
          open = false;
          continue;
        }
        const double x = a.px(std::log2(std::max(1, p.columns))), y = a.py(*t);
        if (!open)
          cairo_move_to(cr, x, y);
        else
          cairo_line_to(cr, x, y);
        open = true;
      }
      use_line_style(cr, series_style[series]);
      cairo_stroke(cr);
    }
    labels.avoid_line(xs, ys, 2);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      draw_marker(cr, xs[i], ys[i], {series_style[series].color, LegendMark::kDot, 4.5});
      labels.reserve_marker(xs[i], ys[i], 5);
    }
  }
}

/** Each solve's time next to its dot. */
void label_convergence_points(const Axes& a, LabelPlacer& labels, const Points& pts,
                              const MarkStyle (&series_style)[2]) {
  for (int series = 0; series < 2; ++series) {
    for (const auto& p : pts) {
      const auto& t = series == 0 ? p.time_s : p.no_elimination_time_s;
      if (!t) continue;
      labels.add(format_fixed(*t, 2) + " s", {11.5, series == 0, series_style[series].color},
                 a.px(std::log2(std::max(1, p.columns))), a.py(*t), 8,
                 series == 0 ? LabelPlacer::kNorthEast : LabelPlacer::kSouthEast);
    }
  }
}

/** The table of single nested meshes beside the plot, with the change towards the answer (or
 *  the finest mesh); returns the y below it. */
double draw_mesh_table(cairo_t* cr, const Points& pts, const std::optional<double>& answer,
                       bool refined, double tx) {
  double ty = 110;
  draw_text(cr, tx, ty, "Table: single nested meshes", {14, true, palette::kInk});
  ty += 26;
  const TextStyle hs{12, true, palette::kMuted};
  // No measured durations on a plate: the same course must give the same pixels; the report's
  // tables carry the recorded compute times.
  const double cols[] = {tx + 36, tx + 130, tx + 250, tx + 350, tx + 470};
  draw_text(cr, cols[0], ty, "m", hs, HAlign::kRight);
  draw_text(cr, cols[1], ty, "time (s)", hs, HAlign::kRight);
  draw_text(cr, cols[2], ty, "ideal (s)", hs, HAlign::kRight);
  draw_text(cr, cols[3], ty, refined ? "vs answer" : "vs finest", hs, HAlign::kRight);
  draw_text(cr, cols[4], ty, "sims (M)", hs, HAlign::kRight);
  ty += 7;
  set_color(cr, palette::kGrid);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, tx, ty + 0.5);
  cairo_line_to(cr, cols[4] + 2, ty + 0.5);
  cairo_stroke(cr);
  // The reference is the answer when refinement ran, else the finest mesh's time (0: none).
  double finest = refined && answer ? *answer : 0.0;
  for (auto it = pts.rbegin(); finest == 0 && it != pts.rend(); ++it)
    finest = it->time_s.value_or(0);
  const TextStyle cs{12, false, palette::kInk};
  for (const auto& p : pts) {
    ty += 22;
    draw_text(cr, cols[0], ty, std::to_string(p.columns), cs, HAlign::kRight);
    draw_text(cr, cols[1], ty, p.time_s ? format_fixed(*p.time_s, 3) : "none", cs, HAlign::kRight);
    draw_text(cr, cols[2], ty,
              p.no_elimination_time_s ? format_fixed(*p.no_elimination_time_s, 3) : "none", cs,
              HAlign::kRight);
    std::string rel = "";
    if (p.time_s && finest > 0) {
      const double pct = 100 * (*p.time_s - finest) / finest;
      rel = (pct >= 0 ? "+" : "") + format_fixed(pct, 2) + "%";
    }
    draw_text(cr, cols[3], ty, rel, cs, HAlign::kRight);
    draw_text(cr, cols[4], ty, format_fixed(static_cast<double>(p.simulations) / 1e6, 2), cs,
              HAlign::kRight);
  }
  return ty;
}

}  // namespace

/** Final time against mesh columns (r.convergence), like the paper's Table 1. */
void draw_ski_convergence(cairo_t* cr, const SkiResult& r, int width_px, int height_px) {
  draw_plate_header(cr, width_px, height_px, "Mesh convergence: " + r.course.name,
                    "single nested meshes against mesh columns m (the paper's Table 1) and the "
                    "answer's refinement passes; rows between key rows fixed at " +
                        std::to_string(r.mesh.rows_between));
  auto pts = r.convergence;
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.columns < b.columns; });
  // The answer (refined and polished) and its no-elimination bound, as reference levels.
  const std::optional<double> answer = r.time_s, bound = r.no_elimination.time_s;
  const bool refined = r.refinement.passes.size() > 1;
  const auto [t_lo, t_hi] = time_range(pts, answer, bound, refined);
  // The tables take the right of the canvas (their widest row, the mesh table's, ends 470 px in
  // with a 70 px margin); the plot follows the canvas in the rest.
  constexpr double kTablesW = 540;
  const double tx = width_px - kTablesW;
  const Axes a = draw_convergence_axes(cr, pts, t_lo, t_hi, tx, height_px);
  const MarkStyle series_style[2] = {{palette::kBest, LegendMark::kLine, 2.6},
                                     {palette::kReference, LegendMark::kDashed, 2}};
  const std::vector<LegendItem> legend = {{"single mesh, with turn losses", series_style[0]},
                                          {kIdealNote, series_style[1]}};
  // The legend in the upper right, where times are lowest (fine meshes): reserved first.
  const Frame lsize = legend_size(cr, legend);
  LabelPlacer labels(cr, a.frame);
  labels.reserve({a.frame.x + a.frame.w - 10 - lsize.w, a.frame.y + 10, a.frame.x + a.frame.w - 10,
                  a.frame.y + 10 + lsize.h});
  if (refined) draw_reference_levels(cr, a, labels, answer, bound);
  draw_convergence_series(cr, a, labels, pts, series_style);
  label_convergence_points(a, labels, pts, series_style);
  labels.draw();
  if (pts.empty()) {
    draw_label(cr, a.frame.x + 20, a.frame.y + 20, "No convergence sequence in this result",
               {15, true, palette::kMuted}, HAlign::kLeft, VAlign::kTop);
  }
  draw_legend(cr, a.frame.x + a.frame.w - 10, a.frame.y + 10, legend, true);
  // The table beside it, with the relative change towards the finest mesh.
  draw_refinement_table(cr, r, tx, draw_mesh_table(cr, pts, answer, refined, tx) + 36);
}

}  // namespace optiline::render::ski_parts
