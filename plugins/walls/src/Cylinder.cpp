#include "Cylinder.hpp"

#include "SurfacePoint.hpp"
#include "vedo/Error.hpp"
#include <cmath>
#include <limits>

namespace vedo::walls {

ParamSpecs Cylinder::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec r = requiredScalar("radius", "m", 0.0, inf, "radius of the cylinder");
  ParamSpec l = requiredScalar("half_length", "m", 0.0, inf, "half length along local z");
  r.minExclusive = l.minExclusive = true;
  return {r, l,
          textParam("side", "outer", {"outer", "inner"},
                    "outer: spheres touch the outside; inner: spheres inside the tube")};
}

std::vector<Scalar> Cylinder::shapeRow(const Params& p) const {
  const Scalar r = p.scalar("radius"), l = p.scalar("half_length");
  const std::string& side = p.text("side");
  // The kernel validates ranges and choices; this guards direct callers.
  if (!(r > 0) || !(l > 0) || !std::isfinite(r + l))
    throw Error("cylinder: radius and half_length must be positive");
  if (side != "outer" && side != "inner")
    throw Error("cylinder: side must be 'outer' or 'inner', not '" + side + "'");
  return {r, l, side == "inner" ? 1.0 : 0.0};
}

MassProperties Cylinder::massProperties(const Scalar* row) const {
  const Scalar r = row[Radius], l = row[HalfLength];
  MassProperties m;
  m.volume = M_PI * r * r * 2 * l;
  // Solid cylinder of length 2l: (3r^2 + (2l)^2)/12 across, r^2/2 along.
  const Scalar across = r * r / 4 + l * l / 3;
  m.inertiaPerMass = Vec3(across, across, r * r / 2);
  m.boundingRadius = std::hypot(r, l);
  m.finite = true;
  return m;
}

Scalar Cylinder::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                                 const Vec3& p) const {
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  const Scalar r = row[Radius], l = row[HalfLength];
  if (!inner(row)) return nearestOnCylinder(local, r, l).distance;
  // Inner: within the tube's length the wall is at radius r (negative beyond
  // it, in the wall); past the ends, the distance to the tube's rim.
  const Scalar rho = std::hypot(local.x(), local.y());
  const Scalar beyond = std::abs(local.z()) - l;
  if (beyond <= 0) return r - rho;
  return std::hypot(rho - r, beyond);
}

void Cylinder::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const {
  // Tight box of a rotated cylinder: along world axis k the extent is
  // L |a_k| + R sqrt(1 - a_k^2), a being the cylinder axis.
  const Vec3 a = b.q[body] * Vec3::UnitZ();
  Vec3 e;
  for (int k = 0; k < 3; ++k)
    e[k] = row[HalfLength] * std::abs(a[k]) +
           row[Radius] * std::sqrt(std::max(Scalar(0), 1 - a[k] * a[k]));
  lo = b.x[body] - e;
  hi = b.x[body] + e;
}

} // namespace vedo::walls
