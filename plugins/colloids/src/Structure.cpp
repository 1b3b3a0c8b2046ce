#include "Structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vedo::colloids::structure {

std::vector<std::pair<std::uint32_t, std::uint32_t>>
neighbourPairs(const std::vector<Vec3>& x, const std::vector<Scalar>& r, Scalar gap) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const std::size_t n = x.size();
  if (n < 2) return out;
  Scalar rmax = 0;
  Vec3 lo = x[0], hi = x[0];
  for (std::size_t k = 0; k < n; ++k) {
    rmax = std::max(rmax, r[k]);
    lo = lo.cwiseMin(x[k]);
    hi = hi.cwiseMax(x[k]);
  }
  const Scalar cell = std::max<Scalar>(2 * rmax + gap, 1e-300);
  std::array<std::int64_t, 3> dims{};
  for (int d = 0; d < 3; ++d)
    dims[d] = std::min<std::int64_t>(std::int64_t((hi[d] - lo[d]) / cell) + 1, 1 << 20);
  auto coord = [&](const Vec3& p, int d) {
    return std::clamp<std::int64_t>(std::int64_t((p[d] - lo[d]) / cell), 0, dims[d] - 1);
  };
  // Bodies sorted by cell key; each cell's range found by binary search.
  std::vector<std::pair<std::int64_t, std::uint32_t>> key(n);
  for (std::size_t k = 0; k < n; ++k)
    key[k] = {(coord(x[k], 2) * dims[1] + coord(x[k], 1)) * dims[0] + coord(x[k], 0),
              std::uint32_t(k)};
  std::sort(key.begin(), key.end());
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t c[3] = {coord(x[k], 0), coord(x[k], 1), coord(x[k], 2)};
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= dims[0] || q[1] >= dims[1] ||
              q[2] >= dims[2])
            continue;
          const std::int64_t ck = (q[2] * dims[1] + q[1]) * dims[0] + q[0];
          auto it = std::lower_bound(key.begin(), key.end(), std::make_pair(ck, std::uint32_t(0)));
          for (; it != key.end() && it->first == ck; ++it) {
            const std::uint32_t m = it->second;
            if (m <= k) continue;
            if ((x[k] - x[m]).norm() - r[k] - r[m] < gap) out.emplace_back(std::uint32_t(k), m);
          }
        }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::uint32_t>
components(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [a, b] : pairs) {
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) parent[ra] = rb;
  }
  for (std::uint32_t k = 0; k < n; ++k) parent[k] = find(k);
  return parent;
}

std::vector<std::uint8_t> sediment(const std::vector<Vec3>& x, const std::vector<Scalar>& r,
                                   const Vec3& wallPoint, const Vec3& toward, Scalar linkGap) {
  const std::size_t n = x.size();
  auto pairs = neighbourPairs(x, r, linkGap);
  const std::uint32_t wall = std::uint32_t(n); // the wall as one more node
  for (std::size_t k = 0; k < n; ++k)
    if ((wallPoint - x[k]).dot(toward) - r[k] < linkGap) pairs.emplace_back(std::uint32_t(k), wall);
  const auto root = components(n + 1, pairs);
  std::vector<std::uint8_t> in(n);
  for (std::size_t k = 0; k < n; ++k) in[k] = root[k] == root[wall];
  return in;
}

Clusters clusters(const std::vector<Vec3>& x, const std::vector<Scalar>& r, Scalar contactGap) {
  Clusters c;
  const std::size_t n = x.size();
  if (n == 0) return c;
  const auto pairs = neighbourPairs(x, r, contactGap);
  std::vector<std::uint32_t> z(n, 0);
  for (const auto& [a, b] : pairs) {
    ++z[a];
    ++z[b];
  }
  const auto root = components(n, pairs);
  std::vector<std::uint32_t> size(n, 0);
  for (std::uint32_t k : root) ++size[k];
  c.meanCoordination = 2.0 * double(pairs.size()) / double(n);
  std::uint64_t members = 0, chainLike = 0;
  for (std::size_t k = 0; k < n; ++k) {
    c.largest = std::max(c.largest, size[k]);
    if (root[k] == k && size[k] >= 2) ++c.count;
    if (size[root[k]] >= 3) {
      ++members;
      if (z[k] <= 2) ++chainLike;
    }
  }
  c.chainFraction =
      members ? double(chainLike) / double(members) : std::numeric_limits<double>::quiet_NaN();
  return c;
}

} // namespace vedo::colloids::structure
