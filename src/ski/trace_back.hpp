#pragma once
/** The DP's answer and trace-back (dp.hpp, "Answer"), written once for the serial, exact and
 *  OpenCL engines (internal to src/ski). */
#include <cstddef>
#include <limits>
#include <vector>

#include "ski/mesh.hpp"

namespace optiline::ski {

/** The last edge row's best edge (from node `i` to finish node `j`); i < 0 when none. */
struct BestLastEdge {
  int i = -1, j = -1;
  double t_s = std::numeric_limits<double>::infinity();
};

/** Least finite `time(i, j)` over i in [0, n_from), j in [0, n_to), scanning i ascending then j
 *  ascending with strict less-than (ties: lowest (i, j)). */
template <typename Time>
BestLastEdge best_last_edge(int n_from, int n_to, Time&& time) {
  BestLastEdge b;
  for (int i = 0; i < n_from; ++i) {
    for (int j = 0; j < n_to; ++j) {
      const double t = static_cast<double>(time(i, j));
      if (t < b.t_s) {
        b.t_s = t;
        b.i = i;
        b.j = j;
      }
    }
  }
  return b;
}

/** Node index per row of the line whose last edge is `last`, following back-pointers:
 *  `pred(e, from, to)` (a RowId and two ColumnIds) is the start node (in row e - 1) of the best
 *  predecessor of the edge from node `from` of row e to node `to` of row e + 1. Calls pred for
 *  e = rows - 2 down to 1. */
template <typename Pred>
std::vector<int> trace_back(int rows, const BestLastEdge& last, Pred&& pred) {
  std::vector<int> nodes(static_cast<std::size_t>(rows), 0);
  nodes[static_cast<std::size_t>(rows - 1)] = last.j;
  nodes[static_cast<std::size_t>(rows - 2)] = last.i;
  for (RowId e(rows - 2); e.value() >= 1; --e) {
    const ColumnId from(nodes[e.at()]), to(nodes[e.at() + 1]);
    const ColumnId before = pred(e, from, to);
    nodes[e.at() - 1] = before.value();
  }
  return nodes;
}

}  // namespace optiline::ski
