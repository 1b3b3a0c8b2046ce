// Mass properties from the divergence theorem (Eberly) against values
// computed independently: analytic for boxes, a tetrahedral decomposition
// (each face triangle with an interior apex, closed-form tetrahedron
// moments) for random hulls; and the hull itself against its input points.
#include "AggregateGenerator.hpp"
#include "Hull.hpp"
#include "MassProperties.hpp"
#include "Polyhedron.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace vedo;
using namespace vedo::poly;

namespace {
struct Tet {
  Scalar volume = 0;
  Vec3 first = Vec3::Zero();  // integral of x
  Mat3 second = Mat3::Zero(); // integral of (x - apex) (x - apex)^T
  Vec3 apex = Vec3::Zero();
};

// Sum over tetrahedra (apex o, face triangle): for a tetrahedron with
// vertices v0..v3, the integral of x x^T is V/20 (sum v v^T + s s^T), s = sum v.
Tet tetrahedra(const ConvexMesh& m) {
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : m.vertices) o += v;
  o /= Scalar(m.vertices.size());
  Tet t;
  for (const auto& f : m.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      // Relative to the apex, so that the moments keep their digits.
      const Vec3 v[4] = {Vec3::Zero(), m.vertices[std::size_t(f[0])] - o,
                         m.vertices[std::size_t(f[k])] - o, m.vertices[std::size_t(f[k + 1])] - o};
      const Scalar vol = (v[1] - v[0]).cross(v[2] - v[0]).dot(v[3] - v[0]) / 6;
      Vec3 s = Vec3::Zero();
      Mat3 vv = Mat3::Zero();
      for (const Vec3& x : v) s += x, vv += x * x.transpose();
      t.volume += vol;
      t.first += vol * (s / 4 + o);
      t.second += vol / 20 * (vv + s * s.transpose());
    }
  t.apex = o;
  return t;
}

Mat3 inertiaAboutCentre(const Tet& t) {
  const Vec3 c = t.first / t.volume - t.apex;
  const Mat3 cov = t.second - t.volume * c * c.transpose();
  return cov.trace() * Mat3::Identity() - cov;
}

ConvexMesh hullOf(const std::vector<Vec3>& p) {
  return meshFromTriangles(p, convexHull(p));
}
} // namespace

TEST_CASE("box: volume, centre and inertia are the analytic ones", "[geometry]") {
  const Vec3 h(0.01, 0.02, 0.035), off(0.3, -0.2, 0.1);
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k)
    p.push_back(off + Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  ConvexMesh m = hullOf(p);
  CHECK(m.faces.size() == 6); // coplanar hull triangles merged into quads
  CHECK(m.vertices.size() == 8);
  CHECK(m.edges.size() == 12);
  const PolyMass pm = polyhedronMass(m);
  const Vec3 a = 2 * h;
  const Scalar V = a.prod();
  CHECK(std::abs(pm.volume / V - 1) < 1e-9);
  CHECK((pm.centre - off).norm() < 1e-9 * h.norm());
  const Vec3 I = V / 12 *
                 Vec3(a.y() * a.y() + a.z() * a.z(), a.x() * a.x() + a.z() * a.z(),
                      a.x() * a.x() + a.y() * a.y());
  CHECK((pm.inertia - Mat3(I.asDiagonal())).norm() < 1e-9 * I.norm());
  // The shape row: principal frame = box axes (no permutation), dims sorted.
  const auto row = Polyhedron::rowFromPoints(p, 0);
  CHECK(std::abs(row[Polyhedron::Volume] / V - 1) < 1e-9);
  for (int d = 0; d < 3; ++d)
    CHECK(std::abs(row[std::size_t(Polyhedron::InertiaX + d)] * V / I[d] - 1) < 1e-9);
  CHECK(row[Polyhedron::RotW] == 1.0);
  CHECK(std::abs(row[Polyhedron::DimA] - a.z()) < 1e-12);
  CHECK(std::abs(row[Polyhedron::DimB] - a.y()) < 1e-12);
  CHECK(std::abs(row[Polyhedron::DimC] - a.x()) < 1e-12);
  CHECK((Vec3(row[Polyhedron::CentreX], row[Polyhedron::CentreY], row[Polyhedron::CentreZ]) - off)
            .norm() < 1e-12);
}

