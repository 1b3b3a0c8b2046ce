#include "MassProperties.hpp"

#include "vedo/Error.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>

namespace vedo::poly {

namespace {
void subexpressions(Scalar w0, Scalar w1, Scalar w2, Scalar& f1, Scalar& f2, Scalar& f3, Scalar& g0,
                    Scalar& g1, Scalar& g2) {
  const Scalar t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
  f1 = t0 + w2;
  f2 = t2 + w2 * f1;
  f3 = w0 * t1 + w1 * t2 + w2 * f2;
  g0 = f2 + w0 * (f1 + w0);
  g1 = f2 + w1 * (f1 + w1);
  g2 = f2 + w2 * (f1 + w2);
}
} // namespace

PolyMass polyhedronMass(const ConvexMesh& m) {
  // Integrate about the vertex mean: far from the origin, the second
  // moments would otherwise cancel against V c^2 and lose digits.
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : m.vertices) o += v;
  o /= Scalar(m.vertices.size());
  Scalar in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& f : m.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 p0 = m.vertices[std::size_t(f[0])] - o;
      const Vec3 p1 = m.vertices[std::size_t(f[k])] - o;
      const Vec3 p2 = m.vertices[std::size_t(f[k + 1])] - o;
      const Vec3 d = (p1 - p0).cross(p2 - p0);
      Scalar f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z,
          g2z;
      subexpressions(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
      subexpressions(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
      subexpressions(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
      in[0] += d.x() * f1x;
      in[1] += d.x() * f2x;
      in[2] += d.y() * f2y;
      in[3] += d.z() * f2z;
      in[4] += d.x() * f3x;
      in[5] += d.y() * f3y;
      in[6] += d.z() * f3z;
      in[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
      in[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
      in[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
    }
  const Scalar mult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                           1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int k = 0; k < 10; ++k) in[k] *= mult[k];
  PolyMass r;
  r.volume = in[0];
  if (!(r.volume > 0)) throw Error("polyhedron: non-positive volume (faces inward or flat)");
  const Vec3 c(in[1] / r.volume, in[2] / r.volume, in[3] / r.volume);
  r.centre = c + o;
  const Scalar v = r.volume;
  Mat3& I = r.inertia;
  I(0, 0) = in[5] + in[6] - v * (c.y() * c.y() + c.z() * c.z());
  I(1, 1) = in[4] + in[6] - v * (c.z() * c.z() + c.x() * c.x());
  I(2, 2) = in[4] + in[5] - v * (c.x() * c.x() + c.y() * c.y());
  I(0, 1) = I(1, 0) = -(in[7] - v * c.x() * c.y());
  I(1, 2) = I(2, 1) = -(in[8] - v * c.y() * c.z());
  I(0, 2) = I(2, 0) = -(in[9] - v * c.z() * c.x());
  return r;
}

PrincipalFrame toPrincipalFrame(ConvexMesh& m) {
  const PolyMass pm = polyhedronMass(m);
  PrincipalFrame pf;
  pf.centre = pm.centre;
  pf.volume = pm.volume;
  const Mat3& I = pm.inertia;
  const Scalar off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  // Already diagonal (boxes, given aligned): keep the input axes, so that a
  // cube placed face-down stays face-down and no axes are permuted.
  if (off <= 1e-12 * I.trace()) {
    pf.rotation.setIdentity();
    pf.moments = I.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> es(I);
    pf.rotation = es.eigenvectors();
    if (pf.rotation.determinant() < 0) pf.rotation.col(2) *= -1;
    pf.moments = es.eigenvalues();
  }
  for (Vec3& v : m.vertices) v = pf.rotation.transpose() * (v - pf.centre);
  m.finish();
  return pf;
}

} // namespace vedo::poly
