// A stable counting sort shared out between threads: the neighbour search's
// cell lists and pair lists and the contact history's table are all ordered
// by a small integer key (a cell, a body). Internal to the SDK: not installed.
#pragma once

#include <omp.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace vedo {

// Sorts the items of nt segments, one per thread and taken in turn as the
// input order, by key(item) in [0, nkeys): put(position, item) receives every
// item, and start[k] .. start[k + 1] are then the positions of key k, holding
// its items in input order. That is the serial result for any thread count.
// segment(t) gives thread t's items as a [first, last) pair of pointers;
// count is scratch the caller keeps across calls. Call it outside a parallel
// region.
template <class Segment, class Key, class Put>
void stableCountingSort(int nt, Segment segment, std::size_t nkeys, Key key, Put put,
                        std::vector<std::size_t>& start,
                        std::vector<std::vector<std::size_t>>& count) {
  const std::size_t T = std::size_t(nt);
  if (count.size() < T) count.resize(T);
  start.resize(nkeys + 1);
  std::vector<std::size_t> before(T + 1, 0); // items of the keys of the threads before
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    const std::size_t t = std::size_t(omp_get_thread_num());
    std::vector<std::size_t>& own = count[t];
    own.assign(nkeys, 0);
    const auto items = segment(t);
    for (auto p = items.first; p != items.second; ++p) ++own[key(*p)];
#pragma omp barrier
    // Each thread places a range of keys: all threads' items of them.
    const std::size_t k0 = nkeys * t / T, k1 = nkeys * (t + 1) / T;
    std::size_t sum = 0;
    for (std::size_t k = k0; k < k1; ++k)
      for (std::size_t u = 0; u < T; ++u) sum += count[u][k];
    before[t + 1] = sum;
#pragma omp barrier
    std::size_t at = 0;
    for (std::size_t u = 0; u <= t; ++u) at += before[u];
    for (std::size_t k = k0; k < k1; ++k) {
      start[k] = at;
      for (std::size_t u = 0; u < T; ++u) {
        const std::size_t c = count[u][k];
        count[u][k] = at; // now where thread u's next item of key k goes
        at += c;
      }
    }
    if (t + 1 == T) start[nkeys] = at;
#pragma omp barrier
    for (auto p = items.first; p != items.second; ++p) put(own[key(*p)]++, *p);
  }
}

} // namespace vedo
