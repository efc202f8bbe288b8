// The search record (search_trace.hpp).
#include "xc/search_trace.hpp"

#include <algorithm>

namespace optiline::xc {

SearchTrace::SearchTrace(bool enabled, const TrackGeometry& g, const BoxTree& tree,
                         const RuleSet& rules, std::size_t max_nodes, std::size_t max_samples)
    : enabled_(enabled), tree_(tree), rules_(rules), nodes_(max_nodes), samples_(max_samples) {
  if (!enabled_) return;
  const std::int64_t slots = tree_.slots(), L = tree_.leaves();
  latlon_boxes_.assign(slots, model::XcBox{90, -90, 180, -180, 0, -1});
  for (std::int64_t i = 0; i < g.size(); ++i) {
    const geo::LatLon p = g.latlon(i);
    latlon_boxes_[L + i] = {p.lat_deg, p.lat_deg, p.lon_deg, p.lon_deg, i, i};
  }
  for (std::int64_t k = L - 1; k >= 1; --k) {
    model::XcBox& b = latlon_boxes_[k];
    for (const model::XcBox& c : {latlon_boxes_[2 * k], latlon_boxes_[2 * k + 1]}) {
      if (c.last < c.first) continue;
      b.lat_min = std::min(b.lat_min, c.lat_min);
      b.lat_max = std::max(b.lat_max, c.lat_max);
      b.lon_min = std::min(b.lon_min, c.lon_min);
      b.lon_max = std::max(b.lon_max, c.lon_max);
    }
    b.first = tree_.first(k);
    b.last = tree_.last(k);
  }
}

void SearchTrace::record(const BBNode& n, model::XcNodeOutcome outcome) {
  if (!enabled_ || !nodes_.want()) return;
  model::XcSearchNode s;
  // The node is shown as the first type still alive in it, or (pruned for all) the first type
  // of its family.
  std::size_t t = 0;
  if (n.alive) {
    while (!((n.alive >> t) & 1u)) ++t;
  } else {
    while (t + 1 < rules_.types.size() && family_of(rules_.types[t].kind) != n.family) ++t;
  }
  s.type = rules_.types[t].code;
  for (int i = 0; i < ranges(n); ++i) s.boxes.push_back(latlon_boxes_[n.r[i]]);
  s.bound = n.key;
  s.outcome = outcome;
  nodes_.keep(std::move(s));
}

void SearchTrace::sample_bound(std::int64_t nodes, double incumbent, double best_queued) {
  if (!enabled_ || !samples_.want()) return;
  samples_.keep(model::XcBoundSample{nodes, std::max(incumbent, best_queued), incumbent});
}

}  // namespace optiline::xc
