#include "vedo/BroadPhase.hpp"

#include "CountingSort.hpp"
#include "vedo/Error.hpp"
#include "vedo/InteractionGroup.hpp"
#include "vedo/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

namespace vedo {

namespace {
// Whole cut-off lengths in `length`, at most 2^20 (the grid is coarsened to
// the body count anyway): bodies far apart, even at +-1e300, must neither
// overflow the conversion to an integer nor the product of three axes.
std::int64_t cellsAlong(Scalar length, Scalar cut) {
  const Scalar cells = std::floor(length / cut);
  constexpr Scalar kMost = Scalar(1 << 20);
  return cells < kMost ? std::int64_t(cells) : std::int64_t(kMost); // also inf and NaN
}
} // namespace

void BroadPhase::configure(const Setup& s) {
  s_ = s;
  images_.assign(1, Vec3::Zero());
  // 27 shifts; index 0 stays the zero shift so that non-periodic runs never
  // look anything up.
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        if (!x && !y && !z) continue;
        const Vec3 L = s_.hi - s_.lo;
        images_.push_back(Vec3(x * L.x(), y * L.y(), z * L.z()));
      }
  flippedImage_.assign(images_.size(), 0);
  for (std::uint32_t k = 1; k < images_.size(); ++k)
    for (std::uint32_t m = 1; m < images_.size(); ++m)
      if ((images_[m] + images_[k]).squaredNorm() == 0) flippedImage_[k] = m;
}

void BroadPhase::setLookup(std::vector<int> lookup, std::size_t nShapes, std::size_t nGroups) {
  lookup_ = std::move(lookup);
  nShapes_ = nShapes;
  nGroups_ = nGroups;
}

bool BroadPhase::moved(const BodyStore& b) const {
  if (ref_.size() != b.size()) return true;
  const std::size_t n = b.size();
  int any = 0;
#pragma omp parallel reduction(| : any) if (n > 8192)
  {
    const std::size_t nt = std::size_t(omp_get_num_threads()),
                      t = std::size_t(omp_get_thread_num());
    any = movedWithin(b, Index(n * t / nt), Index(n * (t + 1) / nt));
  }
  return any;
}

bool BroadPhase::movedWithin(const BodyStore& b, Index lo, Index hi) const {
  if (ref_.size() != b.size()) return true;
  const Scalar limit = 0.25 * s_.skin * s_.skin;
  bool any = false;
  for (Index k = lo; k < hi; ++k)
    // NaN compares false, so a non-finite position also triggers a rebuild,
    // where the health check names it.
    any |= !((b.x[k] - ref_[k]).squaredNorm() <= limit);
  if (any) return true;
  for (Index k : large_) {
    if (k < lo || k >= hi) continue;
    const Scalar r = b.radius[k];
    const Scalar c = std::min<Scalar>(1.0, std::abs(b.q[k].dot(refQ_[k])));
    const Scalar angle = 2 * std::acos(c);
    if (angle > 0 && (!std::isfinite(r) || angle * r > 0.5 * s_.skin)) return true;
  }
  return false;
}

namespace {
std::uint64_t spread(std::uint64_t v) { // 21 bits -> every third bit
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}
} // namespace

std::vector<Index> BroadPhase::mortonOrder(const BodyStore& b) const {
  const std::size_t n = b.size();
  const bool parallel = n > 8192;
  Vec3 lo = Vec3::Constant(std::numeric_limits<Scalar>::infinity()), hi = -lo;
  Scalar rmax = 0;
#pragma omp parallel if (parallel)
  {
    Vec3 tlo = lo, thi = hi;
    Scalar trmax = 0;
#pragma omp for schedule(static) nowait
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(b.radius[k]) || !b.x[k].allFinite()) continue;
      tlo = tlo.cwiseMin(b.x[k]);
      thi = thi.cwiseMax(b.x[k]);
      trmax = std::max(trmax, b.radius[k]);
    }
    // Minima and maxima do not depend on the order they are taken in.
