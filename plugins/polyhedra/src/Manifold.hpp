// A contact manifold between two convex bodies: one normal, a few points.
#pragma once

#include "vedo/Types.hpp"

namespace vedo::poly {

struct Manifold {
  static constexpr int kMax = 4; // points kept per pair (a quad supports a face)
  static constexpr int kCandidates = 64;
  Vec3 normal = Vec3::UnitZ(); // unit, from body j (second) towards body i (first)
  int count = 0;
  Vec3 point[kCandidates];   // contact points (midway through the overlap)
  Scalar depth[kCandidates]; // > 0 penetration, < 0 gap

  void clear() { count = 0; }
  void add(const Vec3& p, Scalar d) {
    if (count < kCandidates) {
      point[count] = p;
      depth[count] = d;
      ++count;
    }
  }
  // Keeps at most kMax points that span the contact area: the deepest, the
  // farthest from it, then the two that enlarge the quad most on either side.
  // Survivors keep their relative order, so history slots stay with points.
  void reduce();
};

} // namespace vedo::poly
