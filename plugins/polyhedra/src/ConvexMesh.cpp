#include "ConvexMesh.hpp"

#include "vedo/Error.hpp"
#include <algorithm>
#include <cmath>
#include <map>

namespace vedo::poly {

void ConvexMesh::finish() {
  normals.clear();
  offsets.clear();
  edges.clear();
  for (const auto& f : faces) {
    // Newell's normal: robust for polygons with nearly collinear vertices.
    Vec3 n = Vec3::Zero(), c = Vec3::Zero();
    for (std::size_t k = 0; k < f.size(); ++k) {
      const Vec3& a = vertices[std::size_t(f[k])];
      const Vec3& b = vertices[std::size_t(f[(k + 1) % f.size()])];
      n += a.cross(b);
      c += a;
    }
    c /= Scalar(f.size());
    // A zero-area face (a flat box's side) keeps the normal its loop was built for.
    if (n.norm() > 0) n.normalize();
    normals.push_back(n);
    offsets.push_back(n.dot(c));
  }
  std::map<std::pair<int, int>, std::size_t> open;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      auto it = open.find({b, a});
      if (it != open.end()) {
        edges[it->second][3] = int(fi);
        open.erase(it);
      } else {
        open[{a, b}] = edges.size();
        edges.push_back({a, b, int(fi), -1});
      }
    }
  }
  if (!open.empty()) throw Error("polyhedron: the faces do not close the surface");
  finishArcs();
  radius = 0;
  lo = hi = vertices.empty() ? Vec3::Zero() : vertices[0];
  for (const Vec3& v : vertices) {
    radius = std::max(radius, v.norm());
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

void ConvexMesh::finishArcs() {
  arcs.resize(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
    arcs[e] = normals[std::size_t(edges[e][3])].cross(normals[std::size_t(edges[e][2])]);
}

Scalar ConvexMesh::support(const Vec3& d) const {
  Scalar s = -std::numeric_limits<Scalar>::infinity();
  for (const Vec3& v : vertices) s = std::max(s, v.dot(d));
  return s;
}

ConvexMesh meshFromTriangles(const std::vector<Vec3>& points,
                             const std::vector<std::array<int, 3>>& triangles) {
  Scalar scale = 0;
  for (const Vec3& p : points) scale = std::max(scale, p.norm());
  std::vector<Vec3> tn;
  std::vector<Scalar> td;
  for (const auto& t : triangles) {
    const Vec3 n = (points[std::size_t(t[1])] - points[std::size_t(t[0])])
                       .cross(points[std::size_t(t[2])] - points[std::size_t(t[0])])
                       .normalized();
    tn.push_back(n);
    td.push_back(n.dot(points[std::size_t(t[0])]));
  }
  // Greedy grouping by plane: hull triangles of one face share it to round-off.
  std::vector<int> group(triangles.size(), -1);
  std::vector<std::vector<int>> polys;
  std::vector<Vec3> polyNormal;
  for (std::size_t a = 0; a < triangles.size(); ++a) {
    if (group[a] >= 0) continue;
    const int g = int(polys.size());
    std::vector<int> verts;
    for (std::size_t b = a; b < triangles.size(); ++b) {
      if (group[b] >= 0) continue;
      if (tn[a].dot(tn[b]) > 1 - 1e-10 && std::abs(td[a] - td[b]) < 1e-10 * scale) {
        group[b] = g;
        for (int v : triangles[b])
          if (std::find(verts.begin(), verts.end(), v) == verts.end()) verts.push_back(v);
      }
    }
    polys.push_back(verts);
    polyNormal.push_back(tn[a]);
  }
  // Order each polygon counter-clockwise around its centroid.
  for (std::size_t g = 0; g < polys.size(); ++g) {
    auto& f = polys[g];
    Vec3 c = Vec3::Zero();
    for (int v : f) c += points[std::size_t(v)];
    c /= Scalar(f.size());
    const Vec3 n = polyNormal[g];
    const Vec3 u = (points[std::size_t(f[0])] - c).normalized();
    const Vec3 w = n.cross(u);
    std::sort(f.begin(), f.end(), [&](int p, int q) {
      const Vec3 dp = points[std::size_t(p)] - c, dq = points[std::size_t(q)] - c;
      return std::atan2(dp.dot(w), dp.dot(u)) < std::atan2(dq.dot(w), dq.dot(u));
    });
  }
  // Keep only the vertices the faces use, renumbered.
  ConvexMesh m;
  std::map<int, int> renum;
  for (auto& f : polys)
    for (int& v : f) {
      auto it = renum.find(v);
      if (it == renum.end()) {
        it = renum.emplace(v, int(m.vertices.size())).first;
        m.vertices.push_back(points[std::size_t(v)]);
      }
      v = it->second;
    }
  m.faces = std::move(polys);
  m.finish();
  return m;
}

ConvexMesh boxMesh(const Vec3& h) {
  ConvexMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(
        Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  m.faces = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  // Normals by construction, so that a zero-thickness box keeps its side normals.
  m.finish();
  m.normals = {-Vec3::UnitX(), Vec3::UnitX(),  -Vec3::UnitY(),
               Vec3::UnitY(),  -Vec3::UnitZ(), Vec3::UnitZ()};
  m.finishArcs();
  resizeBox(m, h);
  return m;
}

void resizeBox(ConvexMesh& m, const Vec3& h) {
  for (int k = 0; k < 8; ++k)
    m.vertices[std::size_t(k)] =
        Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z());
  m.offsets = {h.x(), h.x(), h.y(), h.y(), h.z(), h.z()};
  m.radius = h.norm();
  m.lo = -h;
  m.hi = h;
}

} // namespace vedo::poly
