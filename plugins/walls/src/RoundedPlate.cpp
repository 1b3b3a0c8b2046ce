#include "RoundedPlate.hpp"

#include "SurfacePoint.hpp"
#include "vedo/Error.hpp"
#include <cmath>
#include <limits>

namespace vedo::walls {

ParamSpecs RoundedPlate::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec hx = requiredScalar("half_length_x", "m", 0.0, inf,
                                "half side of the swept rectangle along local x");
  ParamSpec hy = requiredScalar("half_length_y", "m", 0.0, inf,
                                "half side of the swept rectangle along local y");
  ParamSpec r = requiredScalar("radius", "m", 0.0, inf,
                               "radius of the sweeping sphere: half the thickness, and the "
                               "radius of the rounded edges");
  hx.minExclusive = hy.minExclusive = r.minExclusive = true;
  return {hx, hy, r};
}

std::vector<Scalar> RoundedPlate::shapeRow(const Params& p) const {
  const Scalar hx = p.scalar("half_length_x"), hy = p.scalar("half_length_y");
  const Scalar r = p.scalar("radius");
  // The kernel validates ranges; this guards direct callers.
  if (!(hx > 0) || !(hy > 0) || !(r > 0) || !std::isfinite(hx + hy + r))
    throw Error("rounded-plate: half lengths and radius must be positive");
  return {hx, hy, r};
}

MassProperties RoundedPlate::massProperties(const Scalar* row) const {
  const Scalar a = row[HalfX], b = row[HalfY], r = row[Radius];
  const Scalar pi = M_PI;
  // The solid in pieces: the slab over the rectangle, a half cylinder along
  // each edge, a quarter ball at each corner (Steiner: 2 r A + pi r^2 P / 2
  // + 4/3 pi r^3 in volume). Second moments S = integral of x^2, y^2, z^2.
  const Scalar slab = 8 * a * b * r;
  // A half disk of radius r on the outer side of an edge: area, first and
  // second moment of the distance u from the edge (the second moment across,
  // along the normal, is the same).
  const Scalar halfDisk = pi * r * r / 2, u1 = 2 * r * r * r / 3, u2 = pi * r * r * r * r / 8;
  // A quarter ball: volume, first and second moment of the outward distance.
  const Scalar quarter = pi * r * r * r / 3, q1 = pi * r * r * r * r / 8,
               q2 = pi * r * r * r * r * r / 15;
  // Integral of x^2 (c: the half side along x, o: the other): the slab; the
  // two edges along x, of length 2c; the two edges along y, at x = c + u;
  // the corners, at x = c + u.
  auto second = [&](Scalar c, Scalar o) {
    return slab * c * c / 3 + 2 * halfDisk * 2 * c * c * c / 3 +
           2 * (c * c * halfDisk + 2 * c * u1 + u2) * 2 * o +
           4 * (c * c * quarter + 2 * c * q1 + q2);
  };
  const Scalar sxx = second(a, b), syy = second(b, a);
  const Scalar szz = slab * r * r / 3 + u2 * 4 * (a + b) + 4 * q2;
  MassProperties m;
  m.volume = slab + halfDisk * 4 * (a + b) + 4 * quarter;
  m.inertiaPerMass = Vec3(syy + szz, sxx + szz, sxx + syy) / m.volume;
  m.boundingRadius = std::hypot(a, b) + r;
  m.finite = true;
  return m;
}

Scalar RoundedPlate::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                                     const Vec3& p) const {
  const Vec3 local = b.q[body].conjugate() * (p - b.x[body]);
  return nearestOnBox(local, core(row)).distance - row[Radius];
}

void RoundedPlate::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo,
                          Vec3& hi) const {
  // The rotated rectangle's box grown by the radius is tight.
  const Vec3 e = b.q[body].toRotationMatrix().cwiseAbs() * core(row) + Vec3::Constant(row[Radius]);
  lo = b.x[body] - e;
  hi = b.x[body] + e;
}

} // namespace vedo::walls
