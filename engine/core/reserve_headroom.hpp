#pragma once
// Growth with headroom for arrays rebuilt at every neighbour-list rebuild.
//
// std::vector::assign(n, value) with n above the capacity allocates exactly n, so a count that
// creeps up by a few from one rebuild to the next (listed pairs, touching contacts, grid cells)
// would allocate at every rebuild. Reserving an eighth more when the array must grow makes such
// growth rare, at most 12.5 % of the array in memory (docs/performance.md, round 4).
#include <cstddef>
#include <vector>

namespace scree {

template <class T>
void reserve_headroom(std::vector<T>& v, std::size_t n) {
  if (n > v.capacity()) v.reserve(n + n / 8);
}

// v becomes n copies of value, growing with headroom.
template <class T>
void assign_with_headroom(std::vector<T>& v, std::size_t n, const T& value) {
  reserve_headroom(v, n);
  v.assign(n, value);
}

}  // namespace scree
