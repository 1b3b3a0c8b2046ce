// The point of a triangle nearest to a point, and which feature of the
// triangle it lies on: the face (the projection falls inside, within a
// round-off margin), one of its edges or one of its corners. The feature is
// what the sphere-mesh detector de-duplicates on.
#pragma once

#include "vedo/Types.hpp"
#include <algorithm>

namespace vedo::meshes {

enum class Feature { Face, Edge, Vertex };

struct TrianglePoint {
  Vec3 point;
  Feature feature;
  int index; // Edge: k joins corners k and k+1; Vertex: the corner k
};

// A projection this far outside a side (in barycentric terms) still counts
// as on the face: a point on a shared edge then has a face on each side and
// is never lost to round-off between two triangles.
constexpr Scalar kFaceMargin = 1e-12;

inline TrianglePoint closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                       const Vec3& n) {
  // The projection's barycentric coordinates from sub-triangle areas along n.
  const Vec3 q = p - n.dot(p - a) * n;
  const Scalar area = (b - a).cross(c - a).dot(n);
  const Scalar u = (b - q).cross(c - q).dot(n) / area; // weight of a
  const Scalar v = (c - q).cross(a - q).dot(n) / area; // weight of b
  const Scalar w = 1 - u - v;
  if (u >= -kFaceMargin && v >= -kFaceMargin && w >= -kFaceMargin) return {q, Feature::Face, 0};
  // Otherwise the nearest point of the three sides.
  const Vec3* corner[3] = {&a, &b, &c};
  TrianglePoint best{a, Feature::Vertex, 0};
  Scalar bestD = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const Vec3& s0 = *corner[k];
    const Vec3& s1 = *corner[(k + 1) % 3];
    const Vec3 e = s1 - s0;
    const Scalar t = std::clamp((p - s0).dot(e) / e.squaredNorm(), Scalar(0), Scalar(1));
    const Vec3 x = s0 + t * e;
    const Scalar d = (p - x).squaredNorm();
    if (d < bestD) {
      bestD = d;
      if (t <= 0)
        best = {s0, Feature::Vertex, k};
      else if (t >= 1)
        best = {s1, Feature::Vertex, (k + 1) % 3};
      else
        best = {x, Feature::Edge, k};
    }
  }
  return best;
}

} // namespace vedo::meshes
