#include "PolyhedronSphereDetector.hpp"

#include "ContactWriter.hpp"
#include "Polyhedron.hpp"
#include <cmath>
#include <limits>

namespace vedo::poly {

namespace {
Vec3 closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const Scalar t = std::clamp((p - a).dot(d) / d.squaredNorm(), Scalar(0), Scalar(1));
  return a + t * d;
}
} // namespace

SurfaceQuery nearestSurface(const ConvexMesh& m, const Vec3& c) {
  Scalar sMax = -std::numeric_limits<Scalar>::infinity();
  std::size_t fMax = 0;
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    if (Scalar s = m.normals[f].dot(c) - m.offsets[f]; s > sMax) sMax = s, fMax = f;
  if (sMax <= 0) return {sMax, m.normals[fMax]};
  // Outside: the nearest point lies on a face that sees c.
  Scalar best = std::numeric_limits<Scalar>::infinity();
  Vec3 q = Vec3::Zero();
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Scalar s = m.normals[f].dot(c) - m.offsets[f];
    if (s <= 0) continue;
    const auto& loop = m.faces[f];
    const Vec3 proj = c - s * m.normals[f];
    bool inside = true;
    for (std::size_t k = 0; k < loop.size() && inside; ++k) {
      const Vec3& a = m.vertices[std::size_t(loop[k])];
      const Vec3& b = m.vertices[std::size_t(loop[(k + 1) % loop.size()])];
      inside = (b - a).cross(proj - a).dot(m.normals[f]) >= 0;
    }
    if (inside) {
      if (s < best) best = s, q = proj;
      continue;
    }
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Vec3 e = closestOnSegment(m.vertices[std::size_t(loop[k])],
                                      m.vertices[std::size_t(loop[(k + 1) % loop.size()])], c);
      if (Scalar d = (c - e).norm(); d < best) best = d, q = e;
    }
  }
  return {best, (c - q) / best};
}

void PolyhedronSphereDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                      Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar r = b.radius[p.j];
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    if ((xj - xi).norm() - row[Polyhedron::Radius] - r > ctx.maxGap) continue;
    const Mat3 R = b.q[p.i].toRotationMatrix();
    const SurfaceQuery s = nearestSurface(Polyhedron::mesh(row), R.transpose() * (xj - xi));
    if (!(s.distance - r < ctx.maxGap)) continue;
    // n from the sphere towards the polyhedron; the point midway through the overlap.
    const Vec3 nrm = -(R * s.normal);
    Contact& c = out.slot();
    c.i = p.i;
    c.j = p.j;
    c.pair = firstPair + Index(k);
    c.slot = c.pair;
    c.n = nrm;
    c.overlap = r - s.distance;
    c.radius = r;
    const Vec3 point = xj + 0.5 * (r + s.distance) * nrm;
    c.ri = point - xi;
    c.rj = point - xj;
    out.commit();
  }
}

} // namespace vedo::poly
