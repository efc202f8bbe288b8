// The per-fix furthest chords from a hull of candidates (furthest_hull.hpp; the argument is in
// src/xc/README.md §Algorithm, "Furthest chords from the hull").
//
// In short: project the 3-D points on the plane through the earth's centre normal to the
// flight's centre, x = (p.u, p.v). Every point lies on the earth's surface, a graph
// h(x) over that plane, and for a query point p the squared chord G(x) = |p - (x, h(x))|^2 has
// Hessian 2 (I + grad h grad h^T) - 2 (h(p) - h(x)) hess h: within 500 km of the centre
// |h(p) - h(x)| < 20 km and |hess h| < 1 / 6335 km (the sphere's R, WGS84's smallest radius of
// curvature), so G is strongly convex with modulus mu > 1.98. For a point q inside a triangle of
// other points v_i (x_q = sum l_i v_i), strong convexity gives
//   G(x_q) <= max_i G(v_i) - mu / 2 * min_i |v_i - x_q|^2,
// so a point inside a triangle of kept points, at least delta from each of its corners, is
// strictly nearer than some kept point by over delta^2 km^2: never the furthest, never tied with
// it. delta^2 = 1e-8 km x the track's diameter (km) is 400 times what rounding can move a
// computed squared chord (the 3-D points are within 6e-12 km of the surface, so a chord of
// length c moves by 2 c 6e-12 per end; the squared chord's own rounding is 1e-15 relative).
#include "xc/furthest_hull.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace optiline::xc {
namespace {

constexpr std::int64_t kMinFixes = 64;        // below this the tree search is as cheap
constexpr double kMaxRadiusKm = 500;          // the strong-convexity bound above holds within
constexpr std::size_t kMaxCandidates = 1024;  // past this the tree search is cheaper
constexpr std::size_t kRebuildSlack = 16;     // candidates added before a rebuild, at least

/** The plane the hull is taken in: axes u, v normal to the flight's centre direction. */
struct Plane {
  Vec3 u, v;
};

Vec3 normalised(Vec3 a) {
  const double r = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / r, a.y / r, a.z / r};
}

