#pragma once
/** Shards: a deterministic, balanced subset of a batch's items for one of N independent
 *  processes (cluster array tasks), the same on every machine and every run. */
#include <cstddef>
#include <string>
#include <vector>

#include "batch/batch_input.hpp"

namespace optiline::batch {

/** Shard `index` (1-based) of `count`. */
struct Shard {
  int index = 1;  ///< 1..count
  int count = 1;  ///< number of shards (1: the whole batch)
};

/** Parses "I/N" (1 <= I <= N). Throws core::InputError naming `where`. */
Shard parse_shard(const std::string& text, const std::string& where);

/** The items of `shard`: all items ordered by stable_hash64 of (file, rules, claim) (ties by
 *  index), every count-th of them starting at index-1, returned in batch order. Shard sizes
 *  differ by at most one; the assignment depends only on the item strings, so every machine
 *  given the same INPUT arguments picks the same subset, and the shards partition the batch. */
std::vector<BatchItem> select_shard(const std::vector<BatchItem>& items, const Shard& shard);

}  // namespace optiline::batch
