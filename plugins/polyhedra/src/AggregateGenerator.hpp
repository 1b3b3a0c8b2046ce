// Random convex aggregates: the hull of random points in an ellipsoid of
// axes (elongation, 1, flatness), scaled so that the intermediate extent of
// the hull along its principal axes (the dimension a square sieve opening
// tests) equals the requested size. Deterministic for a given seed.
#pragma once

#include "vedo/Types.hpp"
#include <cstdint>
#include <vector>

namespace vedo::poly {

struct AggregateSpec {
  std::uint64_t seed = 1;
  int points = 16;
  Scalar size = 1e-2;      // intermediate dimension, m
  Scalar elongation = 1.4; // longest / intermediate axis of the sampling ellipsoid
  Scalar flatness = 0.7;   // shortest / intermediate axis
};

// The raw points (before the hull); the shape scales the hull afterwards.
std::vector<Vec3> aggregatePoints(const AggregateSpec& s);

} // namespace vedo::poly
