// Counter-based random numbers: a value depends only on (seed, stream, counter),
// so stochastic laws are reproducible, independent of thread count and body
// order, and restartable without saving generator state.
#pragma once

#include <cmath>
#include <cstdint>

namespace vedo {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline double uniform01(std::uint64_t& state) {
  return double(splitmix64(state) >> 11) * 0x1.0p-53;
}

// A stream seeded from several keys (seed, body id, step, ...).
inline std::uint64_t hashKeys(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  std::uint64_t s = a ^ 0x243F6A8885A308D3ull;
  std::uint64_t h = splitmix64(s);
  s = h ^ b;
  h = splitmix64(s);
  s = h ^ c;
  return splitmix64(s);
}

// Standard normal deviates by Box-Muller, two at a time.
inline void normalPair(std::uint64_t& state, double& z0, double& z1) {
  double u1 = uniform01(state);
  const double u2 = uniform01(state);
  if (u1 < 1e-300) u1 = 1e-300;
  const double r = std::sqrt(-2.0 * std::log(u1));
  z0 = r * std::cos(6.283185307179586 * u2);
  z1 = r * std::sin(6.283185307179586 * u2);
}

} // namespace vedo
