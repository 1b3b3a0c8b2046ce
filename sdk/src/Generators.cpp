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

namespace {

// Places spheres of the given radii one by one (largest first) at centres
// drawn by `draw` until one clears every body placed so far; `draw` returns
// false for a candidate outside the region. A hash grid of cell 2 rmax + gap
// keeps the clearance test local. Throws Error when the budget runs out.
// Every centre lies within `span` of `origin` on each axis.
template <class Draw>
std::vector<Vec3> fill(const Vec3& origin, const Vec3& span, const std::vector<Scalar>& radii,
                       std::uint64_t seed, Scalar minGap, const Draw& draw) {
  if (radii.empty()) return {};
  // Place the largest first: it is the hardest to fit.
  std::vector<std::size_t> order(radii.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  const Scalar rmax = radii[order.front()];
  const Scalar cell = 2 * rmax + minGap;
  // Cell indices are 64-bit integers with neighbours at +-1: a region of more
  // than 2^40 cells a side (1e19 m boxes did it) would overflow them, and
  // could not be filled in any case.
  constexpr Scalar kMaxCells = 1099511627776.0; // 2^40
  for (int d = 0; d < 3; ++d)
    if (!(std::isfinite(origin[d]) && span[d] >= 0 && span[d] / cell <= kMaxCells))
      throw Error("random fill: the region is " + std::to_string(span[d]) + " m along " +
                  std::string(1, "xyz"[d]) + ", more than 2^40 bodies of diameter " +
                  std::to_string(cell) + " m side by side; allowed: a finite region of at " +
                  "most 2^40 diameters a side");
  auto key = [&](const Vec3& p) {
    const std::int64_t ix = std::int64_t(std::floor((p.x() - origin.x()) / cell));
    const std::int64_t iy = std::int64_t(std::floor((p.y() - origin.y()) / cell));
    const std::int64_t iz = std::int64_t(std::floor((p.z() - origin.z()) / cell));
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
    bool placed = false;
    for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
      Vec3 p;
      if (!draw(r, state, p)) continue;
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
      throw Error("random fill: could not place " + std::to_string(radii.size()) +
                  " bodies without overlap; the region is too full (use a larger region or "
                  "fewer bodies)");
  }
  return pos;
}

// Two unit vectors completing `axis` (unit) to a right-handed frame.
void completeFrame(const Vec3& axis, Vec3& u, Vec3& w) {
  u = (std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(axis).normalized();
  w = axis.cross(u);
}

} // namespace

std::vector<Vec3> randomFill(const Vec3& lo, const Vec3& hi, const std::vector<Scalar>& radii,
                             std::uint64_t seed, Scalar minGap) {
  for (Scalar r : radii)
    for (int d = 0; d < 3; ++d)
      if (hi[d] - lo[d] > 0 && hi[d] - r < lo[d] + r)
        throw Error("random fill: a body of radius " + std::to_string(r) +
                    " does not fit in the box");
  return fill(lo, hi - lo, radii, seed, minGap, [&](Scalar r, std::uint64_t& state, Vec3& p) {
    for (int d = 0; d < 3; ++d) {
      const bool flat = hi[d] - lo[d] <= 0;
      const Scalar a = flat ? lo[d] : lo[d] + r, b = flat ? lo[d] : hi[d] - r;
      p[d] = a + (b - a) * uniform01(state);
    }
    return true;
  });
}

std::vector<Vec3> randomFillFrustum(const Frustum& f, const std::vector<Scalar>& radii,
                                    std::uint64_t seed, Scalar minGap) {
  if (!(f.height > 0) || !(f.radiusBase >= 0) || !(f.radiusTop >= 0) ||
      !(f.radiusBase > 0 || f.radiusTop > 0) || !(f.axis.norm() > 0))
    throw Error("random fill: a cylinder or cone needs a height > 0, radii >= 0 (not both 0) "
                "and a non-zero axis");
  const Vec3 axis = f.axis.normalized();
  Vec3 u, w;
  completeFrame(axis, u, w);
  const Scalar rmax = std::max(f.radiusBase, f.radiusTop);
  // The side is the line from (radiusBase, 0) to (radiusTop, height) in the
  // (distance from the axis, height) half plane; a centre at distance
  // (R(z) - rho) H / L from it, L the side's length, clears it by that much.
  const Scalar slant = std::hypot(f.height, f.radiusBase - f.radiusTop);
  const Scalar cosine = f.height / slant;
  for (Scalar r : radii)
    if (2 * r > f.height || r / cosine > rmax)
      throw Error("random fill: a body of radius " + std::to_string(r) +
                  " does not fit in the cylinder or cone");
  return fill(f.base - rmax * Vec3::Ones(), Vec3::Constant(2 * rmax + f.height), radii, seed,
              minGap, [&](Scalar r, std::uint64_t& state, Vec3& p) {
                const Scalar z = r + (f.height - 2 * r) * uniform01(state);
                const Scalar a = (2 * uniform01(state) - 1) * rmax;
                const Scalar b = (2 * uniform01(state) - 1) * rmax;
                const Scalar rho = std::hypot(a, b);
                const Scalar wall = f.radiusBase + (f.radiusTop - f.radiusBase) * z / f.height;
                if ((wall - rho) * cosine < r) return false;
                p = f.base + z * axis + a * u + b * w;
                return true;
              });
}

std::vector<PlatePose> plateRing(const Vec3& centre, const Vec3& axis, Scalar radius, int count,
                                 Scalar tilt, Scalar phase) {
  if (count < 1 || !(radius > 0) || !(axis.norm() > 0))
    throw Error("ring of plates: needs count >= 1, radius > 0 and a non-zero axis");
  const Vec3 a = axis.normalized();
  Vec3 u, w;
  completeFrame(a, u, w);
  std::vector<PlatePose> out;
  for (int k = 0; k < count; ++k) {
    const Scalar th = phase + 2 * M_PI * k / count;
    const Vec3 radial = std::cos(th) * u + std::sin(th) * w;
    const Vec3 tangent = a.cross(radial);
    // Local z: the face towards the axis, tipped by `tilt` towards +axis (a
    // funnel's wall faces inwards and up); local x: along the ring.
    const Vec3 normal = -std::cos(tilt) * radial + std::sin(tilt) * a;
    Mat3 frame;
    frame.col(0) = tangent;
    frame.col(1) = normal.cross(tangent);
    frame.col(2) = normal;
    out.push_back({centre + radius * radial, Quat(frame).normalized()});
  }
  return out;
}

} // namespace vedo
