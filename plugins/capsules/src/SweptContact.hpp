// Writes one contact record between two sphere-swept bodies (a sphere is a
// point swept by its radius, a capsule a segment): once the nearest points
// of their cores are known, the contact is that of two spheres of radii ri
// and rj centred there, whatever the bodies' orientations.
#pragma once

#include "vedo/Contact.hpp"

namespace vedo::capsules {

// xi, xj: the bodies' centres (xj image-shifted); pi, pj: the nearest core
// points; fallback: the unit normal to use when pi and pj coincide (a core
// passing through the other's). Returns the gap (negative when overlapping).
inline Scalar writeSweptContact(Contact& c, Index i, Index j, Index pair, const Vec3& xi,
                                const Vec3& xj, const Vec3& pi, const Vec3& pj, Scalar ri,
                                Scalar rj, const Vec3& fallback) {
  const Vec3 d = pi - pj;
  const Scalar dist = d.norm();
  const Vec3 n = dist > 0 ? Vec3(d / dist) : fallback;
  const Scalar overlap = ri + rj - dist;
  c.i = i;
  c.j = j;
  c.pair = pair;
  c.slot = pair; // one point per pair
  c.n = n;
  c.overlap = overlap;
  // Hertz R*: of two spheres at the ends; of a sphere on a cylinder (or two
  // cylinders) along the sides, the same curvature across the axis.
  c.radius = ri * rj / (ri + rj);
  // The contact point sits in the middle of the overlap, as for two spheres.
  const Vec3 point = pi - (ri - 0.5 * overlap) * n;
  c.ri = point - xi;
  c.rj = point - xj;
  return -overlap;
}

// Any unit vector perpendicular to the unit vector a.
inline Vec3 perpendicularTo(const Vec3& a) {
  const Vec3 t = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return a.cross(t).normalized();
}

// The centre for this pair (image 0 is no shift; images may be null).
inline Vec3 shiftedCentre(const Vec3& x, const Vec3* images, std::uint32_t image) {
  return (image != 0 && images != nullptr) ? Vec3(x + images[image]) : x;
}

} // namespace vedo::capsules