#pragma omp critical(vedo_morton_bounds)
    {
      lo = lo.cwiseMin(tlo);
      hi = hi.cwiseMax(thi);
      rmax = std::max(rmax, trmax);
    }
  }
  const Scalar cell = std::max<Scalar>(2 * rmax, 1e-300);
  // (code, id): ties (bodies in one Morton cell) go by id, so the order is a
  // function of positions and ids alone, not of the order before; a run
  // restored from a checkpoint re-sorts into exactly the same order.
  struct Key {
    std::uint64_t code;
    BodyId id;
    Index k;
  };
  std::vector<Key> key(n);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t k = 0; k < n; ++k) {
    std::uint64_t code = ~std::uint64_t(0); // large and unbounded bodies go last
    if (std::isfinite(b.radius[k]) && b.radius[k] <= largeLimit_ && b.x[k].allFinite()) {
      const Vec3 c = ((b.x[k] - lo) / cell).cwiseMax(0.0).cwiseMin(2097151.0);
      code = spread(std::uint64_t(c.x())) | spread(std::uint64_t(c.y())) << 1 |
             spread(std::uint64_t(c.z())) << 2;
    }
    key[k] = {code, b.id[k], Index(k)};
  }
  // Sorted by code with a radix sort over the bits that differ between the
  // bounded bodies (a few cells a side: two or three byte passes, where a
  // comparison sort took most of the rebuild's sorting time), the unbounded
  // ones after them, then runs of equal codes by id. Ids are unique, so the
  // order is total: the same whatever the order before.
  const std::uint64_t unbounded = ~std::uint64_t(0);
  std::uint64_t any = 0, all = unbounded;
  std::size_t bounded = 0;
  for (const Key& k : key)
    if (k.code != unbounded) {
      any |= k.code;
      all &= k.code;
      ++bounded;
    }
  std::vector<Key> tmp(n);
  {
    // The unbounded bodies go to the end, each part in its order.
    std::size_t front = 0, back = bounded;
    for (const Key& k : key) tmp[k.code != unbounded ? front++ : back++] = k;
    key.swap(tmp);
  }
  const std::uint64_t differ = any ^ all;
  for (int shift = 0; shift < 64; shift += 8) {
    if (!((differ >> shift) & 0xff)) continue; // every body has the same byte here
    std::size_t start[257] = {};
    for (std::size_t k = 0; k < bounded; ++k) ++start[((key[k].code >> shift) & 0xff) + 1];
    for (int d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (std::size_t k = 0; k < bounded; ++k) tmp[start[(key[k].code >> shift) & 0xff]++] = key[k];
    std::copy(tmp.begin(), tmp.begin() + std::ptrdiff_t(bounded), key.begin());
  }
  const auto byId = [](const Key& a, const Key& c) { return a.id < c.id; };
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first + 1;
    while (last < n && key[last].code == key[first].code) ++last;
    if (last - first > 1)
      std::sort(key.begin() + std::ptrdiff_t(first), key.begin() + std::ptrdiff_t(last), byId);
    first = last;
  }
  std::vector<Index> perm(n);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::size_t k = 0; k < n; ++k) perm[k] = key[k].k;
  return perm;
}

void BroadPhase::wrap(BodyStore& b) const {
  for (int d = 0; d < 3; ++d) {
    if (!s_.periodic[d]) continue;
    const Scalar L = s_.hi[d] - s_.lo[d];
    for (std::size_t k = 0; k < b.size(); ++k) {
      Scalar& x = b.x[k][d];
      if (x < s_.lo[d] || x >= s_.hi[d]) {
        const Scalar shift = std::floor((x - s_.lo[d]) / L) * L;
        x -= shift;
        b.x0[k][d] -= shift; // keeps prescribed laws continuous
      }
    }
  }
}

