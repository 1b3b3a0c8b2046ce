#include "Plate.hpp"

#include "SurfacePoint.hpp"
#include "vedo/Error.hpp"
#include <cmath>
#include <limits>

namespace vedo::walls {

ParamSpecs Plate::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec hx = requiredScalar("half_length_x", "m", 0.0, inf, "half side along local x");
  ParamSpec hy = requiredScalar("half_length_y", "m", 0.0, inf, "half side along local y");
  hx.minExclusive = hy.minExclusive = true;
  return {hx, hy,
          scalarParam("thickness", "m", 0.0, 0.0, inf,
                      "extent along the normal (local z), centred on the body position")};
}

std::vector<Scalar> Plate::shapeRow(const Params& p) const {
  const Scalar hx = p.scalar("half_length_x"), hy = p.scalar("half_length_y");
  const Scalar t = p.scalar("thickness");
  // The kernel validates ranges; this guards direct callers.
  if (!(hx > 0) || !(hy > 0) || !(t >= 0) || !std::isfinite(hx + hy + t))
    throw Error("plate: half lengths must be positive and thickness non-negative");
  return {hx, hy, t};
}

MassProperties Plate::massProperties(const Scalar* row) const {
  const Scalar a = 2 * row[HalfX], b = 2 * row[HalfY], c = row[Thickness];
  MassProperties m;
  // A zero-thickness plate has no volume, hence no mass: it can only be
  // fixed or prescribed, which the kernel enforces through the zero mass.
  m.volume = a * b * c;
  m.inertiaPerMass = Vec3(b * b + c * c, a * a + c * c, a * a + b * b) / 12.0;
  m.boundingRadius = halfExtents(row).norm();
  m.finite = true;
  return m;
}

Scalar Plate::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                              const Vec3& p) const {
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  return nearestOnBox(local, halfExtents(row)).distance;
}

void Plate::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const {
  // Tight box of the rotated plate: |R| h per world axis.
  const Vec3 e = b.q[body].toRotationMatrix().cwiseAbs() * halfExtents(row);
  lo = b.x[body] - e;
  hi = b.x[body] + e;
}

} // namespace vedo::walls
