// Standard normal deviates for the thermal kicks, drawn from the kernel's
// counter-based stream (vedo/Random.hpp) so that a run stays reproducible and
// independent of thread count. Marsaglia's polar method instead of
// Box-Muller: one log and one square root per pair and no sine or cosine,
// which made Box-Muller the largest cost of a colloid step (profiled: sincos
// and log were 35 % of a 400-particle run). The rejection loop consumes a
// variable, but deterministic, number of draws from the body's own stream.
#pragma once

#include "vedo/Random.hpp"
#include <cmath>
#include <cstdint>

namespace vedo::colloids {

inline void polarPair(std::uint64_t& state, double& z0, double& z1) {
  for (;;) {
    const double u = 2 * uniform01(state) - 1, v = 2 * uniform01(state) - 1;
    const double s = u * u + v * v;
    if (s >= 1 || s == 0) continue; // outside the unit disc: 21 % of draws
    const double f = std::sqrt(-2 * std::log(s) / s);
    z0 = u * f;
    z1 = v * f;
    return;
  }
}

// n <= 6 deviates into z.
inline void normals(std::uint64_t& state, double* z, int n) {
  for (int k = 0; k + 1 < n; k += 2) polarPair(state, z[k], z[k + 1]);
  if (n % 2 != 0) {
    double spare;
    polarPair(state, z[n - 1], spare);
  }
}

} // namespace vedo::colloids
