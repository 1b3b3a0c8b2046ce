// The nearest point of a plate with a centred circular hole: the box of half
// extents h (h.z() may be 0) less the points within R of its z axis, R below
// h.x() and h.y(). In the plate's own frame, like SurfacePoint.hpp.
#pragma once

#include "SurfacePoint.hpp"

namespace vedo::walls {

// The point of the hole's boundary (its wall, or its rim circle on a thin
// plate) on the side `side` of the axis (+1: towards p, -1: diametrically
// opposite) in the plane through the axis and p; rho is p's distance from
// the axis, halfT half the plate's thickness.
inline SurfacePoint nearestOnHoleBoundary(const Vec3& p, Scalar rho, Scalar R, Scalar halfT,
                                          Scalar side) {
  const Vec3 e = radialDirection(p, rho);
  const Scalar beyond = std::max(std::abs(p.z()) - halfT, Scalar(0));
  const Scalar sz = p.z() < 0 ? -1.0 : 1.0;
  const Scalar radial = rho - side * R; // signed, along e
  // Within the thickness: the concave wall (a thin plate has only its rim).
  if (beyond == 0) return {std::abs(radial), (radial < 0 ? -1.0 : 1.0) * e, halfT > 0};
  const Scalar dist = std::hypot(radial, beyond);
  // Past the faces: the rim circle is an edge, not the concave wall.
  return {dist, (radial * e + Vec3(0, 0, beyond * sz)) / dist, false};
}

inline SurfacePoint nearestOnHoledPlate(const Vec3& p, const Vec3& h, Scalar R) {
  const Scalar rho = std::hypot(p.x(), p.y());
  // Over or in the hole: the hole's boundary is nearer than the faces (which
  // are at least as far as the rim) and than the outer edges (R < h.x, h.y).
  if (rho < R) return nearestOnHoleBoundary(p, rho, R, h.z(), 1.0);
  const SurfacePoint box = nearestOnBox(p, h);
  // Outside the box, its nearest point is not in the hole, so in the solid.
  // Inside the solid, the hole's wall is a way out too.
  if (box.distance <= 0 && rho - R < -box.distance)
    return {R - rho, -radialDirection(p, rho), true};
  return box;
}

} // namespace vedo::walls
