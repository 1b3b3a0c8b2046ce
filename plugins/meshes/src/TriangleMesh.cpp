#include "TriangleMesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

namespace vedo::meshes {

namespace {
// Sides shorter than this fraction of the longest make a triangle a needle
// or a sliver no contact normal can be trusted on (|cross| / longest^2).
constexpr Scalar kDegenerate = 1e-12;

Index findRoot(std::vector<Index>& parent, Index a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}
} // namespace

TriangleMesh buildMesh(const TriangleSoup& soup, Scalar scale, const std::string& name) {
  TriangleMesh m;
  m.name = name;
  if (soup.triangles.empty()) throw MeshFileError("the " + soup.format + " file has no triangles");
  // Weld vertices with identical coordinates (exactly: CAD exporters write
  // a shared corner the same way each time).
  std::map<std::array<Scalar, 3>, Index> index;
  std::vector<Index> remap(soup.vertices.size());
  for (std::size_t k = 0; k < soup.vertices.size(); ++k) {
    const Vec3 x = soup.vertices[k] * scale;
    auto [it, added] = index.emplace(std::array<Scalar, 3>{x.x(), x.y(), x.z()}, Index(0));
    if (added) {
      it->second = Index(m.vertices.size());
      m.vertices.push_back(x);
    }
    remap[k] = it->second;
  }
  const std::size_t nt = soup.triangles.size();
  m.triangles.resize(nt);
  m.normals.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) {
    auto& t = m.triangles[k];
    for (int c = 0; c < 3; ++c) t[std::size_t(c)] = remap[soup.triangles[k][std::size_t(c)]];
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    const Scalar longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(n.norm() > kDegenerate * longest)) {
      std::ostringstream msg;
      msg.precision(9);
      msg << triangleName(soup, k) << " is degenerate (its corners are repeated or collinear: "
          << "area " << 0.5 * n.norm() << " m^2, longest side " << std::sqrt(longest)
          << " m); remove it from the mesh";
      throw MeshFileError(msg.str());
    }
    m.normals[k] = n.normalized();
  }
  // Edges: sort the (lower, higher) vertex pairs of all corners.
  struct Half {
    Index a, b, tri, side;
  };
  std::vector<Half> half;
  half.reserve(3 * nt);
  for (std::size_t k = 0; k < nt; ++k)
    for (Index s = 0; s < 3; ++s) {
      const Index a = m.triangles[k][s], b = m.triangles[k][(s + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), Index(k), s});
    }
  std::sort(half.begin(), half.end(), [](const Half& x, const Half& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.tri < y.tri;
  });
  m.triEdges.resize(nt);
  m.edgeFaceStart.push_back(0);
  std::vector<Index> parent(nt);
  std::iota(parent.begin(), parent.end(), Index(0));
  for (std::size_t h = 0; h < half.size();) {
    std::size_t e = h;
    while (e < half.size() && half[e].a == half[h].a && half[e].b == half[h].b) ++e;
    const Index id = Index(m.edges.size());
    m.edges.push_back({half[h].a, half[h].b});
    for (std::size_t k = h; k < e; ++k) {
      m.triEdges[half[k].tri][half[k].side] = id;
      m.edgeFaces.push_back(half[k].tri);
    }
    m.edgeFaceStart.push_back(Index(m.edgeFaces.size()));
    const std::size_t faces = e - h;
    if (faces == 1) ++m.boundaryEdges;
    if (faces > 2) ++m.nonManifoldEdges;
    if (faces == 2) {
      const Index f = half[h].tri, g = half[h + 1].tri;
      // Consistent faces run through a shared edge in opposite directions.
      const bool fForward = m.triangles[f][half[h].side] == half[h].a;
      const bool gForward = m.triangles[g][half[h + 1].side] == half[h].a;
      if (fForward == gForward) ++m.inconsistentEdges;
      // Coplanar neighbours (either orientation) are one flat patch.
      if (std::abs(m.normals[f].dot(m.normals[g])) >= kCoplanarCos)
        parent[findRoot(parent, f)] = findRoot(parent, g);
    }
    h = e;
  }
  // Patches numbered in order of their first triangle.
  m.patch.assign(nt, kNoIndex);
  std::vector<Index> number(nt, kNoIndex);
  for (std::size_t k = 0; k < nt; ++k) {
    const Index r = findRoot(parent, Index(k));
    if (number[r] == kNoIndex) number[r] = m.patches++;
    m.patch[k] = number[r];
  }
  // Vertex neighbours, from the edges.
  const std::size_t nv = m.vertices.size();
  m.vertexStart.assign(nv + 1, 0);
  for (const auto& e : m.edges) ++m.vertexStart[e[0] + 1], ++m.vertexStart[e[1] + 1];
  for (std::size_t v = 0; v < nv; ++v) m.vertexStart[v + 1] += m.vertexStart[v];
  m.vertexNbrs.resize(m.vertexStart[nv]);
  std::vector<Index> fill(m.vertexStart.begin(), m.vertexStart.end() - 1);
  for (const auto& e : m.edges) {
    m.vertexNbrs[fill[e[0]]++] = e[1];
    m.vertexNbrs[fill[e[1]]++] = e[0];
  }
  m.lo = m.hi = m.vertices[0];
  for (const Vec3& v : m.vertices) {
    m.lo = m.lo.cwiseMin(v);
    m.hi = m.hi.cwiseMax(v);
    m.radius = std::max(m.radius, v.norm());
  }
  m.grid.build(m.vertices, m.triangles);
  return m;
}

} // namespace vedo::meshes