TEST_CASE("cube: inertia a^2/6 per unit mass, radius half the diagonal", "[geometry]") {
  const Scalar a = 0.01;
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k)
    p.push_back(0.5 * a * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
  const auto row = Polyhedron::rowFromPoints(p, 0);
  CHECK(std::abs(row[Polyhedron::Volume] / (a * a * a) - 1) < 1e-9);
  for (int d = 0; d < 3; ++d)
    CHECK(std::abs(row[std::size_t(Polyhedron::InertiaX + d)] / (a * a / 6) - 1) < 1e-9);
  CHECK(std::abs(row[Polyhedron::Radius] / (0.5 * a * std::sqrt(3.0)) - 1) < 1e-12);
}

TEST_CASE("random hulls: the hull is convex, closed and holds every point", "[geometry]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    AggregateSpec s;
    s.seed = seed;
    s.points = 8 + int(seed % 40);
    const auto p = aggregatePoints(s);
    const ConvexMesh m = hullOf(p);
    INFO("seed " << seed);
    // Euler's formula for a closed convex polyhedron.
    CHECK(int(m.vertices.size()) - int(m.edges.size()) + int(m.faces.size()) == 2);
    for (const Vec3& x : p)
      for (std::size_t f = 0; f < m.faces.size(); ++f)
        CHECK(m.normals[f].dot(x) - m.offsets[f] < 1e-12);
    for (std::size_t f = 0; f < m.faces.size(); ++f)
      for (int v : m.faces[f])
        CHECK(std::abs(m.normals[f].dot(m.vertices[std::size_t(v)]) - m.offsets[f]) < 1e-12);
    for (const auto& e : m.edges) CHECK(e[3] >= 0); // every edge has two faces
  }
}

TEST_CASE("random hulls: mass properties match a tetrahedral decomposition to 1e-9", "[geometry]") {
  std::mt19937_64 rng(7);
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    AggregateSpec s;
    s.seed = seed;
    s.points = 6 + int(seed % 60);
    s.elongation = 1 + 0.05 * Scalar(seed);
    auto p = aggregatePoints(s);
    const Vec3 off(0.1 * Scalar(seed), -0.05, 0.2); // away from the origin on purpose
    for (Vec3& x : p) x = x * 0.01 + off;
    ConvexMesh m = hullOf(p);
    const PolyMass pm = polyhedronMass(m);
    const Tet t = tetrahedra(m);
    const Mat3 It = inertiaAboutCentre(t);
    INFO("seed " << seed);
    CHECK(std::abs(pm.volume / t.volume - 1) < 1e-9);
    const Scalar L = std::cbrt(t.volume);
    CHECK((pm.centre - t.first / t.volume).norm() < 1e-9 * L);
    INFO("inertia rel " << (pm.inertia - It).norm() / It.norm());
    CHECK((pm.inertia - It).norm() < 1e-9 * It.norm());
    // Principal frame: centre at the origin, diagonal tensor = the moments.
    const PrincipalFrame pf = toPrincipalFrame(m);
    const Tet tp = tetrahedra(m);
    const Mat3 Ip = inertiaAboutCentre(tp);
    CHECK((tp.first / tp.volume).norm() < 1e-9 * L);
    CHECK((Ip - Mat3(pf.moments.asDiagonal())).norm() < 1e-9 * Ip.norm());
    CHECK(pf.rotation.determinant() == Approx(1.0).epsilon(1e-12));
  }
}

TEST_CASE("random-hull rows: the intermediate dimension is the requested size", "[geometry]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    AggregateSpec s;
    s.seed = seed;
    s.size = 4.75e-3;
    const auto row = Polyhedron::rowFromPoints(aggregatePoints(s), s.size);
    CHECK(std::abs(row[Polyhedron::DimB] / s.size - 1) < 1e-12);
    CHECK(row[Polyhedron::DimA] >= row[Polyhedron::DimB]);
    CHECK(row[Polyhedron::DimB] >= row[Polyhedron::DimC]);
    const ConvexMesh& m = Polyhedron::mesh(row.data());
    CHECK(std::abs(polyhedronMass(m).volume / row[Polyhedron::Volume] - 1) < 1e-9);
  }
}