void BroadPhase::classify(const BodyStore& b, const BodyStore* more) {
  classified_ = true;
  // "Large" bodies (walls, sieves, unbounded planes, bodies much bigger than
  // the typical one) are tested against small ones by their surface distance
  // instead of being binned, which would make every cell huge.
  std::vector<Scalar> r;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (std::isfinite(b.radius[k])) r.push_back(b.radius[k]);
  // `more`: bodies that enter later (insertion) count as the typical ones too.
  if (more)
    for (Scalar x : more->radius)
      if (std::isfinite(x)) r.push_back(x);
  Scalar median = 0;
  if (!r.empty()) {
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    median = r[r.size() / 2];
  }
  largeLimit_ = 4 * median;
}

void BroadPhase::build(const BodyStore& b, const std::vector<ShapeKind>& shapes,
                       std::vector<InteractionGroup>& groups) {
  const std::size_t n = b.size();
  if (!classified_) classify(b);
  small_.clear();
  large_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isfinite(b.radius[k]) && b.radius[k] <= largeLimit_)
      small_.push_back(Index(k));
    else
      large_.push_back(Index(k));
  }
  for (auto& g : groups)
    if (!g.bonded) g.pairs.clear();

  Scalar rmax = 0, gapMax = 0;
  for (Index k : small_) rmax = std::max(rmax, b.radius[k]);
  for (auto& g : groups)
    if (!g.bonded && std::isfinite(g.maxGap)) gapMax = std::max(gapMax, g.maxGap);
  const Scalar margin = s_.skin;

  // Pairs are found in parallel into per-thread lists over contiguous ranges
  // of bodies and joined in thread order: the same lists as a serial search,
  // for any thread count.
  const int nt = small_.size() > 4096 ? omp_get_max_threads() : 1;
  const std::size_t ng = groups.size();
  // One padded list per (thread, group), kept across builds: a list's header
  // is written at every push and must not share a cache line with another
  // thread's (that cost more than the search itself on two CPUs).
  found_.resize(std::max(found_.size(), std::size_t(nt) * ng));
  auto join = [&]() {
    for (std::size_t t = 0; t < std::size_t(nt); ++t)
      for (std::size_t g = 0; g < ng; ++g) {
        std::vector<PairRef>& l = found_[t * ng + g].pairs;
        groups[g].pairs.insert(groups[g].pairs.end(), l.begin(), l.end());
        l.clear();
      }
  };
  // The pairs of `parts` lists (segment(t): a [first, last) pair of pointers)
  // into `to`, ordered by first body, those of one first body in the lists'
  // order: a counting sort, each part counted and placed by its own thread.
  auto sortByFirst = [&](int parts, auto segment, PairRef* to) {
    stableCountingSort(
        parts, segment, n, [](const PairRef& q) { return std::size_t(q.i); },
        [to](std::size_t at, const PairRef& q) { to[at] = q; }, sortStart_, sortCount_);
  };
  // The threads' lists joined by first body (a pair found from its second
  // body comes out reversed, see emit).
  auto joinByFirst = [&]() {
    for (std::size_t g = 0; g < ng; ++g) {
      std::size_t total = 0;
      for (std::size_t t = 0; t < std::size_t(nt); ++t) total += found_[t * ng + g].pairs.size();
      if (total == 0) continue;
      std::vector<PairRef>& out = groups[g].pairs;
      const std::size_t base = out.size();
      out.resize(base + total);
      sortByFirst(
          nt,
          [&](std::size_t t) {
            const std::vector<PairRef>& l = found_[t * ng + g].pairs;
            return std::make_pair(l.data(), l.data() + l.size());
          },
          out.data() + base);
      for (std::size_t t = 0; t < std::size_t(nt); ++t) found_[t * ng + g].pairs.clear();
    }
  };
  auto emit = [&](Index i, Index j, std::uint32_t image) {
    const int code = groupOf(b.shape[i], b.shape[j], b.group[i], b.group[j]);
    if (code < 0) return;
    const InteractionGroup& g = groups[std::size_t(code >> 1)];
    std::vector<PairRef>& out =
        found_[std::size_t(nt > 1 ? omp_get_thread_num() : 0) * ng + std::size_t(code >> 1)].pairs;
    if (g.bonded) return;
    if (b.invMass[i] == 0 && b.invMass[j] == 0) return; // neither can respond
    // j goes first when it has the group's first shape or, between bodies of
    // one shape, the lower id: a pair's orientation is then a function of the
    // two ids alone, so its history (kept in i's frame, keyed by the ids in
    // order) is found again after any re-sort.
    const bool swap = (code & 1) || (g.shapeA == g.shapeB && b.id[j] < b.id[i]);
    // Selected, not branched on: between bodies of one shape it is a coin flip.
    const Index first = swap ? j : i, second = swap ? i : j;
    out.push_back(
        {first, second, swap && image ? flippedImage_[image] : image}); // the shift flips sign
  };
  auto gapOf = [&](Index i, Index j) {
    const int code = groupOf(b.shape[i], b.shape[j], b.group[i], b.group[j]);
    return code < 0 ? -1.0 : groups[std::size_t(code >> 1)].maxGap;
  };

  // Linked cells over the small bodies.
  if (!small_.empty()) {
    const Scalar cut = 2 * rmax + margin + gapMax;
    Vec3 lo = Vec3::Constant(std::numeric_limits<Scalar>::infinity()), hi = -lo;
    for (Index k : small_) {
      if (!b.x[k].allFinite())
        throw SimulationFault("body id " + std::to_string(b.id[k]) + " has a non-finite position");
      lo = lo.cwiseMin(b.x[k]);
      hi = hi.cwiseMax(b.x[k]);
    }
    std::array<std::int64_t, 3> dims{};
    Vec3 cell;
    for (int d = 0; d < 3; ++d) {
      if (s_.periodic[d]) {
        lo[d] = s_.lo[d];
        hi[d] = s_.hi[d];
        dims[d] = cellsAlong(hi[d] - lo[d], cut);
        if (dims[d] < 3)
          throw Error("the periodic cell along axis " + std::string(1, "xyz"[d]) +
                      " is shorter than three neighbour-search cells (" + std::to_string(3 * cut) +
                      " m); enlarge it");
      } else {
        dims[d] = std::max<std::int64_t>(1, cellsAlong(hi[d] - lo[d], cut) + 1);
      }
    }
    // A few far-flung bodies, or a periodic cell much larger than what its
    // bodies fill, must not make the grid explode: coarsen it (a periodic
    // axis keeps at least three cells, so a cell still spans the cut-off).
    const std::int64_t cap = std::max<std::int64_t>(64, 4 * std::int64_t(small_.size()));
    for (bool coarser = true; coarser && dims[0] * dims[1] * dims[2] > cap;) {
      coarser = false;
      for (int d = 0; d < 3; ++d) {
        const std::int64_t least = s_.periodic[d] ? 3 : 1;
        if (dims[d] > least) {
          dims[d] = std::max(least, (dims[d] + 1) / 2);
          coarser = true;
        }
      }
    }
    for (int d = 0; d < 3; ++d)
      cell[d] = s_.periodic[d] ? (hi[d] - lo[d]) / Scalar(dims[d])
                               : std::max(cut, (hi[d] - lo[d]) / Scalar(dims[d]) * (1 + 1e-12));
    const std::size_t ncell = std::size_t(dims[0] * dims[1] * dims[2]);
    const std::size_t ns = small_.size();
    cellOf_.resize(ns);
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1)
    for (std::size_t s = 0; s < ns; ++s) {
      const Vec3& x = b.x[small_[s]];
      std::int64_t c[3];
      for (int d = 0; d < 3; ++d)
        c[d] = std::clamp<std::int64_t>(std::int64_t((x[d] - lo[d]) / cell[d]), 0, dims[d] - 1);
      cellOf_[s] = std::size_t((c[2] * dims[1] + c[1]) * dims[0] + c[0]);
    }
    // Each cell's bodies in index order (the search relies on it). By one
    // thread: with about one body per cell, sharing out the counts of every
    // cell cost more than it saved (settle 10k: 0.0018 against 0.0014 s).
    cellBodies_.resize(ns);
    const Index* smallAt = small_.data();
    stableCountingSort(
        1, [&](std::size_t) { return std::make_pair(smallAt, smallAt + ns); }, ncell,
        [&](const Index& k) { return cellOf_[std::size_t(&k - smallAt)]; },
        [&](std::size_t at, Index k) { cellBodies_[at] = k; }, cellStart_, sortCount_);
    // Half stencil: the cell itself (j after i) and 13 forward neighbours.
    static const int stencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                       {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                       {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
    const Vec3 L = s_.hi - s_.lo;
    // The stencil as offsets in the cell index, for cells away from the grid's
    // faces (most of them): no bounds, no periodic images.
    std::int64_t offset[13];
    for (int k = 0; k < 13; ++k)
      offset[k] = (stencil[k][2] * dims[1] + stencil[k][1]) * dims[0] + stencil[k][0];
    // Only a candidate within the largest reach any pair can have is looked
    // up (its group, its own reach): most candidates in the stencil are not.
    const Scalar reachMax = rmax + margin + gapMax;
    // Tests j as a neighbour of i seen at xi; returns nothing, emits the pair.
    const auto consider = [&](Index i, const Vec3& xi, Index j, std::uint32_t image) {
      const Scalar d2 = (xi - b.x[j]).squaredNorm();
      const Scalar outer = b.radius[i] + reachMax;
      if (!(d2 < outer * outer)) return;
      const Scalar gmax = gapOf(i, j);
      if (gmax < 0) return;
      const Scalar reach = b.radius[i] + b.radius[j] + margin + gmax;
      if (d2 < reach * reach) emit(i, j, image);
    };
    // Walk the bodies in memory order (Morton order after a re-sort), so that
    // the pair list is ordered by i and the detector's accesses stay local.
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1)
    for (std::size_t si = 0; si < small_.size(); ++si) {
      const Index i = small_[si];
      const std::size_t c = cellOf_[si];
      const std::int64_t cx = std::int64_t(c % std::size_t(dims[0]));
      const std::int64_t cy = std::int64_t((c / std::size_t(dims[0])) % std::size_t(dims[1]));
      const std::int64_t cz = std::int64_t(c / std::size_t(dims[0] * dims[1]));
      const Vec3& xi0 = b.x[i];
      // Same cell: bodies after i (cells list their bodies in index order).
      for (std::size_t e = cellStart_[c]; e < cellStart_[c + 1]; ++e) {
        const Index j = cellBodies_[e];
        if (j > i) consider(i, xi0, j, 0);
      }
      if (cx > 0 && cy > 0 && cz > 0 && cx + 1 < dims[0] && cy + 1 < dims[1] && cz + 1 < dims[2]) {
        for (const std::int64_t off : offset) {
          const std::size_t c2 = std::size_t(std::int64_t(c) + off);
          for (std::size_t e = cellStart_[c2]; e < cellStart_[c2 + 1]; ++e)
            consider(i, xi0, cellBodies_[e], 0);
        }
        continue;
      }
      for (const auto& st : stencil) {
        std::int64_t nc[3] = {cx + st[0], cy + st[1], cz + st[2]};
        int shift[3] = {0, 0, 0};
        bool inside = true;
        for (int d = 0; d < 3; ++d) {
          if (nc[d] >= 0 && nc[d] < dims[d]) continue;
          if (!s_.periodic[d]) {
            inside = false;
            break;
          }
          // The neighbour cell lies across the periodic boundary: j's image
          // is shifted by one cell length.
          shift[d] = nc[d] < 0 ? -1 : 1;
          nc[d] = (nc[d] + dims[d]) % dims[d];
        }
        if (!inside) continue;
        const std::size_t c2 = std::size_t((nc[2] * dims[1] + nc[1]) * dims[0] + nc[0]);
        const std::uint32_t image = imageIndex(shift[0], shift[1], shift[2]);
        const Vec3 xi = b.x[i] - Vec3(shift[0] * L.x(), shift[1] * L.y(), shift[2] * L.z());
        for (std::size_t e = cellStart_[c2]; e < cellStart_[c2 + 1]; ++e)
          consider(i, xi, cellBodies_[e], image);
      }
    }
  }

  joinByFirst();

  // Large bodies against small ones by surface distance, and among themselves.
  // One pass over the small bodies for all the large ones: the pairs come out
  // ordered by the small body, as the pair lists want them.
  if (!large_.empty() && !small_.empty()) {
    struct Surface {
      Index k;
      const DiscreteObjectType* type;
      const Scalar* row;
    };
    std::vector<Surface> surfaces;
    for (Index L : large_) {
      const ShapeKind& sk = shapes[b.shape[L]];
      surfaces.push_back({L, sk.type.get(), sk.table.row(b.shapeRow[L])});
    }
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1)
    for (std::size_t k = 0; k < small_.size(); ++k) {
      const Index s = small_[k];
      for (const Surface& L : surfaces) {
        const Scalar gmax = gapOf(s, L.k);
        if (gmax < 0) continue;
        if (b.invMass[s] == 0 && b.invMass[L.k] == 0) continue;
        if (L.type->surfaceWithin(b, L.k, L.row, b.x[s], b.radius[s] + margin + gmax))
          emit(s, L.k, 0);
      }
    }
    join();
  }
  for (std::size_t a = 0; a < large_.size(); ++a)
    for (std::size_t c = a + 1; c < large_.size(); ++c) {
      const Index i = large_[a], j = large_[c];
      const Scalar gmax = gapOf(i, j);
      if (gmax < 0) continue;
      const Scalar reach = b.radius[i] + b.radius[j] + margin + gmax;
      if (!std::isfinite(reach) || (b.x[i] - b.x[j]).squaredNorm() < reach * reach) emit(i, j, 0);
    }
  join();

  // A group that got pairs from both passes (large and small bodies of one
  // shape) is sorted again: every searched list leaves ordered by first body.
  for (auto& g : groups) {
    const auto byI = [](const PairRef& p, const PairRef& q) { return p.i < q.i; };
    if (g.bonded || std::is_sorted(g.pairs.begin(), g.pairs.end(), byI)) continue;
    std::vector<PairRef> all;
    all.swap(g.pairs);
    g.pairs.resize(all.size());
    sortByFirst(
        1, [&](std::size_t) { return std::make_pair(all.data(), all.data() + all.size()); },
        g.pairs.data());
  }
  keepReference(b);
  ++rebuilds_;
}

