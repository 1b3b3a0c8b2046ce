#include "Hull.hpp"

#include "vedo/Error.hpp"
#include <algorithm>
#include <cmath>
#include <set>

namespace vedo::poly {

namespace {
struct Tri {
  std::array<int, 3> v;
  Vec3 n;
  Scalar d;
};

Tri makeTri(const std::vector<Vec3>& p, int a, int b, int c) {
  Tri t{{a, b, c}, Vec3::Zero(), 0};
  t.n = (p[std::size_t(b)] - p[std::size_t(a)]).cross(p[std::size_t(c)] - p[std::size_t(a)]);
  t.n.normalize();
  t.d = t.n.dot(p[std::size_t(a)]);
  return t;
}
} // namespace

std::vector<std::array<int, 3>> convexHull(const std::vector<Vec3>& p) {
  const std::size_t n = p.size();
  if (n < 4) throw Error("polyhedron: a hull needs at least 4 points");
  Scalar scale = 0;
  for (const Vec3& x : p) scale = std::max(scale, (x - p[0]).norm());
  const Scalar eps = 1e-10 * scale;
  // Initial tetrahedron from extreme points, so that it is well shaped.
  int i0 = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (p[k].x() < p[std::size_t(i0)].x()) i0 = int(k);
  int i1 = -1, i2 = -1, i3 = -1;
  Scalar best = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (Scalar d = (p[k] - p[std::size_t(i0)]).norm(); d > best) best = d, i1 = int(k);
  best = 0;
  const Vec3 e = (p[std::size_t(i1)] - p[std::size_t(i0)]).normalized();
  for (std::size_t k = 0; k < n; ++k)
    if (Scalar d = (p[k] - p[std::size_t(i0)]).cross(e).norm(); d > best) best = d, i2 = int(k);
  if (i2 < 0 || best < eps) throw Error("polyhedron: the points are collinear");
  const Tri base = makeTri(p, i0, i1, i2);
  best = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (Scalar d = std::abs(base.n.dot(p[k]) - base.d); d > best) best = d, i3 = int(k);
  if (i3 < 0 || best < eps) throw Error("polyhedron: the points are coplanar");

  std::vector<Tri> hull;
  const Vec3 inside =
      (p[std::size_t(i0)] + p[std::size_t(i1)] + p[std::size_t(i2)] + p[std::size_t(i3)]) / 4;
  auto add = [&](int a, int b, int c) {
    Tri t = makeTri(p, a, b, c);
    if (t.n.dot(inside) - t.d > 0) t = makeTri(p, a, c, b); // orient outward
    hull.push_back(t);
  };
  add(i0, i1, i2);
  add(i0, i1, i3);
  add(i0, i2, i3);
  add(i1, i2, i3);

  for (std::size_t k = 0; k < n; ++k) {
    const int ik = int(k);
    if (ik == i0 || ik == i1 || ik == i2 || ik == i3) continue;
    std::vector<bool> visible(hull.size());
    bool any = false;
    for (std::size_t f = 0; f < hull.size(); ++f)
      any |= (visible[f] = hull[f].n.dot(p[k]) - hull[f].d > eps);
    if (!any) continue; // inside (or on) the current hull
    // Horizon: directed edges of visible faces whose twin is not visible.
    std::set<std::pair<int, int>> vis;
    for (std::size_t f = 0; f < hull.size(); ++f)
      if (visible[f])
        for (int s = 0; s < 3; ++s)
          vis.insert({hull[f].v[std::size_t(s)], hull[f].v[std::size_t((s + 1) % 3)]});
    std::vector<Tri> next;
    for (std::size_t f = 0; f < hull.size(); ++f)
      if (!visible[f]) next.push_back(hull[f]);
    for (const auto& [a, b] : vis)
      if (!vis.count({b, a})) next.push_back(makeTri(p, a, b, ik)); // keeps the orientation
    hull = std::move(next);
  }
  std::vector<std::array<int, 3>> out;
  for (const Tri& t : hull) out.push_back(t.v);
  return out;
}

} // namespace vedo::poly
