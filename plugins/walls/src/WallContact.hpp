// Writes one sphere-wall contact record, the same way for every wall, from
// the signed distance of the sphere centre to the wall surface.
#pragma once

#include "vedo/Contact.hpp"

namespace vedo::walls {

// i is the sphere (centre xi, radius r), j the wall (image-shifted centre xj);
// n points from the wall to the sphere; dist is the centre's signed distance
// to the wall surface.
inline void writeWallContact(Contact& c, Index i, Index j, Index pair, const Vec3& xi,
                             const Vec3& xj, Scalar r, const Vec3& n, Scalar dist, Scalar radius) {
  const Scalar overlap = r - dist;
  c.i = i;
  c.j = j;
  c.pair = pair;
  c.slot = pair; // one point per pair
  c.n = n;
  c.overlap = overlap;
  c.radius = radius;
  // The contact point sits in the middle of the overlap, as for two spheres:
  // halfway between the wall surface point and the sphere's deepest point.
  c.ri = -(r - 0.5 * overlap) * n;
  c.rj = xi + c.ri - xj;
}

// The wall's centre for this pair (image 0 is no shift; images may be null).
inline Vec3 shiftedCentre(const Vec3& x, const Vec3* images, std::uint32_t image) {
  return (image != 0 && images != nullptr) ? Vec3(x + images[image]) : x;
}

} // namespace vedo::walls
