// Writes one sphere-wall contact record, the same way for every wall, from
// the signed distance of the sphere centre to the wall surface.
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/InteractionContext.hpp"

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

// What a sphere-wall detector starts from for pair p (i the sphere, j the
// wall): the sphere's centre and radius, the wall's image-shifted centre,
// rotation and shape row, and the sphere's centre in the wall's frame.
struct SphereOnWall {
  Vec3 xi;
  Scalar r;
  Vec3 xj;
  Mat3 rot;
  Vec3 local;
  const Scalar* row;
};

inline SphereOnWall sphereOnWall(const InteractionContext& ctx, const PairRef& p) {
  const BodyStore& b = *ctx.bodies;
  SphereOnWall s;
  s.xi = b.x[p.i];
  s.r = b.radius[p.i];
  s.xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
  s.rot = b.q[p.j].toRotationMatrix();
  s.local = s.rot.transpose() * (s.xi - s.xj);
  s.row = ctx.shapeB->row(b.shapeRow[p.j]);
  return s;
}

} // namespace vedo::walls
