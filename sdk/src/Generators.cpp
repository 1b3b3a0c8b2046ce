#include "vedo/Generators.hpp"

#include "vedo/Error.hpp"
#include "vedo/Random.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace vedo {

LatticeType latticeType(const std::string& name) {
  if (name == "sc" || name == "simple-cubic") return LatticeType::SimpleCubic;
  if (name == "fcc") return LatticeType::FCC;
  if (name == "hcp") return LatticeType::HCP;
  throw Error("unknown lattice type '" + name + "'; " + suggest(name, {"sc", "fcc", "hcp"}));
}

std::vector<Vec3> latticeSites(LatticeType type, const Vec3& origin, Scalar a,
                               const std::array<int, 3>& n) {
  std::vector<Vec3> out;
  if (type == LatticeType::SimpleCubic) {
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) out.push_back(origin + a * Vec3(i, j, k));
  } else if (type == LatticeType::FCC) {
    const Scalar c = a * std::sqrt(2.0); // cubic cell edge for nearest distance a
    const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          for (const auto& b : basis) out.push_back(origin + c * (Vec3(i, j, k) + b));
  } else {
    // hcp: hexagonal layers A B A B, rows offset by half a spacing.
    const Scalar dy = a * std::sqrt(3.0) / 2, dz = a * std::sqrt(2.0 / 3.0);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Scalar sx = (j % 2) * 0.5 * a + (k % 2) * 0.5 * a;
          const Scalar sy = (k % 2) * dy / 3;
          out.push_back(origin + Vec3(i * a + sx, j * dy + sy, k * dz));
        }
  }
  return out;
}

std::vector<Vec3> randomFill(const Vec3& lo, const Vec3& hi, const std::vector<Scalar>& radii,
                             std::uint64_t seed, Scalar minGap) {
  if (radii.empty()) return {};
  // Place the largest first: it is the hardest to fit.
  std::vector<std::size_t> order(radii.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  const Scalar rmax = radii[order.front()];
  const Scalar cell = 2 * rmax + minGap;
  auto key = [&](const Vec3& p) {
    const std::int64_t ix = std::int64_t(std::floor((p.x() - lo.x()) / cell));
    const std::int64_t iy = std::int64_t(std::floor((p.y() - lo.y()) / cell));
    const std::int64_t iz = std::int64_t(std::floor((p.z() - lo.z()) / cell));
    return std::array<std::int64_t, 3>{ix, iy, iz};
  };
  auto hash = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return std::uint64_t(x) * 73856093ull ^ std::uint64_t(y) * 19349663ull ^
           std::uint64_t(z) * 83492791ull;
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  std::vector<Vec3> pos(radii.size());
  std::uint64_t state = seed;
  for (std::size_t k : order) {
    const Scalar r = radii[k];
    Vec3 a, b;
    for (int d = 0; d < 3; ++d) {
      const bool flat = hi[d] - lo[d] <= 0;
      a[d] = flat ? lo[d] : lo[d] + r;
      b[d] = flat ? lo[d] : hi[d] - r;
      if (b[d] < a[d])
        throw Error("random fill: a body of radius " + std::to_string(r) +
                    " does not fit in the box");
    }
    bool placed = false;
    for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
      Vec3 p;
      for (int d = 0; d < 3; ++d) p[d] = a[d] + (b[d] - a[d]) * uniform01(state);
      const auto c = key(p);
      bool ok = true;
      for (int dx = -1; dx <= 1 && ok; ++dx)
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dz = -1; dz <= 1 && ok; ++dz) {
            auto it = grid.find(hash(c[0] + dx, c[1] + dy, c[2] + dz));
            if (it == grid.end()) continue;
            for (std::size_t o : it->second) {
              const Scalar need = r + radii[o] + minGap;
              if ((pos[o] - p).squaredNorm() < need * need) {
                ok = false;
                break;
              }
            }
          }
      if (ok) {
        pos[k] = p;
        grid[hash(c[0], c[1], c[2])].push_back(k);
        placed = true;
      }
    }
    if (!placed)
      throw Error(
          "random fill: could not place " + std::to_string(radii.size()) +
          " bodies without overlap; the box is too full (use a larger box or fewer bodies)");
  }
  return pos;
}

} // namespace vedo