/** Axes normal to the centre of the points' bounding box (seen from the earth's centre). */
Plane plane_of(const TrackGeometry& g) {
  Vec3 lo = g.point(0), hi = g.point(0);
  for (std::int64_t i = 1; i < g.size(); ++i) {
    const Vec3& p = g.point(i);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 c = normalised({(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2});
  // The coordinate axis least aligned with c, made normal to it.
  const double ax = std::fabs(c.x), ay = std::fabs(c.y), az = std::fabs(c.z);
  Vec3 e = ax <= ay && ax <= az ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const double ec = e.x * c.x + e.y * c.y + e.z * c.z;
  const Vec3 u = normalised({e.x - ec * c.x, e.y - ec * c.y, e.z - ec * c.z});
  const Vec3 v{c.y * u.z - c.z * u.y, c.z * u.x - c.x * u.z, c.x * u.y - c.y * u.x};
  return {u, v};
}

/** The candidates: every fix added so far, less those proven never to be the furthest. */
class Candidates {
 public:
  Candidates(const TrackGeometry& g, const std::vector<double>& px, const std::vector<double>& py,
             double delta2, double eps_area)
      : g_(g), px_(px), py_(py), delta2_(delta2), eps_area_(eps_area) {}

  /** Adds fix i unless it is certified inside the last hull (then it is never the furthest);
   *  rebuilds when due. False when the candidates stay over kMaxCandidates. */
  bool add(std::int64_t i) {
    if (certified_inside(hull_, i)) return true;
    push(i);
    if (idx_.size() < rebuild_at_) return true;
    rebuild();
    rebuild_at_ = idx_.size() + idx_.size() / 2 + kRebuildSlack;
    return idx_.size() <= kMaxCandidates;
  }

  /** The furthest candidate from point p (the candidates hold the fix p is). */
  FurthestChord furthest(const Vec3& p) {
    const std::size_t m = idx_.size();
    buf_.resize(m);
    // chord2 of tree_queries.cpp, (dx dx + dy dy) + dz dz with dx = p.x - q.x: the same
    // operations lane by lane, so the same doubles.
    double best = 0;
    std::size_t j = 0;
#if defined(__SSE2__)
    const __m128d ax = _mm_set1_pd(p.x), ay = _mm_set1_pd(p.y), az = _mm_set1_pd(p.z);
    __m128d lane_best = _mm_setzero_pd();
    for (; j + 1 < m; j += 2) {
      const __m128d dx = _mm_sub_pd(ax, _mm_loadu_pd(&x_[j]));
      const __m128d dy = _mm_sub_pd(ay, _mm_loadu_pd(&y_[j]));
      const __m128d dz = _mm_sub_pd(az, _mm_loadu_pd(&z_[j]));
      const __m128d c2 =
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
      _mm_storeu_pd(&buf_[j], c2);
      lane_best = _mm_max_pd(lane_best, c2);
    }
    alignas(16) double lanes[2];
    _mm_store_pd(lanes, lane_best);
    best = std::max(lanes[0], lanes[1]);
#endif
    for (; j < m; ++j) {
      const double dx = p.x - x_[j], dy = p.y - y_[j], dz = p.z - z_[j];
      buf_[j] = dx * dx + dy * dy + dz * dz;
      best = std::max(best, buf_[j]);
    }
    // The first candidate at the largest chord, and a tie as the tree search sees one: another
    // point at other coordinates whose chord has the same root (only chords within 2^-48 of
    // the largest can).
    const double near = best - best * 0x1p-48;
    std::size_t arg = m;
    bool tied = false;
    for (std::size_t k = 0; k < m; ++k) {
      if (buf_[k] < near) continue;
      if (arg == m && buf_[k] == best) {
        arg = k;
      } else if (std::sqrt(buf_[k]) == std::sqrt(best)) {
        tied = true;  // the coordinates are compared below, once the first is known
      }
    }
    if (tied) {
      tied = false;
      for (std::size_t k = 0; k < m; ++k) {
        if (k == arg || buf_[k] < near || std::sqrt(buf_[k]) != std::sqrt(best)) continue;
        if (x_[k] != x_[arg] || y_[k] != y_[arg] || z_[k] != z_[arg]) tied = true;
      }
    }
    return {best, idx_[arg], tied};
  }

 private:
  void push(std::int64_t i) {
    const Vec3& p = g_.point(i);
    idx_.push_back(i);
    x_.push_back(p.x);
    y_.push_back(p.y);
    z_.push_back(p.z);
  }

  double orient(std::int64_t a, std::int64_t b, std::int64_t c) const {
    return (px_[b] - px_[a]) * (py_[c] - py_[a]) - (py_[b] - py_[a]) * (px_[c] - px_[a]);
  }
  double dist2(std::int64_t a, std::int64_t b) const {
    const double dx = px_[a] - px_[b], dy = py_[a] - py_[b];
    return dx * dx + dy * dy;
  }

  /** Whether fix q lies inside the fan triangle of hull h (counter-clockwise) that holds it,
   *  clear of its sides by the rounding margin and delta from each corner. */
  bool certified_inside(const std::vector<std::int64_t>& h, std::int64_t q) const {
    const std::size_t n = h.size();
    if (n < 3) return false;
    std::size_t lo = 1, hi = n - 1;  // orient(h0, h[lo], q) >= 0 > orient(h0, h[hi], q)
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (orient(h[0], h[mid], q) >= 0 ? lo : hi) = mid;
    }
    const std::int64_t a = h[0], b = h[lo], c = h[lo + 1];
    return orient(a, b, q) >= eps_area_ && orient(b, c, q) >= eps_area_ &&
           orient(c, a, q) >= eps_area_ && dist2(a, q) >= delta2_ && dist2(b, q) >= delta2_ &&
           dist2(c, q) >= delta2_;
  }

  /** Keeps the hull of the candidates and every point not certified inside it; one of each set
   *  of equal 3-D points (their chords are equal, so any one of them answers). */
  void rebuild() {
    struct Key {
      double px, py, x, y, z;
      std::int64_t i;
      auto tie() const { return std::tie(px, py, x, y, z, i); }
    };
    std::vector<Key> keys(idx_.size());
    for (std::size_t k = 0; k < idx_.size(); ++k) {
      const std::int64_t i = idx_[k];
      keys[k] = {px_[i], py_[i], x_[k], y_[k], z_[k], i};
    }
    std::sort(keys.begin(), keys.end(),
              [](const Key& a, const Key& b) { return a.tie() < b.tie(); });
    std::vector<std::int64_t> uniq;
    uniq.reserve(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const Key &a = keys[k], *b = k > 0 ? &keys[k - 1] : nullptr;
      if (b != nullptr && a.x == b->x && a.y == b->y && a.z == b->z) continue;
      uniq.push_back(a.i);
    }
    // Andrew's monotone chain: lower then upper hull, counter-clockwise, collinear points out.
    std::vector<std::int64_t> h(2 * uniq.size() + 1);
    std::size_t k = 0;
    for (const std::int64_t i : uniq) {
      while (k >= 2 && orient(h[k - 2], h[k - 1], i) <= 0) --k;
      h[k++] = i;
    }
    for (std::size_t t = uniq.size() - 1, lower = k + 1; t-- > 0;) {
      while (k >= lower && orient(h[k - 2], h[k - 1], uniq[t]) <= 0) --k;
      h[k++] = uniq[t];
    }
    h.resize(uniq.size() <= 2 ? uniq.size() : k - 1);
    if (uniq.size() <= 2) std::copy(uniq.begin(), uniq.end(), h.begin());
    hull_ = h;
    std::vector<std::int64_t> on_hull = h;
    std::sort(on_hull.begin(), on_hull.end());
    idx_.clear();
    x_.clear();
    y_.clear();
    z_.clear();
    for (const std::int64_t i : uniq) {
      if (std::binary_search(on_hull.begin(), on_hull.end(), i) || !certified_inside(h, i)) {
        push(i);
      }
    }
  }

  const TrackGeometry& g_;
  const std::vector<double>& px_;
  const std::vector<double>& py_;
  double delta2_, eps_area_;
  std::size_t rebuild_at_ = kRebuildSlack;
  std::vector<std::int64_t> idx_;
  std::vector<std::int64_t> hull_;       // the hull at the last rebuild, counter-clockwise
  std::vector<double> x_, y_, z_, buf_;  // the candidates' 3-D points, and their chords
};

}  // namespace

