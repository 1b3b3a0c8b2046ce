// Shared set-up for the capsule tests: random rotations, the capsule's
// surface sampled without the detector's formulas, and a batch of pairs
// whose bodies (spheres or capsules) each have a pose and a row.
#pragma once

#include "vedo/ContactDetector.hpp"
#include <cmath>
#include <random>
#include <vector>

namespace capsuletest {

using namespace vedo;

inline Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<Scalar> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q;
}

// Points of a capsule's surface in its own frame: the lateral surface of the
// cylinder and the two hemispheres as latitude-longitude grids. `spacing`
// gets the farthest any surface point is from a sample.
inline std::vector<Vec3> sampleCapsule(Scalar R, Scalar L, Scalar& spacing) {
  const int angles = 120, along = 40, latitudes = 30;
  const Scalar dphi = 2 * M_PI / angles, dth = 0.5 * M_PI / latitudes;
  std::vector<Vec3> pts;
  for (int a = 0; a < angles; ++a)
    for (int s = 0; s <= along; ++s)
      pts.emplace_back(R * std::cos(a * dphi), R * std::sin(a * dphi), -L + s * 2 * L / along);
  for (Scalar side : {-1.0, 1.0})
    for (int t = 0; t <= latitudes; ++t)
      for (int a = 0; a < angles; ++a) {
        const Scalar th = t * dth; // from the equator to the pole
        pts.emplace_back(R * std::cos(th) * std::cos(a * dphi),
                         R * std::cos(th) * std::sin(a * dphi), side * (L + R * std::sin(th)));
      }
  spacing = 0.5 * std::max(std::hypot(R * dphi, 2 * L / along), std::hypot(R * dphi, R * dth));
  return pts;
}

// Inside the capsule: in the cylinder or in one of the end balls.
inline bool insideCapsule(const Vec3& p, Scalar R, Scalar L) {
  return (std::hypot(p.x(), p.y()) < R && std::abs(p.z()) < L) || (p - Vec3(0, 0, L)).norm() < R ||
         (p - Vec3(0, 0, -L)).norm() < R;
}

// The outward unit normal at a point w of the capsule's surface, and whether
// w is on the surface (to 1e-9).
inline bool onCapsuleSurface(const Vec3& w, Scalar R, Scalar L, Vec3& normal) {
  const Scalar rho = std::hypot(w.x(), w.y());
  if (std::abs(w.z()) <= L && std::abs(rho - R) < 1e-9) {
    normal = Vec3(w.x(), w.y(), 0) / rho;
    return true;
  }
  const Vec3 end(0, 0, w.z() < 0 ? -L : L);
  if (std::abs(w.z()) >= L - 1e-12 && std::abs((w - end).norm() - R) < 1e-9) {
    normal = (w - end).normalized();
    return true;
  }
  return false;
}

// Pair k is body 2k against body 2k+1, every body with its own row.
struct Batch {
  BodyStore bodies;
  ShapeTable first, second;
  std::vector<PairRef> pairs;
  std::vector<Contact> storage;
  InteractionContext ctx;

  void resize(std::size_t n) {
    bodies.resize(2 * n);
    pairs.clear();
    for (std::size_t k = 0; k < n; ++k) pairs.push_back({Index(2 * k), Index(2 * k + 1), 0});
    storage.resize(n);
    ctx.bodies = &bodies;
    ctx.shapeA = &first;
    ctx.shapeB = &second;
  }
  Index i(std::size_t k) const { return Index(2 * k); }
  Index j(std::size_t k) const { return Index(2 * k + 1); }
  // A sphere's row is its radius; a capsule's {radius, half_length}, its
  // bounding radius the sum.
  void set(Index body, ShapeTable& table, const Vec3& x, const Quat& q,
           const std::vector<Scalar>& row) {
    bodies.x[body] = x;
    bodies.q[body] = q;
    bodies.radius[body] = row.size() > 1 ? row[0] + row[1] : row[0];
    bodies.shapeRow[body] = table.addRow(row);
  }
  std::size_t run(const ContactDetector& d, Index firstPair = 0) {
    ContactBuffer out(storage.data(), storage.size());
    d.detect(ctx, pairs.data(), firstPair, pairs.size(), out);
    return out.size();
  }
};

} // namespace capsuletest
