#include "Sphere.hpp"

#include "vedo/Error.hpp"
#include <cmath>
#include <limits>

namespace vedo::spheres {

ParamSpecs Sphere::specs() {
  ParamSpec radius = requiredScalar("radius", "m", 0.0, std::numeric_limits<double>::infinity(),
                                    "radius of the sphere");
  radius.minExclusive = true;
  return {radius};
}

std::vector<Scalar> Sphere::shapeRow(const Params& p) const {
  const Scalar r = p.scalar("radius");
  // The kernel validates the range; this guards direct callers (tests, tools).
  if (!(r > 0) || !std::isfinite(r)) throw Error("sphere: radius must be positive and finite");
  return {r};
}

MassProperties Sphere::massProperties(const Scalar* row) const {
  const Scalar r = row[0];
  MassProperties m;
  m.volume = 4.0 / 3.0 * M_PI * r * r * r;
  m.inertiaPerMass = Vec3::Constant(0.4 * r * r);
  m.boundingRadius = r;
  m.finite = true;
  return m;
}

Scalar Sphere::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                               const Vec3& p) const {
  return (p - b.x[body]).norm() - row[0];
}

} // namespace vedo::spheres
