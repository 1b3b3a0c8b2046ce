#include "Sieve.hpp"

#include "vedo/Error.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace vedo::poly {

WireLines::WireLines(Scalar half, Scalar wire, Scalar opening)
    : h(half), w(wire), pitch(wire + opening) {
  // Regular lines while they fit, then the border line (unless it coincides).
  const int regular = int(std::floor((2 * h - w) / pitch + 1e-9)) + 1;
  const Scalar lastRegular = -h + 0.5 * w + (regular - 1) * pitch;
  count = regular + (h - 0.5 * w - lastRegular > 1e-9 * h ? 1 : 0);
}

void WireLines::near(Scalar c, Scalar m, int& lo, int& hi) const {
  lo = std::max(0, int(std::floor((c - m + h - 0.5 * w) / pitch)) - 1);
  hi = std::min(count - 1, int(std::ceil((c + m + h - 0.5 * w) / pitch)) + 1);
}

ParamSpecs Sieve::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec hx = requiredScalar("half_length_x", "m", 0.0, inf, "half side along local x");
  ParamSpec hy = requiredScalar("half_length_y", "m", 0.0, inf, "half side along local y");
  ParamSpec o = requiredScalar("opening", "m", 0.0, inf, "side of the square openings");
  ParamSpec w = requiredScalar("wire", "m", 0.0, inf, "wire width and thickness");
  hx.minExclusive = hy.minExclusive = o.minExclusive = w.minExclusive = true;
  return {hx, hy, o, w};
}

std::vector<Scalar> Sieve::shapeRow(const Params& p) const {
  const Scalar hx = p.scalar("half_length_x"), hy = p.scalar("half_length_y");
  const Scalar o = p.scalar("opening"), w = p.scalar("wire");
  if (!(2 * std::min(hx, hy) > 2 * w + o))
    throw InputError(p.loc("opening"), "sieve: the screen must hold at least one opening");
  return {hx, hy, o, w};
}

MassProperties Sieve::massProperties(const Scalar* row) const {
  // Mass of the wires; the inertia of a full plate is close enough for a
  // body that can only be fixed or prescribed.
  const WireLines lx(row[HalfX], row[Wire], row[Opening]), ly(row[HalfY], row[Wire], row[Opening]);
  const Scalar a = 2 * row[HalfX], b = 2 * row[HalfY], c = row[Wire];
  MassProperties m;
  m.volume = c * row[Wire] * (ly.count * a + lx.count * (b - ly.count * row[Wire]));
  m.inertiaPerMass = Vec3(b * b + c * c, a * a + c * c, a * a + b * b) / 12.0;
  m.boundingRadius = halfExtents(row).norm();
  m.finite = true;
  return m;
}

Scalar Sieve::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                              const Vec3& p) const {
  // Distance to the screen's outline: a lower bound (openings only add).
  const Vec3 d = (b.q[body].conjugate() * (p - b.x[body])).cwiseAbs() - halfExtents(row);
  const Scalar out = d.cwiseMax(0.0).norm();
  return out > 0 ? out : d.maxCoeff();
}

void Sieve::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const {
  const Vec3 e = b.q[body].toRotationMatrix().cwiseAbs() * halfExtents(row);
  lo = b.x[body] - e;
  hi = b.x[body] + e;
}

} // namespace vedo::poly
