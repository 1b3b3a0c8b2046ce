// The kernel's shared counting sort (sdk/src/CountingSort.hpp, internal): for
// any number of threads and any split of the input into their segments, the
// serial stable sort.
#include "../../sdk/src/CountingSort.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace {

struct Item {
  std::size_t key;
  std::size_t serial; // input position: tells a stable order from another
};

} // namespace

TEST_CASE("stable counting sort: the serial stable order for any thread count and split",
          "[kernel]") {
  std::mt19937_64 rng(7);
  std::vector<std::vector<std::size_t>> count; // kept across calls, as the kernel does
  std::vector<std::size_t> start;
  for (int nt : {1, 2, 3, 4}) {
    for (std::size_t nkeys : {std::size_t(1), std::size_t(5), std::size_t(1000)}) {
      const std::size_t n = 3000;
      std::vector<Item> in(n);
      for (std::size_t k = 0; k < n; ++k) in[k] = {rng() % nkeys, k};
      // Uneven segments, one of them empty when there are several.
      std::vector<std::size_t> cut{0};
      for (int t = 1; t < nt; ++t) cut.push_back(t == 1 ? 0 : std::size_t(rng() % n));
      std::sort(cut.begin(), cut.end());
      cut.push_back(n);
      std::vector<Item> out(n, Item{~std::size_t(0), ~std::size_t(0)});
      vedo::stableCountingSort(
          nt,
          [&](std::size_t t) { return std::make_pair(in.data() + cut[t], in.data() + cut[t + 1]); },
          nkeys, [](const Item& a) { return a.key; },
          [&](std::size_t at, const Item& a) { out[at] = a; }, start, count);
      std::vector<Item> expect = in;
      std::stable_sort(expect.begin(), expect.end(),
                       [](const Item& a, const Item& b) { return a.key < b.key; });
      INFO(nt << " threads, " << nkeys << " keys");
      bool same = true;
      for (std::size_t k = 0; k < n; ++k)
        same = same && out[k].key == expect[k].key && out[k].serial == expect[k].serial;
      CHECK(same);
      REQUIRE(start.size() == nkeys + 1);
      CHECK(start[0] == 0);
      CHECK(start[nkeys] == n);
      bool bounds = true;
      for (std::size_t key = 0; key < nkeys; ++key)
        for (std::size_t at = start[key]; at < start[key + 1]; ++at)
          bounds = bounds && out[at].key == key;
      CHECK(bounds);
    }
  }
}
