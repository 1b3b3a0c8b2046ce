// The nearest point of a wall's surface to a point, in the wall's own frame.
// Shapes (surfaceDistance) and detectors share these so that the broad phase
// and the narrow phase agree on what "distance" means.
#pragma once

#include "vedo/Types.hpp"
#include <algorithm>
#include <cmath>

namespace vedo::walls {

struct SurfacePoint {
  Scalar distance; // signed: negative when the point is inside the solid
  Vec3 normal;     // unit, from the surface towards the point
  bool curved;     // on the lateral surface of a cylinder (for R*)
};

// A box of half extents h centred at the origin; h.z() may be 0 (a plate).
inline SurfacePoint nearestOnBox(const Vec3& p, const Vec3& h) {
  const Vec3 clamped = p.cwiseMax(-h).cwiseMin(h);
  const Vec3 d = p - clamped;
  const Scalar d2 = d.squaredNorm();
  if (d2 > 0) {
    const Scalar dist = std::sqrt(d2);
    return {dist, d / dist, false};
  }
  // Inside (or on the surface): leave through the nearest face. z is tried
  // first so that a point on a zero-thickness plate gets the face normal.
  int axis = 2;
  Scalar depth = h.z() - std::abs(p.z());
  for (int k = 0; k < 2; ++k) {
    const Scalar dk = h[k] - std::abs(p[k]);
    if (dk < depth) {
      depth = dk;
      axis = k;
    }
  }
  Vec3 n = Vec3::Zero();
  n[axis] = p[axis] < 0 ? -1.0 : 1.0;
  return {-depth, n, false};
}

// The radial unit vector of p about the z axis (any one on the axis itself).
inline Vec3 radialDirection(const Vec3& p, Scalar rho) {
  return rho > 0 ? Vec3(p.x() / rho, p.y() / rho, 0.0) : Vec3::UnitX();
}

// Solid cylinder of radius R and half length L about z: lateral surface and
// flat end caps.
inline SurfacePoint nearestOnCylinder(const Vec3& p, Scalar R, Scalar L) {
  const Scalar rho = std::hypot(p.x(), p.y());
  const Vec3 e = radialDirection(p, rho);
  const Scalar sz = p.z() < 0 ? -1.0 : 1.0;
  const Scalar dr = rho - R;
  const Scalar dz = std::abs(p.z()) - L;
  if (dr > 0 || dz > 0) {
    const Scalar a = std::max(dr, Scalar(0));
    const Scalar b = std::max(dz, Scalar(0));
    const Scalar dist = std::hypot(a, b);
    // Only the side region (within the caps' span) touches the curved face;
    // the rim counts as an edge, like a cap.
    return {dist, (a * e + Vec3(0, 0, b * sz)) / dist, dz <= 0};
  }
  if (-dr < -dz) return {dr, e, true};
  return {dz, Vec3(0, 0, sz), false};
}

// Open tube of radius R and half length L seen from inside: the distance to
// the wall for points within the tube's length, normal towards the axis.
inline SurfacePoint nearestInsideTube(const Vec3& p, Scalar R) {
  const Scalar rho = std::hypot(p.x(), p.y());
  return {R - rho, -radialDirection(p, rho), true};
}

} // namespace vedo::walls
