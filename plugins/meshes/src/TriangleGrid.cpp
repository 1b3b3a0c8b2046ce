#include "TriangleGrid.hpp"

#include <algorithm>
#include <cmath>

namespace vedo::meshes {

namespace {
// Cells per triangle and entries per triangle the grid may spend; a coarser
// cell is chosen until both hold, so memory stays linear in the triangles
// even for meshes of a few huge triangles beside many small ones.
constexpr double kCellsPerTriangle = 8, kEntriesPerTriangle = 32;
} // namespace

std::array<long, 3> TriangleGrid::cell(const Vec3& p) const {
  std::array<long, 3> c;
  for (std::size_t k = 0; k < 3; ++k) {
    // Clamped in floating point first: far or non-finite points map to one
    // cell beyond the grid, never to an overflowing integer.
    const double f = std::floor((p[int(k)] - origin_[int(k)]) / h_);
    c[k] = f >= double(n_[k]) ? n_[k] : (f >= -1 ? long(f) : -1);
  }
  return c;
}

void TriangleGrid::build(const std::vector<Vec3>& v,
                         const std::vector<std::array<Index, 3>>& tris) {
  const std::size_t nt = tris.size();
  Vec3 lo = Vec3::Constant(INFINITY), hi = -lo;
  Scalar mean = 0;
  for (const auto& t : tris) {
    Vec3 a = v[t[0]].cwiseMin(v[t[1]]).cwiseMin(v[t[2]]);
    Vec3 b = v[t[0]].cwiseMax(v[t[1]]).cwiseMax(v[t[2]]);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
    mean += (b - a).maxCoeff();
  }
  mean /= Scalar(std::max<std::size_t>(nt, 1));
  const Scalar span = std::max((hi - lo).maxCoeff(), Scalar(1e-300));
  // A cell about as wide as a triangle: a sphere of that size meets a few.
  h_ = std::max(mean, span * 1e-6);
  const double cap = kCellsPerTriangle * double(nt) + 64;
  for (;;) {
    double cells = 1;
    for (int k = 0; k < 3; ++k) {
      n_[std::size_t(k)] = long(std::floor((hi[k] - lo[k]) / h_)) + 1;
      cells *= double(n_[std::size_t(k)]);
    }
    origin_ = lo;
    double entries = 0;
    if (cells <= cap)
      for (const auto& t : tris) {
        const auto a = cell(v[t[0]].cwiseMin(v[t[1]]).cwiseMin(v[t[2]]));
        const auto b = cell(v[t[0]].cwiseMax(v[t[1]]).cwiseMax(v[t[2]]));
        entries += double(b[0] - a[0] + 1) * double(b[1] - a[1] + 1) * double(b[2] - a[2] + 1);
      }
    if (cells <= cap && entries <= kEntriesPerTriangle * double(nt) + 64) break;
    h_ *= 1.5;
  }
  const std::size_t cells = std::size_t(n_[0] * n_[1] * n_[2]);
  auto each = [&](auto&& f) {
    for (std::size_t k = 0; k < nt; ++k) {
      const auto& t = tris[k];
      auto a = cell(v[t[0]].cwiseMin(v[t[1]]).cwiseMin(v[t[2]]));
      auto b = cell(v[t[0]].cwiseMax(v[t[1]]).cwiseMax(v[t[2]]));
      for (int d = 0; d < 3; ++d) {
        a[std::size_t(d)] = std::clamp(a[std::size_t(d)], 0L, n_[std::size_t(d)] - 1);
        b[std::size_t(d)] = std::clamp(b[std::size_t(d)], 0L, n_[std::size_t(d)] - 1);
      }
      for (long z = a[2]; z <= b[2]; ++z)
        for (long y = a[1]; y <= b[1]; ++y)
          for (long x = a[0]; x <= b[0]; ++x) f(std::size_t((z * n_[1] + y) * n_[0] + x), Index(k));
    }
  };
  start_.assign(cells + 1, 0);
  each([&](std::size_t c, Index) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(start_[cells]);
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  each([&](std::size_t c, Index k) { items_[fill[c]++] = k; });
}

bool TriangleGrid::cellRange(const Vec3& lo, const Vec3& hi, std::array<long, 3>& a,
                             std::array<long, 3>& b) const {
  if (start_.empty()) return false;
  a = cell(lo), b = cell(hi);
  for (std::size_t d = 0; d < 3; ++d) {
    if (b[d] < 0 || a[d] >= n_[d]) return false; // NaN-free: outside the grid
    a[d] = std::max(a[d], 0L);
    b[d] = std::min(b[d], n_[d] - 1);
  }
  return true;
}

void TriangleGrid::near(const Vec3& lo, const Vec3& hi, std::vector<Index>& out) const {
  out.clear();
  std::array<long, 3> a, b;
  if (!cellRange(lo, hi, a, b)) return;
  for (long z = a[2]; z <= b[2]; ++z)
    for (long y = a[1]; y <= b[1]; ++y)
      for (long x = a[0]; x <= b[0]; ++x) {
        const std::size_t c = std::size_t((z * n_[1] + y) * n_[0] + x);
        out.insert(out.end(), items_.begin() + start_[c], items_.begin() + start_[c + 1]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

} // namespace vedo::meshes
