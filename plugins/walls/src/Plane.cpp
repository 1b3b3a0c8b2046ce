#include "Plane.hpp"

#include <cmath>
#include <limits>

namespace vedo::walls {

MassProperties Plane::massProperties(const Scalar*) const {
  MassProperties m;
  m.volume = 0; // a surface
  m.inertiaPerMass = Vec3::Zero();
  m.boundingRadius = std::numeric_limits<Scalar>::infinity();
  m.finite = false;
  return m;
}

Scalar Plane::surfaceDistance(const BodyStore& b, Index body, const Scalar*, const Vec3& p) const {
  return normal(b.q[body]).dot(p - b.x[body]);
}

void Plane::bounds(const BodyStore& b, Index body, const Scalar*, Vec3& lo, Vec3& hi) const {
  // Unbounded along every axis except the one the plane is perpendicular to
  // (if any), where the plane sits at a single coordinate.
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  const Vec3 n = normal(b.q[body]);
  for (int k = 0; k < 3; ++k) {
    const bool perpendicular = std::abs(std::abs(n[k]) - 1) < 1e-12;
    lo[k] = perpendicular ? b.x[body][k] : -inf;
    hi[k] = perpendicular ? b.x[body][k] : inf;
  }
}

} // namespace vedo::walls
