// Turns a manifold into the kernel's contact records: one record per point,
// slot = pair * maxPoints + point, so each point keeps its own history.
#pragma once

#include "Manifold.hpp"
#include "vedo/Contact.hpp"
#include <limits>

namespace vedo::poly {

// A manifold computed in A's frame (rotation RA, centre xA) to world.
inline void manifoldToWorld(Manifold& m, const Mat3& RA, const Vec3& xA) {
  m.normal = RA * m.normal;
  for (int k = 0; k < m.count; ++k) m.point[k] = xA + RA * m.point[k];
}

// Writes the points of a world-frame manifold; firstSlot is the point index
// of the first one within the pair (several manifolds may share a pair).
inline void writeManifold(const Manifold& m, Index i, Index j, Index pair, unsigned maxPoints,
                          unsigned firstPoint, const Vec3& xi, const Vec3& xj, Scalar radius,
                          ContactBuffer& out) {
  for (int k = 0; k < m.count && firstPoint + unsigned(k) < maxPoints; ++k) {
    Contact& c = out.slot();
    c.i = i;
    c.j = j;
    c.pair = pair;
    c.slot = pair * maxPoints + firstPoint + unsigned(k);
    c.n = m.normal;
    c.overlap = m.depth[k];
    c.radius = radius;
    c.ri = m.point[k] - xi;
    c.rj = m.point[k] - xj;
    out.commit();
  }
}

inline Vec3 shifted(const Vec3& x, const Vec3* images, std::uint32_t image) {
  return (image != 0 && images != nullptr) ? Vec3(x + images[image]) : x;
}

constexpr Scalar kFlat = std::numeric_limits<Scalar>::infinity();

} // namespace vedo::poly
