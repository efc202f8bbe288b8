#include "batch/shard.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <utility>

#include "batch/content_hash.hpp"
#include "core/errors.hpp"

namespace optiline::batch {

Shard parse_shard(const std::string& text, const std::string& where) {
  const auto slash = text.find('/');
  Shard s;
  auto number = [](std::string_view part, int& out) {
    const auto* end = part.data() + part.size();
    auto [p, ec] = std::from_chars(part.data(), end, out);
    return !part.empty() && ec == std::errc() && p == end;
  };
  const std::string_view t(text);
  if (slash == std::string::npos || !number(t.substr(0, slash), s.index) ||
      !number(t.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw core::InputError(where, "expected I/N with 1 <= I <= N (e.g. 3/8), got \"" + text + "\"");
  }
  return s;
}

std::vector<BatchItem> select_shard(const std::vector<BatchItem>& items, const Shard& shard) {
  if (shard.count == 1) return items;
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  order.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const BatchItem& it = items[i];
    order.emplace_back(stable_hash64(it.file + "\n" + it.rules + "\n" + it.claim), i);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> picked;
  for (std::size_t k = static_cast<std::size_t>(shard.index - 1); k < order.size();
       k += static_cast<std::size_t>(shard.count)) {
    picked.push_back(order[k].second);
  }
  std::sort(picked.begin(), picked.end());
  std::vector<BatchItem> out;
  out.reserve(picked.size());
  for (std::size_t i : picked) out.push_back(items[i]);
  return out;
}

}  // namespace optiline::batch
