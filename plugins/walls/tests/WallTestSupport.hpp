// Shared set-up for the wall tests: random poses, and a batch of
// (sphere, wall) pairs run through a detector.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"
#include <random>
#include <vector>

namespace walltest {

using namespace vedo;

// A scalar parameter as the scenario reader gives it.
inline RawParam rawScalar(double v, SourceLoc loc = {}) {
  return {ParamKind::Scalar, v, Vec3::Zero(), {}, std::move(loc)};
}

inline Quat randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<Scalar> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q;
}

// Pair k is sphere 2k against wall 2k+1, every wall with its own row.
struct Batch {
  BodyStore bodies;
  ShapeTable spheres, walls;
  std::vector<PairRef> pairs;
  std::vector<Contact> storage;
  InteractionContext ctx;

  void resize(std::size_t n) {
    bodies.resize(2 * n);
    pairs.clear();
    for (std::size_t k = 0; k < n; ++k) pairs.push_back({Index(2 * k), Index(2 * k + 1), 0});
    storage.resize(n);
    ctx.bodies = &bodies;
    ctx.shapeA = &spheres;
    ctx.shapeB = &walls;
  }
  Index sphere(std::size_t k) const { return Index(2 * k); }
  Index wall(std::size_t k) const { return Index(2 * k + 1); }
  void setSphere(std::size_t k, const Vec3& x, Scalar r) {
    bodies.x[sphere(k)] = x;
    bodies.radius[sphere(k)] = r;
    bodies.shapeRow[sphere(k)] = spheres.addRow({r});
  }
  void setWall(std::size_t k, const Vec3& x, const Quat& q, const std::vector<Scalar>& row,
               Scalar boundingRadius) {
    bodies.x[wall(k)] = x;
    bodies.q[wall(k)] = q;
    bodies.radius[wall(k)] = boundingRadius;
    bodies.shapeRow[wall(k)] = walls.addRow(row);
  }
  // Runs the detector; returns how many records it committed.
  std::size_t run(const ContactDetector& d, Index firstPair = 0) {
    ContactBuffer out(storage.data(), storage.size());
    d.detect(ctx, pairs.data(), firstPair, pairs.size(), out);
    return out.size();
  }
};

} // namespace walltest
