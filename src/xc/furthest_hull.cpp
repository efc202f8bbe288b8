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

/** chord2 of tree_queries.cpp, (dx dx + dy dy) + dz dz with dx = a.x - b.x: the same
 *  operations, so the same doubles. */
inline double chord2(const Vec3& a, const Vec3& b) noexcept {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

/** The furthest candidate from a point: its squared chord, its fix, and whether another
 *  position ties it (furthest_chords_by_hull). */
struct Furthest {
  double chord2;
  std::int64_t arg;
  bool tied;
};

/** The candidates: every fix added so far, less those proven never to be the furthest, in
 *  order of their chord from a reference point, longest first. A query from p scans them in
 *  that order and stops where the chord from the reference plus the reference's chord from p
 *  (the triangle inequality, with a margin far above rounding) cannot reach the best so far. */
class Candidates {
 public:
  Candidates(const TrackGeometry& g, const std::vector<double>& px, const std::vector<double>& py,
             double delta2, double eps_area)
      : g_(g), px_(px), py_(py), delta2_(delta2), eps_area_(eps_area), mark_(px.size(), 0) {}

  /** Adds fix i unless it is certified inside the last hull (then it is never the furthest);
   *  rebuilds when due. False when the candidates stay over kMaxCandidates. */
  bool add(std::int64_t i) {
    if (certified_inside(hull_, i)) return true;
    insert(i);
    if (c_.size() < rebuild_at_) return true;
    rebuild();
    rebuild_at_ = 2 * c_.size() + kRebuildSlack;
    return c_.size() <= kMaxCandidates;
  }

  /** The furthest candidate from point p (the candidates hold the fix p is). */
  Furthest furthest(const Vec3& p) {
    double slack = std::sqrt(chord2(ref_, p));
    // The reference follows the flight: once it is a sixteenth of the furthest chord away, the
    // scan would go deep, so the order is taken again from p.
    if (slack > last_root_ / 16) {
      reference(p);
      slack = 0;
    }
    seen_.resize(c_.size());
    double best = -1, root = -1;
    std::size_t m = 0;
    for (; m < c_.size(); ++m) {
      const Candidate& c = c_[m];
      if ((c.ref_km + slack) * (1 + 1e-9) + 1e-9 < root) break;  // nor any after it
      const double c2 = chord2(p, c.p);
      seen_[m] = c2;
      if (c2 > best) best = c2, root = std::sqrt(c2);
    }
    last_root_ = root;
    // The first candidate at the largest chord, and a tie as the tree search sees one: another
    // point at other coordinates whose chord has the same root (only chords within 2^-48 of
    // the largest can; every such candidate was scanned, its bound being at least its chord).
    const double near = best - best * 0x1p-48;
    std::size_t arg = 0;
    while (seen_[arg] != best) ++arg;
    bool tied = false;
    for (std::size_t k = 0; k < m; ++k) {
      if (k == arg || seen_[k] < near || std::sqrt(seen_[k]) != root) continue;
      const Vec3 &a = c_[k].p, &b = c_[arg].p;
      if (a.x != b.x || a.y != b.y || a.z != b.z) tied = true;
    }
    return {best, c_[arg].i, tied};
  }

 private:
  struct Candidate {
    Vec3 p;         // the fix's 3-D point
    double ref_km;  // its chord from the reference point
    std::int64_t i;
  };

  /** Inserts fix i at its place in the order. */
  void insert(std::int64_t i) {
    const Candidate c{g_.point(i), std::sqrt(chord2(ref_, g_.point(i))), i};
    const auto at = std::upper_bound(
        c_.begin(), c_.end(), c,
        [](const Candidate& a, const Candidate& b) { return a.ref_km > b.ref_km; });
    c_.insert(at, c);
  }

  /** Takes the order again from reference point r. */
  void reference(const Vec3& r) {
    ref_ = r;
    for (Candidate& c : c_) c.ref_km = std::sqrt(chord2(r, c.p));
    std::stable_sort(c_.begin(), c_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.ref_km > b.ref_km; });
  }

  double orient(std::int64_t a, std::int64_t b, std::int64_t c) const {
    return (px_[b] - px_[a]) * (py_[c] - py_[a]) - (py_[b] - py_[a]) * (px_[c] - px_[a]);
  }
  double dist2(std::int64_t a, std::int64_t b) const {
    const double dx = px_[a] - px_[b], dy = py_[a] - py_[b];
    return dx * dx + dy * dy;
  }

  /** Whether fix q lies inside the fan triangle of hull h (counter-clockwise) that holds it,
   *  clear of its sides by the rounding margin and delta from each corner. The triangle is found
   *  by bisection on the fan from h[0], unless the last one found (consecutive fixes are mostly
   *  in one) holds q's direction; any triangle that passes the test is a proof. */
  bool certified_inside(const std::vector<std::int64_t>& h, std::int64_t q) {
    const std::size_t n = h.size();
    if (n < 3) return false;
    std::size_t lo = fan_ + 1 < n ? fan_ : 1;
    if (!(orient(h[0], h[lo], q) >= 0 && orient(h[0], h[lo + 1], q) < 0)) {
      lo = 1;
      std::size_t hi = n - 1;  // orient(h0, h[lo], q) >= 0 > orient(h0, h[hi], q)
      while (hi - lo > 1) {
        const std::size_t mid = (lo + hi) / 2;
        (orient(h[0], h[mid], q) >= 0 ? lo : hi) = mid;
      }
      fan_ = lo;
    }
    const std::int64_t a = h[0], b = h[lo], c = h[lo + 1];
    return orient(a, b, q) >= eps_area_ && orient(b, c, q) >= eps_area_ &&
           orient(c, a, q) >= eps_area_ && dist2(a, q) >= delta2_ && dist2(b, q) >= delta2_ &&
           dist2(c, q) >= delta2_;
  }

  /** Keeps the hull of the candidates and every point not certified inside it; one of each set
   *  of equal 3-D points (their chords are equal, so any one of them answers). */
  void rebuild() {
    std::vector<Key>& keys = keys_;
    keys.resize(c_.size());
    for (std::size_t k = 0; k < c_.size(); ++k) keys[k] = {px_[c_[k].i], py_[c_[k].i], k};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
      return a.px < b.px || (a.px == b.px && (a.py < b.py || (a.py == b.py && a.k < b.k)));
    });
    // Equal 3-D points project alike, so they lie in one run of equal (px, py).
    std::vector<std::int64_t>& uniq = uniq_;
    uniq.clear();
    for (std::size_t k = 0, run = 0; k < keys.size(); ++k) {
      if (k == 0 || keys[k].px != keys[k - 1].px || keys[k].py != keys[k - 1].py) {
        run = uniq.size();
      }
      const Vec3& p = c_[keys[k].k].p;
      bool equal = false;
      for (std::size_t u = run; u < uniq.size() && !equal; ++u) {
        const Vec3& q = g_.point(uniq[u]);
        equal = p.x == q.x && p.y == q.y && p.z == q.z;
      }
      if (!equal) uniq.push_back(c_[keys[k].k].i);
    }
    // Andrew's monotone chain: lower then upper hull, counter-clockwise, collinear points out.
    std::vector<std::int64_t>& h = hull_;
    h.resize(2 * uniq.size() + 1);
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
    // Marks: 1 kept, 0 not (a duplicate, or certified inside); cleared again below.
    for (const std::int64_t i : uniq) mark_[i] = 1;
    for (const std::int64_t i : uniq) {
      if (!certified_inside(h, i)) mark_[i] = 2;  // 2: kept, not on the hull
    }
    for (const std::int64_t i : h) mark_[i] = 3;  // on the hull: kept
    std::size_t kept = 0;                         // in the order of c_: by chord from the reference
    for (const Candidate& c : c_) {
      if (mark_[c.i] >= 2) c_[kept++] = c;
    }
    c_.resize(kept);
    for (const std::int64_t i : uniq) mark_[i] = 0;
  }

  const TrackGeometry& g_;
  const std::vector<double>& px_;
  const std::vector<double>& py_;
  double delta2_, eps_area_;
  std::size_t rebuild_at_ = kRebuildSlack;
  std::vector<Candidate> c_;        // in order of ref_km, longest first
  std::vector<std::int64_t> hull_;  // the hull at the last rebuild, counter-clockwise
  std::size_t fan_ = 1;             // the fan triangle (hull_[0], hull_[fan_], ...) last found
  std::vector<double> seen_;        // the chords of the scanned candidates, in c_'s order
  // rebuild's scratch, kept so that its capacity is
  struct Key {
    double px, py;
    std::size_t k;  // the candidate's place in c_
  };
  std::vector<Key> keys_;
  std::vector<std::int64_t> uniq_;
  std::vector<char> mark_;  // per fix, rebuild's marks (all 0 between rebuilds)
  Vec3 ref_;                // the reference point of the order
  double last_root_ = 0;    // the last query's furthest chord, km
};

}  // namespace

bool furthest_chords_by_hull(const TrackGeometry& g, bool forward, std::vector<double>& chord2,
                             std::vector<std::int64_t>& arg, std::vector<char>& tied) {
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
  chord2.resize(static_cast<std::size_t>(n));
  arg.resize(static_cast<std::size_t>(n));
  tied.resize(static_cast<std::size_t>(n));
  for (std::int64_t s = 0; s < n; ++s) {
    const std::int64_t t = forward ? s : n - 1 - s;
    if (!c.add(t)) return false;
    const Furthest f = c.furthest(g.point(t));
    chord2[t] = f.chord2;
    arg[t] = f.arg;
    tied[t] = f.tied;
  }
  return true;
}

}  // namespace optiline::xc
