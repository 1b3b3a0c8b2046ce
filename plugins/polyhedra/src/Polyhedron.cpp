#include "Polyhedron.hpp"

#include "AggregateGenerator.hpp"
#include "Hull.hpp"
#include "MassProperties.hpp"
#include "MeshLibrary.hpp"
#include "SieveSize.hpp"
#include "vedo/Error.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vedo::poly {

ParamSpecs Polyhedron::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      textParam("generator", "box", {"box", "vertices", "random-hull"},
                "where the vertices come from: a box, a vertex list, a random aggregate"),
      vectorParam("half_extents", "m", Vec3(5e-3, 5e-3, 5e-3), "box: half sides"),
      textParam("vertices", "", {},
                "vertices: 'x y z; x y z; ...' in m (their convex hull is used)"),
      scalarParam("seed", "-", 1, 0, 1e15, "random-hull: seed of this aggregate"),
      scalarParam("points", "-", 16, 4, 100, "random-hull: points whose hull is taken"),
      scalarParam("size", "m", 1e-2, 0, inf,
                  "random-hull: the aggregate's size (see size_by); vertices: same, if > 0"),
      scalarParam("elongation", "-", 1.4, 1, 10, "random-hull: long / intermediate axis"),
      scalarParam("flatness", "-", 0.7, 0.1, 1, "random-hull: short / intermediate axis"),
      textParam("size_by", "intermediate", {"intermediate", "sieve"},
                "what size sets: the intermediate principal extent (dim_b) or the sieve size "
                "(the smallest square opening the aggregate passes)"),
  };
}

namespace {
constexpr Scalar kMaxAspect = 10000;
} // namespace

std::vector<Scalar> Polyhedron::rowFromPoints(const std::vector<Vec3>& points, Scalar size,
                                              SizeBy by, bool wantSieve) {
  for (const Vec3& x : points)
    if (!x.allFinite()) throw Error("polyhedron: every vertex coordinate must be a finite number");
  ConvexMesh m = meshFromTriangles(points, convexHull(points));
  PrincipalFrame pf = toPrincipalFrame(m);
  auto extents = [](const ConvexMesh& mm) {
    Vec3 lo = Vec3::Constant(std::numeric_limits<Scalar>::infinity()), hi = -lo;
    for (const Vec3& v : mm.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    Vec3 e = hi - lo;
    std::sort(e.data(), e.data() + 3, std::greater<Scalar>());
    return e;
  };
  Vec3 dims = extents(m);
  // A hull far longer than it is thick is a mistyped vertex (a fuzzed file's
  // -2147483649 among millimetres kept the sieve search busy for minutes),
  // not an aggregate: its mass, contacts and sieve size would all be noise.
  if (!(dims[2] > 0) || !(dims[0] <= kMaxAspect * dims[2]))
    throw Error("polyhedron: the vertices' hull is " + std::to_string(dims[0]) + " long and " +
                std::to_string(dims[2]) + " thick; allowed: longest / shortest extent <= " +
                std::to_string(int(kMaxAspect)) + " (is a vertex mistyped?)");
  Scalar sieve = std::numeric_limits<Scalar>::quiet_NaN();
  if (wantSieve || (size > 0 && by == SizeBy::Sieve)) sieve = sieveSize(m.vertices).side;
  if (size > 0) {
    const Scalar s = size / (by == SizeBy::Sieve ? sieve : dims[1]);
    for (Vec3& v : m.vertices) v *= s;
    m.finish();
    pf.centre *= s;
    pf.volume *= s * s * s;
    pf.moments *= s * s * s * s * s;
    dims *= s;
    sieve = by == SizeBy::Sieve ? size : sieve * s;
  }
  const Quat q(pf.rotation);
  const Vec3 ipm = pf.moments / pf.volume;
  const std::size_t idx = MeshLibrary::instance().add(m);
  return {Scalar(idx), m.radius,      dims[0],       dims[1],       dims[2], pf.volume,
          ipm.x(),     ipm.y(),       ipm.z(),       q.w(),         q.x(),   q.y(),
          q.z(),       pf.centre.x(), pf.centre.y(), pf.centre.z(), sieve};
}

std::vector<Scalar> Polyhedron::shapeRow(const Params& p) const {
  const std::string& gen = p.text("generator");
  std::vector<Vec3> pts;
  Scalar size = 0;
  if (gen == "box") {
    const Vec3 h = p.vector("half_extents");
    if (!(h.minCoeff() > 0) || !h.allFinite())
      throw InputError(p.loc("half_extents"), "polyhedron: half_extents must be positive");
    for (int k = 0; k < 8; ++k)
      pts.push_back(Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  } else if (gen == "vertices") {
    std::string s = p.text("vertices");
    std::replace(s.begin(), s.end(), ';', ' ');
    std::replace(s.begin(), s.end(), ',', ' ');
    std::istringstream in(s);
    Scalar x, y, z;
    while (in >> x >> y >> z) pts.push_back(Vec3(x, y, z));
    if (!in.eof() || pts.size() < 4)
      throw InputError(p.loc("vertices"),
                       "polyhedron: 'vertices' needs at least 4 points 'x y z; x y z; ...'");
    size = p.scalar("size") * (p.given("size") ? 1 : 0);
  } else {
    AggregateSpec a;
    a.seed = std::uint64_t(p.scalar("seed"));
    a.points = int(p.scalar("points"));
    a.size = p.scalar("size");
    a.elongation = p.scalar("elongation");
    a.flatness = p.scalar("flatness");
    if (!(a.size > 0)) throw InputError(p.loc("size"), "polyhedron: random-hull needs size > 0");
    pts = aggregatePoints(a);
    size = a.size;
  }
  try {
    const SizeBy by = p.text("size_by") == "sieve" ? SizeBy::Sieve : SizeBy::Intermediate;
    return rowFromPoints(pts, size, by, true);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(gen == "vertices" ? p.loc("vertices") : p.loc("generator"), e.what());
  }
}

MassProperties Polyhedron::massProperties(const Scalar* row) const {
  MassProperties m;
  m.volume = row[Volume];
  m.inertiaPerMass = Vec3(row[InertiaX], row[InertiaY], row[InertiaZ]);
  m.boundingRadius = row[Radius];
  m.finite = true;
  return m;
}

Scalar Polyhedron::surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                                   const Vec3& p) const {
  // The bounding sphere: a lower bound, which is all the broad phase needs.
  return (p - b.x[body]).norm() - row[Radius];
}

void Polyhedron::bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo,
                        Vec3& hi) const {
  lo = b.x[body] - Vec3::Constant(row[Radius]);
  hi = b.x[body] + Vec3::Constant(row[Radius]);
}

std::vector<std::string> Polyhedron::rowNames() const {
  return {"mesh",
          "bounding_radius",
          "dim_a",
          "dim_b",
          "dim_c",
          "volume",
          "inertia_per_mass_x",
          "inertia_per_mass_y",
          "inertia_per_mass_z",
          "rotation_w",
          "rotation_x",
          "rotation_y",
          "rotation_z",
          "centre_x",
          "centre_y",
          "centre_z",
          "sieve_size"};
}

const ConvexMesh& Polyhedron::mesh(const Scalar* row) {
  return MeshLibrary::instance().get(std::size_t(row[Mesh]));
}

} // namespace vedo::poly
