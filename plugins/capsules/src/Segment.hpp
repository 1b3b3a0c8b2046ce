// Nearest points on axis segments, the geometry of every capsule contact. A
// segment is its centre c, unit direction a and half length L: the points
// c + s a with s in [-L, L].
#pragma once

#include "vedo/Types.hpp"
#include <algorithm>

namespace vedo::capsules {

inline Scalar clampTo(Scalar s, Scalar L) {
  return std::min(L, std::max(-L, s));
}

// The point of the segment nearest to p.
inline Vec3 nearestOnSegment(const Vec3& c, const Vec3& a, Scalar L, const Vec3& p) {
  return c + clampTo(a.dot(p - c), L) * a;
}

struct SegmentPair {
  Vec3 onFirst, onSecond;
};

// A pair of nearest points of two segments (Ericson, Real-Time Collision
// Detection, 5.1.9, in centre-direction form). Parallel segments have a
// whole interval of nearest pairs; the middle of their common span is
// taken, so that two capsules lying side by side touch at the middle of
// their overlap and not at an end, which would give them a spurious torque.
inline SegmentPair nearestSegmentPair(const Vec3& c1, const Vec3& a1, Scalar L1, const Vec3& c2,
                                      const Vec3& a2, Scalar L2) {
  const Vec3 r = c1 - c2;
  const Scalar b = a1.dot(a2), d = a1.dot(r), e = a2.dot(r);
  const Scalar denom = 1 - b * b; // sin^2 of the angle between the axes
  Scalar s;
  if (denom > 1e-14) {
    s = clampTo((b * e - d) / denom, L1);
  } else {
    // Segment 2 spans [-d - L2, -d + L2] along segment 1 (|b| = 1).
    const Scalar lo = std::max(-L1, -d - L2), hi = std::min(L1, -d + L2);
    s = clampTo(0.5 * (lo + hi), L1);
  }
  const Scalar t = clampTo(s * b + e, L2);
  // If t was clamped, s is re-chosen against the clamped end.
  s = clampTo(t * b - d, L1);
  return {c1 + s * a1, c2 + t * a2};
}

} // namespace vedo::capsules
