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
  Scalar cellSize() const { return h_; }
  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::size_t entries() const { return items_.size(); }

private:
  std::array<long, 3> cell(const Vec3& p) const;
  Vec3 origin_ = Vec3::Zero();
  Scalar h_ = 1;
  std::array<long, 3> n_{1, 1, 1};
  std::vector<Index> start_, items_;
};

} // namespace vedo::meshes
