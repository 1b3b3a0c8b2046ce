// The detector's rule on a closed box seen from outside and inside, over
// many sphere positions: outside, one contact wherever the sphere touches
// (face, convex edge, convex corner) with the analytic box's distance and
// normal; inside, one contact per face touched (concave edges and corners),
// each with that face's plane distance.
#include "MeshContacts.hpp"
#include "MeshTestSupport.hpp"

#include <catch2/catch.hpp>

using namespace vedo;
using namespace meshtest;

namespace {
meshes::TriangleMesh boxMesh(const Vec3& h) {
  return meshes::buildMesh(
      meshes::parseMesh(meshes::readMeshBytes(writeObj(box(h), "fbox.obj"), 100), 100), 1.0, "box");
}
} // namespace

TEST_CASE("meshes: outside a box mesh one contact, the analytic box's, at faces, edges, corners") {
  const Vec3 h(0.3, 0.2, 0.1);
  const auto m = boxMesh(h);
  CHECK(m.patches == 6);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  std::vector<Index> near;
  std::vector<meshes::MeshHit> hits;
  int faces = 0, edges = 0, corners = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 p(0.4 * u(rng), 0.3 * u(rng), 0.2 * u(rng));
    const Vec3 clamped = p.cwiseMax(-h).cwiseMin(h);
    const Vec3 d = p - clamped;
    if (d.norm() == 0) continue; // inside: the other test
    const Scalar reach = 0.08;
    meshes::meshContacts(m, p, reach, 8, near, hits);
    if (d.norm() >= reach) {
      CHECK(hits.empty());
      continue;
    }
    INFO("p " << p.transpose());
    REQUIRE(hits.size() == 1);
    CHECK(hits[0].distance == Approx(d.norm()).epsilon(1e-12));
    CHECK((hits[0].normal - d.normalized()).norm() < 1e-9);
    const int outside = (d.array() != 0).count();
    (outside == 1 ? faces : outside == 2 ? edges : corners)++;
    CHECK(int(hits[0].kind) == outside - 1); // Face, Edge, Vertex
  }
  CHECK(faces > 100);
  CHECK(edges > 100);
  CHECK(corners > 20);
}

TEST_CASE("meshes: inside a box mesh one contact per face touched") {
  const Vec3 h(0.3, 0.2, 0.1);
  const auto m = boxMesh(h);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  std::vector<Index> near;
  std::vector<meshes::MeshHit> hits;
  int two = 0, three = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 p = h.cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Scalar reach = 0.07;
    meshes::meshContacts(m, p, reach, 8, near, hits);
    std::size_t touched = 0;
    for (int a = 0; a < 3; ++a) touched += (h[a] - p[a] < reach) + (h[a] + p[a] < reach);
    INFO("p " << p.transpose());
    REQUIRE(hits.size() == touched);
    for (const auto& hit : hits) {
      CHECK(hit.kind == meshes::Feature::Face);
      // The face's distance along its axis.
      const int a = hit.normal.cwiseAbs().maxCoeff() == std::abs(hit.normal.x())   ? 0
                    : hit.normal.cwiseAbs().maxCoeff() == std::abs(hit.normal.y()) ? 1
                                                                                   : 2;
      CHECK(hit.distance == Approx(h[a] - std::abs(p[a])).epsilon(1e-12));
    }
    two += touched == 2;
    three += touched == 3;
  }
  CHECK(two > 100);
  CHECK(three > 10);
}

TEST_CASE("meshes: surfaceWithin says what the brute-force distance to every triangle says") {
  // The broad phase's question (is the surface within reach of a body
  // centre?), answered from the grid cells within reach only, against the
  // minimum over all triangles; on a box, a tube and a sliver-rich
  // Delaunay square, for points inside, outside and far away.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<Scalar> u(-1, 1), ur(0.001, 0.2);
  const std::vector<std::pair<std::string, Surface>> surfaces = {
      {"within-box.obj", box(Vec3(0.3, 0.2, 0.1))},
      {"within-tube.obj", tube(0.1, 0.2, 24, 0.0)},
      {"within-delaunay.obj", squareDelaunay(0.1, 500, 3)}};
  int within = 0, beyond = 0;
  for (const auto& [name, surface] : surfaces) {
    const auto m = meshes::buildMesh(
        meshes::parseMesh(meshes::readMeshBytes(writeObj(surface, name), 1000000), 1000000), 1.0,
        name);
    for (int k = 0; k < 4000; ++k) {
      const Vec3 p(0.5 * u(rng), 0.4 * u(rng), 0.4 * u(rng));
      const Scalar reach = ur(rng);
      Scalar d = INFINITY;
      for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        d = std::min(d, (p - meshes::closestOnTriangle(p, m.vertices[tri[0]], m.vertices[tri[1]],
                                                       m.vertices[tri[2]], m.normals[t])
                                 .point)
                            .norm());
      }
      if (std::abs(d - reach) < 1e-12) continue; // a tie either answer may take
      INFO(name << ": p " << p.transpose() << ", reach " << reach << ", distance " << d);
      CHECK(meshes::surfaceWithin(m, p, reach) == (d < reach));
      (d < reach ? within : beyond)++;
    }
  }
  CHECK(within > 1000);
  CHECK(beyond > 1000);
}
