#pragma once
// Loops that run on the OpenMP team only when there is a team to run on.
//
// libgomp enters its team machinery for every `#pragma omp parallel`, also when the team has one
// thread or the region's if() clause is false, and wakes the team's futex when the region ends:
// a quick flume run at --threads 1 made 390 000 futex system calls, about 10 % of its time
// (strace -c; docs/performance.md, round 4). These helpers call the loop body directly on the
// calling thread when one thread would run it anyway. The body is the same code either way, so
// results do not depend on which path ran (and, as before, not on the number of threads).
#include <cstddef>

#include <omp.h>

namespace scree {

// True when a loop of `items` items is worth the team: at least `min_items` and more than one
// OpenMP thread available.
inline bool use_team(std::size_t items, std::size_t min_items) {
  return items >= min_items && omp_get_max_threads() > 1;
}

// body(i) for i in [0, n), split statically over the team when `team`.
template <class Body>
void parallel_for_static(std::size_t n, bool team, const Body& body) {
  if (!team) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

// body(i) for i in [0, n), handed out in chunks of `chunk` when `team` (for uneven items).
template <class Body>
void parallel_for_dynamic(std::size_t n, bool team, int chunk, const Body& body) {
  if (!team) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(dynamic, chunk)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

// body(thread, threads) once on each thread of the team when `team`, else body(0, 1).
template <class Body>
void parallel_region(bool team, const Body& body) {
  if (!team) {
    body(std::size_t{0}, std::size_t{1});
    return;
  }
#pragma omp parallel
  body(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()));
}

}  // namespace scree
