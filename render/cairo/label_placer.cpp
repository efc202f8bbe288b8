#include "render/cairo/label_placer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace optiline::render {
namespace {

/** Padding of the white box around the text, px (as draw_label). */
constexpr double kPadX = 3, kPadY = 1;
/** Ring distances as multiples of the label's gap. */
constexpr double kRings[] = {1.0, 1.9, 3.0, 4.4, 6.2, 8.5};
/** Direction unit vectors, canvas y down, counter-clockwise from east. */
constexpr double kDir[8][2] = {{1, 0},  {0.7071, -0.7071}, {0, -1}, {-0.7071, -0.7071},
                               {-1, 0}, {-0.7071, 0.7071}, {0, 1},  {0.7071, 0.7071}};

double sign(double v) { return v > 1e-9 ? 1 : (v < -1e-9 ? -1 : 0); }

double overlap_area(const Box& a, const Box& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0 && h > 0 ? w * h : 0;
}

thread_local TextRecorder* active_recorder = nullptr;

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

}  // namespace

LabelPlacer::LabelPlacer(cairo_t* cr, const Frame& bounds) : cr_(cr), bounds_(box_of(bounds)) {}

void LabelPlacer::reserve(const Box& box) { reserved_.push_back(box); }

void LabelPlacer::reserve_marker(double x, double y, double r) {
  reserved_.push_back({x - r, y - r, x + r, y + r});
}

void LabelPlacer::avoid_segment(double x0, double y0, double x1, double y1, double half_width) {
  segments_.push_back({x0, y0, x1, y1, half_width});
}

void LabelPlacer::avoid_line(const std::vector<double>& xs, const std::vector<double>& ys,
                             double half_width) {
  const std::size_t n = std::min(xs.size(), ys.size());
  if (n == 0) return;
  // Points closer than 3 px to the last kept one add nothing at label scale.
  double lx = xs[0], ly = ys[0];
  for (std::size_t i = 1; i < n; ++i) {
    if (i + 1 < n && std::hypot(xs[i] - lx, ys[i] - ly) < 3) continue;
    segments_.push_back({lx, ly, xs[i], ys[i], half_width});
    lx = xs[i], ly = ys[i];
  }
}

std::size_t LabelPlacer::add(const std::string& text, const TextStyle& style, double ax, double ay,
                             double gap, int prefer, bool optional) {
  Request r{text, style, ax, ay, gap, ((prefer % 8) + 8) % 8, optional, 0, 0};
  r.w = text_width(cr_, text, style) + 2 * kPadX;
  r.h = style.size_px * 1.05 + 2 * kPadY;
  requests_.push_back(r);
  return requests_.size() - 1;
}

double LabelPlacer::line_cost(const Box& b) const {
  double cost = 0;
  for (const auto& s : segments_) {
    const Box grown{b.x0 - s.half_width, b.y0 - s.half_width, b.x1 + s.half_width,
                    b.y1 + s.half_width};
    if (segment_meets(grown, s.x0, s.y0, s.x1, s.y1)) cost += 1;
  }
  return cost;
}

bool LabelPlacer::hard_free(const Box& b) const {
  if (!bounds_.contains(b)) return false;
  for (const auto& r : reserved_) {
    if (r.overlaps(b)) return false;
  }
  for (const auto& p : placed_) {
    if (p.box.overlaps(b)) return false;
  }
  return true;
}

