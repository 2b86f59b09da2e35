#pragma once
// Sums whose result does not depend on the number of OpenMP threads: the range is cut into
// fixed-size blocks (independent of the thread count), blocks are summed in parallel, and the
// block sums are added in order on one thread.
#include <cstddef>
#include <vector>

#include "core/parallel_for.hpp"

namespace scree {

inline constexpr std::size_t kSumBlock = 1024;

template <class Term>
double deterministic_sum(std::size_t n, Term term) {
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  std::vector<double> partial(blocks, 0.0);
  parallel_for_static(blocks, use_team(blocks, 2), [&](std::size_t b) {
    const std::size_t end = (b + 1) * kSumBlock < n ? (b + 1) * kSumBlock : n;
    double s = 0.0;
    for (std::size_t i = b * kSumBlock; i < end; ++i) s += term(i);
    partial[b] = s;
  });
  double total = 0.0;
  for (double s : partial) total += s;
  return total;
}

}  // namespace scree
