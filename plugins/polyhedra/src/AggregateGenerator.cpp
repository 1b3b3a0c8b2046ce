#include "AggregateGenerator.hpp"

#include <cmath>
#include <random>

namespace vedo::poly {

std::vector<Vec3> aggregatePoints(const AggregateSpec& s) {
  std::mt19937_64 rng(s.seed * 0x9E3779B97F4A7C15ull + 12345);
  std::normal_distribution<Scalar> g;
  std::uniform_real_distribution<Scalar> u(0, 1);
  const Vec3 axes(0.5 * s.elongation, 0.5, 0.5 * s.flatness);
  std::vector<Vec3> p;
  for (int k = 0; k < s.points; ++k) {
    // Near the surface (radius^(1/6)) so that most points end up on the hull.
    Vec3 d(g(rng), g(rng), g(rng));
    d.normalize();
    p.push_back(std::pow(u(rng), 1.0 / 6) * d.cwiseProduct(axes));
  }
  return p;
}

} // namespace vedo::poly