void LabelPlacer::draw() {
  placed_.clear();
  for (const auto& r : requests_) {
    // Direction order: the preferred one, then its neighbours alternately.
    int order[8];
    order[0] = r.prefer;
    for (int k = 1, i = 1; k < 8; ++i) {
      order[k++] = (r.prefer + i) % 8;
      if (k < 8) order[k++] = (r.prefer - i + 8) % 8;
    }
    double best_cost = std::numeric_limits<double>::infinity();
    Box best{};
    int best_ring = 0;
    double fallback_cost = std::numeric_limits<double>::infinity();
    Box fallback{};
    int fallback_ring = 0;
    for (int ring = 0; ring < static_cast<int>(std::size(kRings)); ++ring) {
      const double dist = r.gap * kRings[ring];
      for (int k = 0; k < 8; ++k) {
        const double ux = kDir[order[k]][0], uy = kDir[order[k]][1];
        const double cx = r.ax + ux * dist + sign(ux) * r.w / 2;
        const double cy = r.ay + uy * dist + sign(uy) * r.h / 2;
        Box b{cx - r.w / 2, cy - r.h / 2, cx + r.w / 2, cy + r.h / 2};
        const double rank = ring * 1.0 + k * 0.05;
        if (hard_free(b)) {
          const double cost = 4 * line_cost(b) + rank;
          if (cost < best_cost) best_cost = cost, best = b, best_ring = ring;
          continue;
        }
        // Not free: remember the least-bad position inside the bounds, for a crowded plate.
        const double dx = std::max(0.0, bounds_.x0 - b.x0) - std::max(0.0, b.x1 - bounds_.x1);
        const double dy = std::max(0.0, bounds_.y0 - b.y0) - std::max(0.0, b.y1 - bounds_.y1);
        b = {b.x0 + dx, b.y0 + dy, b.x1 + dx, b.y1 + dy};
        double area = 0;
        for (const auto& o : reserved_) area += overlap_area(o, b);
        for (const auto& p : placed_) area += overlap_area(p.box, b);
        if (area + rank < fallback_cost)
          fallback_cost = area + rank, fallback = b, fallback_ring = ring;
      }
      // A position on a nearer ring that crosses no line cannot be beaten farther out.
      if (best_cost < ring + 1) break;
    }
    PlacedLabel p;
    p.text = r.text;
    p.anchor_x = r.ax;
    p.anchor_y = r.ay;
    if (std::isfinite(best_cost)) {
      p.box = best;
      p.leader = best_ring > 0;
    } else {
      p.box = fallback;
      p.leader = fallback_ring > 0;
      p.clean = false;
      if (r.optional) p.drawn = false, p.box = {-1, -1, -1, -1};
    }
    placed_.push_back(p);
  }
  for (std::size_t i = 0; i < placed_.size(); ++i) {
    const auto& p = placed_[i];
    const auto& r = requests_[i];
    if (!p.drawn) continue;
    if (p.leader) {
      // From the anchor to the nearest point of the box.
      const double nx = std::clamp(p.anchor_x, p.box.x0, p.box.x1);
      const double ny = std::clamp(p.anchor_y, p.box.y0, p.box.y1);
      cairo_save(cr_);
      set_color(cr_, r.style.color, 0.8);
      cairo_set_line_width(cr_, 1);
      cairo_move_to(cr_, p.anchor_x, p.anchor_y);
      cairo_line_to(cr_, nx, ny);
      cairo_stroke(cr_);
      cairo_restore(cr_);
    }
    cairo_rectangle(cr_, p.box.x0, p.box.y0, p.box.x1 - p.box.x0, p.box.y1 - p.box.y0);
    set_color(cr_, {1, 1, 1}, 0.88);
    cairo_fill(cr_);
    draw_text(cr_, p.box.x0 + kPadX, 0.5 * (p.box.y0 + p.box.y1), r.text, r.style, HAlign::kLeft,
              VAlign::kMiddle);
  }
}

TextRecorder::TextRecorder() : previous_(active_recorder) { active_recorder = this; }

TextRecorder::~TextRecorder() { active_recorder = previous_; }

void TextRecorder::record(const std::string& text, const Box& box, Rgb color) {
  TextRecorder* rec = active_recorder;
  if (!rec) return;
  rec->texts_.push_back({text, box, color, rec->open_furniture_});
  if (rec->open_furniture_ >= 0) {
    Box& f = rec->furniture_[static_cast<std::size_t>(rec->open_furniture_)].box;
    f = {std::min(f.x0, box.x0), std::min(f.y0, box.y0), std::max(f.x1, box.x1),
         std::max(f.y1, box.y1)};
  }
}

FurnitureScope::FurnitureScope(const std::string& what) {
  TextRecorder* rec = active_recorder;
  if (!rec || rec->open_furniture_ >= 0) return;
  outermost_ = true;
  rec->open_furniture_ = static_cast<int>(rec->furniture_.size());
  rec->furniture_.push_back({what, {1e300, 1e300, -1e300, -1e300}});
}

FurnitureScope::~FurnitureScope() {
  if (outermost_ && active_recorder) active_recorder->open_furniture_ = -1;
}

void FurnitureScope::include(const Box& box) {
  TextRecorder* rec = active_recorder;
  if (!rec || rec->open_furniture_ < 0) return;
  Box& f = rec->furniture_[static_cast<std::size_t>(rec->open_furniture_)].box;
  f = {std::min(f.x0, box.x0), std::min(f.y0, box.y0), std::max(f.x1, box.x1),
       std::max(f.y1, box.y1)};
}

bool segment_meets(const Box& b, double x0, double y0, double x1, double y1) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - b.x0, b.x1 - x0, y0 - b.y0, b.y1 - y0};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

double contrast_ratio(Rgb a, Rgb b) {
  const double la = 0.2126 * linear(a.r) + 0.7152 * linear(a.g) + 0.0722 * linear(a.b);
  const double lb = 0.2126 * linear(b.r) + 0.7152 * linear(b.g) + 0.0722 * linear(b.b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace optiline::render