bool furthest_chords_by_hull(const TrackGeometry& g, bool forward,
                             std::vector<FurthestChord>& out) {
  const std::int64_t n = g.size();
  if (n < kMinFixes) return false;
  const Plane pl = plane_of(g);
  std::vector<double> px(static_cast<std::size_t>(n)), py(static_cast<std::size_t>(n));
  double r2 = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& p = g.point(i);
    px[i] = p.x * pl.u.x + p.y * pl.u.y + p.z * pl.u.z;
    py[i] = p.x * pl.v.x + p.y * pl.v.y + p.z * pl.v.z;
    r2 = std::max(r2, px[i] * px[i] + py[i] * py[i]);
  }
  if (!(r2 <= kMaxRadiusKm * kMaxRadiusKm)) return false;
  const double diameter = std::max(1.0, 2 * std::sqrt(r2));
  // The orientation margin: products of coordinates within 500 km carry rounding under 1e-9 D^2.
  Candidates c(g, px, py, 1e-8 * diameter, 1e-9 * diameter * diameter);
  out.assign(static_cast<std::size_t>(n), FurthestChord{});
  for (std::int64_t s = 0; s < n; ++s) {
    const std::int64_t t = forward ? s : n - 1 - s;
    if (!c.add(t)) return false;
    out[t] = c.furthest(g.point(t));
  }
  return true;
}

}  // namespace optiline::xc
