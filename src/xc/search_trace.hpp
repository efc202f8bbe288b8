#pragma once
/** The record of one XC search for the search plate: a bounded, evenly spread sample of the
 *  nodes (their boxes in lat/lon, bound and fate) and of the bound against the incumbent. */
#include <cstdint>
#include <vector>

#include "model/xc_score.hpp"
#include "xc/box_tree.hpp"
#include "xc/rules.hpp"
#include "xc/search_node.hpp"

namespace optiline::xc {

/** Keeps every stride-th item, halving the kept set and doubling the stride when full, so a
 *  trace of any length is a deterministic, evenly spread sample of bounded size. */
template <typename T>
class Sampler {
 public:
  explicit Sampler(std::size_t cap) : cap_(cap < 2 ? 2 : cap) {}
  /** Whether the next item is to be kept (counts it). */
  bool want() noexcept { return (seen_++ % stride_) == 0; }
  /** Keeps an item that want() asked for. */
  void keep(T item) {
    items_.push_back(std::move(item));
    if (items_.size() >= cap_) {
      std::vector<T> half;
      for (std::size_t i = 0; i < items_.size(); i += 2) half.push_back(std::move(items_[i]));
      items_ = std::move(half);
      stride_ *= 2;
    }
  }
  /** The kept items. */
  std::vector<T> take() { return std::move(items_); }

 private:
  std::size_t cap_;
  std::uint64_t seen_ = 0, stride_ = 1;
  std::vector<T> items_;
};

/** Sampled nodes and bound history of one search (does nothing unless enabled). */
class SearchTrace {
 public:
  /** A trace of at most `max_nodes` nodes and `max_samples` bound samples; disabled: no-op. */
  SearchTrace(bool enabled, const TrackGeometry& g, const BoxTree& tree, const RuleSet& rules,
              std::size_t max_nodes, std::size_t max_samples);
  /** Whether anything is recorded. */
  bool enabled() const noexcept { return enabled_; }
  /** Records node `n` with its fate (sampled). */
  void record(const BBNode& n, model::XcNodeOutcome outcome);
  /** Records the best queued bound against the incumbent after `nodes` expansions (sampled). */
  void sample_bound(std::int64_t nodes, double incumbent, double best_queued);
  /** The sampled nodes. */
  std::vector<model::XcSearchNode> take_nodes() { return nodes_.take(); }
  /** The sampled bound history. */
  std::vector<model::XcBoundSample> take_samples() { return samples_.take(); }

 private:
  bool enabled_;
  const BoxTree& tree_;
  const RuleSet& rules_;
  std::vector<model::XcBox> latlon_boxes_;  // per tree node
  Sampler<model::XcSearchNode> nodes_;
  Sampler<model::XcBoundSample> samples_;
};

}  // namespace optiline::xc