void BroadPhase::renumber(const BodyStore& b, const std::vector<Index>& where) {
  keepReference(b);
  const std::int64_t ns = std::int64_t(small_.size());
#pragma omp parallel for schedule(static) if (ns > 8192)
  for (std::int64_t s = 0; s < ns; ++s) small_[std::size_t(s)] = where[small_[std::size_t(s)]];
  for (Index& k : large_) k = where[k];
  cellBodies_.clear(); // rebuilt with the next build
}

void BroadPhase::keepReference(const BodyStore& b) {
  const std::size_t n = b.size();
  ref_.resize(n);
  refQ_.resize(n);
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::size_t k = 0; k < n; ++k) {
    ref_[k] = b.x[k];
    refQ_[k] = b.q[k];
  }
}

std::uint32_t BroadPhase::imageIndex(int sx, int sy, int sz) const {
  if (!sx && !sy && !sz) return 0;
  const int k = (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1); // 0..26 with 13 = zero
  return std::uint32_t(k < 13 ? k + 1 : k);
}

std::uint32_t BroadPhase::nearestImage(const Vec3& xi, const Vec3& xj) const {
  std::uint32_t best = 0;
  Scalar bd = (xi - xj).squaredNorm();
  for (std::uint32_t m = 1; m < images_.size(); ++m) {
    const Scalar d = (xi - (xj + images_[m])).squaredNorm();
    if (d < bd) {
      bd = d;
      best = m;
    }
  }
  return best;
}

} // namespace vedo
