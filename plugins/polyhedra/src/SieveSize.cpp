#include "SieveSize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedo::poly {

namespace {
struct Frame {
  Vec3 u, d1, d2;
};

// Direction from spherical angles (a from +z, b about z), the square turned by t.
Frame frame(Scalar a, Scalar b, Scalar t) {
  const Scalar sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
  const Vec3 u(sa * cb, sa * sb, ca), e1(ca * cb, ca * sb, -sa), e2(-sb, cb, 0);
  const Scalar st = std::sin(t), ct = std::cos(t);
  return {u, ct * e1 + st * e2, -st * e1 + ct * e2};
}

Scalar width(const std::vector<Vec3>& v, const Vec3& d) {
  Scalar lo = std::numeric_limits<Scalar>::infinity(), hi = -lo;
  for (const Vec3& p : v) {
    const Scalar s = p.dot(d);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return hi - lo;
}

Scalar side(const std::vector<Vec3>& v, Scalar a, Scalar b, Scalar t) {
  const Frame f = frame(a, b, t);
  return std::max(width(v, f.d1), width(v, f.d2));
}

struct Candidate {
  Scalar side, a, b, t;
};
} // namespace

SieveFit sieveSize(const std::vector<Vec3>& v) {
  // Coarse: a Fibonacci half sphere (u and -u give the same shadow) and
  // turns of the square over a quarter turn (its symmetry).
  const int nDir = 1500, nTurn = 36;
  std::vector<Candidate> all;
  all.reserve(std::size_t(nDir));
  for (int k = 0; k < nDir; ++k) {
    const Scalar z = 1 - (k + 0.5) / nDir;
    const Scalar a = std::acos(z), b = std::fmod(k * M_PI * (3 - std::sqrt(5.0)), 2 * M_PI);
    Candidate best{std::numeric_limits<Scalar>::infinity(), a, b, 0};
    for (int j = 0; j < nTurn; ++j) {
      const Scalar t = 0.5 * M_PI * j / nTurn;
      const Scalar s = side(v, a, b, t);
      if (s < best.side) best.side = s, best.t = t;
    }
    all.push_back(best);
  }
  const std::size_t keep = 12;
  std::partial_sort(all.begin(), all.begin() + keep, all.end(),
                    [](const Candidate& p, const Candidate& q) { return p.side < q.side; });
  // Refine the best few by a pattern search in (a, b, t): the 26 moves of a
  // cube's neighbours, so that it can follow the ridges where the square's
  // two widths are equal.
  Candidate best = all[0];
  for (std::size_t c = 0; c < keep; ++c) {
    Candidate x = all[c];
    // Each accepted move lowers the side; the count is bounded all the same
    // (a few hundred moves in practice), so no hull can keep it going.
    int moves = 0;
    for (Scalar step = 0.03; step > 1e-9 && moves < 100000; ++moves) {
      bool moved = false;
      for (int m = 0; m < 27; ++m) {
        if (m == 13) continue;
        const Scalar da = (m % 3 - 1) * step, db = (m / 3 % 3 - 1) * step, dt = (m / 9 - 1) * step;
        const Scalar s = side(v, x.a + da, x.b + db, x.t + dt);
        if (s < x.side) {
          x = {s, x.a + da, x.b + db, x.t + dt};
          moved = true;
        }
      }
      if (!moved) step *= 0.5;
    }
    if (x.side < best.side) best = x;
  }
  const Frame f = frame(best.a, best.b, best.t);
  return {best.side, f.u, f.d1, f.d2};
}

} // namespace vedo::poly
