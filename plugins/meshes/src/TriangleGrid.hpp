// A static uniform grid over a mesh's triangles, in the mesh's own frame:
// built once, it serves the mesh wherever the body carrying it moves or
// turns (queries are made in the body frame), so a moving mesh costs no
// rebuild. Each cell lists the triangles whose bounding boxes overlap it
// (compressed rows), so a query costs the cells it covers and the triangles
// near it, never the triangle count.
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <vector>

namespace vedo::meshes {

class TriangleGrid {
public:
  void build(const std::vector<Vec3>& vertices, const std::vector<std::array<Index, 3>>& triangles);
  // The triangles whose boxes overlap cells touching the box [lo, hi],
  // sorted and without repeats (out is cleared first).
  void near(const Vec3& lo, const Vec3& hi, std::vector<Index>& out) const;
  // Whether pred(t) holds for a triangle t listed in the cells touching
  // [lo, hi]; stops at the first (a triangle in several cells may be asked
  // more than once).
  template <class Pred> bool any(const Vec3& lo, const Vec3& hi, Pred pred) const {
    std::array<long, 3> a, b;
    if (!cellRange(lo, hi, a, b)) return false;
    for (long z = a[2]; z <= b[2]; ++z)
      for (long y = a[1]; y <= b[1]; ++y)
        for (long x = a[0]; x <= b[0]; ++x) {
          const std::size_t c = std::size_t((z * n_[1] + y) * n_[0] + x);
          for (Index e = start_[c]; e < start_[c + 1]; ++e)
            if (pred(items_[e])) return true;
        }
    return false;
  }
  Scalar cellSize() const { return h_; }
  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::size_t entries() const { return items_.size(); }

private:
  std::array<long, 3> cell(const Vec3& p) const;
  // The cells [a, b] the box [lo, hi] touches; false if it misses the grid.
  bool cellRange(const Vec3& lo, const Vec3& hi, std::array<long, 3>& a,
                 std::array<long, 3>& b) const;
  Vec3 origin_ = Vec3::Zero();
  Scalar h_ = 1;
  std::array<long, 3> n_{1, 1, 1};
  std::vector<Index> start_, items_;
};

} // namespace vedo::meshes
